# The library: physics, catalogs and I/O. The apps are thin wrappers around it.

# Schemas are compiled into the library so that a tool always validates with the schema it was
# built against, wherever it runs.
file(GLOB DUTYCYCLE_SCHEMA_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/schemas/*.schema.json")
set(DUTYCYCLE_EMBEDDED_SCHEMAS "${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_schemas.cpp")
add_custom_command(
  OUTPUT "${DUTYCYCLE_EMBEDDED_SCHEMAS}"
  COMMAND "${CMAKE_COMMAND}" -DOUTPUT=${DUTYCYCLE_EMBEDDED_SCHEMAS}
          -DSCHEMA_DIR=${PROJECT_SOURCE_DIR}/schemas
          -P "${PROJECT_SOURCE_DIR}/cmake/EmbedSchemas.cmake"
  DEPENDS ${DUTYCYCLE_SCHEMA_FILES} "${PROJECT_SOURCE_DIR}/cmake/EmbedSchemas.cmake"
  COMMENT "Embedding JSON schemas")

configure_file(include/dutycycle/version.hpp.in
               "${CMAKE_CURRENT_BINARY_DIR}/generated/dutycycle/version.hpp" @ONLY)

add_library(dutycycle STATIC
  src/error.cpp
  src/sha256.cpp
  src/text_input.cpp
  src/json_document.cpp
  src/schema_registry.cpp
  src/catalog_path.cpp
  src/soil.cpp
  src/tractor.cpp
  src/bench.cpp
  src/bulldozing.cpp
  src/gauss_jacobi.cpp
  src/contact.cpp
  src/hub_torque.cpp
  src/csv_reader.cpp
  src/number_format.cpp
  src/output_file.cpp
  src/tool_runner.cpp
  src/linkage_kinematics.cpp
  src/steering_unit.cpp
  src/axle_statics.cpp
  src/multibody_axle.cpp
  src/axle_table.cpp
  src/maneuver.cpp
  src/load_generator.cpp
  src/duty_cycle.cpp
  src/valve_calibration.cpp
  src/lookup_table.cpp
  src/table_formats.cpp
  src/tdms_writer.cpp
  src/provenance.cpp
  src/contact_report.cpp
  src/contact_case.cpp
  "${DUTYCYCLE_EMBEDDED_SCHEMAS}")
target_include_directories(dutycycle PUBLIC include "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_compile_definitions(dutycycle PRIVATE
  DUTYCYCLE_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dutycycle
  PUBLIC nlohmann_json::nlohmann_json fmt::fmt Eigen3::Eigen Boost::headers
  PRIVATE valijson OpenSSL::Crypto)
