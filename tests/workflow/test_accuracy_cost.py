"""The accuracy-cost study: the sweep config expands to the intended runs, the metrics and
errors come out right on synthetic curves, and the workflow plans one job per run."""
import copy
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
import accuracy_cost  # noqa: E402
import accuracy_plan  # noqa: E402



def merged(base, over):
    """Snakemake's merge of --configfile over the Snakefile's configfile (recursive)."""
    out = copy.deepcopy(base)
    for k, v in over.items():
        out[k] = merged(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


PAPER_ALL = yaml.safe_load((ROOT / "config/paper.yaml").read_text())
PAPER = PAPER_ALL["accuracy_cost"]
SMOKE = merged(PAPER_ALL, yaml.safe_load((ROOT / "config/smoke.yaml").read_text()))["accuracy_cost"]


def dry_run(*configfiles):
    """Snakemake's plan of the accuracy_cost target for these config files (preset plan-test)."""
    r = subprocess.run(["snakemake", "-n", "--cores", "2", "--configfile", *configfiles, "--config", "preset=plan-test",
                        "--", "accuracy_cost"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    return r.stdout


def test_paper_sweeps_expand_one_knob_at_a_time_with_shared_defaults():
    pts = accuracy_plan.points(PAPER)
    runs = accuracy_plan.runs(PAPER)
    sw = PAPER["sweeps"]
    per_case = {
        "clean": sum(len(v) for k, v in sw.items() if k != "mass_scaling"),
        "hydrate": sum(len(v) for v in sw.values()),
    }
    for case, n in per_case.items():
        assert sum(p.case == case for p in pts) == n
    # mass scaling only where there are hydrates
    assert not [p for p in pts if p.case == "clean" and p.knob == "mass_scaling"]
    # every sweep contains the defaults: they run once per case
    for case in PAPER["cases"]:
        ids = [r for c, r in runs if c == case]
        assert ids.count("default") == 1 and len(ids) == len(set(ids))
        knobs_with_default = {p.knob for p in pts if p.case == case and p.run == "default"}
        swept = {k for k in accuracy_plan.KNOBS if sw.get(k)}
        assert knobs_with_default == {k for k in swept if k != "mass_scaling" or case != "clean"}
    # the defaults appear in every non-empty sweep of a case (one knob fewer for clean sand)
    n = sum(1 for k in accuracy_plan.KNOBS if sw.get(k))
    assert len(runs) == len(pts) - (n - 1 - 1) - (n - 1)


def test_run_ids_round_trip_to_the_settings():
    d = PAPER["defaults"]
    for p in accuracy_plan.points(PAPER):
        s = accuracy_plan.parse_run_id(p.run, d)
        assert accuracy_plan.run_id(s, d) == p.run
        assert math.isclose(float(s[p.knob]), p.value)
        others = [k for k in accuracy_plan.KNOBS if k != p.knob]
        assert all(float(s[k]) == float(d[k]) for k in others)
    with pytest.raises(ValueError, match="unknown setting"):
        accuracy_plan.parse_run_id("xyz0.1", d)


def test_a_case_with_its_own_defaults_names_runs_against_them():
    measured = merged(PAPER_ALL, yaml.safe_load((ROOT / "config/accuracy-measured.yaml").read_text()))["accuracy_cost"]
    assert accuracy_plan.validate(measured) == []
    runs = accuracy_plan.runs(measured)
    # true hydrate mass is a setting of the case, so its default run is "default" there and
    # "ms1" in the case around the preset's mass scaling x10
    assert ("hydrate_true_mass", "default") in runs and ("hydrate", "ms1") in runs
    d = accuracy_plan.case_defaults(measured, "hydrate_true_mass")
    assert d["mass_scaling"] == 1 and accuracy_plan.parse_run_id("I0.0001", d)["mass_scaling"] == 1
    assert accuracy_plan.case_defaults(measured, "hydrate")["mass_scaling"] == measured["defaults"]["mass_scaling"]
    bad = copy.deepcopy(measured)
    bad["cases"]["hydrate_true_mass"]["defaults"]["dt"] = 1
    assert any("accuracy_cost.cases.hydrate_true_mass.defaults.dt" in e for e in accuracy_plan.validate(bad))


def test_validation_names_the_key_of_a_bad_reference_or_knob():
    bad = copy.deepcopy(PAPER)
    bad["reference"]["safety"] = 0.01
    assert any("accuracy_cost.reference.safety" in e for e in accuracy_plan.validate(bad))
    bad = copy.deepcopy(PAPER)
    bad["sweeps"]["dt"] = [1]
    assert any("accuracy_cost.sweeps.dt" in e for e in accuracy_plan.validate(bad))
    assert accuracy_plan.validate(PAPER) == [] and accuracy_plan.validate(SMOKE) == []


def synthetic_curve(scale=1.0, dil=0.3):
    """q rises linearly with E = 100 MPa to 1 MPa at 1 %, then stays; eps_v compacts to
    0.1 % at 1 % and then dilates at rate `dil`."""
    ea = np.linspace(0.0, 0.06, 61)
    q = scale * np.where(ea < 0.01, 1e8 * ea, 1e6)
    ev = np.where(ea < 0.01, 0.1 * ea, 0.001 - dil * (ea - 0.01))
    return pd.DataFrame({"eps_a": ea, "eps_v": ev, "q": q})


def test_metrics_of_a_synthetic_curve_are_the_known_values():
    m = accuracy_cost.curve_metrics(synthetic_curve())
    assert m["peak_q"] == pytest.approx(1e6)
    assert m["q_1pct"] == pytest.approx(1e6)
    assert m["q_5pct"] == pytest.approx(1e6)
    assert m["E01"] == pytest.approx(1e8)
    assert m["max_dilatancy"] == pytest.approx(0.3)
    assert m["eps_v_end"] == pytest.approx(0.001 - 0.3 * 0.05)
    short = accuracy_cost.curve_metrics(synthetic_curve().iloc[:30])  # to 2.9 %
    assert math.isnan(short["q_5pct"]) and not math.isnan(short["q_1pct"])


def point_rows(knob, value, curves, wall):
    """point_table rows of one point: one per realization, from (scale, dil) curves."""
    return [{"case": "c", "knob": knob, "value": value, "realization": r + 1, "run": f"{knob}{value}",
             **accuracy_cost.curve_metrics(synthetic_curve(scale, dil)), "wall_s": wall, "cpu_s": 2 * wall, "steps": 1,
             "particle_steps": 1} for r, (scale, dil) in enumerate(curves)]


def test_errors_are_paired_over_realizations_relative_for_stresses_absolute_for_strains():
    sec = {"cases": {"c": {"variant": "clean"}}, "reference": {"safety": 0.1},
           "tolerance": {"relative": 0.02, "absolute": 0.002}}
    # three realizations whose skeletons differ by +-10 %; the coarse step adds +5 % to q
    # and +0.02 to the dilatancy rate on every one of them
    skel = [0.9, 1.0, 1.1]
    rows = (point_rows("safety", 0.1, [(k, 0.3) for k in skel], 10.0)
            + point_rows("safety", 0.3, [(1.05 * k, 0.32) for k in skel], 3.0)
            + point_rows("safety", 0.2, [(1.001 * k, 0.3) for k in skel], 5.0)
            + point_rows("safety", 0.25, [(k * f, 0.3) for k, f in zip(skel, (0.97, 1.01, 1.05))], 4.0))
    agg = accuracy_cost.with_errors(pd.DataFrame(rows), sec).set_index("value")
    ref, fast, near, noisy = agg.loc[0.1], agg.loc[0.3], agg.loc[0.2], agg.loc[0.25]
    assert ref["reference"] and ref["err_peak_q"] == 0 and ref["verdict"] == "reference"
    assert fast["R"] == 3 and fast["err_peak_q"] == pytest.approx(0.05) and fast["err_E01"] == pytest.approx(0.05)
    assert fast["err_peak_q_lo"] == pytest.approx(0.05) and fast["err_peak_q_hi"] == pytest.approx(0.05)
    assert fast["err_max_dilatancy"] == pytest.approx(0.02)
    assert fast["err_eps_v_end"] == pytest.approx(-0.02 * 0.05)
    assert fast["verdict"] == "outside"
    assert near["err_peak_q"] == pytest.approx(0.001) and near["verdict"] == "within"
    # the paired errors scatter over -3 % .. +5 %: their CI straddles the tolerance
    assert noisy["err_peak_q_lo"] < -0.02 < 0.02 < noisy["err_peak_q_hi"] and noisy["verdict"] == "cannot tell"
    assert fast["wall_s"] == 3.0 and fast["peak_q"] == pytest.approx(1.05e6)
    guide = "\n".join(accuracy_cost.reading_guide(agg.reset_index(), sec))
    assert "knee at safety = 0.2: 5 s against 10 s" in guide and "outside: 0.3 (3 s)" in guide
    assert "cannot tell: 0.25 (4 s)" in guide


def test_one_realization_tells_nothing():
    sec = {"cases": {"c": {"variant": "clean"}}, "reference": {"safety": 0.1}}
    rows = point_rows("safety", 0.1, [(1.0, 0.3)], 10.0) + point_rows("safety", 0.3, [(1.5, 0.3)], 3.0)
    agg = accuracy_cost.with_errors(pd.DataFrame(rows), sec).set_index("value")
    assert agg.loc[0.3, "err_peak_q"] == pytest.approx(0.5) and agg.loc[0.3, "verdict"] == "cannot tell"


def test_the_workflow_plans_one_job_per_study_run():
    for cfg, sec in (("config/paper.yaml", PAPER), ("config/smoke.yaml", SMOKE)):
        out = dry_run(cfg)
        m = re.search(r"^accuracy_run\s+(\d+)", out, re.M)
        R = yaml.safe_load((ROOT / cfg).read_text())["realizations"]
        assert m and int(m.group(1)) == len(accuracy_plan.runs(sec)) * R, out


RATE = merged(PAPER_ALL, yaml.safe_load((ROOT / "config/accuracy-rate.yaml").read_text()))["accuracy_cost"]


def test_a_named_one_case_study_runs_only_its_case_and_has_its_own_folder():
    # The overlay cannot delete paper.yaml's clean case; run_cases keeps it out.
    assert set(RATE["cases"]) == {"clean", "hydrate"}
    assert accuracy_plan.validate(RATE) == []
    sel = accuracy_plan.selected(RATE)
    assert list(sel["cases"]) == ["hydrate"]
    runs = accuracy_plan.runs(sel)
    assert sorted(r for _, r in runs) == sorted(["I1e-05", "I0.0001", "default", "damp0.1", "damp0.3", "damp0.5",
                                                 "damp0.9"])
    assert accuracy_plan.reference(sel, "hydrate", "damping") == ("inertial", 1e-5)
    assert accuracy_plan.reference(sel, "hydrate", "inertial") == ("inertial", 1e-5)
    assert accuracy_plan.study_name(sel) == "accuracy_rate" and accuracy_plan.study_name(PAPER) == "accuracy_cost"
    bad = dict(RATE, run_cases=["hydrat"])
    assert any("accuracy_cost.run_cases" in e and "hydrat" in e for e in accuracy_plan.validate(bad))
    out = dry_run("config/paper.yaml", "config/accuracy-rate.yaml")
    m = re.search(r"^accuracy_run\s+(\d+)", out, re.M)
    assert m and int(m.group(1)) == 7 * PAPER_ALL["realizations"], out
    assert "results/plan-test/accuracy_rate/hydrate/r1/I1e-05.csv" in out
    assert f"results/plan-test/accuracy_rate/hydrate/r{PAPER_ALL['realizations']}/I1e-05.csv" in out
    assert "results/plan-test/accuracy_cost/" not in out


SAFETY = merged(PAPER_ALL, yaml.safe_load((ROOT / "config/accuracy-safety.yaml").read_text()))["accuracy_cost"]


def test_the_hydrate_safety_study_sweeps_the_step_and_the_threads_against_their_references():
    assert accuracy_plan.validate(SAFETY) == []
    sel = accuracy_plan.selected(SAFETY)
    assert list(sel["cases"]) == ["hydrate"]
    runs = sorted(r for _, r in accuracy_plan.runs(sel))
    # safety 0.3 and threads 2 are the defaults: one run serves both sweeps
    assert runs == sorted(["sf0.05", "sf0.1", "sf0.2", "default", "sf0.4", "sf0.5", "t1", "skin0.2", "skin1"])
    assert accuracy_plan.reference(sel, "hydrate", "safety") == ("safety", 0.05)
    assert accuracy_plan.reference(sel, "hydrate", "threads") == ("threads", 1)
    assert accuracy_plan.study_name(sel) == "accuracy_safety"


SIZE = merged(PAPER_ALL, yaml.safe_load((ROOT / "config/accuracy-size.yaml").read_text()))["accuracy_cost"]


def test_the_hydrate_size_study_runs_every_size_and_seed_of_the_hydrate_case_only():
    assert accuracy_plan.validate(SIZE) == []
    sel = accuracy_plan.selected(SIZE)
    assert list(sel["cases"]) == ["hydrate"]
    runs = accuracy_plan.runs(sel)
    assert len(runs) == 4  # every size, default included, each on every realization
    assert accuracy_plan.study_name(sel) == "accuracy_size"
    out = dry_run("config/paper.yaml", "config/accuracy-size.yaml")
    m = re.search(r"^seed\s+(\d+)", out, re.M)
    assert m and int(m.group(1)) == len(runs) * PAPER_ALL["realizations"], out  # one seeding per size and realization


def test_the_first_size_pass_drops_only_the_largest_samples():
    first = merged(merged(PAPER_ALL, yaml.safe_load((ROOT / "config/accuracy-size.yaml").read_text())),
                   yaml.safe_load((ROOT / "config/accuracy-size-to2600.yaml").read_text()))["accuracy_cost"]
    assert accuracy_plan.validate(first) == []
    runs = accuracy_plan.runs(accuracy_plan.selected(first))
    assert len(runs) == 3 and not [r for _, r in runs if r.startswith("n5200")]
    assert first["reference"]["grains"] == 2600 and first["reference"]["safety"] == PAPER["reference"]["safety"]
    assert accuracy_plan.study_name(accuracy_plan.selected(first)) == "accuracy_size"


TIMESTEP = merged(PAPER_ALL, yaml.safe_load((ROOT / "config/accuracy-timestep.yaml").read_text()))["accuracy_cost"]


def test_the_time_step_study_sweeps_the_stiffness_rule_against_the_smallest_rayleigh_step():
    assert accuracy_plan.validate(TIMESTEP) == []
    sel = accuracy_plan.selected(TIMESTEP)
    assert set(sel["cases"]) == {"clean", "hydrate"}
    runs = {c: sorted(r for cc, r in accuracy_plan.runs(sel) if cc == c) for c in sel["cases"]}
    assert [r for r in runs["hydrate"] if r.startswith("st")] == ["st0.7", "st1", "st1.4"]
    assert "sf0.05" in runs["clean"] and "sf0.05" in runs["hydrate"] and "default" in runs["hydrate"]
    assert accuracy_plan.reference(sel, "hydrate", "stiffness") == ("safety", 0.05)
    s = accuracy_plan.parse_run_id("st1", accuracy_plan.case_defaults(sel, "hydrate"))
    assert s["stiffness"] == 1.0 and s["safety"] == 0.3
    r = subprocess.run(["snakemake", "-n", "-p", "--cores", "2", "--configfile", "config/paper.yaml",
                        "config/accuracy-timestep.yaml", "--config", "preset=plan-test", "--", "accuracy_cost"],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "--set timestep.method=stiffness --set timestep.safety=1.0 " in r.stdout
    # three safeties, two cases, each on every realization
    assert r.stdout.count("timestep.method=stiffness") == 6 * PAPER_ALL["realizations"]
