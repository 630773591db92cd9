"""The rolling-resistance study: its config expands to the intended runs, the page's numbers
and sentences come out right on synthetic curves, and the workflow plans one job per run
with the rolling resistance declared only where mu_r > 0."""
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
import rolling_plan  # noqa: E402
import rolling_study  # noqa: E402

PAPER = yaml.safe_load((ROOT / "config/paper.yaml").read_text())["rolling_study"]


def test_the_paper_study_runs_every_rate_rolling_friction_and_damping_plus_the_lock():
    runs = rolling_plan.runs(PAPER)
    assert len(runs) == 3 * 2 * (3 + 1) and len(set(runs)) == len(runs)
    settings = [rolling_plan.parse(r) for r in runs]
    assert {s["inertial"] for s in settings} == {2.5e-4, 1e-4, 3e-5}
    assert {s["mu_r"] for s in settings if not s["lock"]} == {0, 0.05, 0.1}
    assert {s["damping"] for s in settings} == {0.2, 0.7}
    assert sum(s["lock"] for s in settings) == 6


def test_run_ids_round_trip():
    for inertial, damping, mu in [(3e-5, 0.2, 0.05), (2.5e-4, 0.7, None), (1e-4, 0.7, 0.0)]:
        s = rolling_plan.parse(rolling_plan.run_id(inertial, damping, mu))
        assert s["inertial"] == inertial and s["damping"] == damping and s["mu_r"] == mu and s["lock"] == (mu is None)


def test_the_schema_rejects_a_bad_value_of_the_study_naming_its_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"rolling_study": dict(PAPER, damping=[0.2, 1.0])}))
    r = subprocess.run(["snakemake", "-n", "--cores", "1", "--configfile", "config/paper.yaml", str(bad), "--config",
                        "preset=plan-test", "--", "rolling_study"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode != 0
    out = r.stdout + r.stderr
    assert "rolling_study" in out and "damping" in out and "1.0" in out, out


def synthetic(tmp, peaks):
    """One series per run and realization: q rises to its peak at 2 % and falls; eps_v
    dilates. peaks: run -> [peak of realization 1, 2, ...]."""
    ea = np.linspace(0, 0.05, 51)
    series, runs, reals = [], [], []
    for run, per_r in peaks.items():
        for r, peak in enumerate(per_r, start=1):
            q = peak * 1e6 * np.minimum(ea / 0.02, 1.0 - 0.5 * np.maximum(ea - 0.02, 0) / 0.03)
            path = tmp / f"{run}_r{r}.csv"
            pd.DataFrame({"eps_a": ea, "eps_v": -0.5 * ea, "q": q}).to_csv(path, index=False)
            series.append(str(path))
            runs.append(run)
            reals.append(r)
    return runs, series, reals


def test_gaps_trends_and_sentences_follow_the_numbers_over_realizations(tmp_path):
    # Three realizations whose skeletons scale every peak by 0.9, 1.0, 1.1.
    # mu_r = 0: the damping gap stays 40 %, peak falls 10 % per 3x slower.
    # mu_r = 0.1: the gap closes (20 % -> 2 %), the peak at damping 0.7 changes by -0.5 %, +0 %, +0.5 %.
    skel = (0.9, 1.0, 1.1)
    base = {"I0.0003_mur0_c0.2": 1.2, "I0.0003_mur0_c0.7": 1.8, "I0.0001_mur0_c0.2": 1.08, "I0.0001_mur0_c0.7": 1.62,
            "I0.0003_mur0.1_c0.2": 1.8, "I0.0003_mur0.1_c0.7": 2.2, "I0.0001_mur0.1_c0.2": 2.15}
    peaks = {run: [k * v for k in skel] for run, v in base.items()}
    peaks["I0.0001_mur0.1_c0.7"] = [k * 2.2 * f for k, f in zip(skel, (0.995, 1.0, 1.005))]
    runs, series, reals = synthetic(tmp_path, peaks)
    df = rolling_study.table(runs, series, [None] * len(runs), reals)
    assert np.allclose(df["peak_q_MPa"], [p for run in peaks for p in peaks[run]])
    groups = dict(rolling_study.groups(df))
    gaps = rolling_study.damping_gaps(groups["mu_r = 0"])
    assert [g[0] for g in gaps] == [3e-4, 1e-4]
    assert np.allclose(gaps[0][1], 0.6 / 1.5) and np.allclose(gaps[1][1], 0.54 / 1.35)  # every realization
    trend = rolling_study.rate_trends(groups["mu_r = 0"], 0.7)
    assert len(trend) == 1 and np.allclose(trend[0][2], -0.1)
    text = "\n".join(rolling_study.findings(df))
    assert "**mu_r = 0**: the damping gap" in text and "cannot be told to narrow or widen" in text
    assert re.search(r"\*\*mu_r = 0.1\*\*: the damping gap .* narrows", text)
    assert "-10.0 % [-10.0, -10.0] per 3x slower" in text and "(it is still moving)" in text
    assert "(no change resolved)" in text  # mu_r = 0.1 at damping 0.7
    assert "still harden" not in text  # every synthetic peak is at 2 %, before the end
    page = rolling_study.page(df, "test", PAPER)
    assert "| 0.0003 | 0.2 | mu_r = 0.1 | 1.8 ± 0.447 |" in page and "R = 3 realizations" in page
    assert f"each run stops {PAPER['stop_after_peak']:g} past its highest q" in page
    assert "stops" not in rolling_study.page(df, "test", {k: v for k, v in PAPER.items() if k != "stop_after_peak"})


def test_a_resumed_run_counts_the_wall_time_of_every_sitting(tmp_path):
    runs, series, _ = synthetic(tmp_path, {"I0.0001_mur0.1_c0.2": [2.0], "I0.0001_mur0_c0.2": [1.5]})
    times = []
    for run, earlier in zip(runs, ["whole run: 2 sittings; earlier sittings 100 s wall, 95 s CPU\n", ""]):
        tsv = tmp_path / f"{run}.time.tsv"
        tsv.write_text("s\th:m:s\tmax_rss\tcpu_time\n42.5\t0:00:42\t50\t40.1\n")
        (tmp_path / f"{run}.log").write_text("triaxial: done\n" + earlier)
        times.append(str(tsv))
    df = rolling_study.table(runs, series, times)
    assert df["wall_s"].tolist() == [142.5, 42.5]  # this sitting's benchmark + the earlier ones from the log


def test_the_workflow_declares_rolling_resistance_only_where_mu_r_is_positive():
    r = subprocess.run(["snakemake", "-n", "-p", "--cores", "2", "--config", "preset=plan-test", "--", "rolling_study"],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    commands = [line for line in r.stdout.splitlines() if "hydem triaxial" in line]
    R = yaml.safe_load((ROOT / "config/paper.yaml").read_text())["realizations"]
    assert len(commands) == len(rolling_plan.runs(PAPER)) * R
    for c in commands:
        run = re.search(r"rolling_study/r[0-9]+/([^ ]+)\.csv", c).group(1)
        s = rolling_plan.parse(run)
        declared = re.search(r"rolling_resistance=\{coefficient: \{sand: ([0-9.]+), hydrate: ([0-9.]+)\}\}", c)
        assert bool(declared) == bool(s["mu_r"]), c
        if declared:
            assert float(declared.group(1)) == float(declared.group(2)) == s["mu_r"]
        assert ("triaxial_hydrate_locked.yaml" in c) == s["lock"]
        assert f"local_damping.coefficient={s['damping']:g}" in c
        assert f"--stop-after-peak {PAPER['stop_after_peak']:g} " in c  # the page reads peak q only


def test_the_studys_runs_are_not_counted_in_the_papers_job_time(tmp_path):
    """tools/main_job_time.py times the paper (`all`): a rolling study or an accuracy study
    run in the same results folder adds nothing to it."""
    res = tmp_path / "results" / "timing-test"
    head = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"
    for folder, wall in (("r1/triaxial/loose_1MPa/clean", 100.0), ("rolling_study/r1/I0.00025_mur0_c0.7", 5000.0),
                         ("accuracy_cost/clean/r1/sf0.3", 7000.0)):
        f = res / "logs" / f"{folder}.time.tsv"
        f.parent.mkdir(parents=True)
        f.write_text(head + f"{wall}\t0:00:00\t1\t1\t1\t1\t0\t0\t99\t{wall}\n")
    r = subprocess.run(["/usr/bin/python3", str(ROOT / "tools/main_job_time.py"), "--preset", "timing-test"],
                       cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert re.search(r"^triaxial\s+1\s", r.stdout, re.M), r.stdout
    assert "rolling_study" not in r.stdout and "accuracy" not in r.stdout, r.stdout
    assert "1 jobs with a benchmark file" in r.stdout, r.stdout
