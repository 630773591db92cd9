#!/usr/bin/env bash
# Clean-sand study of issue 3 (docs/clean-sand.md): loose and dense samples at 1 MPa,
# triaxial tests to 15 % at several strain rates and time-step safety factors, and the
# packings at 0.5, 2 and 4 MPa. Prints wall times and the key numbers.
# Usage: bash tools/study-clean-sand.sh [outdir]   (after tools/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/study-clean-sand}
mkdir -p "$out/packing" "$out/triaxial" "$out/logs"
hydem=build/hydem
timed() {  # timed NAME CMD...: runs CMD, appends "NAME seconds" to times.txt
  local name=$1; shift
  local t0; t0=$(date +%s.%N)
  "$@" > "$out/logs/$name.log" 2>&1
  echo "$name $(echo "$(date +%s.%N) - $t0" | bc)" >> "$out/times.txt"
}
: > "$out/times.txt"
for spec in loose:0.42 dense:0.37; do
  name=${spec%%:*}; n=${spec##*:}
  timed "pack_${name}_1MPa" $hydem pack --count 1300 --porosity "$n" --stress 1e6 --seed 1 \
    --out "$out/packing/${name}_1MPa.h5" --series "$out/packing/${name}_1MPa.csv" --overwrite --quiet
done
for rate in 100 50 25; do
  timed "tx_loose_rate${rate}" $hydem triaxial --in "$out/packing/loose_1MPa.h5" --strain-rate $rate \
    --out "$out/triaxial/loose_rate${rate}.h5" --series "$out/triaxial/loose_rate${rate}.csv" --overwrite --quiet
done
timed tx_loose_rate50_safety015 $hydem triaxial --in "$out/packing/loose_1MPa.h5" --strain-rate 50 \
  --set timestep.safety=0.15 --out "$out/triaxial/loose_rate50_safety015.h5" \
  --series "$out/triaxial/loose_rate50_safety015.csv" --overwrite --quiet
for rate in 50 25; do
  timed "tx_dense_rate${rate}" $hydem triaxial --in "$out/packing/dense_1MPa.h5" --strain-rate $rate \
    --out "$out/triaxial/dense_rate${rate}.h5" --series "$out/triaxial/dense_rate${rate}.csv" --overwrite --quiet
done
/usr/bin/python3 workflow/scripts/triaxial_metrics.py "$out"/triaxial/*.csv | tee "$out/metrics.txt"
for s in 0.5 2 4; do
  for spec in loose:0.42 dense:0.37; do
    name=${spec%%:*}; n=${spec##*:}
    timed "pack_${name}_${s}MPa" $hydem pack --count 1300 --porosity "$n" --stress "${s}e6" --seed 1 \
      --out "$out/packing/${name}_${s}MPa.h5" --overwrite --quiet || echo "pack ${name} ${s} MPa failed" >> "$out/times.txt"
  done
done
for f in "$out"/packing/*.h5; do echo "$f $($hydem info "$f" | grep porosity)"; done | tee "$out/porosities.txt"
cat "$out/times.txt"
