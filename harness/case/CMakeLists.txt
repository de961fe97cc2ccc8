add_library(ff_case STATIC lexer.cpp commands.cpp directives.cpp arrays.cpp lists.cpp buffers.cpp parser.cpp enum_names.cpp mesh.cpp)
target_link_libraries(ff_case PUBLIC ffref ff_base PRIVATE ff_warnings)
ff_unit_tests(ff_case parser_test.cpp parser_errors_test.cpp enum_names_test.cpp mesh_test.cpp)
