cmake_minimum_required(VERSION 3.20)
project(mmrl LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(MMRL_BUILD_NATIVE "Build the native CLI and trainer (needs libtorch, libonnx)" ON)
option(MMRL_BUILD_TESTS "Build the Catch2 tests" ON)
option(MMRL_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; scripts/build-fuzz.sh)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MmrlModule)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The core: plain C++17 + Eigen; builds natively and with Emscripten.
add_subdirectory(shared)

if(EMSCRIPTEN)
  add_subdirectory(wasm)
else()
  if(MMRL_BUILD_NATIVE)
    add_subdirectory(native)
  endif()
  if(MMRL_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  if(MMRL_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()
