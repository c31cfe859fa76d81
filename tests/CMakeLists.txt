# One Catch2 executable per layer, each TEST_CASE registered with CTest on its own so that
# `ctest -j` spreads them over the cores. Tests tagged [.slow] are hidden: they run only when
# asked for by tag (scripts/test.sh --slow).
include(Catch)

add_library(ilpo_catch_main STATIC catch_main.cpp)
target_link_libraries(ilpo_catch_main PUBLIC Catch2::Catch2)

function(ilpo_add_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ilpo_catch_main ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    ILPO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    ILPO_BINARY="$<TARGET_FILE:ilpo>")
  ilpo_set_warnings(${name})
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 600)
endfunction()

ilpo_add_test_suite(test_envs envs ilpo_envs)
ilpo_add_test_suite(test_data data_layer ilpo_data)
ilpo_add_test_suite(test_core core ilpo_core)
if(TARGET ilpo_core)
  file(GLOB _core_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
  if(_core_tests)
    target_precompile_headers(test_core REUSE_FROM ilpo_core)
  endif()
endif()
ilpo_add_test_suite(test_experiments experiments ilpo_experiments)
if(TARGET test_experiments)
  add_dependencies(test_experiments ilpo)  # its tests run the command line
endif()

# Farama's Minari itself, both ways (tests/data_layer/real_minari_test.py): runs where Python can
# import minari and gymnasium, installed or from the folders ILPO_MINARI_REF names (docs/datasets.md);
# elsewhere it exits 77 and CTest reports it as skipped, not passed.
if(TARGET ilpo)
  add_test(NAME minari_real_both_ways
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/data_layer/real_minari_test.py
                   $<TARGET_FILE:ilpo> ${PROJECT_SOURCE_DIR}/configs/cartpole_ilpo.yaml)
  set_tests_properties(minari_real_both_ways
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
