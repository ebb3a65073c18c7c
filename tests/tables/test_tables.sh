#!/usr/bin/env bash
# share/tables/Makefile: one command regenerates every table and plot; a second run from clean
# gives identical bytes (also at another -j); touching one input (a soil, a tractor, the bench,
# a tool) remakes exactly the outputs made from it and nothing else; the SVGs render.
# Usage: test_tables.sh SOURCE_DIR BIN_DIR
set -u
src=$1 bin=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
ok() { passed=$((passed + 1)); echo "ok $1"; }
fail() { failed=$((failed + 1)); echo "FAIL $1"; }
# Private copies of the catalogs and the tools, so that touching one leaves the source and
# build trees alone.
mkdir -p "$work/catalog/share" "$work/bin"
cp -r "$src/soils" "$src/tractors" "$work/catalog/"
cp -r "$src/share/bench" "$work/catalog/share/"
for tool in soil-sinkage dutycycle-gen lut-export axle-kin; do cp -p "$bin/$tool" "$work/bin/"; done
run_make() { make -s -C "$src/share/tables" BIN="$work/bin" CATALOG="$work/catalog" OUT="$1" "${@:2}"; }

if run_make "$work/a" -j2 > "$work/make-a.log" 2>&1; then ok "make -j2 builds everything"; else fail "make -j2: $(tail -3 "$work/make-a.log")"; fi
n_tsv=$(ls "$work/a"/*.tsv 2>/dev/null | wc -l)
n_tdms=$(ls "$work/a"/*.tdms 2>/dev/null | wc -l)
n_svg=$(ls "$work/a"/*.svg 2>/dev/null | wc -l)
n_sweep=$(ls "$work/a"/inflation_*.csv 2>/dev/null | wc -l)
n_transient=$(ls "$work/a"/transient_*.dc.csv 2>/dev/null | wc -l)
# 4 tractors x 4 soils x 2 presets = 32 tables, each as tsv, tdms and svg, plus seven figures
# (Fig. 5.1, Fig. 5.2, the inflation-pressure figure from 16 sweeps of the paper's two tractors,
# the axles figure, the plan views of the two trapezoid tractors, and the transient figure from
# 4 soils x (8 speeds + the extended preset) = 36 headland runs of the T4.75.4RM).
[ "$n_tsv" -eq 32 ] && [ "$n_tdms" -eq 32 ] && [ "$n_svg" -eq 39 ] && [ "$n_sweep" -eq 16 ] &&
  [ "$n_transient" -eq 36 ] &&
  ok "32 tables (tsv, tdms, svg), 16 inflation sweeps, 36 headland runs and 7 figures" \
  || fail "expected 32 tsv, 32 tdms, 39 svg, 16 sweeps, 36 runs; found $n_tsv, $n_tdms, $n_svg, $n_sweep, $n_transient"
# Every table of every tractor passes lut-export --check (the new axles' included).
unchecked=""
for f in "$work/a"/*.tsv; do "$bin/lut-export" --check "$f" > /dev/null 2>&1 || unchecked="$unchecked $(basename "$f")"; done
[ -z "$unchecked" ] && ok "all 32 tables pass lut-export --check" || fail "--check rejects:$unchecked"
# share/doc/axles.md shows the figures as the Makefile makes them from the catalog.
stale=""
for f in axles.svg plan-t6-180-trapezoid.svg plan-t6-180-twin-cylinder.svg; do
  cmp -s "$work/a/$f" "$src/share/doc/axles/$f" || stale="$stale $f"
done
[ -z "$stale" ] && ok "share/doc/axles/ holds the figures the Makefile makes" \
  || fail "share/doc/axles/ is stale:$stale (copy them from make -C share/tables OUT=...)"
# The second run from clean, at -j1, makes the tables of every tractor on two of the soils (the
# rigid surface and the softest): the same code paths at half the CI time of the whole catalog.
# From the same catalog directory, named target by target: the provenance records each
# catalog's path, so a copy of the catalogs elsewhere would differ in those paths alone.
half_targets=()
for t in "$work"/catalog/tractors/*.json; do
  for s in asphalt moist-heavy-clay; do
    for p in paper extended; do
      for e in tsv tdms svg; do half_targets+=("$work/b/$(basename "$t" .json)_${s}_${p}.$e"); done
    done
  done
done
if run_make "$work/b" -j1 "${half_targets[@]}" > "$work/make-b.log" 2>&1; then
  differ=""
  for f in "$work/b"/*; do cmp -s "$f" "$work/a/$(basename "$f")" || differ="$differ $(basename "$f")"; done
  n_b=$(ls "$work/b"/*.tsv | wc -l)
  if [ -z "$differ" ] && [ "$n_b" -eq 16 ]; then
    ok "a second run from clean (at -j1) gives identical bytes (16 tables of 2 soils)"
  else
    fail "second run differs:$(echo "$differ" | cut -c1-200) ($n_b tables)"
  fi
else
  fail "second run: $(tail -3 "$work/make-b.log")"
fi
if [ -z "$(run_make "$work/a" -n)" ]; then ok "nothing to do when nothing changed"; else fail "make -n is not empty after a full build"; fi

# What `make -n` would remake after touching one file, as the sorted names of the files the
# commands write (the tools' -o, gnuplot's output='X.tmp' before its mv, a sweep's X.out.tmp
# before its paste and mv). The file is touched
# to a time just after the newest output (already past: no sleeping, never in the future) and
# gets its old time back afterwards, so that each case starts from an up-to-date tree.
newest=$(find "$work/a" -type f -printf '%T@\n' | sort -n | tail -1 | cut -d. -f1)
remade_after_touching() {
  touch -r "$1" "$work/stamp"
  while [ "$(date +%s)" -le $((newest + 1)) ]; do sleep 0.2; done
  touch -d "@$((newest + 1))" "$1"
  run_make "$work/a" -n > "$work/dry.txt" 2>&1
  touch -r "$work/stamp" "$1"
  grep -o -E -- "-o [^ ]+|output='[^']+'" "$work/dry.txt" | sed -E "s/^-o //; s/^output='//; s/'$//; s/(\.out)?\.tmp$//" |
    xargs -r -n1 basename | sort
}
tractors="t4-75-4rm t6-180 t6-180-trapezoid t6-180-twin-cylinder"
soils="asphalt fertile-loam moist-heavy-clay standard-sandy-loam"
# The expected names: the outputs of the given kinds (dc.csv, tsv, tdms, svg; sweep for the
# inflation sweep) of the cases TRACTOR x SOIL (patterns, '*' for all), and the figures given.
expected() {
  local tractor_pattern=$1 soil_pattern=$2 kinds=$3; shift 3
  {
    for t in $tractors; do for s in $soils; do for p in paper extended; do
      case "$t" in $tractor_pattern) ;; *) continue ;; esac
      case "$s" in $soil_pattern) ;; *) continue ;; esac
      for k in $kinds; do
        # Only the paper's two tractors are swept in the inflation pressure.
        if [ "$k" = sweep ]; then
          case "$t" in t4-75-4rm | t6-180) echo "inflation_${t}_${s}_${p}.csv" ;; esac
        else echo "${t}_${s}_${p}.$k"; fi
      done
    done; done; done
    for f in "$@"; do echo "$f"; done
  } | sort
}
# The transient figure's headland runs (T4.75.4RM) on the soils matching a pattern.
transient_runs() {
  for s in $soils; do
    case "$s" in $1) ;; *) continue ;; esac
    for v in 0 0.25 0.5 1 1.5 2 2.5 3 extended; do echo "transient_${s}_${v}.dc.csv"; done
  done
}
check_touch() {  # name file expected-list
  local got
  got=$(remade_after_touching "$2")
  if [ "$got" = "$3" ]; then
    ok "touching $1 remakes exactly its $(echo "$3" | grep -c .) outputs"
  else
    fail "touching $1: remade and expected differ: $(diff <(echo "$3") <(echo "$got") | grep '^[<>]' | head -4 | tr '\n' ' ')"
  fi
}
all_kinds="dc.csv tsv tdms svg"
# A soil: its 8 duty cycles (4 tractors x 2 presets) with their tables and plots, its 4
# inflation sweeps, its 9 headland runs, Fig. 5.2, the inflation and the transient figures (which
# show every soil); Fig. 5.1 is the T4.75.4RM on fertile loam and the axles figure shows fertile
# loam: both stay.
check_touch "a soil (standard-sandy-loam)" "$work/catalog/soils/standard-sandy-loam.json" \
  "$(expected '*' standard-sandy-loam "$all_kinds sweep" fig5.2.svg inflation.svg transient.svg \
     $(transient_runs standard-sandy-loam))"
# A tractor: its 8 cases and sweeps, and all the figures (Fig. 5.1's multibody run reads the
# T4.75.4RM itself).
check_touch "a tractor (t4-75-4rm)" "$work/catalog/tractors/t4-75-4rm.json" \
  "$(expected t4-75-4rm '*' "$all_kinds sweep" fig5.1.multibody.csv fig5.1.svg fig5.2.svg inflation.svg \
     transient.svg $(transient_runs '*'))"
check_touch "the other tractor (t6-180)" "$work/catalog/tractors/t6-180.json" \
  "$(expected t6-180 '*' "$all_kinds sweep" fig5.2.svg inflation.svg axles.svg)"
# A trapezoid: its 8 cases, the axles figure and its plan view; not the paper's figures.
check_touch "a trapezoid tractor (t6-180-trapezoid)" "$work/catalog/tractors/t6-180-trapezoid.json" \
  "$(expected t6-180-trapezoid '*' "$all_kinds" axles.svg plan-t6-180-trapezoid.csv plan-t6-180-trapezoid.svg)"
# The paper's bench: every duty cycle and table on it (all but the single-cylinder trapezoid's,
# which is tested on the differential bench) and the figures made from them; the sweeps do not.
tractors="t4-75-4rm t6-180 t6-180-twin-cylinder"
check_touch "the bench" "$work/catalog/share/bench/paper-platform.json" \
  "$(expected '*' '*' "$all_kinds" fig5.1.multibody.csv fig5.1.svg fig5.2.svg axles.svg transient.svg \
     $(transient_runs '*'))"
tractors="t6-180-trapezoid"
check_touch "the differential bench" "$work/catalog/share/bench/differential-platform.json" \
  "$(expected '*' '*' "$all_kinds" axles.svg)"
tractors="t4-75-4rm t6-180 t6-180-trapezoid t6-180-twin-cylinder"
# Tools: lut-export makes every table (and so every plot) but no duty cycle, sweep or figure;
# axle-kin only Fig. 5.1's multibody curve and the plan views; soil-sinkage the sweeps and their
# figure.
check_touch "lut-export" "$work/bin/lut-export" "$(expected '*' '*' "tsv tdms svg")"
check_touch "axle-kin" "$work/bin/axle-kin" "$(printf '%s\n' fig5.1.multibody.csv fig5.1.svg \
  plan-t6-180-trapezoid.csv plan-t6-180-trapezoid.svg plan-t6-180-twin-cylinder.csv plan-t6-180-twin-cylinder.svg | sort)"
check_touch "soil-sinkage" "$work/bin/soil-sinkage" "$(expected '*' '*' sweep inflation.svg)"
if [ -z "$(run_make "$work/a" -n)" ]; then ok "and the tree is up to date again"; else fail "make -n is not empty after the touches"; fi

if rsvg-convert -w 800 "$work/a/fig5.1.svg" -o "$work/fig5.1.png" && [ -s "$work/fig5.1.png" ] &&
   [ "$(head -c 8 "$work/fig5.1.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; then
  ok "Fig. 5.1 renders to PNG with rsvg-convert"
else
  fail "rsvg-convert could not render fig5.1.svg"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
