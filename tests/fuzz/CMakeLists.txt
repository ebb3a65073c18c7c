# libFuzzer targets, one per reader (clang, -fsanitize=fuzzer,address,undefined), all in one
# executable: fuzz_main.cpp runs the target named by the link it is started through,
# fuzz_<target> (made here next to it). Built with -DDUTYCYCLE_FUZZ=ON; tests/fuzz/run_fuzzers.sh
# seeds them from the shipped files and runs each for a bounded time.
set(DUTYCYCLE_FUZZ_TARGETS catalog_json soil_sinkage_filter axle_kin_filter maneuver_log stream_samples
    duty_cycle_table valve_calibration table_check rt_datagram rt_options)
set(fuzz_sources fuzz_main.cpp)
foreach(target IN LISTS DUTYCYCLE_FUZZ_TARGETS)
  list(APPEND fuzz_sources fuzz_${target}.cpp)
endforeach()
add_executable(dutycycle_fuzz ${fuzz_sources})
target_link_libraries(dutycycle_fuzz PRIVATE dutycycle dutycycle_apps)
target_link_options(dutycycle_fuzz PRIVATE -fsanitize=fuzzer)
target_include_directories(dutycycle_fuzz PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(dutycycle_fuzz PRIVATE DUTYCYCLE_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}")
foreach(target IN LISTS DUTYCYCLE_FUZZ_TARGETS)
  add_custom_command(TARGET dutycycle_fuzz POST_BUILD
                     COMMAND "${CMAKE_COMMAND}" -E create_symlink dutycycle_fuzz fuzz_${target}
                     WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" VERBATIM)
endforeach()
