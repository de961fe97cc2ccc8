add_library(ff_golden STATIC golden.cpp bless.cpp)
target_link_libraries(ff_golden PUBLIC ff_play ff_base PkgConfig::OIIO PRIVATE ff_warnings)
ff_unit_tests(ff_golden golden_test.cpp)
