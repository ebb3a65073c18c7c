find_package(Catch2 2 REQUIRED)  # catch2 (v2)
include(Catch)

# One Catch2 binary, one file per unit (tests/<area>/test_<unit>.cpp).
file(GLOB_RECURSE DUTYCYCLE_TEST_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp")
# Catch2's runner and main() come compiled with the package (libCatch2WithMain.a).
add_executable(dutycycle_tests ${DUTYCYCLE_TEST_SOURCES})
target_link_libraries(dutycycle_tests PRIVATE dutycycle dutycycle_apps Catch2::Catch2WithMain)
target_include_directories(dutycycle_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(dutycycle_tests PRIVATE
  DUTYCYCLE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}")
if(DUTYCYCLE_SANITIZE OR DUTYCYCLE_FUZZ)
  # Instrumented, the test drivers get AddressSanitizer only: UBSan's checks are for the product
  # (the library, the tools, the C library, all still built with them), and instrumenting
  # Catch2's and the reference models' template code with them took a third of the tests'
  # compile time (133 → 91 s of processor time).
  target_compile_options(dutycycle_tests PRIVATE -fno-sanitize=undefined)
  # One process per test file (Catch2's -# tags each case with its file's name), not per case:
  # an instrumented start and its leak check at exit cost about 0.1 s, 150 times over. The cases
  # tagged [sweep] are left out there: each repeats one code path thousands of times over (a
  # steering cycle per speed, per soil, per wheel; a kink swept across the contact), which the
  # other cases of their file run too (instrumented, these six took about 35 s of that run's
  # 230 s of processor time).
  foreach(source IN LISTS DUTYCYCLE_TEST_SOURCES)
    get_filename_component(unit "${source}" NAME_WE)
    add_test(NAME unit.${unit} COMMAND dutycycle_tests "-#" "[#${unit}]~[sweep]" --warn NoTests)
  endforeach()
else()
  # --warn NoTests: an entry whose name matches no test case fails (Catch2 v2 exits 0 on "No
  # tests ran" otherwise); structure.test_discovery checks that entries and cases pair up.
  catch_discover_tests(dutycycle_tests EXTRA_ARGS --warn NoTests)
endif()

# Tests through the real executables, and the independent schema validator.
find_program(DUTYCYCLE_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DUTYCYCLE_SYSTEM_PYTHON3)
  find_program(DUTYCYCLE_SYSTEM_PYTHON3 NAMES python3 REQUIRED)
endif()
add_test(NAME cli.soil_sinkage
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_cases.py"
                 --bin-dir "$<TARGET_FILE_DIR:soil-sinkage>"
                 --source-dir "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_CURRENT_SOURCE_DIR}/cli/soil_sinkage_cases.json")
add_test(NAME cli.axle_kin
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_cases.py"
                 --bin-dir "$<TARGET_FILE_DIR:axle-kin>" --tool axle-kin --specials none
                 --source-dir "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_CURRENT_SOURCE_DIR}/cli/axle_kin_cases.json")
add_test(NAME cli.axle_kin_trapezoid_reference
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_trapezoid_reference.py"
                 --bin-dir "$<TARGET_FILE_DIR:axle-kin>" --source-dir "${PROJECT_SOURCE_DIR}")
add_test(NAME cli.dutycycle_gen
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_cases.py"
                 --bin-dir "$<TARGET_FILE_DIR:dutycycle-gen>" --tool dutycycle-gen --specials none
                 --source-dir "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_CURRENT_SOURCE_DIR}/cli/dutycycle_gen_cases.json")
add_test(NAME cli.dutycycle_gen_stream
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_dutycycle_stream.py"
                 --bin-dir "$<TARGET_FILE_DIR:dutycycle-gen>" --source-dir "${PROJECT_SOURCE_DIR}")
add_test(NAME cli.soil_sinkage_stream
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_soil_sinkage_stream.py"
                 --bin-dir "$<TARGET_FILE_DIR:soil-sinkage>" --source-dir "${PROJECT_SOURCE_DIR}")
add_test(NAME cli.flexible_tyre_pipeline
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_flexible_tyre_pipeline.py"
                 --bin-dir "$<TARGET_FILE_DIR:soil-sinkage>" --source-dir "${PROJECT_SOURCE_DIR}")
add_test(NAME lut.export_and_tdms_readback
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/tables/test_lut_export.py"
                 --bin-dir "$<TARGET_FILE_DIR:lut-export>" --source-dir "${PROJECT_SOURCE_DIR}")
add_test(NAME lut.veristand_profile
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/tables/test_veristand_profile.py"
                 --bin-dir "$<TARGET_FILE_DIR:lut-export>" --source-dir "${PROJECT_SOURCE_DIR}")
# The sanitizer builds compile the C program with their compiler and flags (one runtime).
set(install_c_flags "")
set(install_linker "${CMAKE_C_COMPILER}")
if(DUTYCYCLE_SANITIZE OR DUTYCYCLE_FUZZ)
  set(install_c_flags "-fsanitize=address,undefined")
  set(install_linker "${CMAKE_CXX_COMPILER}")
endif()
add_test(NAME install.pipeline_from_prefix
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh" "${CMAKE_BINARY_DIR}"
                 "${PROJECT_SOURCE_DIR}" "${CMAKE_C_COMPILER}" "${install_c_flags}" "${install_linker}")
add_test(NAME tables.makefile
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tables/test_tables.sh" "${PROJECT_SOURCE_DIR}"
                 "$<TARGET_FILE_DIR:soil-sinkage>")
add_test(NAME montecarlo.bands
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/test_bands.sh" "${PROJECT_SOURCE_DIR}"
                 "$<TARGET_FILE_DIR:soil-sinkage>")
add_test(NAME cli.bad_input_matrix
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_bad_input_matrix.py"
                 --bin-dir "$<TARGET_FILE_DIR:soil-sinkage>" --source-dir "${PROJECT_SOURCE_DIR}")
add_test(NAME schemas.independent_validation
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/schemas/validate_with_jsonschema.py"
                 --bin-dir "$<TARGET_FILE_DIR:soil-sinkage>"
                 --source-dir "${PROJECT_SOURCE_DIR}")
# The folders are the layers: no include points up a layer (share/doc/architecture.md).
add_test(NAME structure.layers
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/structure/check_layers.py"
                 --source-dir "${PROJECT_SOURCE_DIR}")
add_test(NAME structure.format
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/structure/check_format.sh" "${PROJECT_SOURCE_DIR}")
# Every Catch2 test case is run by exactly one CTest entry, and every entry runs a test case.
add_test(NAME structure.test_discovery
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/structure/check_test_discovery.py"
                 --ctest "${CMAKE_CTEST_COMMAND}" --build-dir "${CMAKE_BINARY_DIR}"
                 --test-binary "$<TARGET_FILE:dutycycle_tests>")
set_tests_properties(structure.test_discovery PROPERTIES LABELS structure)
# The independent reference model (tests/reference) checks itself, then holds every physics
# column of the four tools to it.
add_test(NAME reference.selftest
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/reference/test_reference.py"
                 --source-dir "${PROJECT_SOURCE_DIR}")
# The transient preset through dutycycle-gen (model.md §10): a locked pivot against its own
# integral, the K_s -> 0, large-K_s and V -> 0 limits, the speed trend.
add_test(NAME cli.transient_chain
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_transient_chain.py"
                 --bin-dir "$<TARGET_FILE_DIR:dutycycle-gen>" --source-dir "${PROJECT_SOURCE_DIR}")
# The transient preset on soil that remembers (model.md sections 10, 14) against the Lagrangian
# reference of soil points (tests/reference/transient_lagrangian.py), and that reference's limits.
add_test(NAME cli.transient_rolling
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_transient_rolling.py"
                 --bin-dir "$<TARGET_FILE_DIR:dutycycle-gen>" --source-dir "${PROJECT_SOURCE_DIR}")
add_test(NAME cli.transient_matrix
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_transient_chain.py"
                 --bin-dir "$<TARGET_FILE_DIR:dutycycle-gen>" --source-dir "${PROJECT_SOURCE_DIR}" --matrix)
# model.md's quoted figures against evaluations that are not the tools' own (§6's T6.180 torques
# by the mpmath reference, §11's parking-torque brackets from the catalogs).
add_test(NAME cli.quoted_figures
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_quoted_figures.py"
                 --bin-dir "$<TARGET_FILE_DIR:soil-sinkage>" --source-dir "${PROJECT_SOURCE_DIR}")
add_test(NAME cli.physics_columns
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_physics_columns.py"
                 --bin-dir "$<TARGET_FILE_DIR:soil-sinkage>" --source-dir "${PROJECT_SOURCE_DIR}")

# Co-simulation (model.md §12): the C library from a C program and from Python (ctypes), its
# allocations, the server's protocol, load, bad input and watchdog, the equality of the three
# ways in. The sanitizer builds' instrumented library needs their runtime preloaded in Python.
find_package(Threads REQUIRED)
add_executable(rt_c_api_test rt/c_api_test.c)
target_link_libraries(rt_c_api_test PRIVATE dutycycle_rt Threads::Threads m)
target_compile_definitions(rt_c_api_test PRIVATE DUTYCYCLE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}"
                                                 DUTYCYCLE_VERSION="${PROJECT_VERSION}")
add_test(NAME rt.c_api COMMAND rt_c_api_test)
if(DUTYCYCLE_SANITIZE OR DUTYCYCLE_FUZZ)
  # Compiled as C; linked by the C++ driver, which brings the C++ half of the sanitizer runtime
  # that the (C++) library's checks call.
  set_target_properties(rt_c_api_test PROPERTIES LINKER_LANGUAGE CXX)
endif()
add_executable(rt_step_allocations rt/rt_step_allocations.cpp)
target_link_libraries(rt_step_allocations PRIVATE dutycycle_rt)
target_compile_definitions(rt_step_allocations PRIVATE DUTYCYCLE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}")
# Under the sanitizers the sweep as short as on the emulator (tests/controller: 2000 steps, still
# past both locks and through every reset): the same code paths, where 25 000 instrumented
# transient steps took 88 s of CI's sanitizer run.
if(DUTYCYCLE_SANITIZE OR DUTYCYCLE_FUZZ)
  add_test(NAME rt.step_allocates_nothing COMMAND rt_step_allocations 2000)
else()
  add_test(NAME rt.step_allocates_nothing COMMAND rt_step_allocations)
endif()
# The sinkage field's step (model.md §14) allocates nothing, re-maps included.
add_executable(sinkage_step_allocations terramechanics/sinkage_step_allocations.cpp)
target_link_libraries(sinkage_step_allocations PRIVATE dutycycle)
target_compile_definitions(sinkage_step_allocations PRIVATE DUTYCYCLE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME sinkage.step_allocates_nothing COMMAND sinkage_step_allocations)
# Every output bit of dc_rt_step over three presets, for comparing two builds of the library
# (tests/rt/compare_traces.py: the armel build's against this one, README "On the controller").
add_executable(rt_step_trace rt/rt_step_trace.c)
target_link_libraries(rt_step_trace PRIVATE dutycycle_rt m)
if(DUTYCYCLE_SANITIZE OR DUTYCYCLE_FUZZ)
  set_target_properties(rt_step_trace PROPERTIES LINKER_LANGUAGE CXX)
endif()
set(DUTYCYCLE_SANITIZER_RUNTIME "")
if(DUTYCYCLE_SANITIZE OR DUTYCYCLE_FUZZ)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(runtime_name libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so)
  else()
    set(runtime_name libasan.so)
  endif()
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime_name}
                  OUTPUT_VARIABLE DUTYCYCLE_SANITIZER_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
set(rt_python_args --bin-dir "$<TARGET_FILE_DIR:dutycycle-rt>" --library "$<TARGET_FILE:dutycycle_rt>"
    --source-dir "${PROJECT_SOURCE_DIR}" "--preload=${DUTYCYCLE_SANITIZER_RUNTIME}")
add_test(NAME rt.ctypes
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/rt/test_rt_ctypes.py" ${rt_python_args})
add_test(NAME rt.equality_library_server_stream
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/rt/test_cosim_equality.py" ${rt_python_args})
# The library's and the server's forces against the independent reference (tests/reference).
add_test(NAME rt.reference_lock_to_lock
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/rt/test_rt_reference.py" ${rt_python_args})
foreach(case protocol ipv6 load bad_input watchdog replay)
  add_test(NAME rt.server_${case}
           COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/rt/test_cosim_server.py" --case ${case}
                   ${rt_python_args})
endforeach()
# A host without IPv6 cannot run that case: reported as skipped (exit 77), which .ci/run fails.
set_tests_properties(rt.server_ipv6 PROPERTIES SKIP_RETURN_CODE 77)
# The server's peers, queue and stop (issue 23): concurrent clients, a stall, the sequence wrap,
# every stop signal, one check of a sample at every door, the allow list.
foreach(case peers stall wrap signals refusal allow)
  add_test(NAME rt.server_${case}
           COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/rt/test_cosim_peers.py" --case ${case}
                   ${rt_python_args})
endforeach()

# The binaries for the controller load on an older glibc (cmake/PortableRuntime.cmake: every
# target passed to dutycycle_make_portable, the FMUs' too), and no target of the build searches
# an empty or relative RUNPATH entry. At the end of the configuration, when every target exists.
function(dutycycle_add_binary_tests)
  set(checker "${DUTYCYCLE_SYSTEM_PYTHON3}" "${PROJECT_SOURCE_DIR}/tests/portable/check_portable.py"
      --readelf "${DUTYCYCLE_READELF}")
  if(DUTYCYCLE_PORTABLE_RT)
    get_property(portable GLOBAL PROPERTY DUTYCYCLE_PORTABLE_TARGETS)
    set(files "")
    foreach(target IN LISTS portable)
      list(APPEND files "$<TARGET_FILE:${target}>")
    endforeach()
    add_test(NAME portable.glibc_only COMMAND ${checker} --max-glibc "${DUTYCYCLE_GLIBC_MAX}" ${files})
    # The check finds what it is for, in a tool that is not portable (libstdc++ beside it).
    add_test(NAME portable.finds_a_dependency
             COMMAND ${checker} --max-glibc "${DUTYCYCLE_GLIBC_MAX}" --expect-problem "NEEDED libstdc\\+\\+"
                     --expect-problem "needs version GLIBCXX_" "$<TARGET_FILE:dutycycle-gen>")
    set_tests_properties(portable.glibc_only portable.finds_a_dependency PROPERTIES LABELS portable)
  endif()
  set(files "")
  set(directories "${PROJECT_SOURCE_DIR}")
  while(directories)
    list(POP_FRONT directories directory)
    get_property(subdirectories DIRECTORY "${directory}" PROPERTY SUBDIRECTORIES)
    list(APPEND directories ${subdirectories})
    get_property(targets DIRECTORY "${directory}" PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      if(type MATCHES "^(EXECUTABLE|SHARED_LIBRARY|MODULE_LIBRARY)$")
        list(APPEND files "$<TARGET_FILE:${target}>")
      endif()
    endforeach()
  endwhile()
  add_test(NAME portable.runpath_every_target COMMAND ${checker} --runpath-only ${files})
  set_tests_properties(portable.runpath_every_target PROPERTIES LABELS portable)
endfunction()
cmake_language(DEFER DIRECTORY "${PROJECT_SOURCE_DIR}" CALL dutycycle_add_binary_tests)

# Every tool dies quietly of SIGPIPE under pipefail (exit 141), and writes the same bytes under a
# comma-decimal locale (de_DE.UTF-8, built with localedef into a temporary LOCPATH where none is
# installed; the test fails, never skips, if neither works).
add_test(NAME cli.pipes_and_locale
         COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_pipes_and_locale.py"
                 --bin-dir "$<TARGET_FILE_DIR:soil-sinkage>" --source-dir "${PROJECT_SOURCE_DIR}")

# The sanitizer build's run (.ci/run: `ctest -LE 'source-only|makefile|pipeline'`) skips:
# - the tests that read only the source tree (no compiled code: instrumenting the tools cannot
#   change their result);
# - the table Makefile's test (its dependency graph and the catalog's reproducibility; under
#   instrumentation it alone took longer than the rest of that run);
# - the pipeline value checks: whole pipelines over the catalog whose job is the numbers
#   (against the Python reference, the schemas, the flexible tyre's and the transient preset's
#   every manoeuvre, the Monte Carlo bands). They feed the tools well-formed inputs along the
#   code paths that the unit tests (every tool also in-process), the CLI case files, the
#   bad-input matrix, the stream, co-simulation and table tests and the fuzzers run in that
#   build too; instrumented, each tool start costs 0.07–0.1 s (about 40 % of it the leak check at
#   exit), and these suites start the tools thousands of times.
# The longest tests start first (ctest runs the costliest first; a fresh build has no timings
# yet, and a long test started last keeps a core waiting at the end of the run): the
# co-simulation load case is paced by the clock (10 s at 1 kHz, a core mostly idle), the table
# Makefile's test is the longest of the suite, and the tool suites below are the longest of the
# sanitizer build's run (35 s down to 12 s there), in that order.
set(cost 1000)
foreach(test rt.server_load tables.makefile lut.export_and_tdms_readback cli.soil_sinkage cli.dutycycle_gen
             cli.pipes_and_locale cli.transient_chain cli.axle_kin)
  set_tests_properties(${test} PROPERTIES COST ${cost})
  math(EXPR cost "${cost} - 100")
endforeach()
set_tests_properties(structure.layers structure.format reference.selftest PROPERTIES LABELS source-only)
set_tests_properties(tables.makefile PROPERTIES LABELS makefile)
set_tests_properties(cli.physics_columns cli.flexible_tyre_pipeline cli.transient_matrix
                     schemas.independent_validation montecarlo.bands PROPERTIES LABELS pipeline)

# The FMI co-simulation units through our own importer (tests/fmu): unzip (libzip), read the
# model description (expat), load the binary, run the standard's call sequence against
# dutycycle-gen --stream. A C program, as an importer is.
if(TARGET fmu)
  find_package(EXPAT REQUIRED)                          # libexpat1-dev
  pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip) # libzip-dev
  add_executable(fmu_importer_test fmu/fmu_importer_test.c)
  target_link_libraries(fmu_importer_test PRIVATE EXPAT::EXPAT PkgConfig::LIBZIP ${CMAKE_DL_LIBS} m)
  if(DUTYCYCLE_SANITIZE OR DUTYCYCLE_FUZZ)
    set_target_properties(fmu_importer_test PROPERTIES LINKER_LANGUAGE CXX)
  else()
    # The allocation count replaces malloc (glibc's __libc_malloc underneath): not under a
    # sanitizer, whose runtime owns malloc.
    target_compile_definitions(fmu_importer_test PRIVATE DUTYCYCLE_COUNT_MALLOC)
  endif()
  add_dependencies(fmu_importer_test fmu dutycycle-gen)
  foreach(fmi 2 3)
    add_test(NAME fmu.importer_fmi${fmi}
             COMMAND fmu_importer_test "${CMAKE_BINARY_DIR}/fmu/dutycycle-fmi${fmi}.fmu" ${fmi}
                     "$<TARGET_FILE:dutycycle-gen>")
    set_tests_properties(fmu.importer_fmi${fmi} PROPERTIES LABELS fmu)
  endforeach()
endif()
