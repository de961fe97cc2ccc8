find_package(CLI11 CONFIG REQUIRED)
add_executable(ffconform ffconform.cpp cli.cpp cli_args.cpp)
target_link_libraries(ffconform PRIVATE ff_run ff_explore ff_bench ff_golden CLI11::CLI11 ff_warnings)
