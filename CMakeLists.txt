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

# ./run test --sanitize: AddressSanitizer + UndefinedBehaviorSanitizer in their
# own build folder (build-sanitize/); undefined behaviour aborts the test.
option(SB_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# ./run fuzz: clang with libFuzzer's coverage instrumentation plus ASan and
# UBSan, in build-fuzz/; only the fuzz_* executables are built there.
option(SB_FUZZ "Build the libFuzzer executables (clang)" OFF)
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
add_subdirectory(workbench/filters)
add_subdirectory(datasets)
add_subdirectory(evaluation)
add_subdirectory(workbench/app)
add_subdirectory(workbench/cli)
add_subdirectory(tests)
