# Project-wide warnings, applied to ilpo's own targets only.
function(ilpo_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
  if(ILPO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# A precompiled <torch/torch.h> makes every source of a target pay for parsing it (seconds per
# file). Sources that include nothing torch-based skip it; a wrong guess only costs build time.
function(ilpo_skip_pch_for_torch_free_sources)
  foreach(src ${ARGN})
    file(READ ${src} text)
    if(NOT text MATCHES "#include [<\"](torch/|ilpo/(nets|methods|eval|checkpoint|common|data/transitions)|experiments/(runner/(experiment_runner|method_factory)|bench_train))")
      set_source_files_properties(${src} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    endif()
  endforeach()
endfunction()
