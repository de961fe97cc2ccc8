cmake_minimum_required(VERSION 3.25)
project(ffconform VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS ON)   # gnu++20: __float128 literals and numeric_limits
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FFCONFORM_WERROR "Treat warnings as errors (CI)" OFF)
option(FFCONFORM_WITH_GL "Build the OSMesa and EGL backends" ON)
# The libFuzzer tree (tools/fuzz.sh configures build/fuzz with Clang, FFCONFORM_WITH_GL=OFF): every
# library is compiled with coverage instrumentation and ASan+UBSan, so the fuzz targets in fuzz/ link
# the very libraries the CLI uses. No __float128 or MPFR tier (FF_NO_EXTENDED_TIERS: Clang's libstdc++
# lacks numeric_limits<__float128>, which Boost.Multiprecision needs) and no SIMD batch tier.
option(FFCONFORM_FUZZ "Build the libFuzzer targets (Clang only)" OFF)
if(FFCONFORM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FFCONFORM_FUZZ needs Clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(FF_NO_EXTENDED_TIERS FF_NO_SIMD_TIER)
endif()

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
# -Wno-restrict: GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string` at -O2
# (GCC bug 105329); it is not about our code, and -Werror would make it fatal.
target_compile_options(ff_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-psabi
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       $<$<BOOL:${FFCONFORM_WERROR}>:-Werror>)
# The reference's results must not move with the compiler's FMA contraction, nor with GCC's
# vectorizer: GCC 12.2 at -O2 drops a double -> float -> double rounding when SLP packs two struct
# members (ref/strict_fp_test.cpp is the canary; the reference is scalar, so it costs little).
add_library(ff_strict_fp INTERFACE)
target_compile_options(ff_strict_fp INTERFACE -ffp-contract=off -fno-fast-math
                       $<$<CXX_COMPILER_ID:GNU>:-fno-tree-vectorize>)

enable_testing()
include(GoogleTest)

# Unit tests sit beside the code and share one thin main; one executable per test file, so a file's
# tests build and run on their own (`ninja lighting_test`). ff_unit_tests(LIB SOURCES...) registers them.
add_library(ff_test_main OBJECT tests/test_main.cpp)
target_link_libraries(ff_test_main PUBLIC GTest::gtest GTest::gmock)
function(ff_unit_tests lib)
  file(RELATIVE_PATH label ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(src ${ARGN})
    get_filename_component(target ${src} NAME_WE)
    add_executable(${target} ${src} $<TARGET_OBJECTS:ff_test_main>)
    target_link_libraries(${target} PRIVATE ${lib} GTest::gtest GTest::gmock ff_warnings ff_strict_fp)
    target_compile_definitions(${target} PRIVATE FF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                               FF_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;${label}")
  endforeach()
endfunction()

# Layers, bottom to top: ref (the clean-room reference), harness (its folders in the order of
# harness/CMakeLists.txt), bench, tools (the CLI), then the whole-system tests and the fuzz targets.
# A folder includes only from the layers below it.
add_subdirectory(ref)
add_subdirectory(harness)
add_subdirectory(bench)
add_subdirectory(tools)
add_subdirectory(tests)
add_subdirectory(fuzz)

