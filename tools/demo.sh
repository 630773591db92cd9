#!/usr/bin/env bash
# A two-minute look at the solver: import the 1300-grain YADE packing, re-equilibrate
# it isotropically at 1 MPa, then load it axially with the lateral stress servo-held,
# printing the stress path. (Installs what is missing and builds first.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-debian.sh
bash tools/build.sh
packing=${PACKING:-data/sand1300_loose.txt}
[ -f "$packing" ] || { echo "demo: packing $packing not found (set PACKING=...)" >&2; exit 2; }
out=results/demo
mkdir -p "$out"
hydem=build/hydem
$hydem import "$packing" --out "$out/imported.h5" --overwrite
echo "== isotropic re-equilibration at 1 MPa"
$hydem run --scene config/scenes/isotropic_hold.yaml --in "$out/imported.h5" --out "$out/isotropic.h5" \
  --steps 6000 --series "$out/isotropic.csv" --overwrite
echo "== axial compression to 1 % with lateral stress held at 1 MPa"
$hydem run --scene config/scenes/triaxial_demo.yaml --in "$out/isotropic.h5" --out "$out/loaded.h5" \
  --until-axial-strain 0.01 --reset-strain --every 2000 --series "$out/loaded.csv" --overwrite
echo "demo: results in $out (open $out/loaded.xmf in ParaView)"
