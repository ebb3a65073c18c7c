# libFuzzer targets, one per reader (clang, -fsanitize=fuzzer,address,undefined). Built with
# -DDUTYCYCLE_FUZZ=ON; tests/fuzz/run_fuzzers.sh seeds them from the shipped files and runs
# each for a bounded time.
set(DUTYCYCLE_FUZZ_TARGETS catalog_json soil_sinkage_filter axle_kin_filter maneuver_log stream_samples
    duty_cycle_table valve_calibration table_check rt_datagram)
foreach(target IN LISTS DUTYCYCLE_FUZZ_TARGETS)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE dutycycle dutycycle_apps)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(fuzz_${target} PRIVATE DUTYCYCLE_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
