"""The quasi-static study's table and page (Snakemake script; the functions are tested by
tests/workflow/test_quasi_static.py; the figure is paper_figures/quasi_static.py).

Every run is made on each of the study's realizations. For every run and realization:
peak q, the strain at the peak, the wall time, and the energy ledger at the peak: the
shares of the boundary work W that friction, local damping (sand and hydrates,
translation and spin apart) and the contact dashpots took, and the mean kinetic energy
of the hydrates' spin and translation up to the peak. Then, each per realization and
given as mean [95 % CI] over them (workflow/scripts/ensemble_stats.py):
  fit            peak q(I) = q0 + a I^b per law and mass, with one exponent b for the
                 whole study (least squares over every law, mass and realization with
                 three rates or more; b = 1 when no group has three), q0 and a per
                 realization by linear least squares;
  limit          q0* per realization = the mean of the groups' q0 (a quasi-static
                 answer is the same under every law); each group's q0 against the
                 preset's law, paired;
  within         each run's (peak q / q0* - 1): within the tolerance with confidence
                 (the CI inside +-tol), outside it with confidence (outside), or cannot
                 tell at this R; the cheapest run within it with confidence is the
                 study's answer for the preset.
The sentences of the page are written from these numbers, whichever way they go.
"""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, snakemake.scriptdir if "snakemake" in globals() else str(Path(__file__).parent))  # noqa: F821
import quasi_static_plan  # noqa: E402
import run_times  # noqa: E402
import study_page  # noqa: E402
import triaxial_metrics  # noqa: E402
from ensemble_stats import estimate, paired_difference  # noqa: E402
from study_page import figure_line, pct, still_hardening  # noqa: E402

PARTS = ["sand_translation", "sand_spin", "hydrate_translation", "hydrate_spin"]
B_GRID = np.round(np.arange(0.2, 2.0001, 0.05), 2)


def ledger_at(curve, k):
    """The energy shares at record k (the peak) and the mean kinetic energies up to it."""
    row = curve.iloc[k]
    W = float(row["boundary_work"]) if "boundary_work" in curve else float("nan")
    out = {"W_J": W}
    for name, col in [("friction", "friction_dissipation"), ("damping", "damping_dissipation"),
                      ("dashpots", "viscous_dissipation")]:
        out[f"share_{name}"] = float(row[col]) / W if col in curve and W > 0 else (0.0 if W > 0 else float("nan"))
    for part in PARTS:
        col = f"damping_{part}"
        out[f"share_damping_{part}"] = float(row[col]) / W if col in curve and W > 0 else float("nan")
        col = f"kinetic_{part}"
        out[f"kinetic_{part}_J"] = float(curve[col].iloc[: k + 1].mean()) if col in curve else float("nan")
    return out


def table(runs, series, times, realizations=None):
    """One row per run and realization: settings, peak, energy at the peak, wall time [s]."""
    rows = []
    for run, r, csv, tsv in zip(runs, realizations or [1] * len(runs), series, times):
        s = quasi_static_plan.parse(run)
        curve = pd.read_csv(csv)
        m = triaxial_metrics.curve_metrics(curve)
        wall = run_times.whole_run(tsv)[0] if tsv and Path(tsv).is_file() else float("nan")
        rows.append({"run": run, "realization": int(r), "inertial": s["inertial"], "law": s["law"], "mass": s["mass"],
                     "peak_q_MPa": m["peak_q"] / 1e6, "strain_at_peak": m["strain_at_peak"],
                     "eps_a_end": m["eps_a_end"], "wall_s": wall, **ledger_at(curve, m["peak_index"])})
    return pd.DataFrame(rows)


def groups(df):
    """(law, mass) -> rows, for the groups measured at two rates or more."""
    out = {}
    for (law, mass), g in df.groupby(["law", "mass"], sort=False):
        if g["inertial"].nunique() >= 2:
            out[(law, mass)] = g
    return out


def fit_one(I, q, b):
    """Least squares q = q0 + a I^b: (q0, a, sum of squared residuals)."""
    A = np.column_stack([np.ones_like(I), I ** b])
    coef, *_ = np.linalg.lstsq(A, q, rcond=None)
    res = q - A @ coef
    return float(coef[0]), float(coef[1]), float(res @ res)


def common_exponent(df):
    """The exponent b that fits every group with three rates or more best, summed over
    their realizations; 1 when no group has three rates."""
    curves = [(g["inertial"].to_numpy(float), g["peak_q_MPa"].to_numpy(float))
              for grp in groups(df).values() if grp["inertial"].nunique() >= 3
              for _, g in grp.groupby("realization")]
    if not curves:
        return 1.0
    cost = [sum(fit_one(I, q, b)[2] for I, q in curves) for b in B_GRID]
    return float(B_GRID[int(np.argmin(cost))])


def fits(df, b):
    """Per (law, mass): a frame indexed by realization with its q0 [MPa] and a [MPa]."""
    out = {}
    for key, g in groups(df).items():
        rows = {}
        for r, gr in g.groupby("realization"):
            if gr["inertial"].nunique() >= 2:
                q0, a, _ = fit_one(gr["inertial"].to_numpy(float), gr["peak_q_MPa"].to_numpy(float), b)
                rows[int(r)] = {"q0": q0, "a": a}
        out[key] = pd.DataFrame.from_dict(rows, orient="index").sort_index()
    return out


def limit(fitted):
    """q0* per realization: the mean of every group's q0 (realizations that every group has)."""
    if not fitted:
        return pd.Series(dtype=float)
    common = sorted(set.intersection(*[set(f.index) for f in fitted.values()]))
    return pd.Series({r: float(np.mean([f.loc[r, "q0"] for f in fitted.values()])) for r in common})


def within_rate(f, b, tol):
    """Per realization, the inertial number below which |a| I^b <= tol q0 (inf when a = 0,
    NaN when q0 <= 0)."""
    out = {}
    for r, row in f.iterrows():
        if row["q0"] <= 0:
            out[r] = float("nan")
        elif row["a"] == 0:
            out[r] = float("inf")
        else:
            out[r] = (tol * row["q0"] / abs(row["a"])) ** (1.0 / b)
    return pd.Series(out)


def classify(e, tol):
    """within / outside / cannot tell for an estimate of a relative deviation."""
    if not e.resolved:
        return "cannot tell (R = 1)"
    if -tol < e.lo and e.hi < tol:
        return "within"
    if e.lo >= tol or e.hi <= -tol:
        return "outside"
    return "cannot tell"


def deviations(df, q0star):
    """Per run: (its rows, the estimate of peak q / q0* - 1 over the realizations q0* has)."""
    out = []
    for run, g in df.groupby("run", sort=False):
        g = g.set_index("realization").sort_index()
        both = g.index.intersection(q0star.index)
        e = paired_difference(g.loc[both, "peak_q_MPa"].to_numpy(), q0star[both].to_numpy(), relative=True)
        out.append((run, g, e))
    return out


def share(values):
    """A share of W over the realizations, '–' where it is 0 on every one (a law without
    that damping)."""
    v = np.asarray(values, dtype=float)
    if len(v) and (v == 0).all():
        return "–"
    e = estimate(v)
    return "nan" if not math.isfinite(e.mean) else (f"{e.mean:.3f}" if not e.resolved else
                                                    f"{e.mean:.3f} [{e.lo:.3f}, {e.hi:.3f}]")


def law_words(section, law):
    return f"{law} ({quasi_static_plan.describe(section['laws'][law])})"


def energy_findings(df, section):
    """Sentences on where the energy goes: the local damping's take on the hydrates' spin
    at each law, fastest and slowest rate, and whether slow loading lets the hydrates spin."""
    lines = []
    main = df[np.isclose(df["mass"], section["mass_scaling"])]
    fast, slow = main["inertial"].max(), main["inertial"].min()
    for law in section["laws"]:
        g = main[main["law"] == law]
        parts = []
        for I in sorted({fast, slow}, reverse=True):
            gi = g[np.isclose(g["inertial"], I)]
            if len(gi):
                parts.append(f"at I = {I:g}: damping of the hydrates' spin {share(gi['share_damping_hydrate_spin'])} "
                             f"of W, all local damping {share(gi['share_damping'])}, dashpots "
                             f"{share(gi['share_dashpots'])}, friction {share(gi['share_friction'])}")
        if parts:
            lines.append(f"- {law_words(section, law)}: " + "; ".join(parts) + ".")
        if fast != slow:
            a = g[np.isclose(g["inertial"], slow)].set_index("realization")["kinetic_hydrate_spin_J"].sort_index()
            b = g[np.isclose(g["inertial"], fast)].set_index("realization")["kinetic_hydrate_spin_J"].sort_index()
            both = a.index.intersection(b.index)
            if len(both):
                e = paired_difference(a[both].to_numpy(), b[both].to_numpy(), relative=True)
                moves = ("more" if e.lo > 0 else "less") if e.resolved and not (e.lo <= 0 <= e.hi) else None
                lines.append(f"  The hydrates' mean spin energy up to the peak at I = {slow:g} against {fast:g}: {pct(e)}"
                             + (f" (they spin {moves} as loading slows)." if moves else " (no change resolved)."))
    return lines


def page(df, preset, section):
    tol = float(section.get("tolerance", 0.02))
    b = common_exponent(df)
    fitted = fits(df, b)
    q0star = limit(fitted)
    R = int(df["realization"].nunique())
    ref_law = next(iter(section["laws"]))
    ref_key = (ref_law, float(section["mass_scaling"]))
    out = [f"# The hydrate answer at quasi-static loading ({preset} preset)", "",
           "*Generated by the workflow (`snakemake --cores 2 quasi_static`, rules quasi_static_table and "
           "quasi_static_figure); do not edit.*", "",
           f"The hydrate case {section['variant']} on {section['sample']}, loaded to {section['end_strain']:g} axial strain"
           + (f" (each run stops {section['stop_after_peak']:g} past its highest q: the page reads peak q)"
              if section.get("stop_after_peak") else "")
           + f", with the energy ledger on, on R = {R} realization{'s' if R != 1 else ''}, at inertial numbers "
           f"{', '.join(f'{x:g}' for x in sorted(df['inertial'].unique(), reverse=True))} under the damping laws "
           + "; ".join(law_words(section, law) for law in section["laws"])
           + f", with the hydrates' mass scaled x{section['mass_scaling']:g}"
           + (f", and x{', x'.join(f'{m:g}' for m in section['mass_study']['mass_scaling'])} for "
              f"{', '.join(section['mass_study']['laws'])} at I = "
              f"{', '.join(f'{x:g}' for x in section['mass_study']['inertial'])}" if section.get("mass_study") else "")
           + ".", "", "## The limit", "",
           f"Peak q(I) = q0 + a I^b, with one exponent for the study: b = {b:g} "
           + ("(least squares over every law, mass and realization measured at three rates or more)."
              if any(g["inertial"].nunique() >= 3 for g in groups(df).values()) else
              "(no group has three rates, so b is not fitted)."), ""]
    if len(q0star):
        out.append(f"The quasi-static estimate q0*, the mean of the laws' q0 per realization: "
                   f"{estimate(q0star.to_numpy()).text(1, 4, 'MPa')}.")
        out.append("")
    out += ["| law | mass | q0 [MPa] | a | q0 against the preset's law (paired) | I within "
            f"{100 * tol:g} % of its own q0 |", "|---|---|---|---|---|---|"]
    for (law, mass), f in fitted.items():
        against = ""
        if ref_key in fitted and (law, mass) != ref_key:
            ref = fitted[ref_key]
            both = f.index.intersection(ref.index)
            e = paired_difference(f.loc[both, "q0"].to_numpy(), ref.loc[both, "q0"].to_numpy(), relative=True)
            against = pct(e) + (" (apart)" if e.resolved and not (e.lo <= 0 <= e.hi) else "")
        itol = within_rate(f, b, tol)
        finite = itol[np.isfinite(itol)]
        if len(itol) and np.isinf(itol).all():
            rate = "any"
        elif len(finite) >= 2:  # the CI of log10 I, back in I: rates spread over decades
            e = estimate(np.log10(finite))
            rate = f"{10 ** e.mean:.2g} [{10 ** e.lo:.2g}, {10 ** e.hi:.2g}]"
        else:
            rate = f"{finite.iloc[0]:.2g} (R = 1)" if len(finite) else "nan"
        out.append(f"| {law} | x{mass:g} | {estimate(f['q0']).text(1, 4)} | {estimate(f['a']).text(1, 3)} | {against} | "
                   f"{rate} |")
    out += ["", "## Each setting against the limit", "",
            f"Each run's peak q against q0* (paired per realization): **within** {100 * tol:g} % with confidence (the CI "
            f"inside ±{100 * tol:g} %), **outside** with confidence, or **cannot tell** at this R.", "",
            "| I | law | mass | peak q [MPa] | against q0* | verdict | wall [s] |", "|---|---|---|---|---|---|---|"]
    dev = deviations(df, q0star) if len(q0star) else []
    cheapest = None
    for run, g, e in dev:
        s = quasi_static_plan.parse(run)
        word = classify(e, tol)
        wall = g["wall_s"].mean()
        if word == "within" and math.isfinite(wall) and (cheapest is None or wall < cheapest[1]):
            cheapest = (run, wall, e)
        out.append(f"| {s['inertial']:g} | {s['law']} | x{s['mass']:g} | {estimate(g['peak_q_MPa']).pm(1, 4)} | {pct(e)} | "
                   f"{word} | {'' if not math.isfinite(wall) else f'{wall:.0f}'} |")
    out += ["", "## The decision", ""]
    if cheapest:
        s = quasi_static_plan.parse(cheapest[0])
        out.append(f"The cheapest setting within {100 * tol:g} % of q0* with confidence: I = {s['inertial']:g}, "
                   f"{law_words(section, s['law'])}, hydrate mass x{s['mass']:g} ({pct(cheapest[2])}, "
                   f"{cheapest[1]:.0f} s a run).")
    else:
        out.append(f"No setting of this study is within {100 * tol:g} % of q0* with confidence at R = {R}: the "
                   "preset's answer and the quasi-static estimate are both given above.")
    out += ["", "## Where the energy goes (shares of the boundary work W at the peak)", ""]
    out += energy_findings(df, section)
    out += ["", "| I | law | mass | friction | local damping | of it: hydrate spin | dashpots | hydrate spin K [J] |",
            "|---|---|---|---|---|---|---|---|"]
    for run, g in df.groupby("run", sort=False):
        s = quasi_static_plan.parse(run)
        out.append(f"| {s['inertial']:g} | {s['law']} | x{s['mass']:g} | {share(g['share_friction'])} | "
                   f"{share(g['share_damping'])} | {share(g['share_damping_hydrate_spin'])} | "
                   f"{share(g['share_dashpots'])} | {g['kinetic_hydrate_spin_J'].mean():.3g} |")
    hardening = still_hardening(df)
    if hardening:
        out += ["", hardening]
    out += ["", figure_line(preset, "quasi_static"), ""]
    return "\n".join(out)


if __name__ == "__main__" and "snakemake" in globals():
    study_page.write(snakemake, table, page)  # noqa: F821
