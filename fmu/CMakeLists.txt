# The FMI co-simulation units (share/doc/cosim.md, "FMI units"): build/fmu/dutycycle-fmi2.fmu
# (FMI 2.0) and build/fmu/dutycycle-fmi3.fmu (FMI 3.0), each a zip archive (deflate, as
# `cmake -E tar --format=zip` writes: no zip tool needed) of
#   modelDescription.xml                      written from the unit's variable table
#   binaries/linux64/dutycycle_fmi2.so        (FMI 2.0) or binaries/x86_64-linux/dutycycle_fmi3.so
#   resources/{soils,tractors,bench}/*.json   the shipped catalogs, which the ids resolve to.

# FMI 2.0 names linux64 (x86_64) and FMI 3.0 x86_64-linux: other targets (the ARM cross build)
# make no unit.
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  message(STATUS "No FMI units for ${CMAKE_SYSTEM_PROCESSOR} (they are for x86_64 controllers)")
  return()
endif()

add_executable(fmu-model-description model_description_main.cpp)
target_link_libraries(fmu-model-description PRIVATE dutycycle)

# The token (FMI 2.0 GUID, FMI 3.0 instantiationToken): a name-based UUID of the version and the
# unit's source, so that it changes whenever the variables or the code can have, and is the
# same for every build of the same source (reproducible units).
file(SHA256 "${PROJECT_SOURCE_DIR}/lib/src/rt/fmu_unit.cpp" dutycycle_fmu_source_hash)
file(GLOB dutycycle_fmu_soils CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/soils/*.json")
file(GLOB dutycycle_fmu_tractors CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tractors/*.json")
file(GLOB dutycycle_fmu_benches CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/share/bench/*.json")
list(SORT dutycycle_fmu_soils)
list(SORT dutycycle_fmu_tractors)
list(SORT dutycycle_fmu_benches)
set(DUTYCYCLE_FMU_MAP "${CMAKE_CURRENT_SOURCE_DIR}/fmu.map")

set(DUTYCYCLE_FMU_FILES "")
foreach(fmi 2 3)
  set(id dutycycle_fmi${fmi})
  if(fmi EQUAL 2)
    set(platform linux64)
  else()
    set(platform ${CMAKE_SYSTEM_PROCESSOR}-linux)
  endif()
  string(UUID token NAMESPACE 6ba7b811-9dad-11d1-80b4-00c04fd430c8
         NAME "dutycycle-fmi${fmi}-${PROJECT_VERSION}-${dutycycle_fmu_source_hash}" TYPE SHA1)
  set(token "{${token}}")
  add_library(${id} SHARED "${PROJECT_SOURCE_DIR}/lib/src/rt/fmi${fmi}_entry.cpp")
  target_link_libraries(${id} PRIVATE dutycycle)
  target_compile_definitions(${id} PRIVATE "DUTYCYCLE_FMU_TOKEN=\"${token}\"")
  target_link_options(${id} PRIVATE "-Wl,--version-script=${DUTYCYCLE_FMU_MAP}")
  if(NOT (DUTYCYCLE_SANITIZE OR DUTYCYCLE_FUZZ))
    target_link_options(${id} PRIVATE "-Wl,--no-undefined")
  endif()
  set_target_properties(${id} PROPERTIES PREFIX "" LINK_DEPENDS "${DUTYCYCLE_FMU_MAP}"
                        C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/lib")
  # The portable build of the real-time library (static C++ runtime, old glibc symbols), where
  # the build has it.
  if(COMMAND dutycycle_make_portable)
    dutycycle_make_portable(${id})
  endif()

  set(stage "${CMAKE_CURRENT_BINARY_DIR}/dutycycle-fmi${fmi}")
  set(unit "${CMAKE_CURRENT_BINARY_DIR}/dutycycle-fmi${fmi}.fmu")
  set(members modelDescription.xml binaries/${platform}/${id}.so)
  set(copies "")
  foreach(kind soils tractors bench)
    if(kind STREQUAL "soils")
      set(files ${dutycycle_fmu_soils})
    elseif(kind STREQUAL "tractors")
      set(files ${dutycycle_fmu_tractors})
    else()
      set(files ${dutycycle_fmu_benches})
    endif()
    list(APPEND copies COMMAND "${CMAKE_COMMAND}" -E make_directory "${stage}/resources/${kind}"
                       COMMAND "${CMAKE_COMMAND}" -E copy ${files} "${stage}/resources/${kind}/")
    foreach(f IN LISTS files)
      get_filename_component(name "${f}" NAME)
      list(APPEND members resources/${kind}/${name})
    endforeach()
  endforeach()
  add_custom_command(
    OUTPUT "${unit}"
    COMMAND "${CMAKE_COMMAND}" -E rm -rf "${stage}" "${unit}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${stage}/binaries/${platform}"
    COMMAND "${CMAKE_COMMAND}" -E copy "$<TARGET_FILE:${id}>" "${stage}/binaries/${platform}/${id}.so"
    COMMAND fmu-model-description ${fmi} "${token}" ${id} "${stage}/modelDescription.xml"
    ${copies}
    # The members listed one by one, in a fixed order, with a fixed time: the same bytes each build.
    COMMAND "${CMAKE_COMMAND}" -E chdir "${stage}"
            "${CMAKE_COMMAND}" -E tar cf "${unit}" --format=zip --mtime=2000-01-01 ${members}
    DEPENDS ${id} fmu-model-description ${dutycycle_fmu_soils} ${dutycycle_fmu_tractors} ${dutycycle_fmu_benches}
    COMMENT "FMI ${fmi}.0 co-simulation unit dutycycle-fmi${fmi}.fmu"
    VERBATIM)
  list(APPEND DUTYCYCLE_FMU_FILES "${unit}")
endforeach()
add_custom_target(fmu ALL DEPENDS ${DUTYCYCLE_FMU_FILES})
set(DUTYCYCLE_FMU_FILES "${DUTYCYCLE_FMU_FILES}" PARENT_SCOPE)
install(FILES ${DUTYCYCLE_FMU_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/dutycycle/fmu)
