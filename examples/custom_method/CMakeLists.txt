# An out-of-tree ilpo program: one environment, one expert and one method of its own, registered
# before ilpo's command line runs. Built against an installed ilpo:
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=/path/to/ilpo-prefix
cmake_minimum_required(VERSION 3.18)
project(ilpo_custom_method LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(ilpo CONFIG REQUIRED)

add_executable(my_ilpo
  main.cpp
  plugins.cpp
  line_walk_env.cpp
  line_walk_expert.cpp
  lookahead_method.cpp
  lookahead_registration.cpp
  demonstrations.cpp)  # the only source that includes LibTorch
target_link_libraries(my_ilpo PRIVATE ilpo::ilpo_experiments)
target_compile_options(my_ilpo PRIVATE -Wall -Wextra -Wno-unused-parameter)
