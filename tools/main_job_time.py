"""How long a preset's jobs took, from the workflow's own benchmark files
(results/<preset>/logs/[r<N>/]**/*.time.tsv: one per job, written by Snakemake's `benchmark:`).

Run under Debian's interpreter:  /usr/bin/python3 tools/main_job_time.py [--preset paper]

Per rule: jobs, summed wall time and CPU time. Overall: the elapsed time the jobs
spanned, i.e. the union of their [end - s, end] intervals (end = the benchmark file's
modification time), so two jobs side by side count once and idle gaps between sittings
not at all. A triaxial run resumed from a checkpoint has a benchmark of its last sitting
only; the earlier sittings' wall time (from the run's log, as in the summary table) is
printed apart, and so is each realization's share (its jobs under logs/r<N>/). The
studies' runs (accuracy-cost, rolling resistance, quasi-static) are left out: they are
not part of `all`.
"""
import argparse
import csv
import re
import sys
from collections import defaultdict
from pathlib import Path

# The summary table's reader of a triaxial log (earlier sittings of a resumed run).
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "workflow" / "scripts"))
from summary import from_log  # noqa: E402


# Log folders of the studies beside the paper (not part of `all`): accuracy_cost and the
# named accuracy studies (accuracy_rate, ...), the rolling-resistance and quasi-static studies.
STUDY_LOGS = ("accuracy", "rolling_study", "quasi_static")


def jobs(root):
    """(rule folder, path, wall s, cpu s, end time, realization or None) of every
    benchmark under root/logs."""
    out = []
    for p in sorted((root / "logs").rglob("*.time.tsv")):
        rel = p.relative_to(root / "logs")
        if rel.parts[0].startswith(STUDY_LOGS):
            continue
        r = None
        if re.fullmatch(r"r[0-9]+", rel.parts[0]):  # a realization's jobs: logs/r<N>/<rule folder>/...
            r = int(rel.parts[0][1:])
            rel = Path(*rel.parts[1:])
        with p.open() as f:
            row = next(csv.DictReader(f, delimiter="\t"))
        cpu = row.get("cpu_time", "NA")
        out.append((rel.parts[0], p, float(row["s"]), float(cpu) if cpu not in ("", "NA") else 0.0, p.stat().st_mtime, r))
    return out


def union_length(intervals):
    total, end = 0.0, -float("inf")
    for a, b in sorted(intervals):
        if b <= end:
            continue
        total += b - max(a, end)
        end = b
    return total


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--preset", default="paper")
    ap.add_argument("--results", type=Path, default=Path("results"))
    a = ap.parse_args()
    root = a.results / a.preset
    js = jobs(root)
    if not js:
        print(f"main_job_time: no benchmark file under {root}/logs (has the preset run?)", file=sys.stderr)
        return 2
    per = defaultdict(lambda: [0, 0.0, 0.0])
    earlier = 0.0
    for rule, path, wall, cpu, _, _ in js:
        per[rule][0] += 1
        per[rule][1] += wall
        per[rule][2] += cpu
        if rule == "triaxial":
            earlier += from_log(path.with_name(path.name.replace(".time.tsv", ".log")))[3]
    print(f"preset {a.preset}: {len(js)} jobs with a benchmark file")
    print(f"{'step':<12} {'jobs':>5} {'job wall [h]':>13} {'job CPU [h]':>12}")
    for rule in sorted(per):
        n, wall, cpu = per[rule]
        print(f"{rule:<12} {n:>5} {wall / 3600:>13.3f} {cpu / 3600:>12.3f}")
    elapsed = union_length([(end - wall, end) for _, _, wall, _, end, _ in js])
    print(f"elapsed (union of the jobs' intervals): {elapsed / 3600:.3f} h")
    # What one realization costs, so that R realizations can be priced before they run.
    per_r = defaultdict(lambda: [0, 0.0, 0.0])
    for _, _, wall, cpu, _, r in js:
        if r is not None:
            per_r[r][0] += 1
            per_r[r][1] += wall
            per_r[r][2] += cpu
    for r in sorted(per_r):
        n, wall, cpu = per_r[r]
        print(f"realization r{r}: {n} jobs, {wall / 3600:.3f} h of job wall, {cpu / 3600:.3f} h of job CPU")
    if earlier > 0:
        print(f"earlier sittings of resumed triaxial runs (not in their benchmarks): {earlier / 3600:.3f} h of job wall time")
    return 0


if __name__ == "__main__":
    sys.exit(main())
