#!/usr/bin/env bash
# Runs every libFuzzer target for a bounded time, seeded from the shipped files.
# Usage: run_fuzzers.sh FUZZ_BUILD_DIR SOURCE_DIR [SECONDS_EACH]
# A finding leaves its input as fuzz-findings/<target>/crash-* and fails the run; reproduce it
# with `FUZZ_BUILD_DIR/tests/fuzz/fuzz_<target> crash-...`, then add it as a regression case.
set -u
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd) seconds=${3:-20}
bin="$build/tests/fuzz"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
findings="$build/fuzz-findings"
mkdir -p "$findings"
seeds="$work/seeds"
# The targets are the links the build made, fuzz_<target> (tests/fuzz/CMakeLists.txt lists them).
targets=()
for link in "$bin"/fuzz_*; do [ -e "$link" ] && targets+=("${link##*/fuzz_}"); done
if [ ${#targets[@]} -eq 0 ]; then echo "no fuzz targets in $bin (configure with -DDUTYCYCLE_FUZZ=ON)"; exit 1; fi
for target in "${targets[@]}"; do mkdir -p "$seeds/$target"; done
cp "$src"/soils/*.json "$src"/tractors/*.json "$src"/share/bench/*.json "$seeds/catalog_json/"
printf 'wheel_load_N,n,k_c\n5000,1.01,60\n9000,0.7,5270\n' > "$seeds/soil_sinkage_filter/rows.csv"
printf 'wheel_load_N,sinkage_m,cohesion_Pa,friction_angle_deg\r\n27755,0.2,20690,6\r\n' > "$seeds/soil_sinkage_filter/crlf.csv"
printf '0\n0.05\n-0.095\n' > "$seeds/axle_kin_filter/bare.txt"
printf 't_s,u_m,x\n0,0.01,1\n1,0.02,2\n' > "$seeds/axle_kin_filter/column.csv"
printf 't_s,wheel_angle_deg\n0,0\n0.5,90\n1.0,-45\n' > "$seeds/maneuver_log/log.csv"
printf '\xef\xbb\xbft_s,wheel_angle_deg\r\n# bench log\r\n0,0\r\n2,300\r\n' > "$seeds/maneuver_log/bom.csv"
cp "$seeds/maneuver_log/log.csv" "$seeds/stream_samples/"
"$build/apps/dutycycle-gen" --soil "$src/soils/fertile-loam.json" --tractor "$src/tractors/t4-75-4rm.json" \
  --bench "$src/share/bench/paper-platform.json" --return --sample-rate-hz 20 > "$seeds/duty_cycle_table/dc.csv"
cat > "$seeds/valve_calibration/synthetic.json" <<'JSON'
{"$schema": "valve-calibration.schema.json", "id": "synthetic-test-curve", "source": "fuzz seed, not a measurement",
 "command_unit": "mA",
 "A": {"rising": [{"command": 200, "pressure_Pa": 0}, {"command": 800, "pressure_Pa": 2.1e7}],
       "falling": [{"command": 180, "pressure_Pa": 0}, {"command": 790, "pressure_Pa": 2.1e7}]},
 "B": {"rising": [{"command": 200, "pressure_Pa": 0}, {"command": 800, "pressure_Pa": 2.1e7}],
       "falling": [{"command": 180, "pressure_Pa": 0}, {"command": 790, "pressure_Pa": 2.1e7}]}}
JSON
for format in tsv csv json tdms; do
  "$build/apps/lut-export" --input "$seeds/duty_cycle_table/dc.csv" --bench "$src/share/bench/paper-platform.json" \
    --points 5 --format "$format" -o "$work/t.$format" 2> /dev/null
  case $format in tsv) tag='\x00' ;; csv) tag='\x01' ;; json) tag='\x02' ;; tdms) tag='\x03' ;; esac
  { printf "$tag"; cat "$work/t.$format"; if [ -f "$work/t.$format.json" ]; then printf '\0'; cat "$work/t.$format.json"; fi; } \
    > "$seeds/table_check/$format.bin"
done

# Request datagrams (share/doc/cosim.md): a wheel angle, a rod position, a NaN, a stale one.
python3 - "$seeds/rt_datagram" <<'PY'
import struct, sys
for name, fields in {"wheel": (0, 1, 0.001, 120.0, 0.0), "rod": (1, 2, 0.002, -0.05, 1.5),
                     "nan": (0, 3, float("nan"), 0.0, 0.0), "huge": (0, 4, 1.0, 1e300, 0.0)}.items():
    flags, sequence, t, value, v = fields
    open("%s/%s.bin" % (sys.argv[1], name), "wb").write(struct.pack(">IHHIIddd", 0x44435254, 1, flags, sequence, 0, t, value, v))
PY
# dc_rt_create's options (the table in share/doc/cosim.md).
printf '{"model":"extended","wheel":"rolling","sample_rate_hz":1000}' > "$seeds/rt_options/extended.json"
printf '{"model":"transient","transient_grid":"32x16","tyre":"flexible","inflation_bar":1.6}' \
  > "$seeds/rt_options/transient.json"
printf '{"wheel_load_fraction":0.5,"omega_eps_deg_per_s":0.5,"sinkage_m":1e-400}' > "$seeds/rt_options/numbers.json"
failed=0 passed=0
# Earlier findings first: each must now run clean (named <target>-<what>.<ext>).
for input in "$src"/tests/fuzz/regressions/*; do
  [ -e "$input" ] || continue
  name=$(basename "$input"); target=${name%%-*}
  if "$bin/fuzz_$target" "$input" > "$work/regression.log" 2>&1; then
    passed=$((passed + 1)); echo "ok regression $name"
  else
    failed=$((failed + 1)); echo "FAIL regression $name"; grep -E "ERROR|what\(\)" "$work/regression.log" | head -3
  fi
done
# The targets run side by side, as many at once as the machine has cores (FUZZ_JOBS to choose):
# each is one single-threaded libFuzzer process, so two cores fuzz two targets in the time of one.
fuzz_target() {
  local target=$1
  mkdir -p "$findings/$target" "$work/corpus/$target"
  if (cd "$findings/$target" && "$bin/fuzz_$target" "$work/corpus/$target" "$seeds/$target" \
        -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        > "$work/$target.log" 2>&1); then
    echo "ok fuzz_$target: $(grep -o 'stat::number_of_executed_units: [0-9]*' "$work/$target.log" | grep -o '[0-9]*$') runs in ${seconds} s, no finding" > "$work/$target.result"
  else
    { echo "FAIL fuzz_$target: finding in $findings/$target"
      grep -E "ERROR|SUMMARY|runtime error" "$work/$target.log" | head -5; } > "$work/$target.result"
  fi
}
jobs=${FUZZ_JOBS:-$(nproc)}
running=0
for target in "${targets[@]}"; do
  if [ "$running" -ge "$jobs" ]; then wait -n; running=$((running - 1)); fi
  fuzz_target "$target" &
  running=$((running + 1))
done
wait
for target in "${targets[@]}"; do
  cat "$work/$target.result"
  if grep -q '^ok ' "$work/$target.result"; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
