# Benchmarks (Google Benchmark) and accuracy-vs-time sweeps. scripts/bench runs them in full;
# ctest runs only a smoke pass of each (label "bench").
add_library(appear_sweep STATIC sweep.cpp bench_images.cpp)
target_include_directories(appear_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(appear_sweep PUBLIC appear::image appear::util PRIVATE appear::build_flags)
if(APPEAR_WITH_OIIO)
  target_link_libraries(appear_sweep PRIVATE appear::oiio)
  target_compile_definitions(appear_sweep PRIVATE APPEAR_BENCH_HAVE_OIIO=1)
endif()

find_program(GNUPLOT gnuplot)
function(appear_bench name)
  add_executable(appear_bench_${name} bench_${name}.cpp)
  target_link_libraries(appear_bench_${name} PRIVATE appear_sweep appear::color appear::image
    benchmark::benchmark appear::build_flags)
  add_test(NAME bench.smoke.${name}
           COMMAND appear_bench_${name} --benchmark_min_time=0.01 --benchmark_filter=Smoke)
  set_tests_properties(bench.smoke.${name} PROPERTIES LABELS bench)
endfunction()
function(appear_sweep name)
  add_executable(appear_sweep_${name} sweep_${name}.cpp)
  target_link_libraries(appear_sweep_${name} PRIVATE appear_sweep appear::color appear::image
    appear::build_flags)
  add_test(NAME bench.sweep.${name}
           COMMAND appear_sweep_${name} --smoke --out ${CMAKE_CURRENT_BINARY_DIR}/smoke-${name})
  set_tests_properties(bench.sweep.${name} PROPERTIES LABELS bench
    ENVIRONMENT "APPEAR_SAMPLES=${APPEAR_SAMPLES_DIR}")
endfunction()

appear_bench(color)
appear_bench(image)
appear_bench(manifold)
target_link_libraries(appear_bench_manifold PRIVATE appear::manifold)
appear_sweep(bilateral)
appear_sweep(lut3d)
appear_sweep(manifold)
target_link_libraries(appear_sweep_manifold PRIVATE appear::manifold)
if(APPEAR_WITH_OCIO)
  add_library(appear_bench_fruit STATIC bench_fruit.cpp)
  target_link_libraries(appear_bench_fruit PUBLIC appear_sweep appear::manifold PRIVATE appear::build_flags)
  appear_bench(ocio)
  target_link_libraries(appear_bench_ocio PRIVATE appear_bench_fruit appear::ocio)
  appear_bench(balance)
  target_link_libraries(appear_bench_balance PRIVATE appear_bench_fruit appear::balance)
  appear_sweep(ocio)
  target_link_libraries(appear_sweep_ocio PRIVATE appear_bench_fruit appear::ocio)
endif()
