#!/usr/bin/env bash
# Installs the build into a temporary prefix and runs the whole pipeline from there, in a
# directory outside the source tree: the tools must find their catalogs under
# <prefix>/share/dutycycle by themselves.
# Usage: test_install.sh BUILD_DIR [SOURCE_DIR C_COMPILER C_FLAGS LINKER]
# With those, a C program is compiled against the installed C library (header and .so from
# the prefix only) and drives a lock-to-lock cycle whose forces must be dutycycle-gen's. LINKER
# links it (the C compiler; a sanitizer build's C++ compiler, whose runtime the library needs).
set -u
build_dir=$1 source_dir=${2:-} c_compiler=${3:-cc} c_flags=${4:-} linker=${5:-${3:-cc}}
prefix=$(mktemp -d)
work=$(mktemp -d)
trap 'rm -rf "$prefix" "$work"' EXIT
passed=0 failed=0
check() {  # check NAME COMMAND...
  local name=$1; shift
  if "$@" > "$work/out.txt" 2> "$work/err.txt"; then passed=$((passed + 1)); echo "ok $name"
  else failed=$((failed + 1)); echo "FAIL $name: $(head -c 400 "$work/err.txt")"; fi
}
check "cmake --install into a temporary prefix" cmake --install "$build_dir" --prefix "$prefix"
for tool in soil-sinkage axle-kin dutycycle-gen lut-export dutycycle-rt; do
  check "$tool installed in bin/" test -x "$prefix/bin/$tool"
  check "$tool manual page installed" test -s "$prefix/share/man/man1/$tool.1"
done
check "catalogs and schemas installed" test -s "$prefix/share/dutycycle/soils/fertile-loam.json" \
  -a -s "$prefix/share/dutycycle/bench/paper-platform.json" -a -s "$prefix/share/dutycycle/schemas/lut.schema.json"
cd "$work"
unset DUTYCYCLE_DATA_DIR
pipeline() {
  "$prefix/bin/soil-sinkage" --soil fertile-loam --tractor t4-75-4rm |
    "$prefix/bin/dutycycle-gen" --contact - --tractor t4-75-4rm --return |
    "$prefix/bin/lut-export" -o "$work/table.tsv"
}
check "the pipeline runs from the prefix with catalog ids" pipeline
check "the installed checker accepts the table" "$prefix/bin/lut-export" --check "$work/table.tsv"
check "axle-kin finds the installed bench" "$prefix/bin/axle-kin" --points 3
# The catalogs it used are the installed ones: an unknown id lists the installed directory.
"$prefix/bin/soil-sinkage" --soil no-such-soil > /dev/null 2> "$work/unknown-id.txt"
check "ids resolve in <prefix>/share/dutycycle" grep -qF "in $prefix/share/dutycycle/soils" "$work/unknown-id.txt"
for fmi in 2 3; do
  check "the FMI $fmi.0 unit installed, the build's bytes" cmp "$build_dir/fmu/dutycycle-fmi$fmi.fmu" \
    "$prefix/share/dutycycle/fmu/dutycycle-fmi$fmi.fmu"
done
check "the C library and its header installed" test -s "$prefix/include/dutycycle_rt.h" -a -e "$prefix/lib/libdutycycle_rt.so"
if [ -n "$source_dir" ]; then
  # No installed binary searches the current directory or a relative path for its libraries.
  check "no empty or relative RUNPATH entry in the installed binaries" \
    python3 "$source_dir/tests/portable/check_portable.py" --runpath-only "$prefix"/bin/* "$prefix"/lib/libdutycycle_rt.so.*.*
fi
check "replay.py and the co-simulation guide installed" test -x "$prefix/share/dutycycle/cosim/replay.py" \
  -a -s "$prefix/share/doc/dutycycle/cosim.md"
if [ -n "$source_dir" ]; then
  # shellcheck disable=SC2086  # the flags are words
  check "a C99 program compiles against the installed header only" \
    "$c_compiler" -std=c99 -Wall -Wextra -Wpedantic -Werror $c_flags -I"$prefix/include" \
    -c "$source_dir/tests/install/lock_to_lock.c" -o "$work/lock_to_lock.o"
  # shellcheck disable=SC2086
  check "  and links against the installed library only" \
    "$linker" $c_flags "$work/lock_to_lock.o" -L"$prefix/lib" -ldutycycle_rt -lm -Wl,-rpath,"$prefix/lib" \
    -o "$work/lock_to_lock"
  "$prefix/bin/dutycycle-gen" --soil fertile-loam --tractor t4-75-4rm --maneuver lock-to-lock > "$work/l2l.csv"
  check "its lock-to-lock cycle gives dutycycle-gen's forces" sh -c "'$work/lock_to_lock' < '$work/l2l.csv'"
  cat "$work/out.txt"
  "$work/lock_to_lock" no-such-soil > "$work/probe.txt"
  check "the library finds the catalogs in <prefix>/share/dutycycle beside it" \
    grep -qF "in $prefix/share/dutycycle/soils" "$work/probe.txt"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
