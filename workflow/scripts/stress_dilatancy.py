"""Rowe's stress–dilatancy relation as the paper's Eq. 5 states it (pure functions; tested by
tests/workflow/test_stress_dilatancy.py).

    sigma1/sigma3 = (tan^2(pi/4 + phi_cs/2) + (2c/sigma3) tan(pi/4 + phi_cs/2)) (1 - de_v/de_1)

With compression positive, de_v/de_1 < 0 while the sample dilates. For a cohesionless
material sigma1/sigma3 = K D (D = 1 - de_v/de_1) is a line through the origin whose
slope K = tan^2(pi/4 + phi_cs/2) does not depend on sigma3 or density. Cohesion adds
(2c/sigma3) tan(pi/4 + phi_cs/2) to the slope, so the slope grows as sigma3 falls:
    K(sigma3) = K_cs + B / sigma3,   B = 2c sqrt(K_cs),
which is how c is read: from the slopes at several sigma3, never from one line's intercept.

Choices, each a parameter:
  rates     de_v/de_1 from the recorded series by a local least-squares parabola through
            the `window` records around each record, differentiated at it (a
            Savitzky–Golay derivative of order 2): exact wherever the series is
            quadratic over the window, the ends included, and it smooths the
            record-to-record noise a plain difference amplifies;
  range     the stress–dilatancy range: from the onset of dilation (the first record
            from which de_v/de_1 stays below 0 up to the peak) to `past_peak` axial
            strain past the peak of q.
"""
import math

import numpy as np


def dilatancy_rate(ea, ev, window=7):
    """de_v/de_1 at every record: the derivative at that record of the least-squares
    parabola through the `window` records around it (centred, shifted inwards at the
    ends; at least three)."""
    ea = np.asarray(ea, dtype=float)
    ev = np.asarray(ev, dtype=float)
    if window < 3:
        raise ValueError(f"stress-dilatancy: window {window} must be at least 3 records")
    n = len(ea)
    w = min(window, n)
    out = np.full(n, math.nan)
    if w < 3:
        return out
    for k in range(n):
        lo = min(max(0, k - w // 2), n - w)
        x = ea[lo:lo + w] - ea[k]
        c = np.polyfit(x, ev[lo:lo + w], 2)
        out[k] = float(c[1])  # d/dx (c0 x^2 + c1 x + c2) at x = 0
    return out


def stress_dilatancy_range(df, past_peak=0.01, window=7):
    """The records of the stress–dilatancy range of one series: (D, sigma1/sigma3, eps_a)
    from the onset of dilation to past_peak past the peak of q. Empty when it never
    dilates before its peak."""
    ea = df["eps_a"].to_numpy(dtype=float)
    ev = df["eps_v"].to_numpy(dtype=float)
    q = df["q"].to_numpy(dtype=float)
    ratio = (df["sigma_zz"] / (0.5 * (df["sigma_xx"] + df["sigma_yy"]))).to_numpy(dtype=float)
    rate = dilatancy_rate(ea, ev, window)
    peak = int(np.argmax(q))
    dilating = np.nan_to_num(rate, nan=0.0) < 0
    # the onset: the first record from which it dilates without a break up to the peak
    onset = peak + 1
    for k in range(peak, -1, -1):
        if not dilating[k]:
            break
        onset = k
    if onset > peak:
        return np.array([]), np.array([]), np.array([])
    end = ea[peak] + past_peak
    sel = np.arange(len(ea))[(np.arange(len(ea)) >= onset) & (ea <= end + 1e-12)]
    return 1.0 - rate[sel], ratio[sel], ea[sel]


def fit_through_origin(D, R):
    """Slope K of R = K D (least squares through the origin)."""
    D = np.asarray(D, dtype=float)
    R = np.asarray(R, dtype=float)
    return float((D * R).sum() / (D * D).sum()) if len(D) else math.nan


def fit_line(D, R):
    """(slope, intercept) of the least-squares line R = K D + b (NaN with fewer than 2 points)."""
    if len(D) < 2:
        return math.nan, math.nan
    K, b = np.polyfit(np.asarray(D, dtype=float), np.asarray(R, dtype=float), 1)
    return float(K), float(b)


def cohesion_from_slopes(sigma3, K):
    """(K_cs, B, c [units of sigma3], phi_cs [deg]) from slopes K at confining stresses
    sigma3 (at least two), by least squares K = K_cs + B / sigma3; c = B / (2 sqrt(K_cs))."""
    s = np.asarray(sigma3, dtype=float)
    K = np.asarray(K, dtype=float)
    if len(np.unique(s)) < 2:
        raise ValueError("stress-dilatancy: the slope against sigma3 needs at least two confining stresses")
    A = np.column_stack([np.ones_like(s), 1.0 / s])
    (k_cs, B), *_ = np.linalg.lstsq(A, K, rcond=None)
    c = B / (2 * math.sqrt(k_cs)) if k_cs > 0 else math.nan
    phi = math.degrees(2 * math.atan(math.sqrt(k_cs))) - 90 if k_cs > 0 else math.nan
    return float(k_cs), float(B), float(c), float(phi)
