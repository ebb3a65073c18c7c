# Benchmarks (Google Benchmark, Debian's libbenchmark-dev): built by default, never run as
# tests. benchmarks/run_benchmarks.py runs them and the tools and prints each figure next to
# its target and the accuracy reached.
find_package(benchmark REQUIRED)
add_executable(dutycycle_benchmarks bench_model.cpp bench_transient.cpp bench_sinkage.cpp bench_fmu.cpp)
target_link_libraries(dutycycle_benchmarks PRIVATE dutycycle dutycycle_apps benchmark::benchmark)
target_include_directories(dutycycle_benchmarks PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(dutycycle_benchmarks PRIVATE DUTYCYCLE_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}")

# The sinkage field's samples over the benchmark runs (compare_sinkage.py: two builds, the grid study).
add_executable(dutycycle_sinkage_trace sinkage_trace.cpp)
target_link_libraries(dutycycle_sinkage_trace PRIVATE dutycycle)
target_compile_definitions(dutycycle_sinkage_trace PRIVATE DUTYCYCLE_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}")

# The parse + format floor under soil-sinkage's filter mode (filter_floor.cpp).
add_executable(dutycycle_filter_floor filter_floor.cpp)
target_link_libraries(dutycycle_filter_floor PRIVATE dutycycle)

# The co-simulation server's round trip at the DAQ's pace (run_benchmarks.py --rt-seconds).
add_executable(rt_roundtrip rt_roundtrip.cpp)
target_link_libraries(rt_roundtrip PRIVATE dutycycle)

# dc_rt_step through the C library, per preset: CPU time, and instructions under callgrind
# (run_benchmarks.py; the armel build's under qemu, tests/controller/CMakeLists.txt).
add_executable(rt_step_cost rt_step_cost.c)
target_link_libraries(rt_step_cost PRIVATE dutycycle_rt m)
# The math functions it calls, every bit, to compare with the armel build's (README, "On the controller").
add_executable(libm_values libm_values.c)
target_link_libraries(libm_values PRIVATE m)

# The transient preset in the runs of the Chrono SCM comparison (model.md §14's tables).
add_executable(scm_comparison scm_comparison.cpp)
target_link_libraries(scm_comparison PRIVATE dutycycle)
target_include_directories(scm_comparison PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_compile_definitions(scm_comparison PRIVATE DUTYCYCLE_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}")
