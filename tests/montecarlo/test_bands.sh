#!/usr/bin/env bash
# share/montecarlo/run.sh end to end on a few samples: the bands exist for every grid point,
# are ordered (p5 <= p50 <= p95) and contain the nominal soil's force; the plot renders.
# Usage: test_bands.sh SOURCE_DIR BIN_DIR
set -u
src=$1 bin=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! BIN="$bin" JOBS=2 bash "$src/share/montecarlo/run.sh" 300 fertile-loam t4-75-4rm "$work" > "$work/log" 2>&1; then
  echo "FAIL run.sh: $(tail -3 "$work/log")"; echo "0 passed, 1 failed"; exit 1
fi
# The nominal soil (every factor 1) must lie inside the bands: its force at u = 0 toward +u.
"$bin/soil-sinkage" --soil "$src/soils/fertile-loam.json" --tractor "$src/tractors/t4-75-4rm.json" --format csv > "$work/nominal.csv"
nominal=$(python3 "$src/share/montecarlo/reduce.py" --contacts "$work/nominal.csv" --axle "$work/axle.csv" \
            --tractor "$src/tractors/t4-75-4rm.json" | awk -F, '$1 == "0.000000" {print $3}')
python3 - "$work/bands.csv" "$nominal" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
nominal = float(sys.argv[2]) if sys.argv[2] else None
checks = {
    "39 grid points across the stroke": len(rows) == 39,
    "p5 <= p50 <= p95 in both directions": all(float(r[d + "_p5_N"]) <= float(r[d + "_p50_N"]) <= float(r[d + "_p95_N"])
                                                for r in rows for d in ("pos", "neg")),
    "the bands have width (the soil parameters vary)": all(float(r["pos_p95_N"]) > float(r["pos_p5_N"]) for r in rows),
    "the nominal soil lies inside the +u band at u = 0": nominal is not None and any(
        abs(float(r["u_mm"])) < 1e-9 and float(r["pos_p5_N"]) <= nominal <= float(r["pos_p95_N"]) for r in rows),
}
for name, ok in checks.items():
    print(("ok " if ok else "FAIL ") + name)
failed = sum(not ok for ok in checks.values())
print("%d passed, %d failed" % (len(checks) - failed, failed))
sys.exit(1 if failed else 0)
PY
status=$?
rsvg-convert -w 600 "$work/bands.svg" -o "$work/bands.png" && [ -s "$work/bands.png" ] && echo "ok bands.svg renders" || { echo "FAIL bands.svg"; status=1; }
exit $status
