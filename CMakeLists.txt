cmake_minimum_required(VERSION 3.25)
project(dutycycle VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Steering-cylinder duty cycles and DAQ look-up tables for a hydraulic steering bench")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DUTYCYCLE_BUILD_TESTS "Build the test suite" ON)
option(DUTYCYCLE_WERROR "Treat warnings as errors" OFF)

# Every dependency is a Debian package (see README, "Dependencies").
find_package(CLI11 REQUIRED)            # libcli11-dev
find_package(nlohmann_json 3.10 REQUIRED) # nlohmann-json3-dev
find_package(Eigen3 3.3 REQUIRED NO_MODULE) # libeigen3-dev
find_package(fmt REQUIRED)              # libfmt-dev
find_package(Boost 1.74 REQUIRED)       # libboost-math-dev (header-only parts)
find_package(valijson REQUIRED)         # libvalijson-dev
find_package(OpenSSL REQUIRED)          # libssl-dev: SHA-256 of catalog bytes for provenance

add_compile_options(-Wall -Wextra -Wpedantic)
if(DUTYCYCLE_WERROR)
  add_compile_options(-Werror)
endif()

add_subdirectory(lib)
add_subdirectory(apps)

if(DUTYCYCLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
