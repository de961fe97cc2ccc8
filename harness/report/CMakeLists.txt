add_library(ff_report STATIC results.cpp report.cpp markup.cpp variant_image.cpp)
target_link_libraries(ff_report PUBLIC ff_judge PRIVATE ff_warnings)
ff_unit_tests(ff_report results_test.cpp report_test.cpp variant_image_test.cpp)
