# Google Benchmark binaries, one per library: tests/bench/bench_<lib>.cpp -> bench_<lib>.
# Not part of `all`, so `make test` does not pay for them: `make bench` builds and runs them, and .ci/run
# builds them (target `benchmarks`) after the tests so that they cannot rot.
find_package(benchmark REQUIRED)
foreach(lib IN ITEMS dmp bt bls sim tasks)
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/bench_${lib}.cpp)
  if(EXISTS ${src})
    add_executable(bench_${lib} EXCLUDE_FROM_ALL ${src})
    target_link_libraries(bench_${lib} PRIVATE skill::${lib} benchmark::benchmark_main)
    target_compile_definitions(bench_${lib} PRIVATE SKILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    skill_set_warnings(bench_${lib})
    list(APPEND bench_targets bench_${lib})
  endif()
endforeach()
add_custom_target(benchmarks DEPENDS ${bench_targets})
