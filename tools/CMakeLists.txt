add_executable(ffconform ffconform.cpp)
target_link_libraries(ffconform PRIVATE ffharness ff_warnings)
