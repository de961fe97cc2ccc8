add_library(ff_play STATIC backend_spec.cpp tier.cpp dispatch.cpp ref_context.cpp ref_tier_float.cpp ref_tier_double.cpp
                           ref_tier_long_double.cpp ref_tier_float128.cpp ref_tier_mpfr.cpp ref_tier_simd.cpp)
target_link_libraries(ff_play PUBLIC ff_case PRIVATE ff_warnings)
if(FFCONFORM_WITH_GL)
  target_compile_definitions(ff_play PUBLIC FFCONFORM_WITH_GL=1)
  add_subdirectory(gl)
endif()
ff_unit_tests(ff_play ref_arrays_test.cpp ref_lists_test.cpp)
