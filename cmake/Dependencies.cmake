# Finds every dependency; each missing one stops configuration with a single line that says how
# to fix it. All come from Debian packages installed by scripts/setup.sh.

macro(ilpo_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "ilpo: missing dependency ${pkg} (Debian package ${debian}); run scripts/setup.sh")
  endif()
endmacro()

ilpo_require(Threads libc6-dev)
ilpo_require(yaml-cpp libyaml-cpp-dev)
ilpo_require(spdlog libspdlog-dev)
ilpo_require(fmt libfmt-dev)
ilpo_require(CLI11 libcli11-dev)
ilpo_require(nlohmann_json nlohmann-json3-dev)
ilpo_require(OpenCV libopencv-dev COMPONENTS core imgproc imgcodecs videoio)
ilpo_require(HDF5 libhdf5-dev COMPONENTS C)
ilpo_require(ZLIB zlib1g-dev)  # CRC-32 of checkpoint files
if(ILPO_BUILD_TESTS)
  ilpo_require(Catch2 catch2)
endif()

# LibTorch's config prints warnings about optional CUDA pieces; keep them out of the way.
ilpo_require(Torch libtorch-dev)

# Debian's libtorch links libblas.so.3; the reference BLAS makes small networks 4-5x slower.
if(NOT ILPO_ALLOW_REFERENCE_BLAS AND NOT EXISTS "/usr/lib/x86_64-linux-gnu/openblas-pthread/libblas.so.3"
   AND EXISTS "/usr/lib/x86_64-linux-gnu/libblas.so.3")
  message(FATAL_ERROR "ilpo: OpenBLAS is missing (Debian package libopenblas0); run scripts/setup.sh")
endif()

# HDF5's imported target differs across CMake versions; wrap it once.
if(NOT TARGET ilpo_hdf5)
  add_library(ilpo_hdf5 INTERFACE)
  target_include_directories(ilpo_hdf5 INTERFACE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(ilpo_hdf5 INTERFACE ${HDF5_C_LIBRARIES})
  target_compile_definitions(ilpo_hdf5 INTERFACE ${HDF5_DEFINITIONS})
endif()
