# The Python package `ilpo`: the pure-Python side (python/ilpo/*.py: Gymnasium's Env and vector
# API, spaces) over the compiled `ilpo._ilpo` (python/src/: the registry, Env, VectorEnv and
# saved policies through pybind11). Laid out in the build tree as build/python/ilpo/, so that
# `PYTHONPATH=build/python python3 -c 'import ilpo'` works without installing.

file(GLOB ILPO_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation of the static libraries it links (minutes of link for
# nothing measurable: the hot loops are in the libraries, compiled already).
pybind11_add_module(_ilpo MODULE NO_EXTRAS ${ILPO_PYTHON_SOURCES})
target_link_libraries(_ilpo PRIVATE ilpo_core ilpo_envs)
target_include_directories(_ilpo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
ilpo_set_warnings(_ilpo)
set(ILPO_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/ilpo)
set_target_properties(_ilpo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ILPO_PYTHON_PACKAGE_DIR}
                                       UNITY_BUILD OFF)

file(GLOB ILPO_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ilpo/*.py)
set(_ilpo_python_copies)
foreach(py ${ILPO_PYTHON_FILES})
  get_filename_component(name ${py} NAME)
  add_custom_command(OUTPUT ${ILPO_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${py} ${ILPO_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${py} VERBATIM)
  list(APPEND _ilpo_python_copies ${ILPO_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(ilpo_python_package ALL DEPENDS ${_ilpo_python_copies})
add_dependencies(_ilpo ilpo_python_package)

install(TARGETS _ilpo LIBRARY DESTINATION ${ILPO_PYTHON_INSTALL_DIR}/ilpo)
install(FILES ${ILPO_PYTHON_FILES} DESTINATION ${ILPO_PYTHON_INSTALL_DIR}/ilpo)
