add_library(ff_run STATIC project_root.cpp run_one.cpp jobs.cpp runner.cpp mutants.cpp sensitivity_table.cpp discover.cpp
                          output.cpp lifetime.cpp budget.cpp)
target_link_libraries(ff_run PUBLIC ff_report ff_golden ff_judge PRIVATE ff_warnings)
ff_unit_tests(ff_run runner_test.cpp sensitivity_test.cpp discover_test.cpp output_test.cpp budget_test.cpp)
