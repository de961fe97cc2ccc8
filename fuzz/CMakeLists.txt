# FFCONFORM_FUZZ=ON (Clang only; tools/fuzz.sh configures build/fuzz): fuzz/parser_fuzz.cpp and the
# sources it needs (parser, enum names, meshes, the reference context at the float/double/long-double
# tiers) become the libFuzzer executable `parser_fuzz`, compiled on their own with
# -fsanitize=fuzzer,address,undefined, FF_NO_SIMD_TIER (no batch tier: its kernels live in ffref) and
# FF_NO_EXTENDED_TIERS (ref/scalar.h: no __float128 or MPFR tier; Clang's libstdc++ lacks
# numeric_limits<__float128>, which Boost.Multiprecision needs). The
# other targets are untouched (build only `parser_fuzz` in a Clang tree). Off by default.
option(FFCONFORM_FUZZ "Build the libFuzzer targets (Clang only)" OFF)
if(FFCONFORM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FFCONFORM_FUZZ needs Clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(ff_fuzz_sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  add_executable(parser_fuzz
    parser_fuzz.cpp ${PROJECT_SOURCE_DIR}/harness/case/parser.cpp ${PROJECT_SOURCE_DIR}/harness/case/enum_names.cpp ${PROJECT_SOURCE_DIR}/harness/case/mesh.cpp
    ${PROJECT_SOURCE_DIR}/harness/play/ref_context.cpp ${PROJECT_SOURCE_DIR}/harness/play/ref_tier_float.cpp ${PROJECT_SOURCE_DIR}/harness/play/ref_tier_double.cpp
    ${PROJECT_SOURCE_DIR}/harness/play/ref_tier_long_double.cpp)
  target_include_directories(parser_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(parser_fuzz PRIVATE FF_NO_EXTENDED_TIERS FF_NO_SIMD_TIER
                             GLM_FORCE_UNRESTRICTED_GENTYPE GLM_FORCE_XYZW_ONLY GLM_FORCE_CXX17)
  target_compile_options(parser_fuzz PRIVATE ${ff_fuzz_sanitizers} -fno-omit-frame-pointer)
  target_link_options(parser_fuzz PRIVATE ${ff_fuzz_sanitizers})
  target_link_libraries(parser_fuzz PRIVATE glm::glm PkgConfig::MPFR ff_warnings ff_strict_fp)
endif()
