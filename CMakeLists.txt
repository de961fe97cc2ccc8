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

add_subdirectory(ref)
add_subdirectory(harness)
add_subdirectory(tools)
add_subdirectory(bench)
add_subdirectory(tests)

# --- fuzzing ---
# FFCONFORM_FUZZ=ON (Clang only; tools/fuzz.sh configures build/fuzz): harness/parser_fuzz.cpp and the
# sources it needs (parser, enum names, meshes, the reference context at the float/double/long-double
# tiers) become the libFuzzer executable `parser_fuzz`, compiled on their own with
# -fsanitize=fuzzer,address,undefined and FF_NO_EXTENDED_TIERS (ref/scalar.h: no __float128 or MPFR
# tier; Clang's libstdc++ lacks numeric_limits<__float128>, which Boost.Multiprecision needs). The
# other targets are untouched (build only `parser_fuzz` in a Clang tree). Off by default.
option(FFCONFORM_FUZZ "Build the libFuzzer targets (Clang only)" OFF)
if(FFCONFORM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FFCONFORM_FUZZ needs Clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(ff_fuzz_sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  add_executable(parser_fuzz
    harness/parser_fuzz.cpp harness/parser.cpp harness/enum_names.cpp harness/mesh.cpp
    harness/ref_context.cpp harness/ref_tier_float.cpp harness/ref_tier_double.cpp
    harness/ref_tier_long_double.cpp)
  target_include_directories(parser_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(parser_fuzz PRIVATE FF_NO_EXTENDED_TIERS
                             GLM_FORCE_UNRESTRICTED_GENTYPE GLM_FORCE_XYZW_ONLY GLM_FORCE_CXX17)
  target_compile_options(parser_fuzz PRIVATE ${ff_fuzz_sanitizers} -fno-omit-frame-pointer)
  target_link_options(parser_fuzz PRIVATE ${ff_fuzz_sanitizers})
  target_link_libraries(parser_fuzz PRIVATE glm::glm PkgConfig::MPFR ff_warnings ff_strict_fp)
endif()
# --- end fuzzing ---
