#!/usr/bin/env bash
# The README's main job: install what is missing, build, and regenerate every figure
# of the paper at paper scale (config/paper.yaml) with the Snakemake workflow.
# Progress: Snakemake prints each job as it starts and "N of M steps done"; each run's
# own progress is in results/paper/logs/. A killed run continues where it stopped when
# the command is given again (finished jobs are kept, triaxial tests resume from their
# last checkpoint). Extra arguments go to snakemake (e.g. a figure target: fig05).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-debian.sh
bash tools/build.sh
# A run killed hard (kill -9, power loss, a session that ended) leaves Snakemake's lock
# behind and the next run would refuse to start; remove it when no snakemake process runs
# on this machine (a concurrent run keeps its lock).
if [ -n "$(ls -A .snakemake/locks 2>/dev/null)" ] && ! pgrep -f "bin/snakemake" > /dev/null; then
  echo "run-main: removing a stale Snakemake lock (no snakemake process is running)"
  snakemake --unlock --cores 1 > /dev/null
fi
exec snakemake --cores "$(nproc)" --rerun-incomplete "$@"
