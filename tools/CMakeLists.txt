add_executable(ffconform ffconform.cpp cli.cpp)
target_link_libraries(ffconform PRIVATE ff_run ff_explore ff_bench ff_golden ff_warnings)
