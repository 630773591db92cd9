"""What a triaxial job's own files say of it: its Snakemake benchmark (<run>.time.tsv)
times only the last sitting, and `hydem triaxial` reports at the end of its log
(<run>.log, beside it) the earlier sittings of a run resumed from a checkpoint and the
deepest overlap it met. Used by the summary and the rolling-resistance study."""
import math
import re
from pathlib import Path

import pandas as pd

DEEPEST = re.compile(r"deepest overlap: ([0-9.eE+-]+) of the smaller radius.*watchdog limit ([0-9.eE+-]+)\)")
EARLIER = re.compile(r"whole run: (\d+) sittings; earlier sittings ([0-9.eE+-]+) s wall, ([0-9.eE+-]+) s CPU")


def from_log(log):
    """The deepest overlap and the watchdog limit that applied (NaN if none: a log from
    before 2026-12-16; a resumed run reports only its own part) and, for a run resumed from
    a checkpoint, its sittings and their wall and CPU time up to it."""
    p = Path(log)
    text = p.read_text(errors="replace") if p.is_file() else ""
    deep = DEEPEST.findall(text)
    earlier = EARLIER.findall(text)
    sittings, wall, cpu = earlier[-1] if earlier else (1, 0.0, 0.0)
    deepest, limit = (float(deep[-1][0]), float(deep[-1][1])) if deep else (math.nan, math.nan)
    return deepest, limit, int(sittings), float(wall), float(cpu)


def log_of(tsv):
    return str(tsv).replace(".time.tsv", ".log")


def whole_run(tsv):
    """Wall and CPU seconds of the whole run over all its sittings, and the sittings."""
    t = pd.read_csv(tsv, sep="\t")
    _, _, sittings, earlier_wall, earlier_cpu = from_log(log_of(tsv))
    return float(t["s"].iloc[0]) + earlier_wall, float(t["cpu_time"].iloc[0]) + earlier_cpu, sittings
