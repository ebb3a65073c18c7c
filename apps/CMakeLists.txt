# The tools' behaviour lives in a small apps library so that tests can call a tool in-process
# (exit code, stdout, stderr); each executable's main() is one line (PROJ's pattern).
add_library(dutycycle_apps STATIC
  cli_support.cpp
  tool_runner.cpp
  soil-sinkage/soil_sinkage_tool.cpp
  axle-kin/axle_kin_tool.cpp
  dutycycle-gen/dutycycle_gen_tool.cpp
  lut-export/lut_export_tool.cpp
  dutycycle-rt/dutycycle_rt_tool.cpp)
target_include_directories(dutycycle_apps PUBLIC include)
target_link_libraries(dutycycle_apps PUBLIC dutycycle PRIVATE CLI11::CLI11)

add_executable(soil-sinkage soil-sinkage/main.cpp)
target_link_libraries(soil-sinkage PRIVATE dutycycle_apps)

add_executable(axle-kin axle-kin/main.cpp)
target_link_libraries(axle-kin PRIVATE dutycycle_apps)

add_executable(dutycycle-gen dutycycle-gen/main.cpp)
target_link_libraries(dutycycle-gen PRIVATE dutycycle_apps)

add_executable(lut-export lut-export/main.cpp)
target_link_libraries(lut-export PRIVATE dutycycle_apps)

add_executable(dutycycle-rt dutycycle-rt/main.cpp)
target_link_libraries(dutycycle-rt PRIVATE dutycycle_apps)
dutycycle_make_portable(dutycycle-rt)  # it runs on the bench's controller too (cmake/PortableRuntime.cmake)
