#!/usr/bin/env bash
# The main job: install what is missing (as root, from Debian's packages), build, and produce
# the default result. Safe to run again; it only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ ninja-build libcli11-dev nlohmann-json3-dev libeigen3-dev libfmt-dev catch2
          libboost-math-dev libvalijson-dev nettle-dev pkgconf python3 python3-jsonschema locales
          make help2man gnuplot-nox librsvg2-bin libbenchmark-dev clang-14 libclang-rt-14-dev clang-format-14 parallel
          python3-scipy python3-numpy python3-mpmath
          libzip-dev libexpat1-dev) # the last two: the FMU importer test unzips the units and reads their XML
# The CompactRIO builds (README, "On the controller"): Debian's armel cross toolchain, qemu for
# the ARM build's tests, valgrind for the step's instruction count (benchmarks), and the armel
# multiarch -dev packages the library links (libc6:armel first: apt resolves the others against
# it). The armel architecture is added once, as root.
packages+=(g++-arm-linux-gnueabi qemu-user-static valgrind libc6:armel nettle-dev:armel libfmt-dev:armel)
if ! dpkg --print-foreign-architectures | grep -qx armel && [ "$(id -u)" -eq 0 ]; then
  echo "quickstart: adding the armel architecture (dpkg --add-architecture armel)"
  dpkg --add-architecture armel
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "quickstart: installing ${missing[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "quickstart: missing Debian packages: ${missing[*]}" >&2
    echo "quickstart: run as root, or: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi
# A comma-decimal locale, so that the tests can show the output does not depend on it.
if [ "$(id -u)" -eq 0 ] && ! locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
  localedef -i de_DE -f UTF-8 de_DE.UTF-8 2>/dev/null || echo "quickstart: note: no de_DE.UTF-8 locale"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DDUTYCYCLE_WERROR=ON
cmake --build build -j2

# The default table: T4.75.4RM on fertile loam (the paper's Fig. 5.1 case), paper preset,
# lock to lock and back, through the whole pipeline.
mkdir -p build/out
table=build/out/t4-75-4rm_fertile-loam_paper.tsv
build/apps/soil-sinkage --soil soils/fertile-loam.json --tractor tractors/t4-75-4rm.json |
  build/apps/dutycycle-gen --contact - --tractor tractors/t4-75-4rm.json \
    --bench share/bench/paper-platform.json --maneuver lock-to-lock --return |
  build/apps/lut-export --bench share/bench/paper-platform.json -o "$table"
build/apps/lut-export --check "$table"
echo "quickstart: the default table is $table (provenance: $table.json)"
