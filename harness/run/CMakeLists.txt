add_library(ff_run STATIC runner.cpp)
target_link_libraries(ff_run PUBLIC ff_report ff_golden ff_judge PRIVATE ff_warnings)
ff_unit_tests(ff_run runner_test.cpp)
