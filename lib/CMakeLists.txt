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

configure_file(include/dutycycle/core/version.hpp.in
               "${CMAKE_CURRENT_BINARY_DIR}/generated/dutycycle/core/version.hpp" @ONLY)

add_library(dutycycle STATIC
  src/core/error.cpp
  src/core/monotone_inverse.cpp
  src/core/number_format.cpp
  src/core/sha256.cpp
  src/model/bench.cpp
  src/model/soil.cpp
  src/model/tractor.cpp
  src/model/trapezoid_linkages.cpp
  src/model/valve_calibration.cpp
  src/io/catalog_path.cpp
  src/io/catalogs.cpp
  src/io/csv_reader.cpp
  src/io/json_document.cpp
  src/io/output_file.cpp
  src/io/provenance.cpp
  src/io/schema_registry.cpp
  src/io/tdms_writer.cpp
  src/io/text_input.cpp
  src/terramechanics/bulldozing.cpp
  src/terramechanics/contact.cpp
  src/terramechanics/edge_pressure.cpp
  src/terramechanics/gauss_jacobi.cpp
  src/terramechanics/hub_torque.cpp
  src/terramechanics/quadrature.cpp
  src/terramechanics/quadrature_rules.cpp
  src/terramechanics/flexible_tyre.cpp
  src/terramechanics/sinkage_terms.cpp
  src/terramechanics/rolling_arc.cpp
  src/terramechanics/vehicle_motion.cpp
  src/terramechanics/transient/free_wheel_balance.cpp
  src/terramechanics/transient/normal_stress_resistance.cpp
  src/terramechanics/transient/scm_conventions.cpp
  src/terramechanics/transient/shear_capacity.cpp
  src/terramechanics/transient/shear_field.cpp
  src/terramechanics/transient/transient_contact.cpp
  src/terramechanics/transient/tread_bulldozing.cpp
  src/terramechanics/transient/sinkage_memory.cpp
  src/terramechanics/transient/soil_loading_law.cpp
  src/terramechanics/transient/soil_trace.cpp
  src/terramechanics/transient/vertical_balance.cpp
  src/terramechanics/transient/wheel_sinkage.cpp
  src/kinematics/ackermann.cpp
  src/kinematics/axle_statics.cpp
  src/kinematics/axle_table.cpp
  src/kinematics/constraint_model.cpp
  src/kinematics/end_stops.cpp
  src/kinematics/hub_kinematics.cpp
  src/kinematics/knuckle_cylinder.cpp
  src/kinematics/knuckle_point.cpp
  src/kinematics/linkage_kinematics.cpp
  src/kinematics/multibody_axle.cpp
  src/kinematics/multibody_trapezoid.cpp
  src/kinematics/plan_view.cpp
  src/kinematics/steering_axle.cpp
  src/kinematics/steering_axles.cpp
  src/kinematics/steering_unit.cpp
  src/kinematics/through_rod_axle.cpp
  src/kinematics/track_rod_closure.cpp
  src/kinematics/trapezoid_axle.cpp
  src/chain/duty_cycle.cpp
  src/chain/duty_cycle_stream.cpp
  src/chain/load_generator.cpp
  src/chain/maneuver.cpp
  src/chain/maneuver_log.cpp
  src/chain/sample_check.cpp
  src/chain/transient_duty_cycle.cpp
  src/tables/lookup_table.cpp
  src/tables/table_formats.cpp
  src/tables/veristand_profile.cpp
  src/usecases/axle_kin_run.cpp
  src/usecases/contact_case.cpp
  src/usecases/contact_report.cpp
  src/usecases/contact_sweep.cpp
  src/usecases/duty_cycle_run.cpp
  src/usecases/model_options.cpp
  src/usecases/table_export.cpp
  src/rt/cosim_server.cpp
  src/rt/cosim_stats.cpp
  src/rt/datagram.cpp
  src/rt/latency_histogram.cpp
  src/rt/rt_options.cpp
  src/rt/rt_state_bytes.cpp
  src/rt/fmu_unit.cpp
  src/rt/rt_step.cpp
  "${DUTYCYCLE_EMBEDDED_SCHEMAS}")
target_include_directories(dutycycle PUBLIC include "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_compile_definitions(dutycycle PRIVATE
  DUTYCYCLE_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}")
# The portable real-time targets (cmake/PortableRuntime.cmake) carry fmt and nettle inside:
# fmt as Debian's header-only target, nettle's static archive (position-independent in Debian).
# The tools link the same library, so they do too; their output is the same bytes.
if(DUTYCYCLE_PORTABLE_RT)
  set(DUTYCYCLE_FMT fmt::fmt-header-only)
  find_library(DUTYCYCLE_NETTLE_STATIC NAMES libnettle.a HINTS ${NETTLE_LIBRARY_DIRS} REQUIRED)
  set(DUTYCYCLE_NETTLE "${DUTYCYCLE_NETTLE_STATIC}")
  target_include_directories(dutycycle PRIVATE ${NETTLE_INCLUDE_DIRS})
else()
  set(DUTYCYCLE_FMT fmt::fmt)
  set(DUTYCYCLE_NETTLE PkgConfig::NETTLE)
endif()
target_link_libraries(dutycycle
  PUBLIC nlohmann_json::nlohmann_json ${DUTYCYCLE_FMT} Eigen3::Eigen Boost::headers
  PRIVATE valijson ${DUTYCYCLE_NETTLE})
# Position-independent, so that the shared C library below links it in; without semantic
# interposition the compiler still inlines across the library's own functions as it does for
# the tools (the code and its results are those of a non-PIC build).
set_target_properties(dutycycle PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(dutycycle PRIVATE -fno-semantic-interposition)

# The co-simulation step as a C library (include/dutycycle_rt.h, model.md §12): the library
# above plus the C ABI, exporting the six dc_rt_* functions and nothing else (version script).
add_library(dutycycle_rt SHARED src/rt/c_api.cpp)
target_include_directories(dutycycle_rt PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(dutycycle_rt PRIVATE dutycycle)
set(DUTYCYCLE_RT_VERSION_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/src/rt/dutycycle_rt.map")
target_link_options(dutycycle_rt PRIVATE "-Wl,--version-script=${DUTYCYCLE_RT_VERSION_SCRIPT}")
if(NOT (DUTYCYCLE_SANITIZE OR DUTYCYCLE_FUZZ))
  # Every symbol resolved at link time (a sanitizer's runtime comes from the executable instead).
  target_link_options(dutycycle_rt PRIVATE "-Wl,--no-undefined")
endif()
set_target_properties(dutycycle_rt PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION 0
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
  LINK_DEPENDS "${DUTYCYCLE_RT_VERSION_SCRIPT}"
  PUBLIC_HEADER "${CMAKE_CURRENT_SOURCE_DIR}/include/dutycycle_rt.h")
dutycycle_make_portable(dutycycle_rt)
if(NOT DUTYCYCLE_PORTABLE_RT)
  # The libraries it needs (libfmt) may sit next to it on the DAQ (share/doc/cosim.md). The same
  # RUNPATH in the build tree: CMake pads a shorter one there with empty entries (`:::::::`,
  # which search the current directory) to leave room for the installed one.
  set_target_properties(dutycycle_rt PROPERTIES INSTALL_RPATH "$ORIGIN" BUILD_WITH_INSTALL_RPATH ON)
endif()

# The contact model's quadrature node loops (model.md §8) vectorise only where sqrt need not set
# errno (the library never reads errno); the results are the same bits either way. So does the
# free wheel's per-cell pass of the transient contact (model.md §10).
set_source_files_properties(
  src/terramechanics/contact.cpp src/terramechanics/edge_pressure.cpp src/terramechanics/hub_torque.cpp
  src/terramechanics/transient/free_wheel_balance.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
