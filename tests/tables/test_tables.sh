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
n_sweep=$(ls "$work/a"/inflation_*.csv 2>/dev/null | wc -l)
# 2 tractors x 4 soils x 2 presets = 16 tables, each as tsv, tdms and svg, plus three figures
# (Fig. 5.1, Fig. 5.2 and the inflation-pressure figure from 16 sweeps).
[ "$n_tsv" -eq 16 ] && [ "$n_tdms" -eq 16 ] && [ "$n_svg" -eq 19 ] && [ "$n_sweep" -eq 16 ] &&
  ok "16 tables (tsv, tdms, svg), 16 inflation sweeps and 3 figures" \
  || fail "expected 16 tsv, 16 tdms, 19 svg, 16 sweeps; found $n_tsv, $n_tdms, $n_svg, $n_sweep"
if run_make "$work/b" -j1 > "$work/make-b.log" 2>&1 && diff -r "$work/a" "$work/b" > "$work/diff.txt"; then
  ok "a second run from clean (at -j1) gives identical bytes"
else
  fail "second run differs: $(head -5 "$work/diff.txt")"
fi
if [ -z "$(run_make "$work/a" -n)" ]; then ok "nothing to do when nothing changed"; else fail "make -n is not empty after a full build"; fi
sleep 1
touch "$work/catalog/soils/standard-sandy-loam.json"
run_make "$work/a" -n > "$work/dry.txt" 2>&1
# Exactly the 4 duty cycles of that soil (2 tractors x 2 presets), their 12 outputs, its 4
# inflation sweeps, and Fig. 5.2 and the inflation figure (which show every soil) are remade;
# nothing of another soil.
others=$(grep -E -o '[a-z0-9-]+_(asphalt|fertile-loam|moist-heavy-clay)_(paper|extended)\.(tsv|tdms|svg)\.tmp|-o [^ ]*_(asphalt|fertile-loam|moist-heavy-clay)_[a-z]+\.[a-z.]+' "$work/dry.txt" | head -3)
remade=$(grep -c -- "--maneuver lock-to-lock" "$work/dry.txt")
swept=$(grep -c -- "-o [^ ]*/inflation_[a-z0-9-]*_standard-sandy-loam_[a-z]*\.csv\.out\.tmp" "$work/dry.txt")
if [ -z "$others" ] && [ "$remade" -eq 4 ] && [ "$swept" -eq 4 ] && grep -q "fig5.2.svg" "$work/dry.txt" &&
   grep -q "inflation.svg" "$work/dry.txt" && ! grep -q "fig5.1.svg" "$work/dry.txt"; then
  ok "touching one soil rebuilds only its 4 cases, its 4 inflation sweeps, Fig. 5.2 and the inflation figure"
else
  fail "after touching standard-sandy-loam: $remade duty cycles and $swept sweeps remade, others: '$others'"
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
