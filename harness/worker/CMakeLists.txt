add_library(ff_worker STATIC worker.cpp worker_pool.cpp child_io.cpp contained_reference.cpp serialize.cpp)
target_link_libraries(ff_worker PUBLIC ff_play $<$<BOOL:${FFCONFORM_WITH_GL}>:ff_gl> PRIVATE ff_warnings)
ff_unit_tests(ff_worker worker_test.cpp serialize_test.cpp worker_pool_test.cpp)
