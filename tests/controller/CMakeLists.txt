# The real-time library's tests in a cross-build for the controller (DUTYCYCLE_RT_ONLY,
# cmake/toolchain-armel.cmake): each runs through CMAKE_CROSSCOMPILING_EMULATOR (qemu-arm-static).
# The C test, the allocation test and the step's unit tests (tests/rt/test_rt_step.cpp, with
# Catch2's header and a main of its own: Debian's compiled Catch2 main is the build machine's),
# the portability check (readelf reads any architecture), and the step's every output against
# the build machine's library (DUTYCYCLE_HOST_BUILD_DIR: a build of the same source for the
# machine that runs the emulator).
set(tests "${PROJECT_SOURCE_DIR}/tests")
find_package(Threads REQUIRED)
find_program(DUTYCYCLE_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

add_executable(rt_c_api_test "${tests}/rt/c_api_test.c")
target_link_libraries(rt_c_api_test PRIVATE dutycycle_rt Threads::Threads m)
target_compile_definitions(rt_c_api_test PRIVATE DUTYCYCLE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}"
                                                 DUTYCYCLE_VERSION="${PROJECT_VERSION}")
add_test(NAME rt.c_api COMMAND rt_c_api_test)

add_executable(rt_step_allocations "${tests}/rt/rt_step_allocations.cpp")
target_link_libraries(rt_step_allocations PRIVATE dutycycle_rt)
target_compile_definitions(rt_step_allocations PRIVATE DUTYCYCLE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}")
# 2000 steps a preset (the program's least) instead of 20000: under the emulator a transient step
# on soil takes milliseconds (the sinkage field of model.md §14); 2000 steps at 1.5 m/s roll 3 m,
# through the sinkage memory's whole-cell shifts (every half margin, about 0.15 m), where an
# allocation would show.
add_test(NAME rt.step_allocates_nothing COMMAND rt_step_allocations 2000)

add_executable(rt_step_tests "${tests}/rt/test_rt_step.cpp" catch_main.cpp)
target_link_libraries(rt_step_tests PRIVATE dutycycle)
target_include_directories(rt_step_tests PRIVATE "${tests}")
target_compile_definitions(rt_step_tests PRIVATE DUTYCYCLE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(rt_step_tests PROPERTIES UNITY_BUILD OFF)
# The transient case compares every 10th sample of its sweep instead of every 2nd (the same
# comparison, a fifth of the emulated work: 300 s before).
target_compile_definitions(rt_step_tests PRIVATE DUTYCYCLE_TRANSIENT_SAMPLE_STRIDE=10)
add_test(NAME rt.step COMMAND rt_step_tests)

set(checker "${DUTYCYCLE_SYSTEM_PYTHON3}" "${tests}/portable/check_portable.py" --readelf "${DUTYCYCLE_READELF}")
if(DUTYCYCLE_PORTABLE_RT)
  add_test(NAME portable.glibc_only COMMAND ${checker} --max-glibc "${DUTYCYCLE_GLIBC_MAX}" "$<TARGET_FILE:dutycycle_rt>")
  set_tests_properties(portable.glibc_only PROPERTIES LABELS portable)
endif()
add_test(NAME portable.runpath_every_target
         COMMAND ${checker} --runpath-only "$<TARGET_FILE:dutycycle_rt>" "$<TARGET_FILE:rt_c_api_test>"
                 "$<TARGET_FILE:rt_step_allocations>" "$<TARGET_FILE:rt_step_tests>" "$<TARGET_FILE:rt_step_trace>")
set_tests_properties(portable.runpath_every_target PROPERTIES LABELS portable)

add_executable(rt_step_trace "${tests}/rt/rt_step_trace.c")
target_link_libraries(rt_step_trace PRIVATE dutycycle_rt m)
set(DUTYCYCLE_HOST_BUILD_DIR "" CACHE PATH "A build of this source for the machine that runs the emulator (its tests/rt_step_trace)")
if(NOT EXISTS "${DUTYCYCLE_HOST_BUILD_DIR}/tests/rt_step_trace")
  message(FATAL_ERROR "tests/controller: DUTYCYCLE_HOST_BUILD_DIR=${DUTYCYCLE_HOST_BUILD_DIR} has no tests/rt_step_trace: "
                      "build the source for this machine first (or -DDUTYCYCLE_BUILD_TESTS=OFF)")
endif()
# To 1e-12 relative: the same source and the same IEEE-754 doubles; where the builds differ is
# the C library's libm (exp, log, pow, hypot, sin, atan2...), correctly rounded in neither (README,
# "On the controller", says what the comparison measured). The transient preset to 1e-9: its
# sinkage field's vertical balance stops within 1e-12 of W (model.md §14), so a 1-ulp difference
# of pow moves where Newton stops, and the plastic memory carries that into every later sample
# (measured: 4.1e-10 after 3000 samples, 109 of them bit for bit). 1500 samples a preset: the
# transient ones take about 30 ms each under the emulator.
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emulator)
add_test(NAME rt.equality_with_the_host_build
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${tests}/rt/compare_traces.py" --rel 1e-12 --rel-for transient=1e-9
                 "--run-a=${emulator} $<TARGET_FILE:rt_step_trace> ${PROJECT_SOURCE_DIR} 1500"
                 "--run-b=${DUTYCYCLE_HOST_BUILD_DIR}/tests/rt_step_trace ${PROJECT_SOURCE_DIR} 1500")

# Not tests: the step's cost on this architecture (benchmarks/run_benchmarks.py --arm-build), and
# the math functions' results (benchmarks/libm_values.c, README "On the controller").
add_executable(rt_step_cost "${PROJECT_SOURCE_DIR}/benchmarks/rt_step_cost.c")
target_link_libraries(rt_step_cost PRIVATE dutycycle_rt m)
add_executable(libm_values "${PROJECT_SOURCE_DIR}/benchmarks/libm_values.c")
target_link_libraries(libm_values PRIVATE m)
