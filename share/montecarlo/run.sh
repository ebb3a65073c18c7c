#!/usr/bin/env bash
# Monte Carlo over soil uncertainty: ±20 % (uniform) on k_c, k_phi, n, c and phi of one soil,
# through soil-sinkage's filter mode (spread over the cores with GNU parallel), reduced to the
# p5/p50/p95 bands of the force table along the stroke, and plotted.
#   share/montecarlo/run.sh [SAMPLES] [SOIL] [TRACTOR] [OUT_DIR]
# Defaults: 2000 samples of fertile loam on the T4.75.4RM (the paper's Fig. 5.1 case), paper
# preset, into build/montecarlo. Deterministic: the samples come from a fixed seed.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
samples=${1:-2000} soil=${2:-fertile-loam} tractor=${3:-t4-75-4rm} out=${4:-$root/build/montecarlo}
bin=${BIN:-$root/build/apps}
jobs=${JOBS:-$(nproc)}
mkdir -p "$out"
soil_file="$root/soils/$soil.json"
# The soil's nominal values, read from its catalog entry.
nominal() { sed -n "s/.*\"$1\": *\([-0-9.eE+]*\).*/\1/p" "$soil_file"; }
awk -v N="$samples" -v kc="$(nominal k_c)" -v kphi="$(nominal k_phi)" -v n="$(nominal n)" \
    -v c="$(nominal cohesion_Pa)" -v phi="$(nominal friction_angle_deg)" 'BEGIN {
  srand(20261212); print "k_c,k_phi,n,cohesion_Pa,friction_angle_deg"
  for (i = 0; i < N; i++) {
    printf "%.6g,%.6g,%.6g,%.6g,%.6g\n", kc*(0.8+0.4*rand()), kphi*(0.8+0.4*rand()), n*(0.8+0.4*rand()),
           c*(0.8+0.4*rand()), phi*(0.8+0.4*rand()) } }' > "$out/samples.csv"
# One process per core; --header 1 gives every chunk the header, -k keeps the order.
parallel --will-cite --pipepart -a "$out/samples.csv" --header 1 --block -1 -k -j "$jobs" \
  "$bin/soil-sinkage" --soil "$soil_file" --tractor "$root/tractors/$tractor.json" --from - |
  awk 'NR == 1 || !/^wheel_load_N/' > "$out/contacts.csv"
"$bin/axle-kin" --tractor "$root/tractors/$tractor.json" --points 39 > "$out/axle.csv"
python3 "$root/share/montecarlo/reduce.py" --contacts "$out/contacts.csv" --axle "$out/axle.csv" \
  --tractor "$root/tractors/$tractor.json" > "$out/bands.csv"
gnuplot -e "bands='$out/bands.csv'; output='$out/bands.svg.tmp'; name='$tractor on $soil: ±20 % on k_c, k_φ, n, c, φ; $samples samples'" \
  "$root/share/montecarlo/bands.gp"
mv "$out/bands.svg.tmp" "$out/bands.svg"
echo "montecarlo: $samples samples -> $out/bands.csv, $out/bands.svg"
