"""Snakemake script: docs-ready table of the paper's numbers and trends next to ours.

Generated from results only. A trend "holds" when our numbers order the same way as the
paper says, or "within noise" when every step against it is below the measured noise
floor (config trend_noise); a number is reported with both values and the difference.
The cohesion claims (Figs. 9 and 12) use the fits of triaxial_metrics.py, as the figures do.
"""
import sys
from pathlib import Path

import h5py
import numpy as np
import pandas as pd

sys.path.insert(0, snakemake.scriptdir if "snakemake" in globals() else str(Path(__file__).parent))  # noqa: F821
from triaxial_metrics import fit_mohr_coulomb, fit_rowe, peak_principal_stresses, rowe_points  # noqa: E402

# "c ≈ 0" in the table: the intercept is below this fraction of the series' own peak shear
# stress at its lowest σ3 (Mohr-Coulomb), or of its mean σ1/σ3 over the fitted points (Rowe).
SMALL_INTERCEPT = 0.10


def fmt(x):
    return f"{float(x):g}"


def kpa(x):
    """A stress in kPa with its sign, rounded (no "-0")."""
    return f"{round(x / 1e3):+d}" if np.isfinite(x) else "nan"


# How each metric's noise floor is measured: relative to the value, or absolute.
RELATIVE = {"peak_q": True, "stiffness_E01": True, "max_dilatancy": False}


def trend_verdict(vals, increasing, col, noise):
    """'yes' if the values order as the paper says; 'yes, within noise' if every step
    against it is below the metric's noise floor (config trend_noise); else 'no'. The
    largest step against the trend is shown whenever there is one."""
    sign = 1 if increasing else -1
    relative = RELATIVE.get(col, True)
    shown = (lambda x: f"{100 * x:.1f} %") if relative else (lambda x: f"{x:.3g}")
    against = [-sign * (b - a) / (abs(a) if relative else 1.0) for a, b in zip(vals, vals[1:]) if sign * (b - a) < 0]
    if not against:
        return "yes"
    worst = max(against)
    floor = noise.get(col) if col else None
    if floor is None:
        return f"no (largest step against it {shown(worst)})"
    verdict = "yes, within noise" if worst <= floor else "no"
    return f"{verdict} (largest step against it {shown(worst)}, noise floor {shown(floor)})"


def mohr_coulomb_rows(series, labels, read=pd.read_csv):
    """Fig. 9: (number rows, trend rows). One envelope per variant over its σ3 levels; the
    paper: hydrates raise the apparent friction angle and the envelopes meet the origin."""
    groups = {}
    for path, label in zip(series, labels):
        groups.setdefault(label.split("/")[-1], []).append(peak_principal_stresses(read(path)))
    fits = {}
    for variant, peaks in groups.items():
        s1 = np.array([a for a, _ in peaks])
        s3 = np.array([b for _, b in peaks])
        phi, c = fit_mohr_coulomb(s1, s3)
        lo = int(np.argmin(s3))
        fits[variant] = (phi, c, (s1[lo] - s3[lo]) / 2, len(peaks))
    numbers, trends = [], []
    for variant, (phi, c, tau_lo, n) in fits.items():
        paper = "φ ≈ 22°, c ≈ 0" if variant == "clean" else "φ above clean sand, c ≈ 0"
        numbers.append(f"| Mohr–Coulomb envelope of peak states, {variant} ({n} σ3 levels) | {paper} | "
                       f"φ = {phi:.1f}°, c = {kpa(c)} kPa | least squares on the peak circles |")
    if "clean" in fits and len(fits) > 1:
        others = {v: f for v, f in fits.items() if v != "clean"}
        ok = all(f[0] > fits["clean"][0] for f in others.values())
        trends.append(f"| hydrates raise the apparent friction angle (Fig. 9) | φ clean {fits['clean'][0]:.1f}° vs "
                      f"{', '.join(f'{v} {f[0]:.1f}°' for v, f in others.items())} | {'yes' if ok else 'no'} |")
    if fits:
        rel = {v: abs(f[1]) / f[2] for v, f in fits.items()}
        ok = all(r < SMALL_INTERCEPT for r in rel.values())
        trends.append(f"| no cohesion intercept: envelopes through the origin (Fig. 9) | size of c relative to the peak τ at the lowest σ3: "
                      f"{', '.join(f'{v} {100 * r:.1f} %' for v, r in rel.items())} | "
                      f"{'yes' if ok else 'no'} (below {100 * SMALL_INTERCEPT:.0f} %) |")
    return numbers, trends


def rowe_rows(series, labels, read=pd.read_csv):
    """Fig. 12: trend rows. One line per group (with / without pore filling) through the
    hardening points of its runs; the paper: a line from the origin (no true cohesion;
    in its Eq. 5 a cohesion would steepen the line at low σ3, and SPEC reads an intercept
    as the sign of one)."""
    groups = {}
    for path, label in zip(series, labels):
        D, R = rowe_points(read(path))
        g = groups.setdefault("0 % pore filling" if label.endswith("_pf0") else "with pore filling", ([], []))
        g[0].extend(D)
        g[1].extend(R)
    rows = []
    for name, (D, R) in groups.items():
        K, b, phi_cs = fit_rowe(D, R)
        rel = abs(b) / float(np.mean(R))
        rows.append(f"| Rowe: σ1/σ3 against 1 − dε_v/dε_a is a line from the origin (Fig. 12, clumped, P = 50 %, {name}) | "
                    f"K = {K:.2f} (φ_cs = {phi_cs:.1f}°), intercept {b:+.2f} = {100 * rel:.1f} % of the mean σ1/σ3 "
                    f"| {'yes' if rel < SMALL_INTERCEPT else 'no'} "
                    f"(below {100 * SMALL_INTERCEPT:.0f} %) |")
    return rows


def main(sm):
    cfg = sm.params.config
    S = pd.read_csv(sm.input.summary)
    F = cfg["figures"]
    lines = [f"# Paper vs ours ({cfg['preset']} preset)", "",
             "Generated by the workflow (rule `paper_vs_ours`) from `results/"
             f"{cfg['preset']}/`; do not edit by hand. Paper values are from its text and figure captions.", "",
             "## Numbers", "", "| quantity | paper | ours | note |", "|---|---|---|---|"]

    def run(sample, variant):
        r = S[(S["sample"] == sample) & (S["variant"] == variant)]
        return r.iloc[0] if len(r) else None

    s5 = f"{F['fig05']['density']}_{fmt(F['fig05']['stress_mpa'])}MPa"
    clean = run(s5, "clean")
    if clean is not None:
        lines.append(f"| φ_peak, clean loose sand (n = 0.42), σ3 = 1 MPa | ≈ 22° | {clean.phi_peak_deg:.1f}° | peak of the raw q series |")
    for extra in cfg.get("extra_runs", []):
        r = run(extra[0], extra[1])
        if r is not None and extra[0].startswith("dense") and extra[1] == "clean":
            lines.append(f"| φ_peak, clean dense sand (n = 0.37), σ3 = 1 MPa | ≈ 32° | {r.phi_peak_deg:.1f}° | |")
    # Saturation per k (seeded states of fig06).
    for path in sm.input.seeds:
        with h5py.File(path, "r") as f:
            sh = float(f["protocol"].attrs["saturation"])
            k = float(f["protocol"].attrs["k"])
        paper = "≈ 18 %" if abs(k - 0.2) < 1e-9 else "18–22 %"
        lines.append(f"| S_h at k = {k:g} | {paper} | {100 * sh:.1f} % | single hydrate size, one seeding pass |")
    paper_d = dict(zip([float(k) for k in F["fig07"]["k"]], F["fig07"].get("paper_delta", [])))
    mc_numbers, mc_trends = mohr_coulomb_rows(sm.input.mohr_coulomb, sm.params.mohr_coulomb_labels)
    lines += mc_numbers
    for path, k in zip(sm.input.deltas, F["fig07"]["k"]):
        d = float(Path(path).read_text())
        pd_ = paper_d.get(float(k))
        lines.append(f"| δ for 50 % participation, k = {fmt(k)} | {pd_ if pd_ is not None else '–'} | {d:.3f} | "
                     f"{'' if pd_ is None else f'difference {d - pd_:+.3f}'} |")
    lines += ["", "## Trends", "", "| paper says | our runs | holds? |", "|---|---|---|"]

    noise = cfg.get("trend_noise", {})

    def trend(text, values, increasing=True, col=None):
        vals = [v for v in values if v is not None]
        return f"| {text} | {' → '.join(f'{v:.3g}' for v in vals)} | {trend_verdict(vals, increasing, col, noise)} |"

    d5 = [float(x) for x in F["fig05"]["delta"]]
    rows5 = [run(s5, f"k{fmt(F['fig05']['k'])}_d{fmt(d)}") for d in d5]
    if all(r is not None for r in rows5) and clean is not None:
        for col, name in (("peak_q", "peak q [Pa]"), ("stiffness_E01", "E_0.1 [Pa]"), ("max_dilatancy", "max −dε_v/dε_a")):
            lines.append(trend(f"higher δ ⇒ higher {name} (δ = {', '.join(fmt(d) for d in d5)})", [getattr(r, col) for r in rows5],
                               col=col))
        r0 = rows5[0]
        rel = (r0.peak_q - clean.peak_q) / clean.peak_q
        lines.append(f"| δ = 0 close to clean sand | peak q {r0.peak_q:.3g} vs clean {clean.peak_q:.3g} ({100 * rel:+.1f} %) | "
                     f"{'yes' if abs(rel) < 0.15 else 'no'} (within 15 %) |")
    s6 = f"{F['fig06']['density']}_{fmt(F['fig06']['stress_mpa'])}MPa"
    k6 = [float(k) for k in F["fig06"]["k"]]
    rows6 = [run(s6, f"k{fmt(k)}_d{fmt(F['fig06']['delta'])}") for k in k6]
    if all(r is not None for r in rows6):
        for col, name in (("peak_q", "peak q [Pa]"), ("stiffness_E01", "E_0.1 [Pa]"), ("max_dilatancy", "max −dε_v/dε_a")):
            lines.append(trend(f"smaller k ⇒ higher {name} (k = {', '.join(fmt(k) for k in k6)})",
                               [getattr(r, col) for r in rows6], increasing=False, col=col))
    s7 = f"{F['fig07']['density']}_{fmt(F['fig07']['stress_mpa'])}MPa"
    p = fmt(F["fig07"]["participation"])
    rows7 = [run(s7, f"k{fmt(k)}_p{p}") for k in F["fig07"]["k"]]
    if all(r is not None for r in rows7) and all(r is not None for r in rows6):
        spread = lambda rows: (max(r.peak_q for r in rows) - min(r.peak_q for r in rows)) / (sum(r.peak_q for r in rows) / len(rows))
        a, b = spread(rows7), spread(rows6)
        lines.append(f"| equal participation ⇒ similar response | peak-q spread {100 * a:.1f} % at P = 50 % vs {100 * b:.1f} % across k at fixed δ | "
                     f"{'yes' if a < b else 'no'} |")
    rows8 = [(run(s7, f"k{fmt(k)}_p{p}"), run(s7, f"k{fmt(k)}_p{p}_pf0")) for k in F["fig08"]["k"]]
    if all(a is not None and b is not None for a, b in rows8):
        diffs = [abs(b.stiffness_E01 - a.stiffness_E01) / a.stiffness_E01 for a, b in rows8]
        lines.append(f"| removing pore-filling hydrates leaves the small-strain stiffness similar | E_0.1 changes "
                     f"{', '.join(f'{100 * x:.1f} %' for x in diffs)} | {'yes' if max(diffs) < 0.2 else 'no'} (within 20 %) |")
    f10 = F.get("fig10", {})
    if f10.get("enabled", True) and "k" in f10:
        s10 = f"{f10['density']}_{fmt(f10['stress_mpa'])}MPa"
        p10 = fmt(f10["participation"])
        rows10 = [run(s10, f"k{fmt(k)}_p{p10}{pf}") for k in f10["k"] for pf in ("", "_pf0")]
        if all(r is not None for r in rows10):
            e = [r.stiffness_E01 for r in rows10]
            spread = (max(e) - min(e)) / (sum(e) / len(e))
            lines.append(f"| clumped sand, P = 50 %: initial stiffness indifferent to (k, δ) and pore filling | E_0.1 spread "
                         f"{100 * spread:.1f} % over {len(e)} runs | {'yes' if spread < 0.2 else 'no'} (within 20 %) |")
    f11 = F.get("fig11", {})
    if f11.get("enabled", True) and "k" in f11:
        s11 = f"{f11['density']}_{fmt(f11['stress_mpa'])}MPa"
        v = f"k{fmt(f11['k'])}_d{fmt(f11['delta'])}"
        free, locked = run(s11, v), run(s11, v + "_lock")
        if free is not None and locked is not None:
            lines.append(f"| locking hydrate rotation (ω = 0) raises q | peak q {free.peak_q:.3g} free vs {locked.peak_q:.3g} locked | "
                         f"{'yes' if locked.peak_q > free.peak_q else 'no'} |")
    lines += mc_trends
    if sm.input.rowe:
        lines += rowe_rows(sm.input.rowe, sm.params.rowe_labels)
    Path(sm.output[0]).write_text("\n".join(lines) + "\n")


if "snakemake" in globals():
    sys.stderr = open(snakemake.log[0], "w", buffering=1)  # noqa: F821  (warnings and tracebacks to the rule's log)
    main(snakemake)  # noqa: F821
