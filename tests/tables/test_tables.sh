#!/usr/bin/env bash
# share/tables/Makefile: one command regenerates every table and plot; a second run from clean
# gives identical bytes (also at another -j); touching one soil rebuilds only what uses it; the
# SVGs render.
# Usage: test_tables.sh SOURCE_DIR BIN_DIR
set -u
src=$1 bin=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0 failed=0
ok() { passed=$((passed + 1)); echo "ok $1"; }
fail() { failed=$((failed + 1)); echo "FAIL $1"; }
# A private copy of the catalogs, so that touching a soil leaves the source tree alone.
mkdir -p "$work/catalog/share"
cp -r "$src/soils" "$src/tractors" "$work/catalog/"
cp -r "$src/share/bench" "$work/catalog/share/"
run_make() { make -s -C "$src/share/tables" BIN="$bin" CATALOG="$work/catalog" OUT="$1" "${@:2}"; }

if run_make "$work/a" -j2 > "$work/make-a.log" 2>&1; then ok "make -j2 builds everything"; else fail "make -j2: $(tail -3 "$work/make-a.log")"; fi
n_tsv=$(ls "$work/a"/*.tsv 2>/dev/null | wc -l)
n_tdms=$(ls "$work/a"/*.tdms 2>/dev/null | wc -l)
n_svg=$(ls "$work/a"/*.svg 2>/dev/null | wc -l)
# 4 tractors x 4 soils x 2 presets = 32 tables, each as tsv, tdms and svg, plus Fig. 5.1, Fig. 5.2,
# the axles figure and the plan views of the two trapezoid tractors.
[ "$n_tsv" -eq 32 ] && [ "$n_tdms" -eq 32 ] && [ "$n_svg" -eq 37 ] && ok "32 tables (tsv, tdms, svg) and 5 figures" \
  || fail "expected 32 tsv, 32 tdms, 37 svg; found $n_tsv, $n_tdms, $n_svg"
# share/doc/axles.md shows the figures as the Makefile makes them from the catalog.
stale=""
for f in axles.svg plan-t6-180-trapezoid.svg plan-t6-180-twin-cylinder.svg; do
  cmp -s "$work/a/$f" "$src/share/doc/axles/$f" || stale="$stale $f"
done
[ -z "$stale" ] && ok "share/doc/axles/ holds the figures the Makefile makes" \
  || fail "share/doc/axles/ is stale:$stale (copy them from make -C share/tables OUT=...)"
# The second run from clean, at -j1, makes the tables of every tractor on two of the soils (the
# rigid surface and the softest): the same code paths at half the CI time of the whole catalog.
mkdir -p "$work/half/soils" "$work/half/share"
cp -r "$work/catalog/tractors" "$work/half/"
cp -r "$work/catalog/share/bench" "$work/half/share/"
cp "$work/catalog/soils/asphalt.json" "$work/catalog/soils/moist-heavy-clay.json" "$work/half/soils/"
if make -s -C "$src/share/tables" BIN="$bin" CATALOG="$work/half" OUT="$work/b" -j1 tables > "$work/make-b.log" 2>&1; then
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
sleep 1
touch "$work/catalog/soils/standard-sandy-loam.json"
run_make "$work/a" -n > "$work/dry.txt" 2>&1
# Exactly the 8 duty cycles of that soil (4 tractors x 2 presets), their 24 outputs, and
# Fig. 5.2 (which shows every soil) are remade; nothing of another soil (the axles figure shows
# fertile loam only).
others=$(grep -E -o '[a-z0-9-]+_(asphalt|fertile-loam|moist-heavy-clay)_(paper|extended)\.(tsv|tdms|svg)\.tmp|-o [^ ]*_(asphalt|fertile-loam|moist-heavy-clay)_[a-z]+\.[a-z.]+' "$work/dry.txt" | head -3)
remade=$(grep -c -- "--maneuver lock-to-lock" "$work/dry.txt")
if [ -z "$others" ] && [ "$remade" -eq 8 ] && grep -q "fig5.2.svg" "$work/dry.txt" && ! grep -q "fig5.1.svg" "$work/dry.txt" &&
   ! grep -q "axles.svg" "$work/dry.txt"; then
  ok "touching one soil rebuilds only its 8 cases and Fig. 5.2"
else
  fail "after touching standard-sandy-loam: $remade duty cycles remade, others: '$others'"
fi
if rsvg-convert -w 800 "$work/a/fig5.1.svg" -o "$work/fig5.1.png" && [ -s "$work/fig5.1.png" ] &&
   [ "$(head -c 8 "$work/fig5.1.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; then
  ok "Fig. 5.1 renders to PNG with rsvg-convert"
else
  fail "rsvg-convert could not render fig5.1.svg"
fi
if "$bin/lut-export" --check "$work/a/t6-180_moist-heavy-clay_paper.tsv" > /dev/null; then ok "a generated table passes --check"; else fail "--check rejects a generated table"; fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
