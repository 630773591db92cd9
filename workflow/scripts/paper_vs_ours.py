"""Snakemake script: docs-ready table of the paper's numbers and claims next to ours.

Generated from results only, over the preset's R realizations. A number is our mean with
its 95 % CI (workflow/scripts/ensemble_stats.py). A claim is a paired difference between
two variants on the same realizations (the same sand skeleton), with its CI and one of
three words: holds, fails, not resolved (ensemble_stats.verdict says which is which). A
monotone trend is judged end to end and step by step. No threshold is set by hand.
The cohesion claims (Figs. 9 and 12) use the fits of triaxial_metrics.py, as the figures
do, once per realization.
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, snakemake.scriptdir if "snakemake" in globals() else str(Path(__file__).parent))  # noqa: F821
from ensemble_stats import LEVEL, combine, estimate, paired_difference, verdict  # noqa: E402
from triaxial_metrics import fit_mohr_coulomb, fit_rowe, peak_principal_stresses, rowe_points  # noqa: E402
import stress_dilatancy  # noqa: E402

CLAIM_HEADER = ["| paper says | A − B (paired on each realization) | R | mean [95 % CI] | verdict |",
                "|---|---|---|---|---|"]
# How a trend's differences are shown: relative to B (%), or absolute (the dilatancy
# rate crosses zero).
RELATIVE = {"peak_q": True, "stiffness_E01": True, "max_dilatancy": False}
NAMES = {"peak_q": "peak q", "stiffness_E01": "E_0.1", "max_dilatancy": "max −dε_v/dε_a", "q_2pct": "q at 2 %"}


def fmt(x):
    return f"{float(x):g}"


def split_label(label):
    """'r2/loose_1MPa/k0.2_d0.75' -> (2, 'loose_1MPa', 'k0.2_d0.75'); without 'r<N>/', r = 1."""
    parts = label.split("/")
    if parts[0].startswith("r") and parts[0][1:].isdigit():
        return int(parts[0][1:]), parts[1], parts[2]
    return 1, parts[0], parts[1]


def shown(est, relative, unit=""):
    """A difference estimate as text: relative ones in %, absolute ones with their unit."""
    return est.text(100, 3, "%") if relative else est.text(1, 3, unit)


def claim_row(text, a, b, est, direction, relative, unit=""):
    return f"| {text} | {a} − {b} | {est.n} | {shown(est, relative, unit)} | **{verdict(est, direction)}** |"


class Runs:
    """The summary's per-realization rows: a metric of one run over the realizations."""

    def __init__(self, S):
        self.S = S
        self.reals = sorted(int(r) for r in S["realization"].unique()) if "realization" in S else [1]

    def has(self, sample, variant):
        return bool(((self.S["sample"] == sample) & (self.S["variant"] == variant)).any())

    def values(self, sample, variant, col):
        g = self.S[(self.S["sample"] == sample) & (self.S["variant"] == variant)]
        by = dict(zip(g["realization"].astype(int), g[col].astype(float))) if "realization" in g else {1: float(g[col].iloc[0])}
        return np.array([by.get(r, np.nan) for r in self.reals])


def trend_rows(runs, text, sample, variants, names, col, direction):
    """A monotone claim over an ordered list of variants (direction +1: the metric rises
    along the list): the end-to-end difference and each step, one row each; the claim's
    word combines the steps."""
    rel = RELATIVE[col]
    vals = [runs.values(sample, v, col) for v in variants]
    end = paired_difference(vals[-1], vals[0], relative=rel)
    steps = [paired_difference(b, a, relative=rel) for a, b in zip(vals, vals[1:])]
    words = [verdict(s, direction) for s in steps]
    if end.n == 0:
        return [f"| {text} | {names[-1]} − {names[0]} | 0 | no data (the runs end before this metric) | – |"]
    if len(steps) == 1:
        return [claim_row(text, names[-1], names[0], end, direction, rel)]
    rows = [f"| {text}, end to end (steps: {combine(words)}) | {names[-1]} − {names[0]} | {end.n} | "
            f"{shown(end, rel)} | **{verdict(end, direction)}** |"]
    for (na, nb), s in zip(zip(names, names[1:]), steps):
        rows.append(claim_row(f"… step", nb, na, s, direction, rel))
    return rows


def mohr_coulomb_fits(series, labels, read=pd.read_csv):
    """{variant: {r: (phi, c, tau at the lowest sigma3, circles)}} of the peak states of each
    realization's series of one variant over its sigma3 levels."""
    groups = {}
    for path, label in zip(series, labels):
        r, _, variant = split_label(label)
        groups.setdefault(variant, {}).setdefault(r, []).append(peak_principal_stresses(read(path)))
    fits = {}
    for variant, per_r in groups.items():
        for r, peaks in sorted(per_r.items()):
            s1 = np.array([a for a, _ in peaks])
            s3 = np.array([b for _, b in peaks])
            phi, c = fit_mohr_coulomb(s1, s3)
            fits.setdefault(variant, {})[r] = (phi, c, len(peaks))
    return fits


def mohr_coulomb_rows(series, labels, read=pd.read_csv):
    """Fig. 9: (number rows, claim rows). The paper: hydrates raise the apparent friction
    angle, and the envelopes meet the origin (c = 0)."""
    fits = mohr_coulomb_fits(series, labels, read)
    reals = sorted({r for f in fits.values() for r in f})

    def over_r(variant, i):
        return np.array([fits[variant].get(r, (np.nan,) * 3)[i] for r in reals])

    numbers, claims = [], []
    for variant in fits:
        paper = "φ ≈ 22°, c ≈ 0" if variant == "clean" else "φ above clean sand, c ≈ 0"
        n = max(f[2] for f in fits[variant].values())
        numbers.append(f"| Mohr–Coulomb envelope of peak states, {variant} ({n} σ3 levels) | {paper} | "
                       f"φ = {estimate(over_r(variant, 0)).text(1, 3, '°')}, "
                       f"c = {estimate(over_r(variant, 1)).text(1e-3, 3, 'kPa')} | least squares on the peak circles, "
                       f"one envelope per realization |")
    others = [v for v in fits if v != "clean"]
    if "clean" in fits:
        for v in others:
            d = paired_difference(over_r(v, 0), over_r("clean", 0))
            claims.append(claim_row("hydrates raise the apparent friction angle φ (Fig. 9)", v, "clean", d, +1, False, "°"))
    for v in fits:
        c = estimate(over_r(v, 1))
        claims.append(f"| no cohesion intercept: the envelope meets the origin (Fig. 9) | c of {v} − 0 | {c.n} | "
                      f"{c.text(1e-3, 3, 'kPa')} | **{verdict(c, 0)}** |")
    if "clean" in fits:
        for v in others:
            d = paired_difference(over_r(v, 1), over_r("clean", 1))
            claims.append(f"| hydrates add no cohesion (Fig. 9; clean sand is cohesionless by construction) | "
                          f"c of {v} − c of clean | {d.n} | {d.text(1e-3, 3, 'kPa')} | **{verdict(d, 0)}** |")
    return numbers, claims


def rowe_rows(series, labels, read=pd.read_csv):
    """Fig. 12: claim rows. Per realization one line per group (with / without pore
    filling) through the hardening points of its runs; the paper: a line from the origin
    (intercept 0)."""
    groups = {}
    for path, label in zip(series, labels):
        r, _, variant = split_label(label)
        D, R = rowe_points(read(path))
        name = "0 % pore filling" if variant.endswith("_pf0") else "with pore filling"
        g = groups.setdefault(name, {}).setdefault(r, ([], []))
        g[0].extend(D)
        g[1].extend(R)
    rows = []
    for name, per_r in groups.items():
        fits = [fit_rowe(D, R) for _, (D, R) in sorted(per_r.items())]
        K = estimate([f[0] for f in fits])
        b = estimate([f[1] for f in fits])
        phi = estimate([f[2] for f in fits])
        rows.append(f"| Rowe: σ1/σ3 against 1 − dε_v/dε_a is a line from the origin (Fig. 12, clumped, P = 50 %, "
                    f"{name}; K = {K.text()}, φ_cs = {phi.text(1, 3, '°')}) | intercept − 0 | {b.n} | {b.text()} | "
                    f"**{verdict(b, 0)}** |")
    return rows


def stress_dilatancy_cohesion(series, labels, read=pd.read_csv, past_peak=0.01, window=7):
    """{variant: {r: (K_cs, c [Pa], number of sigma3 with a range)}}: per realization the
    slopes of Eq. 5 through the origin at each sigma3 of the variant's series, and the
    cohesion their rise as sigma3 falls gives (workflow/scripts/stress_dilatancy.py)."""
    slopes = {}
    for path, label in zip(series, labels):
        r, sample, variant = split_label(label)
        df = read(path)
        D, R, _ = stress_dilatancy.stress_dilatancy_range(df, past_peak, window)
        if len(D) >= 2:
            sigma3 = float(0.5 * (df["sigma_xx"].iloc[0] + df["sigma_yy"].iloc[0]))
            slopes.setdefault(variant, {}).setdefault(r, []).append((sigma3, stress_dilatancy.fit_through_origin(D, R)))
    out = {}
    for variant, per_r in slopes.items():
        for r, pts in sorted(per_r.items()):
            if len({round(s, -3) for s, _ in pts}) >= 2:
                k_cs, _, c, _ = stress_dilatancy.cohesion_from_slopes([s for s, _ in pts], [k for _, k in pts])
                out.setdefault(variant, {})[r] = (k_cs, c, len(pts))
    return out


def stress_dilatancy_rows(series, labels, read=pd.read_csv):
    """Fig. 9's samples through Eq. 5: claim rows. The paper: a cohesionless response, so
    the slope of sigma1/sigma3 against 1 - de_v/de_1 does not grow as sigma3 falls (c = 0),
    and hydrates add no cohesion to clean sand's."""
    fits = stress_dilatancy_cohesion(series, labels, read)
    reals = sorted({r for f in fits.values() for r in f})

    def over_r(variant, i):
        return np.array([fits[variant].get(r, (np.nan,) * 3)[i] for r in reals])

    rows = []
    for variant in fits:
        c = estimate(over_r(variant, 1))
        k = estimate(over_r(variant, 0))
        rows.append(f"| Rowe (Eq. 5): the slope K of σ1/σ3 against 1 − dε_v/dε_a is the same at every σ3 "
                    f"(Fig. 9's samples; K_cs = {k.text()}) | c = B / (2√K_cs) of {variant} − 0, from "
                    f"K(σ3) = K_cs + B/σ3 | {c.n} | {c.text(1e-3, 3, 'kPa')} | **{verdict(c, 0)}** |")
    if "clean" in fits:
        for v in [v for v in fits if v != "clean"]:
            d = paired_difference(over_r(v, 1), over_r("clean", 1))
            rows.append(f"| Rowe (Eq. 5): hydrates add no cohesion to clean sand's | c of {v} − c of clean | {d.n} | "
                        f"{d.text(1e-3, 3, 'kPa')} | **{verdict(d, 0)}** |")
    return rows


# The claim rows' range (7 records, 1 % past the peak) and the others the numbers show.
EQ5_VARIANTS = [(5, 0.01), (9, 0.01), (7, 0.005), (7, 0.02)]


def read_once(read=pd.read_csv):
    """A reader that reads each series once (several analyses read Fig. 9's)."""
    frames = {}

    def cached(path):
        if path not in frames:
            frames[path] = read(path)
        return frames[path]

    return cached


def stress_dilatancy_numbers(series, labels, read=pd.read_csv):
    """Number rows: how the rate's window and the range's end move Eq. 5's c."""
    fits = {(w, p): stress_dilatancy_cohesion(series, labels, read, p, w) for w, p in EQ5_VARIANTS}
    variants = list(dict.fromkeys(v for f in fits.values() for v in f))
    rows = []
    for v in variants:
        parts = [f"{w} records, {100 * p:g} % past the peak: "
                 f"{estimate([x[1] for x in fits[(w, p)].get(v, {}).values()]).text(1e-3, 3, 'kPa')}"
                 for w, p in EQ5_VARIANTS]
        rows.append(f"| Rowe (Eq. 5) c of {v} with other ranges | – | {'; '.join(parts)} | the claim rows use 7 records "
                    "and 1 % past the peak |")
    return rows


def spread(values_per_run):
    """Per realization: (max − min) / mean over runs (arrays over realizations)."""
    v = np.array(values_per_run)
    return (v.max(axis=0) - v.min(axis=0)) / v.mean(axis=0)


def main(sm):
    cfg = sm.params.config
    runs = Runs(pd.read_csv(sm.input.summary))
    R = len(runs.reals)
    F = cfg["figures"]
    lines = [f"# Paper vs ours ({cfg['preset']} preset, R = {R} realization{'s' if R != 1 else ''})", "",
             "Generated by the workflow (rule `paper_vs_ours`) from `results/"
             f"{cfg['preset']}/`; do not edit by hand. Paper values are from its text and figure captions. "
             f"Ours are means over R independent realizations (each packs its own sand and seeds every variant on "
             f"it) with the {LEVEL:.0%} confidence interval of the mean in brackets (Student's t); with R = 1 there is "
             "no interval.", "",
             "## Numbers", "", "| quantity | paper | ours | note |", "|---|---|---|---|"]

    s5 = f"{F['fig05']['density']}_{fmt(F['fig05']['stress_mpa'])}MPa"
    if runs.has(s5, "clean"):
        lines.append(f"| φ_peak, clean loose sand (n = 0.42), σ3 = 1 MPa | ≈ 22° | "
                     f"{estimate(runs.values(s5, 'clean', 'phi_peak_deg')).text(1, 3, '°')} | peak of the raw q series |")
    for extra in cfg.get("extra_runs", []):
        if runs.has(extra[0], extra[1]) and extra[0].startswith("dense") and extra[1] == "clean":
            lines.append(f"| φ_peak, clean dense sand (n = 0.37), σ3 = 1 MPa | ≈ 32° | "
                         f"{estimate(runs.values(extra[0], 'clean', 'phi_peak_deg')).text(1, 3, '°')} | |")
    s6 = f"{F['fig06']['density']}_{fmt(F['fig06']['stress_mpa'])}MPa"
    k6 = [float(k) for k in F["fig06"]["k"]]
    for k in k6:
        v = f"k{fmt(k)}_d{fmt(F['fig06']['delta'])}"
        if runs.has(s6, v):
            paper = "≈ 18 %" if abs(k - 0.2) < 1e-9 else "18–22 %"
            lines.append(f"| S_h at k = {k:g} | {paper} | {estimate(runs.values(s6, v, 'S_h')).text(100, 3, '%')} | "
                         "single hydrate size, one seeding pass |")
    fig09_read = read_once()  # Mohr-Coulomb and both Eq. 5 analyses read Fig. 9's series
    mc_numbers, mc_claims = mohr_coulomb_rows(sm.input.mohr_coulomb, sm.params.mohr_coulomb_labels, fig09_read)
    lines += mc_numbers
    lines += stress_dilatancy_numbers(sm.input.mohr_coulomb, sm.params.mohr_coulomb_labels, fig09_read)
    paper_d = dict(zip([float(k) for k in F["fig07"]["k"]], F["fig07"].get("paper_delta", [])))
    deltas = {}
    for path, label in zip(sm.input.deltas, sm.params.delta_labels):
        deltas.setdefault(float(label), []).append(float(Path(path).read_text()))
    for k, ds in deltas.items():
        e = estimate(ds)
        pd_ = paper_d.get(k)
        note = ""
        if pd_ is not None:
            where = ("inside our CI" if e.lo <= pd_ <= e.hi else "outside our CI") if e.resolved else "no CI at R = 1"
            note = f"ours − paper {e.mean - pd_:+.3f}; the paper's value is {where}"
        lines.append(f"| δ for 50 % participation, k = {fmt(k)} | {pd_ if pd_ is not None else '–'} | {e.text(1, 3)} | {note} |")

    lines += ["", "## Claims", "",
              "Each row is a paired difference A − B over the realizations (relative differences in % of B). "
              "A claim of a direction **holds** when the CI excludes zero on the paper's side, **fails** when it "
              "excludes zero on the other side, and is **not resolved** when the CI contains zero. A claim that two "
              "variants are alike (a difference of zero) **holds** when the CI contains zero and **fails** when it "
              "excludes it; the CI's width says how large a difference could have hidden. With R = 1 nothing is "
              "resolved.", ""] + CLAIM_HEADER

    d5 = [float(x) for x in F["fig05"]["delta"]]
    v5 = [f"k{fmt(F['fig05']['k'])}_d{fmt(d)}" for d in d5]
    if all(runs.has(s5, v) for v in v5):
        for col in ("peak_q", "stiffness_E01", "max_dilatancy"):
            lines += trend_rows(runs, f"higher δ ⇒ higher {NAMES[col]} (Fig. 5)", s5, v5, v5, col, +1)
        if runs.has(s5, "clean"):
            d = paired_difference(runs.values(s5, v5[0], "peak_q"), runs.values(s5, "clean", "peak_q"), relative=True)
            lines.append(claim_row("δ = 0 hydrates leave the peak strength of clean sand (Fig. 5)", v5[0], "clean", d, 0,
                                   True))
    v6 = [f"k{fmt(k)}_d{fmt(F['fig06']['delta'])}" for k in k6]
    if all(runs.has(s6, v) for v in v6):
        for col in ("peak_q", "stiffness_E01", "max_dilatancy"):
            # the paper: smaller k is stronger; along ascending k the metric falls
            lines += trend_rows(runs, f"smaller k ⇒ higher {NAMES[col]} (Fig. 6)", s6, v6, v6, col, -1)
    s7 = f"{F['fig07']['density']}_{fmt(F['fig07']['stress_mpa'])}MPa"
    p = fmt(F["fig07"]["participation"])
    v7 = [f"k{fmt(k)}_p{p}" for k in F["fig07"]["k"]]
    if all(runs.has(s7, v) for v in v7) and all(runs.has(s6, v) for v in v6):
        for col in ("peak_q", "q_2pct"):
            a = spread([runs.values(s7, v, col) for v in v7])
            b = spread([runs.values(s6, v, col) for v in v6])
            d = paired_difference(a, b)
            if d.n == 0:
                continue  # the runs end before this metric (q at 2 % in a short preset)
            lines.append(f"| equal participation ⇒ similar response (Fig. 7): the spread of {NAMES[col]} over k at "
                         f"P = 50 % is smaller than over k at fixed δ (spread = (max − min)/mean) | spread at P = 50 % − "
                         f"spread at δ = {fmt(F['fig06']['delta'])} | {d.n} | {d.text(100, 3, '%')} | "
                         f"**{verdict(d, -1)}** |")
    v8 = [(f"k{fmt(k)}_p{p}", f"k{fmt(k)}_p{p}_pf0") for k in F["fig08"]["k"]]
    if all(runs.has(s7, a) and runs.has(s7, b) for a, b in v8):
        for a, b in v8:
            d = paired_difference(runs.values(s7, b, "stiffness_E01"), runs.values(s7, a, "stiffness_E01"), relative=True)
            lines.append(claim_row("removing pore-filling hydrates leaves the small-strain stiffness (Fig. 8)", b, a, d, 0,
                                   True))
    f10 = F.get("fig10", {})
    if f10.get("enabled", True) and "k" in f10:
        s10 = f"{f10['density']}_{fmt(f10['stress_mpa'])}MPa"
        p10 = fmt(f10["participation"])
        v10 = [(f"k{fmt(k)}_p{p10}", f"k{fmt(k)}_p{p10}_pf0") for k in f10["k"]]
        if all(runs.has(s10, a) and runs.has(s10, b) for a, b in v10):
            for a, b in v10:
                d = paired_difference(runs.values(s10, b, "stiffness_E01"), runs.values(s10, a, "stiffness_E01"),
                                      relative=True)
                lines.append(claim_row("clumped sand, P = 50 %: the initial stiffness is indifferent to pore filling "
                                       "(Fig. 10)", b, a, d, 0, True))
            for (a, _), (b, _) in zip(v10, v10[1:]):
                d = paired_difference(runs.values(s10, b, "stiffness_E01"), runs.values(s10, a, "stiffness_E01"),
                                      relative=True)
                lines.append(claim_row("clumped sand, P = 50 %: the initial stiffness is indifferent to (k, δ) (Fig. 10)",
                                       b, a, d, 0, True))
    f11 = F.get("fig11", {})
    if f11.get("enabled", True) and "k" in f11:
        s11 = f"{f11['density']}_{fmt(f11['stress_mpa'])}MPa"
        v = f"k{fmt(f11['k'])}_d{fmt(f11['delta'])}"
        if runs.has(s11, v) and runs.has(s11, v + "_lock"):
            d = paired_difference(runs.values(s11, v + "_lock", "peak_q"), runs.values(s11, v, "peak_q"), relative=True)
            lines.append(claim_row("locking hydrate rotation (ω = 0) raises the peak q (Fig. 11)", v + "_lock", v, d, +1,
                                   True))
    lines += mc_claims
    lines += stress_dilatancy_rows(sm.input.mohr_coulomb, sm.params.mohr_coulomb_labels, fig09_read)
    if sm.input.rowe:
        lines += rowe_rows(sm.input.rowe, sm.params.rowe_labels)
    Path(sm.output[0]).write_text("\n".join(lines) + "\n")


if "snakemake" in globals():
    sys.stderr = open(snakemake.log[0], "w", buffering=1)  # noqa: F821  (warnings and tracebacks to the rule's log)
    main(snakemake)  # noqa: F821
