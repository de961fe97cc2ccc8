# `ffconform explore`: random scenes, judged as `run` judges cases, classified and reduced.
add_library(ff_explore STATIC generator.cpp ties.cpp features.cpp signature.cpp reducer.cpp geometry_check.cpp
            scene_runner.cpp explore.cpp summary.cpp explore_cli.cpp)
target_link_libraries(ff_explore PUBLIC ff_run PRIVATE ff_warnings)
ff_unit_tests(ff_explore generator_test.cpp ties_test.cpp reducer_test.cpp signature_test.cpp summary_test.cpp
              geometry_check_test.cpp)
