"""Accuracy-cost table: every study point with its metrics, its error against the sweep's
reference and its cost (Snakemake script; the functions are tested by tests/workflow).

Metrics (curve_metrics): peak q, q at 1 % and 5 % axial strain, the secant stiffness
q/eps_a at 0.1 %, the maximum dilatancy rate -d eps_v/d eps_a and eps_v at the end.
Errors: relative |m - m_ref| / |m_ref| for the stresses and the stiffness; absolute
|m - m_ref| for the two strain measures (they cross zero). Sample size: the metrics are
averaged over seeds, the error is that of the mean, and the scatter is the standard
deviation across seeds (relative for stresses, absolute for strains).
"""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, snakemake.scriptdir if "snakemake" in globals() else str(Path(__file__).parent))  # noqa: F821
import accuracy_plan  # noqa: E402
import triaxial_metrics  # noqa: E402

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
    if metric in RELATIVE:
        return abs(value - ref) / abs(ref) if ref != 0 else float("nan")
    return abs(value - ref)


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
    """One row per study point: settings, metrics, cost."""
    rows = []
    for p in accuracy_plan.points(section):
        base = Path(root) / p.case / p.run
        m = curve_metrics(pd.read_csv(f"{base}.csv"))
        stages, info = read_timing(f"{base}.timing.csv")
        rows.append({"case": p.case, "knob": p.knob, "value": p.value, "seed": p.seed, "run": p.run, **m,
                     "wall_s": stages["total"], "cpu_s": info.get("cpu_seconds", float("nan")),
                     "steps": info["steps"], "particle_steps": info["particle_steps"]})
    return pd.DataFrame(rows)


def with_errors(points, section):
    """Aggregates seeds (sample-size sweep) and adds err_<metric> and scatter_<metric>."""
    out = []
    for (case, knob, value), g in points.groupby(["case", "knob", "value"], sort=False):
        row = {"case": case, "knob": knob, "value": value, "runs": len(g), "run": ";".join(g["run"])}
        for m in METRICS:
            row[m] = float(g[m].mean())
            if len(g) > 1:
                sd = float(g[m].std(ddof=1))
                row[f"scatter_{m}"] = sd / abs(row[m]) if m in RELATIVE and row[m] != 0 else sd
            else:
                row[f"scatter_{m}"] = float("nan")
        row["wall_s"] = float(g["wall_s"].mean())
        row["cpu_s"] = float(g["cpu_s"].mean())
        row["steps"] = float(g["steps"].mean())
        row["particle_steps"] = float(g["particle_steps"].mean())
        out.append(row)
    agg = pd.DataFrame(out)
    errs = {m: [] for m in METRICS}
    is_ref = []
    for _, r in agg.iterrows():
        rk, rv = accuracy_plan.reference(section, r["case"], r["knob"])
        ref = agg[(agg["case"] == r["case"]) & (agg["knob"] == rk) & np.isclose(agg["value"], rv)]
        is_ref.append(rk == r["knob"] and math.isclose(r["value"], rv))
        for m in METRICS:
            errs[m].append(error(m, r[m], float(ref[m].iloc[0])) if len(ref) else float("nan"))
    for m in METRICS:
        agg[f"err_{m}"] = errs[m]
    agg["reference"] = is_ref
    return agg


def reading_guide(agg, section):
    """Per case and knob: free (every error below tolerance), or the knee: the cheapest
    value within tolerance, and what it costs against the reference."""
    tol = section.get("tolerance", {"relative": 0.02, "absolute": 0.002})
    lines = [f"## Reading guide (tolerance: {tol['relative']:.0%} relative, {tol['absolute']:g} absolute)", "",
             "The neighbor skin changes nothing in the physics, only the steps at which the list is rebuilt (and "
             "positions are wrapped), i.e. perturbations at the rounding level; a granular sample amplifies them. "
             "The largest error of the skin sweep is therefore the *noise floor* of a case: differences below it "
             "are sample-level chaos, not accuracy. Where a case has a skin sweep, a value counts as within "
             "tolerance when every error is below max(tolerance, noise floor).", ""]
    for case in section["cases"]:
        skin = agg[(agg["case"] == case) & (agg["knob"] == "skin")]
        floor = {m: float(skin[f"err_{m}"].max()) if len(skin) else 0.0 for m in METRICS}
        if len(skin):
            lines.append(f"- `{case}` noise floor (skin sweep): " + ", ".join(
                f"{LABEL[m]} {floor[m]:.1%}" if m in RELATIVE else f"{LABEL[m]} {floor[m]:.2g}" for m in METRICS) + ".")
        else:
            lines.append(f"- `{case}`: no skin sweep, so no noise floor; tolerance only.")
        for knob in accuracy_plan.KNOBS:
            g = agg[(agg["case"] == case) & (agg["knob"] == knob)]
            if g.empty:
                continue
            ok = np.ones(len(g), dtype=bool)
            worst = np.zeros(len(g))
            for m in METRICS:
                e = g[f"err_{m}"].to_numpy()
                t = tol["relative"] if m in RELATIVE else tol["absolute"]
                if knob != "skin":
                    t = max(t, floor[m])
                ok &= ~(e > t)
                worst = np.maximum(worst, np.nan_to_num(e / t))
            rk, rv = accuracy_plan.reference(section, case, knob)
            ref = agg[(agg["case"] == case) & (agg["knob"] == rk) & np.isclose(agg["value"], rv)]
            ref_wall = float(ref["wall_s"].iloc[0]) if len(ref) else float("nan")
            ref_text = f"{rk} = {accuracy_plan.fmt(rv)}"
            identical = all((g[f"err_{m}"].fillna(0) == 0).all() for m in METRICS)
            if knob == "skin":
                text = ("defines the noise floor (above); same steps for every value, wall time "
                        + ", ".join(f"{accuracy_plan.fmt(v)}: {w:.3g} s" for v, w in zip(g["value"], g["wall_s"])))
            elif identical:
                text = (f"free: results bit-identical across {', '.join(accuracy_plan.fmt(v) for v in g['value'])}; "
                        f"wall time {g['wall_s'].min():.3g}-{g['wall_s'].max():.3g} s")
            elif ok.all():
                text = (f"free within tolerance over the range tried (worst {worst.max():.2f} x tolerance); "
                        f"wall time {g['wall_s'].min():.3g}-{g['wall_s'].max():.3g} s")
            elif not ok.any():
                text = (f"no value within tolerance of the reference ({ref_text}, {ref_wall:.3g} s); closest: "
                        + ", ".join(f"{accuracy_plan.fmt(v)} ({w:.3g} s, {x:.1f} x tolerance)"
                                    for v, w, x in zip(g["value"], g["wall_s"], worst)))
            else:
                cheap = g[ok].sort_values("wall_s").iloc[0]
                outside = ", ".join(f"{accuracy_plan.fmt(v)} ({w:.3g} s, {x:.1f} x tolerance)"
                                    for v, w, x in zip(g[~ok]["value"], g[~ok]["wall_s"], worst[~ok]))
                if cheap["reference"]:
                    text = f"expensive: only the reference ({ref_wall:.3g} s) is within tolerance; outside: {outside}"
                else:
                    text = (f"knee at {knob} = {accuracy_plan.fmt(cheap['value'])}, the cheapest value within "
                            f"tolerance: {cheap['wall_s']:.3g} s against {ref_wall:.3g} s for the reference; "
                            f"outside: {outside}")
            lines.append(f"- `{case}`, {knob}: {text}.")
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
        "grains": "sample size [grains], mean over seeds",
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
        f"{100 * section['end_strain']:g} % axial strain, one knob at a time around the defaults "
        + ", ".join(f"{k} = {accuracy_plan.fmt(v)}" for k, v in section["defaults"].items()) + "."
        + "".join(f" Case `{c}` overrides " + ", ".join(f"{k} = {accuracy_plan.fmt(v)}" for k, v in spec["defaults"].items()) + "."
                  for c, spec in section["cases"].items() if isinstance(spec, dict) and spec.get("defaults")),
        "",
        "Errors are against each sweep's reference (marked *ref*): relative for peak q, q at 1 % and 5 % and the "
        "secant stiffness E at 0.1 %; absolute for the maximum dilatancy rate and eps_v at the end. An error of "
        "exactly 0 means the result is bit-identical to the reference. Cost: measured wall time of the run on the "
        "machine that ran the study, its CPU time (all threads; recorded since 2026-12-16, \"-\" before: CPU well below "
        "threads x wall says the run shared the machine), time steps, particle-steps.",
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
            head = ["value", "peak q [MPa]"] + [f"err {LABEL[m]}" for m in METRICS] + ["wall [s]", "CPU [s]", "steps", "particle-steps"]
            if knob == "grains":
                head.insert(2, "scatter peak q")
            lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
            for _, r in g.iterrows():
                mark = " *ref*" if r["reference"] else ""
                cells = [accuracy_plan.fmt(r["value"]) + mark, f"{r['peak_q'] / 1e6:.4g}"]
                if knob == "grains":
                    cells.append(f"{r['scatter_peak_q']:.2%}" if not math.isnan(r["scatter_peak_q"]) else "-")
                for m in METRICS:
                    e = r[f"err_{m}"]
                    cells.append("-" if math.isnan(e) else ("0 (identical)" if e == 0 else
                                 (f"{e:.2%}" if m in RELATIVE else f"{e:.2g}")))
                cells += [f"{r['wall_s']:.3g}", "-" if math.isnan(r["cpu_s"]) else f"{r['cpu_s']:.3g}",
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
