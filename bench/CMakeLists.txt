# The raw-GL twin of our pipeline (`bench --vs-raw`) and the lower-bound programs (`--vs-floor`), a
# library of its own below app/.
add_library(shadelab_bench STATIC raw_reference.cpp lower_bound.cpp lower_bound_setup.cpp
  lower_bound_shaders.cpp gl_texture.cpp)
target_include_directories(shadelab_bench PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(shadelab_bench PUBLIC shadelab_raster)

# Benchmarks (Google Benchmark). Built with the rest (not under the sanitizers, which would time
# their checks); run by hand or by scripts/bench.
if(NOT SHADELAB_SANITIZE)
  find_package(benchmark REQUIRED)
  add_executable(bench_cpu bench_cpu.cpp)
  target_link_libraries(bench_cpu PRIVATE shadelab_trace shadelab_compare shadelab_builtin
    benchmark::benchmark fmt::fmt)
  # Through the driver: the BRDF lab's measurements.
  add_executable(bench_gl bench_gl.cpp)
  target_compile_definitions(bench_gl PRIVATE ${SHADELAB_SOURCE_DIR_DEFINE})
  target_link_libraries(bench_gl PRIVATE shadelab_explain benchmark::benchmark fmt::fmt)
endif()
# A smoke run: the benchmarks build and run (no time is asserted; not under the sanitizers).
if(SHADELAB_TESTS AND NOT SHADELAB_SANITIZE)
  add_test(NAME bench_smoke COMMAND bench_cpu --benchmark_filter=BM_TraceDiffuse/0|BM_Flip --benchmark_min_time=0.01)
  add_test(NAME bench_gl_smoke COMMAND bench_gl --benchmark_filter=BM_BrdfJsonGgx --benchmark_min_time=0.01)
endif()
