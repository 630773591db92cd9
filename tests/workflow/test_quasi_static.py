"""The quasi-static study: its config expands to the intended runs, the fit recovers a known
limit and exponent on synthetic curves, the verdicts and the decision follow the numbers,
the workflow passes each damping law's settings, and the smoke study runs end to end."""
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
import quasi_static  # noqa: E402
import quasi_static_plan  # noqa: E402

PAPER = yaml.safe_load((ROOT / "config/paper.yaml").read_text())["quasi_static"]


def test_the_paper_study_runs_every_law_at_every_rate_and_the_mass_study_beside():
    runs = quasi_static_plan.runs(PAPER)
    assert len(runs) == 3 * 4 + 2 * 2 * 2 and len(set(runs)) == len(runs)
    settings = [quasi_static_plan.parse(r) for r in runs]
    assert {s["law"] for s in settings} == {"local0.7", "local0.2", "translation0.7", "dashpot0.2"}
    assert {s["mass"] for s in settings} == {1, 10, 100}
    light = [s for s in settings if s["mass"] != 10]
    assert {s["law"] for s in light} == {"local0.7", "local0.2"} and {s["inertial"] for s in light} == {1e-4, 3e-5}


def test_run_ids_round_trip_and_laws_become_settings():
    for inertial, law, mass in [(3e-5, "dashpot0.2", 10), (2.5e-4, "local0.7", 1), (1e-4, "translation0.7", 100)]:
        assert quasi_static_plan.parse(quasi_static_plan.run_id(inertial, law, mass)) == {
            "inertial": inertial, "law": law, "mass": mass}
    assert quasi_static_plan.law_sets({"local_damping": 0, "dashpot": 0.2}) == [
        "effects.local_damping.coefficient=0", "'effects.contact_damping={damping_ratio: 0.2}'"]
    assert quasi_static_plan.law_sets({"local_damping": 0.7, "acts_on": "translation"}) == [
        "effects.local_damping.coefficient=0.7", "effects.local_damping.acts_on=translation"]


def test_a_mass_study_law_must_be_a_law_of_the_study():
    bad = dict(PAPER, mass_study={"mass_scaling": [1], "laws": ["local0.9"], "inertial": [1e-4]})
    try:
        quasi_static_plan.runs(bad)
    except ValueError as e:
        assert "local0.9" in str(e) and "quasi_static.mass_study.laws" in str(e)
    else:
        raise AssertionError("accepted a law the study does not have")


def test_the_schema_rejects_a_bad_law_naming_its_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"quasi_static": dict(PAPER, laws={"dashpot1.5": {"dashpot": 1.5}})}))
    r = subprocess.run(["snakemake", "-n", "--cores", "1", "--configfile", "config/paper.yaml", str(bad), "--config",
                        "preset=plan-test", "--", "quasi_static"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode != 0
    out = r.stdout + r.stderr
    assert "quasi_static" in out and "dashpot" in out and "1.5" in out, out


SECTION = {"sample": "loose_1MPa", "variant": "k0.2_d0.63", "end_strain": 0.05, "tolerance": 0.02,
           "inertial": [2.5e-4, 1e-4, 3e-5], "mass_scaling": 10,
           "laws": {"local0.7": {"local_damping": 0.7}, "dashpot0.2": {"local_damping": 0, "dashpot": 0.2}}}


def synthetic(tmp, q0, a, b, offsets):
    """Per run and realization a series whose peak q is (q0[law] + a[law] I^b) (1 +
    offsets[r]) MPa at 2 % strain, with ledger columns: W grows as q, friction takes 0.4 W
    and the local damping 0.05 W, a fifth of it on the hydrates' spin (dashpot laws: the
    dashpots take it instead)."""
    runs, series, times, rs = [], [], [], []
    ea = np.linspace(0, 0.04, 41)
    for run in quasi_static_plan.runs(SECTION):
        s = quasi_static_plan.parse(run)
        for r, off in enumerate(offsets, start=1):
            peak = (q0[s["law"]] + a[s["law"]] * s["inertial"] ** b) * (1 + off) * 1e6
            q = peak * np.where(ea <= 0.02, ea / 0.02, 1 - 5 * (ea - 0.02))
            W = np.cumsum(q) * 1e-12
            dashpots = s["law"].startswith("dashpot")
            df = pd.DataFrame({"eps_a": ea, "eps_v": -0.5 * ea, "q": q, "boundary_work": W,
                               "friction_dissipation": 0.4 * W, "damping_dissipation": 0.0 if dashpots else 0.05 * W})
            for part in quasi_static.PARTS:
                df[f"damping_{part}"] = 0.0 if dashpots else (0.01 * W if part == "hydrate_spin" else 0.04 / 3 * W)
                df[f"kinetic_{part}"] = 1e-9 * s["inertial"] / 1e-4
            if dashpots:
                df["viscous_dissipation"] = 0.05 * W
            path = tmp / f"r{r}_{run}.csv"
            df.to_csv(path, index=False)
            runs.append(run), series.append(path), times.append(None), rs.append(r)
    return quasi_static.table(runs, series, times, rs)


def test_the_fit_recovers_the_limit_and_the_exponent_of_synthetic_curves(tmp_path):
    q0, a = {"local0.7": 2.0, "dashpot0.2": 2.0}, {"local0.7": 80.0, "dashpot0.2": 40.0}
    df = synthetic(tmp_path, q0, a, 0.5, [0.0, 0.0, 0.0])
    b = quasi_static.common_exponent(df)
    assert b == 0.5
    fitted = quasi_static.fits(df, b)
    for (law, mass), f in fitted.items():
        assert mass == 10 and np.allclose(f["q0"], q0[law], rtol=1e-9) and np.allclose(f["a"], a[law], rtol=1e-9)
    assert np.allclose(quasi_static.limit(fitted), 2.0)
    # |a| I^b <= 2 % of q0 below I = (0.02 q0 / a)^(1/b)
    itol = quasi_static.within_rate(fitted[("local0.7", 10)], b, 0.02)
    assert np.allclose(itol, (0.02 * 2.0 / 80.0) ** 2)


def test_verdicts_and_the_decision_follow_the_numbers(tmp_path):
    # The dashpot law converges faster: at I = 3e-5 its peak is 2 + 40 sqrt(3e-5) = 2.219 (+11 %),
    # the local law's +22 %: no run is within 2 %, so the page says so.
    q0, a = {"local0.7": 2.0, "dashpot0.2": 2.0}, {"local0.7": 80.0, "dashpot0.2": 40.0}
    text = quasi_static.page(synthetic(tmp_path, q0, a, 0.5, [-0.01, 0.0, 0.012]), "test", SECTION)
    assert "b = 0.5" in text
    assert "No setting of this study is within 2 % of q0* with confidence at R = 3" in text
    assert "| 3e-05 | dashpot0.2 | x10 |" in text and "outside" in text
    # A law that is flat in I: every run is within, and the cheapest is named.
    flat = synthetic(tmp_path, {"local0.7": 2.0, "dashpot0.2": 2.0}, {"local0.7": 0.1, "dashpot0.2": 0.1}, 0.5,
                     [-0.01, 0.0, 0.012])
    flat["wall_s"] = flat["inertial"].map({2.5e-4: 10.0, 1e-4: 25.0, 3e-5: 80.0}) * np.where(
        flat["law"] == "dashpot0.2", 1.5, 1.0)
    text = quasi_static.page(flat, "test", SECTION)
    assert "The cheapest setting within 2 % of q0* with confidence: I = 0.00025, local0.7" in text


def test_the_energy_shares_come_from_the_ledger_at_the_peak(tmp_path):
    df = synthetic(tmp_path, {"local0.7": 2.0, "dashpot0.2": 2.0}, {"local0.7": 80.0, "dashpot0.2": 40.0}, 0.5, [0.0, 0.01])
    local = df[df["law"] == "local0.7"]
    assert np.allclose(local["share_friction"], 0.4) and np.allclose(local["share_damping"], 0.05)
    assert np.allclose(local["share_damping_hydrate_spin"], 0.01) and (local["share_dashpots"] == 0).all()
    dash = df[df["law"] == "dashpot0.2"]
    assert np.allclose(dash["share_dashpots"], 0.05) and (dash["share_damping"] == 0).all()
    text = quasi_static.page(df, "test", SECTION)
    assert "dashpots –" in text  # a law without dashpots shows no share, not a zero with a CI


def test_the_workflow_passes_each_laws_settings_and_the_ledger():
    r = subprocess.run(["snakemake", "-n", "-p", "--cores", "2", "--config", "preset=plan-test", "--", "quasi_static"],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-3000:]
    commands = [line for line in r.stdout.splitlines() if "hydem triaxial" in line and "quasi_static/" in line]
    assert len(commands) == len(quasi_static_plan.runs(PAPER)) * PAPER["realizations"]
    for c in commands:
        assert "--set effects.energy_ledger={}" in c and "--set timestep.method=stiffness" in c
        run = c.split("--series ")[1].split()[0].rsplit("/", 1)[1][:-4]
        s = quasi_static_plan.parse(run)
        law = PAPER["laws"][s["law"]]
        assert f"effects.local_damping.coefficient={law['local_damping']:g}" in c
        assert ("contact_damping" in c) == ("dashpot" in law)
        assert ("acts_on=translation" in c) == (law.get("acts_on") == "translation")
        assert (f"mass_scaling={{hydrate: {s['mass']:g}}}" in c) == (s["mass"] != 1)


def test_the_smoke_study_runs_end_to_end():
    preset = "qs-test"
    res = ROOT / "results" / preset
    shutil.rmtree(res, ignore_errors=True)
    try:
        r = subprocess.run(["snakemake", "--cores", "2", "--configfile", "config/smoke.yaml", "--config",
                            f"preset={preset}", "--", "quasi_static"], cwd=ROOT, capture_output=True, text=True)
        assert r.returncode == 0, r.stderr[-3000:]
        df = pd.read_csv(res / "quasi_static" / "quasi_static.csv")
        smoke = yaml.safe_load((ROOT / "config/smoke.yaml").read_text())["quasi_static"]
        assert len(df) == len(quasi_static_plan.runs({**PAPER, **smoke})) * smoke["realizations"]
        assert (df["W_J"] > 0).all() and (df["share_friction"] > 0).all()
        dash = df["law"] == "dashpot0.2"
        assert (df.loc[dash, "share_dashpots"] > 0).all() and (df.loc[dash, "share_damping"] == 0).all()
        assert (df.loc[~dash, "share_damping"] > 0).all() and (df.loc[~dash, "share_dashpots"] == 0).all()
        page = (res / "quasi_static" / "quasi-static.md").read_text()
        assert "## The decision" in page and "## Where the energy goes" in page
        assert (res / "figures" / "quasi_static.png").stat().st_size > 10000
    finally:
        shutil.rmtree(res, ignore_errors=True)
        shutil.rmtree(ROOT / "logs" / preset, ignore_errors=True)
