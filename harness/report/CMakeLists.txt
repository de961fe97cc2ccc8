add_library(ff_report STATIC results.cpp report.cpp report_data.cpp markup.cpp json_input.cpp severity.cpp
            run_compare.cpp sha256.cpp variant_image.cpp)
target_link_libraries(ff_report PUBLIC ff_judge PRIVATE ff_warnings)
ff_unit_tests(ff_report results_test.cpp report_test.cpp markup_test.cpp json_input_test.cpp sha256_test.cpp
              run_compare_test.cpp severity_test.cpp case_images_test.cpp variant_image_test.cpp)
