cmake_minimum_required(VERSION 3.25)
project(vekta VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VEKTA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VEKTA_NATIVE "Tune for the build machine (-march=native)" ON)
option(VEKTA_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VEKTA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)

# Layers above the engine are built first so that the command line can link them.
foreach(layer render instrument)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
add_subdirectory(src)

if(VEKTA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VEKTA_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/benchmarks/CMakeLists.txt)
  add_subdirectory(tests/benchmarks)
endif()
