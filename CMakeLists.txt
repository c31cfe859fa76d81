cmake_minimum_required(VERSION 3.18)
project(ilpo VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ILPO_BUILD_TESTS "Build the Catch2 tests" ON)
option(ILPO_WERROR "Treat warnings as errors" OFF)
option(ILPO_SANITIZE "Build with ASan and UBSan" OFF)
option(ILPO_ALLOW_REFERENCE_BLAS "Configure even when OpenBLAS is missing" OFF)
option(ILPO_UNITY_BUILD "Compile sources in batches of 8 per translation unit" ON)

# Each LibTorch translation unit spends most of its time on the same inline LibTorch code, so
# compiling eight sources as one roughly halves a full build (the suite's build is most of CI's
# time). The price: editing one file recompiles its batch. -DILPO_UNITY_BUILD=OFF for editing.
if(ILPO_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(Dependencies)
include(Warnings)
include(Sanitizers)
include(PythonBindings)

# ilpo_envs: environments and experts, with base/ below them (the input-error type and atomic
# file writing every layer uses). No LibTorch anywhere in it (fast to build, easy to reuse).
file(GLOB_RECURSE ILPO_ENVS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/base/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/envs/*.cpp)
add_library(ilpo_envs STATIC ${ILPO_ENVS_SOURCES})
# Headers are included by their path from the repository root ("envs/registry.h"); installed,
# that root is include/ilpo/ (see the install rules below).
target_include_directories(ilpo_envs PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ilpo>)
target_link_libraries(ilpo_envs PUBLIC Threads::Threads PRIVATE opencv_core opencv_imgproc)
ilpo_set_warnings(ilpo_envs)

# ilpo_data: demonstration datasets in the Minari layout (HDF5 + JSON). No LibTorch.
file(GLOB_RECURSE ILPO_DATA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ilpo/data/*.cpp)
list(FILTER ILPO_DATA_SOURCES EXCLUDE REGEX ".*_tensors\\.cpp$")
add_library(ilpo_data STATIC ${ILPO_DATA_SOURCES})
target_link_libraries(ilpo_data PUBLIC ilpo_envs PRIVATE ilpo_hdf5 nlohmann_json::nlohmann_json spdlog::spdlog)
ilpo_set_warnings(ilpo_data)
set_source_files_properties(ilpo/data/metadata_json.cpp PROPERTIES
  COMPILE_DEFINITIONS ILPO_VERSION_STRING="${PROJECT_VERSION}")

# ilpo_core: everything that needs LibTorch (networks, methods, evaluation, checkpoints).
file(GLOB_RECURSE ILPO_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ilpo/*.cpp)
list(FILTER ILPO_CORE_SOURCES EXCLUDE REGEX ".*/ilpo/data/.*")
file(GLOB ILPO_DATA_TENSOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ilpo/data/*_tensors.cpp)
add_library(ilpo_core STATIC ${ILPO_CORE_SOURCES} ${ILPO_DATA_TENSOR_SOURCES})
# CBLAS for the hand-written MLP step-1 pass (ilpo/methods/ilpo/mlp_step1_kernel.cpp): Debian's
# libblas.so is the alternative setup.sh points at OpenBLAS, the BLAS LibTorch itself calls.
find_path(ILPO_CBLAS_INCLUDE_DIR cblas.h PATH_SUFFIXES x86_64-linux-gnu openblas REQUIRED)
find_library(ILPO_CBLAS_LIBRARY NAMES cblas blas openblas REQUIRED)
# Wrapped in a target so that the installed config (cmake/ilpoConfig.cmake.in) can point it at
# the CBLAS found where ilpo is used rather than at this machine's path.
add_library(ilpo_cblas INTERFACE)
target_link_libraries(ilpo_cblas INTERFACE ${ILPO_CBLAS_LIBRARY})
# LibTorch's config gives a list (targets and a library path); wrapped the same way, for the
# same reason.
add_library(ilpo_torch INTERFACE)
target_link_libraries(ilpo_torch INTERFACE ${TORCH_LIBRARIES})
target_link_libraries(ilpo_core PUBLIC ilpo_data ilpo_envs ilpo_torch spdlog::spdlog ZLIB::ZLIB
  PRIVATE ilpo_cblas)
target_include_directories(ilpo_core PRIVATE ${ILPO_CBLAS_INCLUDE_DIR})
target_precompile_headers(ilpo_core PRIVATE <torch/torch.h>)
# Only version.cpp sees the version, so the precompiled header stays valid for other targets.
set_source_files_properties(ilpo/version.cpp PROPERTIES
  COMPILE_DEFINITIONS ILPO_PROJECT_VERSION="${PROJECT_VERSION}" SKIP_PRECOMPILE_HEADERS ON)
ilpo_set_warnings(ilpo_core)

# The experiment runner and the `ilpo` command line.
file(GLOB_RECURSE ILPO_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/experiments/*.cpp)
list(FILTER ILPO_EXPERIMENTS_SOURCES EXCLUDE REGEX ".*/experiments/main\\.cpp$")
add_library(ilpo_experiments STATIC ${ILPO_EXPERIMENTS_SOURCES})
target_link_libraries(ilpo_experiments PUBLIC ilpo_core yaml-cpp CLI11::CLI11 nlohmann_json::nlohmann_json
                      spdlog::spdlog opencv_core opencv_imgcodecs opencv_videoio)
target_precompile_headers(ilpo_experiments REUSE_FROM ilpo_core)
ilpo_skip_pch_for_torch_free_sources(${ILPO_EXPERIMENTS_SOURCES})
ilpo_set_warnings(ilpo_experiments)

add_executable(ilpo experiments/main.cpp)
target_link_libraries(ilpo PRIVATE ilpo_experiments)
ilpo_set_warnings(ilpo)

# Installation: the four static libraries and the `ilpo` executable, exported as ilpo::<target>,
# and the headers under include/ilpo/, so that a program of one's own can register environments,
# experts and methods and build against an installed ilpo with find_package(ilpo)
# (examples/custom_method, docs/extending.md). ilpo_hdf5, ilpo_cblas and ilpo_torch are exported
# too (static libraries' private links reach whoever links them); the config re-points them at
# the HDF5, CBLAS and LibTorch found where ilpo is used. The precompiled header and the unity
# batches are private build settings and stay out of the export.
include(CMakePackageConfigHelpers)
set(ILPO_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ilpo)
install(TARGETS ilpo_envs ilpo_data ilpo_core ilpo_experiments ilpo_hdf5 ilpo_cblas ilpo_torch
        ilpo
        EXPORT ilpoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY base envs ilpo experiments
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ilpo
        FILES_MATCHING PATTERN "*.h")
install(EXPORT ilpoTargets NAMESPACE ilpo:: DESTINATION ${ILPO_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/ilpoConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/ilpoConfig.cmake
                              INSTALL_DESTINATION ${ILPO_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ilpoConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ilpoConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ilpoConfigVersion.cmake
        DESTINATION ${ILPO_INSTALL_CMAKEDIR})

# The Python module `ilpo` (python/): the environments and saved policies from Python.
if(ILPO_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(ILPO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
