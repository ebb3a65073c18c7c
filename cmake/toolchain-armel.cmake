# Cross-build for the ARM CompactRIO (cRIO-906x: Zynq, Cortex-A9): NI's arm-nilrt-linux-gnueabi
# ABI is Debian's armel (soft-float calling convention) with the VFPv3 unit used inside
# functions, so the code is built for ARMv7-A with -mfpu=vfpv3 -mfloat-abi=softfp.
# Debian packages: g++-arm-linux-gnueabi (compiler, its glibc and libstdc++ under
# /usr/arm-linux-gnueabi), qemu-user-static (the tests run under qemu-arm-static), and, with
# `dpkg --add-architecture armel`, nettle-dev:armel and libfmt-dev:armel (the header-only
# libraries are architecture-independent and come from /usr/include).
# Usage (share/cosim/build-crio.sh armv7, .ci/run's ARM stage):
#   cmake -S . -B build-armv7 -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-armel.cmake
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-linux-gnueabi-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabi-g++)
set(DUTYCYCLE_ARM_FLAGS "-march=armv7-a -mfpu=vfpv3 -mfloat-abi=softfp")
set(CMAKE_C_FLAGS_INIT "${DUTYCYCLE_ARM_FLAGS}")
# -Wno-psabi: GCC notes on every std::map iterator passed by value that its ARM calling
# convention changed in GCC 7.1; only the C API crosses the library's boundary.
set(CMAKE_CXX_FLAGS_INIT "${DUTYCYCLE_ARM_FLAGS} -Wno-psabi")
# Debian's multiarch layout: the armel -dev packages' libraries, pkg-config files and CMake
# packages under /usr/lib/arm-linux-gnueabi (the compiler finds its own glibc and libstdc++ under
# /usr/arm-linux-gnueabi).
set(CMAKE_LIBRARY_ARCHITECTURE arm-linux-gnueabi)
set(ENV{PKG_CONFIG_LIBDIR} "/usr/lib/arm-linux-gnueabi/pkgconfig:/usr/share/pkgconfig")
# The tests run the ARM binaries through the user-mode emulator, with the toolchain's glibc:
# its loader, and (LD_LIBRARY_PATH) its libc too. Without that the loader also searches
# /lib/arm-linux-gnueabi, where libc6:armel (a dependency of nettle-dev:armel) may be another
# build of glibc than the loader's: pthread_create then crashes (seen with 2.36-8cross1 against
# 2.36-9+deb12u14).
set(DUTYCYCLE_ARM_SYSROOT /usr/arm-linux-gnueabi)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm-static -L ${DUTYCYCLE_ARM_SYSROOT}
    -E LD_LIBRARY_PATH=${DUTYCYCLE_ARM_SYSROOT}/lib)
# Only the real-time library and its tests (CMakeLists.txt): the tools run on the bench PC.
set(DUTYCYCLE_RT_ONLY ON CACHE BOOL "Build only the real-time library and its tests" FORCE)
