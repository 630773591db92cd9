"""Accuracy-cost table: every study point with its metrics, its error against the sweep's
reference and its cost (Snakemake script; the functions are tested by tests/workflow).

Metrics (curve_metrics): peak q, q at 1 % and 5 % axial strain, the secant stiffness
q/eps_a at 0.1 %, the maximum dilatancy rate -d eps_v/d eps_a and eps_v at the end.
Every point is run on each of the study's realizations (independent sand packings), and
so is its reference. Errors are paired differences over the realizations: per
realization, (m - m_ref) / |m_ref| for the stresses and the stiffness and m - m_ref for
the two strain measures (they cross zero), then their mean and 95 % CI
(workflow/scripts/ensemble_stats.py). A point is within tolerance with confidence when
every metric's CI lies inside +-tolerance, outside it with confidence when some
metric's CI lies wholly beyond it, and cannot be told apart otherwise (with one
realization nothing is told).
"""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, snakemake.scriptdir if "snakemake" in globals() else str(Path(__file__).parent))  # noqa: F821
import accuracy_plan  # noqa: E402
import triaxial_metrics  # noqa: E402
from ensemble_stats import Estimate, estimate  # noqa: E402

METRICS = ["peak_q", "q_1pct", "q_5pct", "E01", "max_dilatancy", "eps_v_end"]
RELATIVE = {"peak_q", "q_1pct", "q_5pct", "E01"}
LABEL = {"peak_q": "peak q", "q_1pct": "q at 1 %", "q_5pct": "q at 5 %", "E01": "E (secant at 0.1 %)",
         "max_dilatancy": "max dilatancy rate", "eps_v_end": "eps_v at end"}


def curve_metrics(df):
    """The study's metrics of one series (definitions shared with triaxial_metrics)."""
    m = triaxial_metrics.curve_metrics(df)
    ea = df["eps_a"].to_numpy(dtype=float)
    q = df["q"].to_numpy(dtype=float)
    return {
        "peak_q": m["peak_q"],
        "q_1pct": triaxial_metrics.q_at(ea, q, 0.01),
        "q_5pct": triaxial_metrics.q_at(ea, q, 0.05),
        "E01": m["stiffness_E01"],
        "max_dilatancy": m["max_dilatancy"],
        "eps_v_end": m["eps_v_end"],
    }


def error(metric, value, ref):
    """The signed error of one realization's value against its reference's."""
    if metric in RELATIVE:
        return (value - ref) / abs(ref) if ref != 0 else float("nan")
    return value - ref


def read_timing(path):
    """stage,seconds,share rows plus a '# steps N, particles P, particle_steps X, ...' line."""
    text = Path(path).read_text().splitlines()
    info = {}
    for line in text:
        if line.startswith("#"):
            for part in line[1:].split(","):
                k, v = part.split()
                info[k] = float(v)
    rows = [ln.split(",") for ln in text[1:] if ln and not ln.startswith("#")]
    stages = {r[0]: float(r[1]) for r in rows}
    return stages, info


def point_table(section, root):
    """One row per study point and realization: settings, metrics, cost."""
    rows = []
    for p in accuracy_plan.points(section):
        for r in accuracy_plan.realizations(section):
            base = Path(root) / p.case / f"r{r}" / p.run
            m = curve_metrics(pd.read_csv(f"{base}.csv"))
            stages, info = read_timing(f"{base}.timing.csv")
            rows.append({"case": p.case, "knob": p.knob, "value": p.value, "realization": r, "run": p.run, **m,
                         "wall_s": stages["total"], "cpu_s": info.get("cpu_seconds", float("nan")),
                         "steps": info["steps"], "particle_steps": info["particle_steps"]})
    return pd.DataFrame(rows)


def with_errors(points, section):
    """One row per (case, knob, value): the metrics' means over realizations, and per metric
    the paired error against the sweep's reference, err_<m> (mean), err_<m>_lo/_hi (its
    95 % CI) and R; the verdict against the tolerance; the mean cost."""
    tol = tolerance(section)
    out = []
    for (case, knob, value), g in points.groupby(["case", "knob", "value"], sort=False):
        rk, rv = accuracy_plan.reference(section, case, knob)
        ref = points[(points["case"] == case) & (points["knob"] == rk) & np.isclose(points["value"], rv)]
        ref = ref.set_index("realization")
        row = {"case": case, "knob": knob, "value": value, "R": len(g), "run": g["run"].iloc[0],
               "reference": rk == knob and math.isclose(value, rv)}
        within, outside = True, False
        for m in METRICS:
            row[m] = float(g[m].mean())
            errs = [error(m, v, float(ref[m].loc[r])) if r in ref.index else float("nan")
                    for r, v in zip(g["realization"], g[m])]
            e = estimate(errs)
            row[f"err_{m}"], row[f"err_{m}_lo"], row[f"err_{m}_hi"] = e.mean, e.lo, e.hi
            t = tol["relative"] if m in RELATIVE else tol["absolute"]
            if row["reference"] or e.n == 0:  # the reference, or a metric the runs do not reach
                continue
            if not e.resolved:
                within = False
                continue
            within &= -t < e.lo and e.hi < t
            outside |= e.lo > t or e.hi < -t
        row["verdict"] = ("reference" if row["reference"] else "within" if within else "outside" if outside
                          else "cannot tell")
        for c in ("wall_s", "cpu_s", "steps", "particle_steps"):
            row[c] = float(g[c].mean())
        out.append(row)
    return pd.DataFrame(out)


def tolerance(section):
    return section.get("tolerance", {"relative": 0.02, "absolute": 0.002})


def error_text(row, m):
    """A table row's error of metric m as 'mean [lo, hi]' (% for the relative ones)."""
    if row["reference"]:
        return "0 (reference)"
    e = Estimate(int(row["R"]), row[f"err_{m}"], float("nan"), row[f"err_{m}_lo"], row[f"err_{m}_hi"])
    return e.text(100, 2, "%") if m in RELATIVE else e.text(1, 2)


def reading_guide(agg, section):
    """Per case and knob: which values are within tolerance with confidence, outside it, or
    cannot be told at this R, and the knee: the cheapest value within tolerance with
    confidence, with its cost against the reference's."""
    tol = tolerance(section)
    R = len(accuracy_plan.realizations(section))
    lines = [f"## Reading guide (tolerance: {tol['relative']:.0%} relative, {tol['absolute']:g} absolute; "
             f"R = {R} realization{'s' if R != 1 else ''})", "",
             "Each point's error is the paired difference of its R realizations against the reference's, with its "
             "95 % CI. *Within* means every metric's CI lies inside ±tolerance; *outside*, some metric's CI lies "
             "wholly beyond it; *cannot tell*, neither, so at this R the point cannot be told apart from the "
             "tolerance (with R = 1 no point can).", ""]
    for case in section["cases"]:
        for knob in accuracy_plan.KNOBS:
            g = agg[(agg["case"] == case) & (agg["knob"] == knob)]
            if g.empty:
                continue
            rk, rv = accuracy_plan.reference(section, case, knob)
            ref = agg[(agg["case"] == case) & (agg["knob"] == rk) & np.isclose(agg["value"], rv)]
            ref_wall = float(ref["wall_s"].iloc[0]) if len(ref) else float("nan")
            parts = []
            for word in ("within", "outside", "cannot tell"):
                vals = g[g["verdict"] == word]
                if len(vals):
                    parts.append(f"{word}: " + ", ".join(f"{accuracy_plan.fmt(v)} ({w:.3g} s)"
                                                          for v, w in zip(vals["value"], vals["wall_s"])))
            ok = g[g["verdict"] == "within"].sort_values("wall_s")
            knee = (f"knee at {knob} = {accuracy_plan.fmt(ok.iloc[0]['value'])}: {ok.iloc[0]['wall_s']:.3g} s against "
                    f"{ref_wall:.3g} s for the reference ({rk} = {accuracy_plan.fmt(rv)}); " if len(ok) else
                    f"no value within tolerance with confidence (reference {rk} = {accuracy_plan.fmt(rv)}, "
                    f"{ref_wall:.3g} s); ")
            lines.append(f"- `{case}`, {knob}: {knee}" + "; ".join(parts) + ".")
    return lines + [""]


def markdown(agg, section, preset):
    study = accuracy_plan.study_name(section)
    knob_text = {
        "safety": "time-step safety factor (x Rayleigh time)",
        "stiffness": "stiffness-based step's safety (x the contacts' estimate)",
        "mass_scaling": "hydrate mass scaling factor",
        "inertial": "inertial number I (sets the strain rate)",
        "damping": "local damping coefficient",
        "skin": "neighbor skin (x smallest radius)",
        "grains": "sample size [grains]",
        "threads": "worker threads",
    }
    lines = [
        "# What accuracy costs in time" + ("" if study == accuracy_plan.DEFAULT_STUDY else f": study `{study}`"),
        "",
        f"Generated by the workflow (`snakemake --cores 2 accuracy_cost`, preset `{preset}`"
        + ("" if study == accuracy_plan.DEFAULT_STUDY else
           f", with the config overlay that declares `study: {study}` (its header gives the full command)")
        + ") from the runs under "
        f"`results/{preset}/{study}/`; never edited by hand. Sample `{section['sample']}`, triaxial to "
        f"{100 * section['end_strain']:g} % axial strain, each run on R = {len(accuracy_plan.realizations(section))} "
        "realizations (the main workflow's packings), one knob at a time around the defaults "
        + ", ".join(f"{k} = {accuracy_plan.fmt(v)}" for k, v in section["defaults"].items()) + "."
        + "".join(f" Case `{c}` overrides " + ", ".join(f"{k} = {accuracy_plan.fmt(v)}" for k, v in spec["defaults"].items()) + "."
                  for c, spec in section["cases"].items() if isinstance(spec, dict) and spec.get("defaults")),
        "",
        "Errors are against each sweep's reference (marked *ref*), paired on each realization, as mean [95 % CI] "
        "over the realizations: relative for peak q, q at 1 % and 5 % and the secant stiffness E at 0.1 %; absolute "
        "for the maximum dilatancy rate and eps_v at the end. Cost, mean over the realizations: measured wall time "
        "of the run on the machine that ran the study, its CPU time (all threads: CPU well below threads x wall "
        "says the run shared the machine), time steps, particle-steps.",
        "",
    ]
    lines += reading_guide(agg, section)
    for case in section["cases"]:
        lines += [f"## Case `{case}` ({accuracy_plan.case_variant(section['cases'][case])})", ""]
        for knob in accuracy_plan.KNOBS:
            g = agg[(agg["case"] == case) & (agg["knob"] == knob)]
            if g.empty:
                continue
            rk, rv = accuracy_plan.reference(section, case, knob)
            ref_text = f"{rk} = {accuracy_plan.fmt(rv)}"
            lines += [f"### {knob_text[knob]} (reference: {ref_text})", ""]
            head = (["value", "peak q [MPa]"] + [f"err {LABEL[m]}" for m in METRICS]
                    + ["verdict", "wall [s]", "CPU [s]", "steps", "particle-steps"])
            lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
            for _, r in g.iterrows():
                mark = " *ref*" if r["reference"] else ""
                cells = [accuracy_plan.fmt(r["value"]) + mark, f"{r['peak_q'] / 1e6:.4g}"]
                cells += [error_text(r, m) for m in METRICS]
                cells += [r["verdict"], f"{r['wall_s']:.3g}", "-" if math.isnan(r["cpu_s"]) else f"{r['cpu_s']:.3g}",
                          f"{r['steps']:.4g}", f"{r['particle_steps']:.3g}"]
                lines.append("| " + " | ".join(cells) + " |")
            lines.append("")
    return "\n".join(lines) + "\n"


def main(section, root, out_csv, out_md, preset):
    pts = point_table(section, root)
    agg = with_errors(pts, section)
    agg.to_csv(out_csv, index=False, float_format="%.8g")
    Path(out_md).write_text(markdown(agg, section, preset))


if "snakemake" in globals():
    sm = snakemake  # noqa: F821
    sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
    # the runs live beside the table (the study's results folder)
    main(sm.params.section, str(Path(sm.output.csv).parent), sm.output.csv, sm.output.md, sm.params.preset)
