#!/usr/bin/env bash
# Builds what goes onto a CompactRIO (share/doc/cosim.md, "Where it goes"), into a folder:
#   x64    the cRIO-903x/904x/905x (NI Linux Real-Time x64): libdutycycle_rt.so.0 and
#          dutycycle_rt.h, and the FMUs when the build has the `fmu` target;
#   armv7  the cRIO-906x (Zynq, Cortex-A9): the same library cross-built for armel with
#          cmake/toolchain-armel.cmake (ARMv7-A, VFPv3, soft-float calling convention).
# Each library is the portable build (DUTYCYCLE_PORTABLE_RT): it needs only glibc >= 2.17, which
# tests/portable/check_portable.py checks here before anything is copied.
# Usage: share/cosim/build-crio.sh x64|armv7 [OUT_DIR]   (default OUT_DIR: build-crio/<target>)
# Exit 2 for a wrong argument, 1 if a build or the check fails (nothing copied then).
set -euo pipefail
cd "$(dirname "$0")/../.."
target=${1:-}
case "$target" in
  x64) cmake_args=() ;;
  armv7) cmake_args=(-DCMAKE_TOOLCHAIN_FILE="$PWD/cmake/toolchain-armel.cmake") ;;
  *) echo "usage: share/cosim/build-crio.sh x64|armv7 [OUT_DIR]" >&2; exit 2 ;;
esac
out=${2:-build-crio/$target}
build=build-crio-$target
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDUTYCYCLE_PORTABLE_RT=ON \
  -DDUTYCYCLE_BUILD_TESTS=OFF -DDUTYCYCLE_BUILD_BENCHMARKS=OFF "${cmake_args[@]}" > /dev/null
cmake --build "$build" -j2 --target dutycycle_rt
library=$(readlink -f "$build/lib/libdutycycle_rt.so.0")
artefacts=("$library")
# The FMUs (FMI 2.0 and 3.0 co-simulation), where this source has them.
fmus=()
targets=$(cmake --build "$build" --target help)  # (not piped into grep -q: pipefail, SIGPIPE)
if grep -q '^fmu:' <<< "$targets"; then
  cmake --build "$build" -j2 --target fmu
  mapfile -t fmus < <(find "$build/fmu" -maxdepth 1 -name '*.fmu' | sort)
  [ ${#fmus[@]} -gt 0 ] || { echo "build-crio.sh: the fmu target made no .fmu in $build/fmu" >&2; exit 1; }
fi
python3 tests/portable/check_portable.py "$library"
mkdir -p "$out"
cp "$library" "$out/libdutycycle_rt.so.0"
cp lib/include/dutycycle_rt.h "$out/"
for fmu in "${fmus[@]}"; do cp "$fmu" "$out/"; done
{
  echo "dutycycle $(sed -n 's/^project(dutycycle VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt) for the CompactRIO ($target), built $(date -u +%Y-%m-%d)"
  echo "libdutycycle_rt.so.0: $(file -b "$library" | cut -d, -f1-2)"
  echo "needs: $(readelf -d "$library" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | tr '\n' ' ')"
  echo "newest glibc symbol version needed: $(objdump -T "$library" | grep -o 'GLIBC_[0-9.]*' | sort -uV | tail -1)"
  echo "Install: share/doc/cosim.md, \"Where it goes\"."
} > "$out/BUILD-INFO.txt"
echo "build-crio.sh: $target artefacts in $out:"
ls -l "$out"
