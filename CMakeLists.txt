cmake_minimum_required(VERSION 3.25)
project(ffconform VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS ON)   # gnu++20: __float128 literals and numeric_limits
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FFCONFORM_WERROR "Treat warnings as errors (CI)" OFF)
option(FFCONFORM_WITH_GL "Build the OSMesa and EGL backends" ON)

find_package(glm REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
# OpenImageIO through pkg-config: Debian 12's CMake config names /usr/include/opencv4, which is absent without OpenCV.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr gmp)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
if(FFCONFORM_WITH_GL)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl gl)
endif()

# Policy lives in INTERFACE targets, not in variables.
add_library(ff_warnings INTERFACE)
target_compile_options(ff_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-psabi
                       $<$<BOOL:${FFCONFORM_WERROR}>:-Werror>)
# The reference's results must not move with the compiler's FMA contraction.
add_library(ff_strict_fp INTERFACE)
target_compile_options(ff_strict_fp INTERFACE -ffp-contract=off -fno-fast-math)

enable_testing()
include(GoogleTest)

add_subdirectory(ref)
add_subdirectory(harness)
add_subdirectory(tools)
add_subdirectory(bench)
add_subdirectory(tests)

# --- fuzzing ---
# FFCONFORM_FUZZ=ON (Clang only; tools/fuzz.sh configures build/fuzz): every library is instrumented
# with -fsanitize=fuzzer-no-link,address,undefined and harness/parser_fuzz.cpp becomes the libFuzzer
# executable `parser_fuzz` (-fsanitize=fuzzer,address,undefined). Off by default: no effect on other builds.
option(FFCONFORM_FUZZ "Build the libFuzzer targets (Clang only)" OFF)
if(FFCONFORM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FFCONFORM_FUZZ needs Clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(ff_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
  foreach(lib ffref ffharness)
    target_compile_options(${lib} PRIVATE ${ff_fuzz_flags})
  endforeach()
  add_executable(parser_fuzz harness/parser_fuzz.cpp)
  target_compile_options(parser_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
  target_link_options(parser_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(parser_fuzz PRIVATE ffharness ff_warnings)
endif()
# --- end fuzzing ---
