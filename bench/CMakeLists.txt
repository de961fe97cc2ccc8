# `ffconform bench` (speed and accuracy per tier beside llvmpipe) and the Google Benchmark programs.
# Numbers live here, never in timed tests.
add_library(ff_bench STATIC bench.cpp bench_rig.cpp bench_phong.cpp bench_simd.cpp bench_extremes.cpp)
if(FFCONFORM_WITH_GL)
  target_sources(ff_bench PRIVATE gl_bench_anchor.cpp)   # the llvmpipe fast-path anchor (real GL)
endif()
target_link_libraries(ff_bench PUBLIC ff_worker ff_base PRIVATE ff_warnings)
add_executable(ffbench lighting_bench.cpp raster_bench.cpp)
target_link_libraries(ffbench PRIVATE ff_bench benchmark::benchmark_main ff_warnings ff_strict_fp)
