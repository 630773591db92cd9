"""How long the main job took, from Snakemake's own logs (.snakemake/log/*.snakemake.log).

Run under Debian's interpreter:  /usr/bin/python3 tools/main_job_time.py [--preset paper]

A reproduction that was stopped and given again runs in several sittings (one Snakemake
invocation each). For every sitting that ran jobs of the preset (outputs under
results/<preset>/, the accuracy-cost studies and their sized samples excluded: they are
not part of `all`), this
prints its start, end (last timestamp in its log: a job finishing, failing or the stop),
elapsed time and jobs per rule, then the elapsed time of all sittings together (where two
overlapped, that time counts once). Each job's own duration
(start to "Finished job") is summed per rule as well, so the packing and seeding time,
which have no benchmark file, are measured too. Sittings that overlapped in time (two
Snakemake processes at once) are flagged: they shared the machine.
"""
import argparse
import re
import sys
from collections import Counter, defaultdict
from datetime import datetime
from pathlib import Path

STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$")
RULE = re.compile(r"^(?:local)?rule (\w+):$")
JOBID = re.compile(r"^\s+jobid: (\d+)$")
OUTPUT = re.compile(r"^\s+output: (.*)$")
FINISHED = re.compile(r"^Finished job (\d+)\.$")
# The accuracy studies' sized samples (<sample>_n<grains>_s<seed>, workflow/scripts/
# accuracy_plan.py) are packed and seeded by the shared rules but are not the main job's.
STUDY_SAMPLE = re.compile(r"_n\d+_s\d+[/.]")


def parse(path, preset):
    """(start, end, {rule: count}, {rule: seconds}) of the preset's jobs in one log, or None."""
    now, rule, outputs, jobs, started = None, None, "", {}, {}
    stamps, durations = [], defaultdict(float)
    for line in Path(path).read_text(errors="replace").splitlines():
        m = STAMP.match(line)
        if m:
            now = datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y")
            stamps.append(now)
            rule, outputs = None, ""
            continue
        if (m := RULE.match(line)) and now is not None:
            rule = m.group(1)
        elif (m := OUTPUT.match(line)) and rule:
            outputs = m.group(1)
        elif (m := JOBID.match(line)) and rule:
            if f"results/{preset}/" in outputs and not rule.startswith("accuracy") and \
                    f"results/{preset}/accuracy" not in outputs and not STUDY_SAMPLE.search(outputs):
                jobs[m.group(1)] = rule
                started[m.group(1)] = now
        elif (m := FINISHED.match(line)) and m.group(1) in started:
            durations[jobs[m.group(1)]] += (now - started.pop(m.group(1))).total_seconds()
    if not jobs:
        return None
    return stamps[0], stamps[-1], Counter(jobs.values()), dict(durations)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--preset", default="paper")
    ap.add_argument("--logs", default=".snakemake/log")
    a = ap.parse_args(argv)
    sittings = []
    for p in sorted(Path(a.logs).glob("*.snakemake.log")):
        r = parse(p, a.preset)
        if r:
            sittings.append((p.name, *r))
    if not sittings:
        print(f"main_job_time: no sitting of preset '{a.preset}' in {a.logs}", file=sys.stderr)
        return 1
    total, per_rule = 0.0, defaultdict(float)
    covered_until = None  # the sittings' union: time two sittings overlapped counts once
    for name, start, end, counts, durations in sittings:
        elapsed = (end - start).total_seconds()
        shared = covered_until is not None and start < covered_until
        lo = max(start, covered_until) if covered_until else start
        total += max(0.0, (end - lo).total_seconds())
        covered_until = max(end, covered_until) if covered_until else end
        for k, v in durations.items():
            per_rule[k] += v
        jobs = ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
        print(f"{name}: {start:%Y-%m-%d %H:%M:%S} -> {end:%H:%M:%S}, {elapsed / 60:.1f} min"
              f"{' (overlaps the previous sitting)' if shared else ''}; jobs: {jobs}")
    print(f"elapsed over {len(sittings)} sittings (overlaps counted once): {total / 3600:.2f} h")
    print("job time per rule (start to finish, finished jobs only): "
          + ", ".join(f"{k} {v / 60:.1f} min" for k, v in sorted(per_rule.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
