# rbcx: one red blood cell in simple shear flow, simulated (IB-LBM + FEM) and rendered headless.
cmake_minimum_required(VERSION 3.25)
project(rbcx VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

# Release unless told otherwise: every number this project reports is a Release number.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RBCX_WERROR "Treat warnings in rbcx code as errors" OFF)
option(RBCX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RBCX_TSAN "Build with ThreadSanitizer" OFF)
option(RBCX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RBCX_BUILD_BENCH "Build the Google Benchmark targets" ON)
# x86-64-v3 (AVX2 + FMA) is on every machine of this project's kind and gives the same
# floating-point results on all of them; "native" may be faster but ties results to one CPU.
set(RBCX_ARCH "x86-64-v3" CACHE STRING "Value for -march (empty: compiler default)")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(cmake/RbcxWarnings.cmake)

find_package(OpenMP REQUIRED COMPONENTS CXX)

add_subdirectory(src)
if(RBCX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RBCX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
