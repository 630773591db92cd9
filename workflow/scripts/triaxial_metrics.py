"""Key numbers of a triaxial series (CSV written by `hydem triaxial`).

Run under Debian's interpreter: /usr/bin/python3 workflow/scripts/triaxial_metrics.py A.csv [B.csv ...]
Definitions (also in docs/clean-sand.md):
  peak q            max of q = sigma_zz - sigma3
  phi_peak          asin((s1 - s3)/(s1 + s3)) at peak q, degrees
  strain_at_peak    eps_a at peak q
  stiffness         secant q / eps_a at eps_a = 0.1 % (E_0.1, Pa), interpolated
  max_dilatancy     max of -d eps_v / d eps_a (central differences over records)
  eps_v_end         eps_v at the last record (dilation negative)
  porosity_end      porosity at the last record
  q_1pct, q_2pct, q_5pct   q interpolated at eps_a = 1, 2, 5 % (NaN where the run stopped before)
The paper's two cohesion analyses (SPEC "Analyses"; Figs. 9 and 12 and docs/paper-vs-ours.md
use these, so the figure and the table cannot disagree):
  Mohr-Coulomb      least squares of t = (s1 - s3)/2 on s = (s1 + s3)/2 over the peak
                    states of one series at several sigma3: t = a + s sin(phi), c = a / cos(phi)
  Rowe              sigma1/sigma3 against D = 1 - d eps_v / d eps_a over the hardening part
                    (records after the first up to peak q); least-squares line R = K D + b,
                    phi_cs = 2 atan(sqrt(K)) - 90 deg; b = 0 means no true cohesion
"""
import math
import sys

import numpy as np
import pandas as pd


def q_at(ea, q, strain):
    """q interpolated at an axial strain; NaN if the series ends before it."""
    return float(np.interp(strain, ea, q)) if ea[-1] >= strain - 1e-12 else float("nan")


def curve_metrics(df: pd.DataFrame) -> dict:
    """The numbers that need only eps_a, eps_v and q (the accuracy-cost study uses these);
    peak_index is the record of the peak."""
    ea = df["eps_a"].to_numpy(dtype=float)
    ev = df["eps_v"].to_numpy(dtype=float)
    q = df["q"].to_numpy(dtype=float)
    k = int(np.argmax(q))
    dil = -np.gradient(ev, ea) if len(ea) > 2 else np.array([float("nan")])
    return {
        "peak_index": k,
        "peak_q": float(q[k]),
        "strain_at_peak": float(ea[k]),
        "stiffness_E01": q_at(ea, q, 0.001) / 0.001,
        "max_dilatancy": float(np.nanmax(dil[1:])) if len(dil) > 1 else float("nan"),
        "eps_v_end": float(ev[-1]),
        "eps_a_end": float(ea[-1]),
    }


def metrics(df: pd.DataFrame) -> dict:
    m = curve_metrics(df)
    k = m["peak_index"]
    s3 = 0.5 * (df["sigma_xx"].to_numpy() + df["sigma_yy"].to_numpy())
    s1 = df["sigma_zz"].to_numpy()
    phi = math.degrees(math.asin((s1[k] - s3[k]) / (s1[k] + s3[k])))
    return {
        "peak_q": m["peak_q"],
        "phi_peak_deg": phi,
        "strain_at_peak": m["strain_at_peak"],
        "stiffness_E01": m["stiffness_E01"],
        "max_dilatancy": m["max_dilatancy"],
        "eps_v_end": m["eps_v_end"],
        "porosity_end": float(df["porosity"].iloc[-1]),
        "eps_a_end": m["eps_a_end"],
        **q_at_strains(df),
    }


Q_STRAINS = {"q_1pct": 0.01, "q_2pct": 0.02, "q_5pct": 0.05}


def q_at_strains(df: pd.DataFrame) -> dict:
    ea = df["eps_a"].to_numpy(dtype=float)
    q = df["q"].to_numpy(dtype=float)
    return {name: q_at(ea, q, strain) for name, strain in Q_STRAINS.items()}


def peak_principal_stresses(df: pd.DataFrame) -> tuple:
    """(sigma1, sigma3) at peak q: sigma_zz and the mean lateral stress."""
    k = int(np.argmax(df["q"].to_numpy(dtype=float)))
    return float(df["sigma_zz"].iloc[k]), float(0.5 * (df["sigma_xx"].iloc[k] + df["sigma_yy"].iloc[k]))


def fit_mohr_coulomb(s1, s3) -> tuple:
    """(phi in degrees, cohesion intercept c in the unit of the stresses) of the envelope of
    the peak circles; NaN for fewer than two circles."""
    s = (np.asarray(s1, dtype=float) + np.asarray(s3, dtype=float)) / 2
    t = (np.asarray(s1, dtype=float) - np.asarray(s3, dtype=float)) / 2
    if len(s) < 2:
        return float("nan"), float("nan")
    slope, a = np.polyfit(s, t, 1)
    phi = math.asin(min(1.0, max(-1.0, slope)))
    return math.degrees(phi), float(a / math.cos(phi))


def rowe_points(df: pd.DataFrame) -> tuple:
    """(D, sigma1/sigma3) over the hardening part of one series (at least two records)."""
    ea = df["eps_a"].to_numpy(dtype=float)
    ev = df["eps_v"].to_numpy(dtype=float)
    k = int(np.argmax(df["q"].to_numpy(dtype=float)))
    sel = slice(1, max(k + 1, 3))  # first record (zero strain, D undefined) excluded
    D = 1 - np.gradient(ev, ea)[sel]
    R = (df["sigma_zz"] / (0.5 * (df["sigma_xx"] + df["sigma_yy"]))).to_numpy(dtype=float)[sel]
    return D, R


def fit_rowe(D, R) -> tuple:
    """(K, intercept, phi_cs in degrees) of the least-squares line R = K D + intercept."""
    if len(D) < 2:
        return float("nan"), float("nan"), float("nan")
    K, b = np.polyfit(np.asarray(D, dtype=float), np.asarray(R, dtype=float), 1)
    return float(K), float(b), math.degrees(2 * math.atan(math.sqrt(max(K, 0.0)))) - 90


def main(paths):
    rows = []
    for p in paths:
        m = metrics(pd.read_csv(p))
        m["series"] = p
        rows.append(m)
    out = pd.DataFrame(rows).set_index("series")
    print(out.to_string(float_format=lambda v: f"{v:.5g}"))


if __name__ == "__main__":
    main(sys.argv[1:])
