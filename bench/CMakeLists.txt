# Google Benchmark targets: numbers live here, never in timed tests.
file(GLOB ff_bench_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ref/*_bench.cpp ${PROJECT_SOURCE_DIR}/harness/*_bench.cpp)
if(ff_bench_sources)
  add_executable(ffbench ${ff_bench_sources})
  target_link_libraries(ffbench PRIVATE ffharness benchmark::benchmark_main ff_warnings ff_strict_fp)
endif()
