cmake_minimum_required(VERSION 3.25)
# C is for the C library's test programs (compiled as C99). A build that names only a clang++
# (the sanitizer and fuzz builds) gets the matching clang, so that one sanitizer runtime serves
# both languages.
if(CMAKE_CXX_COMPILER MATCHES "clang\\+\\+(-[0-9]+)?$" AND NOT CMAKE_C_COMPILER AND NOT DEFINED ENV{CC})
  string(REGEX REPLACE "clang\\+\\+(-[0-9]+)?$" "clang\\1" CMAKE_C_COMPILER "${CMAKE_CXX_COMPILER}")
endif()
project(dutycycle VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Steering-cylinder duty cycles and DAQ look-up tables for a hydraulic steering bench")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A unity build by default: CMake compiles each target's sources in batches of eight, one
# compiler run per batch, so the large headers (nlohmann-json, Eigen, Catch2, CLI11) are parsed
# a few times instead of once per file; a clean build takes about half the time on two cores.
# The numbers do not change (the catalog and README examples compare byte-identical: no file's
# arithmetic depends on its neighbours, and floating-point contraction is off, below).
# -DCMAKE_UNITY_BUILD=OFF compiles file by file, which also shows an #include a file forgot.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

option(DUTYCYCLE_BUILD_TESTS "Build the test suite" ON)
option(DUTYCYCLE_WERROR "Treat warnings as errors" OFF)
option(DUTYCYCLE_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
option(DUTYCYCLE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DUTYCYCLE_FUZZ "Build the libFuzzer targets (clang only; implies DUTYCYCLE_SANITIZE)" OFF)

# A cross-build for the controller (cmake/toolchain-armel.cmake) makes the real-time library and
# its tests only: the tools run on the bench PC.
option(DUTYCYCLE_RT_ONLY "Build only the real-time library and its tests (tests/controller)" OFF)

# Every dependency is a Debian package (see README, "Dependencies").
if(NOT DUTYCYCLE_RT_ONLY)
  find_package(CLI11 REQUIRED)          # libcli11-dev
endif()
find_package(nlohmann_json 3.10 REQUIRED) # nlohmann-json3-dev
find_package(Eigen3 3.3 REQUIRED NO_MODULE) # libeigen3-dev
find_package(fmt REQUIRED)              # libfmt-dev
find_package(Boost 1.74 REQUIRED)       # libboost-math-dev (header-only parts)
find_package(valijson REQUIRED)         # libvalijson-dev
find_package(PkgConfig REQUIRED)        # pkgconf: nettle ships a .pc file, no CMake package
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle) # nettle-dev: SHA-256 of catalog bytes for provenance

add_compile_options(-Wall -Wextra -Wpedantic)
# No fused multiply-add contraction: a*b + c rounds twice, as written, whatever the target CPU
# (GCC contracts by default where the target has FMA, e.g. -march=native or aarch64), so the
# tools print the same bits on every machine.
add_compile_options(-ffp-contract=off)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12's -Wrestrict fires inside libstdc++ on `"literal" + std::string` (GCC bug 105329):
  # a false positive that would fail a -Werror build.
  add_compile_options(-Wno-restrict)
endif()
if(DUTYCYCLE_WERROR)
  add_compile_options(-Werror)
endif()
if(DUTYCYCLE_SANITIZE OR DUTYCYCLE_FUZZ)
  # -O1: fast enough to run the whole test suite, still precise reports; any UB aborts.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # clang 14 instruments every function for stack-use-after-return, a check its runtime leaves
    # off (detect_stack_use_after_return=false): dead code that cost a fifth of the compile time
    # (the largest batch of the library 48 → 39 s).
    add_compile_options(-fsanitize-address-use-after-return=never)
  endif()
endif()
if(DUTYCYCLE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DUTYCYCLE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if((DUTYCYCLE_SANITIZE OR DUTYCYCLE_FUZZ) AND NOT CMAKE_C_COMPILER_ID STREQUAL CMAKE_CXX_COMPILER_ID)
  message(FATAL_ERROR "A sanitizer build needs one compiler family for C and C++ (one sanitizer runtime): "
                      "C is ${CMAKE_C_COMPILER_ID}, C++ ${CMAKE_CXX_COMPILER_ID}; e.g. -DCMAKE_C_COMPILER=clang-14")
endif()

# DUTYCYCLE_PORTABLE_RT and dutycycle_make_portable(): the real-time targets for the controller.
include(cmake/PortableRuntime.cmake)
add_subdirectory(lib)
if(DUTYCYCLE_RT_ONLY)
  if(DUTYCYCLE_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests/controller)
  endif()
  install(TARGETS dutycycle_rt LIBRARY DESTINATION lib PUBLIC_HEADER DESTINATION include)
  return()
endif()
add_subdirectory(apps)
include(GNUInstallDirs)
add_subdirectory(fmu)

if(DUTYCYCLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DUTYCYCLE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(DUTYCYCLE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Installation: the tools in bin/, catalogs, schemas and the bench under share/dutycycle/ (where
# the tools look when run from <prefix>/bin), manual pages under share/man/man1.
include(GNUInstallDirs)
install(TARGETS soil-sinkage axle-kin dutycycle-gen lut-export dutycycle-rt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The co-simulation C library and its header (share/doc/cosim.md).
install(TARGETS dutycycle_rt LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(PROGRAMS share/cosim/replay.py DESTINATION ${CMAKE_INSTALL_DATADIR}/dutycycle/cosim)
install(DIRECTORY soils tractors schemas DESTINATION ${CMAKE_INSTALL_DATADIR}/dutycycle)
install(DIRECTORY share/bench DESTINATION ${CMAKE_INSTALL_DATADIR}/dutycycle)
install(FILES README.md share/doc/model.md share/doc/architecture.md share/doc/bench-operator.md share/doc/cosim.md
        share/doc/axles.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY share/doc/axles DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Manual pages from each tool's --help and --version (help2man, Debian package help2man).
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(manual_pages "")
  set(name_soil-sinkage "tyre sinkage and hub torque of a front wheel steered on the spot")
  set(name_axle-kin "steering-linkage kinematics and statics of the front axle")
  set(name_dutycycle-gen "steering-cylinder duty cycles from a steering manoeuvre")
  set(name_lut-export "look-up tables for the DAQ of the steering bench")
  set(name_dutycycle-rt "co-simulation server for the steering bench's DAQ (UDP)")
  foreach(tool soil-sinkage axle-kin dutycycle-gen lut-export dutycycle-rt)
    set(page "${CMAKE_BINARY_DIR}/man/${tool}.1")
    add_custom_command(
      OUTPUT "${page}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_BINARY_DIR}/man"
      COMMAND ${CMAKE_COMMAND} -E env LC_ALL=C.UTF-8 SOURCE_DATE_EPOCH=0
              "${HELP2MAN}" --no-info --section=1 --source=dutycycle
              "--name=${name_${tool}}" --output=${page} $<TARGET_FILE:${tool}>
      DEPENDS ${tool}
      COMMENT "Manual page for ${tool}"
      VERBATIM)
    list(APPEND manual_pages "${page}")
  endforeach()
  add_custom_target(manual-pages ALL DEPENDS ${manual_pages})
  install(FILES ${manual_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found: no manual pages (apt-get install help2man)")
endif()
