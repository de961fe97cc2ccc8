add_library(ff_base STATIC atomic_file.cpp read_file.cpp suggest.cpp)
target_include_directories(ff_base PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ff_base PRIVATE ff_warnings)
ff_unit_tests(ff_base excerpt_test.cpp read_file_test.cpp)
