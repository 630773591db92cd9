"""Scatter over independent realizations, written once for every page and figure.

Each realization r packs its own sand and seeds every variant on that skeleton, so the
realizations of one variant are independent draws, and two variants of the same r are a
pair. A metric over realizations is given as mean, sample standard deviation and the
Student-t 95 % confidence interval of the mean; a comparison of two variants as the
paired difference (A_r - B_r, or (A_r - B_r) / |B_r|) with its own t interval, which
removes the skeleton-to-skeleton scatter the two share.

The three words of a paper's claim (docs/paper-vs-ours.md):
  direction +1 / -1 (the paper says A > B / A < B):
    holds         the CI excludes zero on the paper's side
    fails         the CI excludes zero on the other side
    not resolved  the CI contains zero (or R < 2: no interval)
  direction 0 (the paper says A and B are alike):
    holds         the CI contains zero: no difference is resolved (its half-width says
                  how large a difference could have hidden)
    fails         the CI excludes zero
    not resolved  R < 2
Run under Debian's interpreter (scipy from python3-scipy).
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy import stats

LEVEL = 0.95
HOLDS, FAILS, NOT_RESOLVED = "holds", "fails", "not resolved"


@dataclass(frozen=True)
class Estimate:
    """Mean, sd and the CI of the mean of n finite values (sd and CI NaN for n < 2)."""

    n: int
    mean: float
    sd: float
    lo: float
    hi: float

    @property
    def half_width(self):
        return 0.5 * (self.hi - self.lo)

    @property
    def resolved(self):
        return self.n >= 2 and math.isfinite(self.lo) and math.isfinite(self.hi)

    def text(self, scale=1.0, digits=3, unit=""):
        """'m [lo, hi]' scaled (e.g. 100 for %, 1e-6 for MPa); 'm (R = 1)' without an interval."""
        u = unit_suffix(unit)
        if not math.isfinite(self.mean):
            return "nan"
        m = f"{self.mean * scale:.{digits}g}"
        if not self.resolved:
            return f"{m}{u} (R = {self.n})"
        return f"{m}{u} [{self.lo * scale:.{digits}g}, {self.hi * scale:.{digits}g}]"

    def pm(self, scale=1.0, digits=3, unit=""):
        """'m ± h' (the CI's half-width), or 'm' for R < 2."""
        u = unit_suffix(unit)
        if not math.isfinite(self.mean):
            return "nan"
        if not self.resolved:
            return f"{self.mean * scale:.{digits}g}{u}"
        return f"{self.mean * scale:.{digits}g} ± {self.half_width * scale:.{digits - 1 if digits > 1 else 1}g}{u}"


def unit_suffix(unit):
    """' kPa', ' %', or '°' (degrees take no space)."""
    return "" if not unit else unit if unit == "°" else f" {unit}"


def estimate(values, level=LEVEL):
    """Estimate of the mean of the finite values (NaN and inf are left out)."""
    x = np.asarray([v for v in np.asarray(values, dtype=float).ravel() if math.isfinite(v)])
    n = len(x)
    if n == 0:
        return Estimate(0, math.nan, math.nan, math.nan, math.nan)
    mean = float(np.mean(x))
    if n < 2:
        return Estimate(1, mean, math.nan, math.nan, math.nan)
    sd = float(np.std(x, ddof=1))
    half = float(stats.t.ppf(0.5 + level / 2, n - 1)) * sd / math.sqrt(n)
    return Estimate(n, mean, sd, mean - half, mean + half)


def paired_differences(a, b, relative=False):
    """The per-realization differences A_r - B_r (relative: divided by |B_r|), for the
    realizations where both are finite."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if a.shape != b.shape:
        raise ValueError(f"paired difference: {a.shape[0]} values of A against {b.shape[0]} of B; "
                         "a pair needs both variants on every realization")
    ok = np.isfinite(a) & np.isfinite(b)
    if relative:
        ok &= b != 0
    d = a[ok] - b[ok]
    return d / np.abs(b[ok]) if relative else d


def paired_difference(a, b, relative=False, level=LEVEL):
    """Estimate of the mean paired difference A - B (relative: of (A - B) / |B|)."""
    return estimate(paired_differences(a, b, relative), level)


def verdict(est, direction):
    """holds / fails / not resolved for a claim of the sign `direction` (+1, -1, or 0 for
    'alike'); see the module's docstring."""
    if not est.resolved:
        return NOT_RESOLVED
    contains_zero = est.lo <= 0 <= est.hi
    if direction == 0:
        return HOLDS if contains_zero else FAILS
    if contains_zero:
        return NOT_RESOLVED
    return HOLDS if (est.lo > 0) == (direction > 0) else FAILS


def combine(verdicts):
    """One word for a claim made of several steps (a monotone trend): fails if any step
    fails, holds if every step holds, else not resolved."""
    v = list(verdicts)
    if any(x == FAILS for x in v):
        return FAILS
    if v and all(x == HOLDS for x in v):
        return HOLDS
    return NOT_RESOLVED


def mean_curve(curves, x="eps_a", columns=("q",)):
    """Mean and sd of columns over realizations' series, on the first series' x records up
    to the shortest series' end (records of every realization fall on the same strains
    when record_every is the same; interpolation covers the rest). Returns a dict
    {x: array, col: mean array, col + '_sd': sd array (NaN for one curve)}."""
    curves = list(curves)
    end = min(float(c[x].iloc[-1]) for c in curves)
    grid = curves[0][x].to_numpy(dtype=float)
    grid = grid[grid <= end + 1e-12]
    out = {x: grid}
    for col in columns:
        ys = np.array([np.interp(grid, c[x].to_numpy(dtype=float), c[col].to_numpy(dtype=float)) for c in curves])
        out[col] = ys.mean(axis=0)
        out[col + "_sd"] = ys.std(axis=0, ddof=1) if len(curves) > 1 else np.full(len(grid), math.nan)
    return out
