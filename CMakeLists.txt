cmake_minimum_required(VERSION 3.25)
project(dssi VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DSSI_BUILD_TESTS "Build the doctest suite (off for consumers of the engine)" OFF)
option(DSSI_WERROR "Treat warnings as errors" OFF)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)

# Common warning and floating-point flags for every dssi target.
add_library(dssi_flags INTERFACE)
target_compile_options(dssi_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # Bit-identical results across builds and thread counts: the compiler must not fuse a*b+c
  # into an FMA in some places and not others (it would change the last bit of a force).
  -ffp-contract=off
  # No errno from sqrt: it changes no result, and drops the check and library call GCC keeps
  # beside every square root of the contact kernel (a branch per pair).
  -fno-math-errno
  $<$<BOOL:${DSSI_WERROR}>:-Werror>)

add_subdirectory(engine)
add_subdirectory(runner)

if(DSSI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
