# SketchBench: sketch-based 3D character modelling workbench (C++17).
# Dependency traps of Debian 12 are handled in cmake/SbDependencies.cmake
# (../shared/docs/PLATFORM.md, "CMake traps").
cmake_minimum_required(VERSION 3.22)
# C is needed: Debian's VTK links VTK::mpi to MPI::MPI_C (trap 2).
project(SketchBench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# AddressSanitizer + UndefinedBehaviorSanitizer builds. ./run fuzz and
# ./run test --sanitize share one: SB_FUZZ (clang, ASan + UBSan plus
# libFuzzer's coverage instrumentation) in build-fuzz/, which builds the
# fuzz_* executables and every test, so the hour-long instrumented build of
# all libraries is done once for both. SB_SANITIZE is the same without the
# coverage instrumentation (any compiler; undefined behaviour aborts), for
# builds outside ./run.
option(SB_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SB_FUZZ "Build with ASan, UBSan and libFuzzer's coverage instrumentation, and the fuzz_* executables (clang)" OFF)
if(SB_FUZZ)
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SbDependencies)
include(SbTargets)

enable_testing()

add_subdirectory(algorithms)
add_subdirectory(workbench/project)
add_subdirectory(workbench/filters)
add_subdirectory(datasets)
add_subdirectory(evaluation)
add_subdirectory(workbench/app)
add_subdirectory(workbench/cli)
add_subdirectory(workbench/python)
add_subdirectory(tests)
