# One Catch2 executable per layer, each TEST_CASE registered with CTest on its own so that
# `ctest -j` spreads them over the cores. Tests tagged [.slow] are hidden: they run only when
# asked for by tag (scripts/test.sh --slow).
include(Catch)

# The Python the tests run: ILPO_PYTHON (cmake/PythonBindings.cmake).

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
    ILPO_BINARY="$<TARGET_FILE:ilpo>"
    ILPO_DEFAULT_PYTHON="${ILPO_PYTHON}")
  ilpo_set_warnings(${name})
  # ILPO_SKIP prints the marker: a test that could not run is reported as skipped, not passed.
  catch_discover_tests(${name} TEST_PREFIX "${name}: "
                       PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "ILPO_TEST_SKIPPED: ")
endfunction()

ilpo_add_test_suite(test_envs envs ilpo_envs)
ilpo_add_test_suite(test_data data_layer ilpo_data)
ilpo_add_test_suite(test_core core ilpo_core)
if(TARGET ilpo_core)
  file(GLOB _core_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
  if(_core_tests)
    target_precompile_headers(test_core REUSE_FROM ilpo_core)
    # With the Python bindings the libraries are -fPIC (cmake/PythonBindings.cmake); an
    # executable would be -fPIE, and GCC refuses a precompiled header made with the other flag
    # (every test source would parse LibTorch again). -fPIC code links into it all the same.
    if(CMAKE_POSITION_INDEPENDENT_CODE)
      set_property(TARGET test_core PROPERTY POSITION_INDEPENDENT_CODE OFF)
      target_compile_options(test_core PRIVATE -fPIC)
    endif()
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
           COMMAND ${ILPO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/data_layer/real_minari_test.py
                   $<TARGET_FILE:ilpo> ${PROJECT_SOURCE_DIR}/configs/cartpole_ilpo.yaml)
  set_tests_properties(minari_real_both_ways
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()

# The Python bridge (python/, tests/python/): bridge_test.py against the built module and the
# `ilpo` binary; gymnasium_check_test.py runs Gymnasium's own check_env on every env where
# Gymnasium is importable (installed, or from the folders ILPO_MINARI_REF names, as for the
# Minari test) and exits 77 elsewhere, which CTest reports as skipped.
if(TARGET _ilpo AND TARGET ilpo)
  set(_ilpo_pythonpath "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  add_test(NAME python_bridge
           COMMAND ${ILPO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/bridge_test.py
                   $<TARGET_FILE:ilpo>)
  add_test(NAME python_gymnasium_check_env
           COMMAND ${ILPO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/gymnasium_check_test.py)
  set_tests_properties(python_bridge python_gymnasium_check_env PROPERTIES
                       ENVIRONMENT "${_ilpo_pythonpath}" TIMEOUT 300 LABELS python)
  set_tests_properties(python_bridge python_gymnasium_check_env PROPERTIES SKIP_RETURN_CODE 77)
  # The CoinRun diagnostic scripts (scripts/action_identifiability.py on a dataset `ilpo collect`
  # records, scripts/constant_policy_returns.py).
  add_test(NAME python_coinrun_scripts
           COMMAND ${ILPO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/coinrun_scripts_test.py
                   $<TARGET_FILE:ilpo>)
  set_tests_properties(python_coinrun_scripts PROPERTIES
                       ENVIRONMENT "${_ilpo_pythonpath}" TIMEOUT 300 LABELS python
                       SKIP_RETURN_CODE 77)
endif()

# The install, as a researcher's own program uses it (tests/install/custom_method_test.sh):
# `cmake --install` into a temporary prefix, examples/custom_method built against it with
# find_package(ilpo), and its my_ilpo run with the example's environment, expert and method.
if(TARGET ilpo)
  set(_ilpo_example_flags "")
  if(ILPO_SANITIZE)
    set(_ilpo_example_flags "-fsanitize=address,undefined")
  endif()
  add_test(NAME install_custom_method
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/custom_method_test.sh
                   ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER} ${CMAKE_C_COMPILER}
                   "${_ilpo_example_flags}")
  set_tests_properties(install_custom_method PROPERTIES TIMEOUT 900 LABELS install)
endif()

# CTest splits a test name at ';' (a CMake list), and each half then matches no Catch test and
# passes without running anything: a name with ';' is refused here instead.
set(_ilpo_suites)
foreach(suite test_envs test_data test_core test_experiments)
  if(TARGET ${suite})
    string(APPEND _ilpo_suites " $<TARGET_FILE:${suite}>")
  endif()
endforeach()
add_test(NAME test_names_have_no_semicolon
         COMMAND sh -c "for s in ${_ilpo_suites}; do \"$s\" --list-test-names-only || exit 1; done | grep ';' && exit 1 || exit 0")
