# The real-time targets that run on the bench's controller (share/doc/cosim.md, "Portable
# binaries"): libdutycycle_rt.so, dutycycle-rt and the FMUs' libraries depend on nothing outside
# glibc's own libraries and need no GLIBC symbol version above 2.17, whatever glibc built them.
option(DUTYCYCLE_PORTABLE_RT
       "Link the real-time targets portably: C++ runtime and libgcc static, glibc symbols pinned to <= 2.17" ON)
if(DUTYCYCLE_PORTABLE_RT AND (DUTYCYCLE_SANITIZE OR DUTYCYCLE_FUZZ))
  # A sanitizer runtime is itself a library the binary needs, and it must own operator new.
  message(STATUS "DUTYCYCLE_PORTABLE_RT is off in a sanitizer build")
  set(DUTYCYCLE_PORTABLE_RT OFF)
endif()
# The newest glibc symbol version a portable binary may need (manylinux2014's baseline; NI Linux
# Real-Time has 2.24 or newer). tests/portable/check_portable.py checks the same bound.
set(DUTYCYCLE_GLIBC_MAX 2.17)
set(DUTYCYCLE_PORTABLE_DIR "${CMAKE_CURRENT_LIST_DIR}")

# The C library of the target (libc.so.6, libm.so.6): its version table decides the pins.
function(dutycycle_target_libc_file name out)
  separate_arguments(flags UNIX_COMMAND "${CMAKE_C_FLAGS}")
  execute_process(COMMAND ${CMAKE_C_COMPILER} ${flags} -print-file-name=${name}
                  OUTPUT_VARIABLE file OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT IS_ABSOLUTE "${file}" OR NOT EXISTS "${file}")
    message(FATAL_ERROR "DUTYCYCLE_PORTABLE_RT: the compiler does not find ${name} (got \"${file}\")")
  endif()
  set(${out} "${file}" PARENT_SCOPE)
endfunction()

# readelf reads any architecture's ELF files (the cross builds' too).
find_program(DUTYCYCLE_READELF NAMES readelf ${CMAKE_READELF} REQUIRED)
if(DUTYCYCLE_PORTABLE_RT)
  # Debian's python3, as the tests use (tests/CMakeLists.txt).
  find_program(DUTYCYCLE_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT DUTYCYCLE_SYSTEM_PYTHON3)
    find_program(DUTYCYCLE_SYSTEM_PYTHON3 NAMES python3 REQUIRED)
  endif()
  dutycycle_target_libc_file(libc.so.6 DUTYCYCLE_TARGET_LIBC)
  dutycycle_target_libc_file(libm.so.6 DUTYCYCLE_TARGET_LIBM)
  set(pins_header "${CMAKE_BINARY_DIR}/generated/portable/glibc_pins.h")
  set(pins_script "${DUTYCYCLE_PORTABLE_DIR}/glibc_pins.py")
  # The symbols glibc_compat.c calls at a pinned version (it says why each).
  set(pins_symbols "")
  foreach(symbol exp exp2 log pow hypot __xstat __lxstat __fxstat __xstat64 __lxstat64 __fxstat64
                 pthread_once pthread_key_create pthread_getspecific pthread_setspecific pthread_sigmask)
    list(APPEND pins_symbols --symbol ${symbol})
  endforeach()
  add_custom_command(
    OUTPUT "${pins_header}"
    COMMAND "${DUTYCYCLE_SYSTEM_PYTHON3}" "${pins_script}" --readelf "${DUTYCYCLE_READELF}"
            --max "${DUTYCYCLE_GLIBC_MAX}" --output "${pins_header}" ${pins_symbols}
            "${DUTYCYCLE_TARGET_LIBC}" "${DUTYCYCLE_TARGET_LIBM}"
    DEPENDS "${pins_script}" "${DUTYCYCLE_TARGET_LIBC}" "${DUTYCYCLE_TARGET_LIBM}"
    COMMENT "Pinning glibc symbol versions to <= ${DUTYCYCLE_GLIBC_MAX}")
  # The definitions that take the place of glibc's newer symbols in each portable binary.
  add_library(dutycycle_glibc_compat OBJECT "${PROJECT_SOURCE_DIR}/lib/src/portable/glibc_compat.c" "${pins_header}")
  target_include_directories(dutycycle_glibc_compat PRIVATE "${CMAKE_BINARY_DIR}/generated/portable")
  set_target_properties(dutycycle_glibc_compat PROPERTIES POSITION_INDEPENDENT_CODE ON
                        C_VISIBILITY_PRESET hidden UNITY_BUILD OFF)
  # It defines functions of the C library (exp, stat, ...): no builtin knowledge of them.
  target_compile_options(dutycycle_glibc_compat PRIVATE -fno-builtin)
endif()

# Makes <target> portable when DUTYCYCLE_PORTABLE_RT is on. A shared library (the C library, an
# FMU's binary): libstdc++ and libgcc linked in, the newer glibc symbols replaced by
# dutycycle_glibc_compat, nothing exported but what its version script says. An executable:
# linked statically, glibc included (it needs no library at all; a shared library cannot be).
function(dutycycle_make_portable target)
  if(NOT DUTYCYCLE_PORTABLE_RT)
    return()
  endif()
  # tests/CMakeLists.txt checks each of these with tests/portable/check_portable.py.
  set_property(GLOBAL APPEND PROPERTY DUTYCYCLE_PORTABLE_TARGETS ${target})
  # Only the parts of libstdc++ the binary calls: its other parts (std::random_device, the
  # rwlocks of std::locale's cache...) would need glibc 2.25 to 2.36.
  target_link_options(${target} PRIVATE "LINKER:--gc-sections")
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE")
    target_link_options(${target} PRIVATE -static)
    return()
  endif()
  target_link_libraries(${target} PRIVATE dutycycle_glibc_compat
                        # The pthread functions of a glibc older than 2.34 live in libpthread.so.0
                        # (glibc_compat.c); a newer one keeps the file, empty, for this reason.
                        "-Wl,--push-state,--no-as-needed" "-l:libpthread.so.0" "-Wl,--pop-state")
  target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc
                      # A NEEDED entry only for a library a symbol comes from.
                      "LINKER:--as-needed")
endfunction()
