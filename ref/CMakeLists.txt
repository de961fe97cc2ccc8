# ffref: the clean-room reference. Spec and textbooks only; never a GL, EGL or Mesa header, and
# nothing from harness/ (the ground floor includes only itself).
add_library(ffref STATIC placeholder.cpp raster_instantiate.cpp)
target_include_directories(ffref PUBLIC ${PROJECT_SOURCE_DIR})
# XYZW_ONLY: GLM without anonymous unions, so vec/mat can hold MPFR values; UNRESTRICTED: inverse()
# and transpose() for __float128 and MPFR. Geometric functions go through ref/vecmath.h (tier traits).
target_compile_definitions(ffref PUBLIC GLM_FORCE_UNRESTRICTED_GENTYPE GLM_FORCE_XYZW_ONLY GLM_FORCE_CXX17)
# ff_strict_fp is PUBLIC: the reference is mostly templates, instantiated in the harness, tests and
# bench translation units, and the numeric policy has to hold wherever they are compiled.
target_link_libraries(ffref PUBLIC glm::glm PkgConfig::MPFR quadmath ff_strict_fp PRIVATE ff_warnings)

ff_unit_tests(ffref
  clip_test.cpp cohen_sutherland_test.cpp coverage_test.cpp lighting_test.cpp machine_test.cpp
  arrays_test.cpp normals_test.cpp raster_line_test.cpp raster_point_test.cpp raster_polygon_test.cpp strict_fp_test.cpp)
