"""End-to-end smoke run (CI): the smoke preset (R = 2 realizations) from clean twice, at 1
and at 2 threads per job; every figure and the summary exist, summary numbers are finite and
physical, and the result files (CSVs, figures, the summary over realizations) are identical
byte for byte between the two runs (wall times and logs excepted; the states record the
command, --threads included, so their datasets are compared instead)."""
import hashlib
import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[2]
PRESET = "smoke-ci"
RES = ROOT / "results" / PRESET
FIGS = ["fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10", "fig11", "fig12"]


def run_smoke(threads=1):
    shutil.rmtree(RES, ignore_errors=True)
    r = subprocess.run(["snakemake", "--cores", "2", "--configfile", "config/smoke.yaml", "--config", f"preset={PRESET}",
                        f"threads={threads}", "--", "all", "accuracy_cost"],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-4000:]


def state_digest(path):
    """sha256 over every dataset of a state file (names, shapes and bytes), in name order:
    what the state holds, without the attributes that record the command."""
    import h5py

    h = hashlib.sha256()
    with h5py.File(path, "r") as f:
        names = []
        f.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
        for n in sorted(names):
            d = f[n][()]
            h.update(n.encode())
            h.update(repr(getattr(d, "shape", ())).encode())
            h.update(d.tobytes() if hasattr(d, "tobytes") else repr(d).encode())
    return h.hexdigest()


def digests():
    out = {}
    for p in sorted(RES.rglob("*")):
        rel = p.relative_to(RES)
        # Wall times (timing.csv, and the summary.md that shows them; the accuracy-cost
        # timings, table and figures) are not reproducible.
        if not p.is_file() or rel.parts[0] == "logs" or p.name in ("timing.csv", "summary.md"):
            continue
        if p.name.endswith(".timing.csv") or p.name.startswith("accuracy_cost") or p.name == "accuracy-cost.md":
            continue
        if p.suffix == ".h5" and "checkpoint" not in p.name:
            out[str(rel)] = state_digest(p)
        else:
            out[str(rel)] = hashlib.sha256(p.read_bytes()).hexdigest()
    return out


def test_smoke_workflow_end_to_end_and_reproducible():
    run_smoke()
    for fig in FIGS:
        for ext in ("png", "pdf"):
            f = RES / "figures" / f"{fig}.{ext}"
            assert f.is_file() and f.stat().st_size > 1000, f
    s = pd.read_csv(RES / "postprocess/summary.csv")
    assert len(s) >= 10
    for col in ("peak_q", "phi_peak_deg", "stiffness_E01", "porosity_end"):
        assert s[col].map(math.isfinite).all(), col
    assert (s["peak_q"] > 0).all() and (s["peak_q"] < 50e6).all()
    assert ((s["phi_peak_deg"] > 0) & (s["phi_peak_deg"] < 60)).all()
    assert ((s["porosity_end"] > 0.2) & (s["porosity_end"] < 0.6)).all()
    hyd = s[s["variant"] != "clean"]
    assert ((hyd["S_h"] > 0.05) & (hyd["S_h"] < 0.4)).all()
    assert ((hyd["participation"] >= 0) & (hyd["participation"] <= 1)).all()
    assert (RES / "postprocess/paper-vs-ours.md").read_text().count("|") > 20
    t = pd.read_csv(RES / "postprocess/timing.csv")
    # Snakemake samples CPU time, so a sub-second job can show 0.
    assert len(t) == len(s) and (t["wall_s"] > 0).all() and (t["cpu_s"] >= 0).all()
    # Every run reports the deepest overlap it met, below the watchdog's default limit.
    assert ((t["deepest_overlap"] > 0) & (t["deepest_overlap"] <= 0.5)).all(), t
    # The limit the solver applied is the workflow's rule for each sample's stress; at and
    # below 1 MPa the workflow passes nothing (its SOLVER_MAX_OVERLAP copy of the solver's
    # default), so this fails if the two defaults drift apart.
    wd = yaml.safe_load((ROOT / "config/paper.yaml").read_text())["watchdog_overlap"]
    sigma = t["sample"].str.extract(r"_([0-9.]+)MPa")[0].astype(float)
    expected = [float(f"{min(wd['max'], wd['at_1mpa'] * max(1.0, s) ** (2 / 3)):.3g}") for s in sigma]
    assert (t["watchdog_limit"].to_numpy() == expected).all() and (sigma <= 1).any() and (sigma > 1).any(), t
    assert "Sum over the" in (RES / "postprocess/summary.md").read_text()
    ac = pd.read_csv(RES / "accuracy_cost/accuracy_cost.csv")
    assert set(ac["case"]) == {"clean", "hydrate"} and len(ac) >= 8
    assert (ac[ac["reference"]]["err_peak_q"] == 0).all()
    assert ac["wall_s"].gt(0).all() and ac["err_peak_q"].map(math.isfinite).all()
    for name in ("accuracy_cost", "accuracy_cost_stages"):
        assert (RES / "figures" / f"{name}.png").stat().st_size > 1000
    # Every step's job times come from the workflow's benchmark files.
    jt = subprocess.run(["/usr/bin/python3", "tools/main_job_time.py", "--preset", PRESET], cwd=ROOT,
                        capture_output=True, text=True)
    assert jt.returncode == 0, jt.stderr
    steps = {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)\s+[0-9.]+\s+[0-9.]+$", jt.stdout, re.M)}
    assert steps.get("triaxial") == len(s) and steps.get("figures") == len(FIGS), jt.stdout
    assert steps.get("packing", 0) > 0 and steps.get("seeding", 0) > 0 and steps.get("postprocess", 0) > 0, jt.stdout
    assert re.search(r"^elapsed \(union of the jobs' intervals\): [0-9.]+ h$", jt.stdout, re.M), jt.stdout
    per_r = re.findall(r"^realization r(\d+): (\d+) jobs, [0-9.]+ h of job wall", jt.stdout, re.M)
    assert [r for r, _ in per_r] == ["1", "2"] and per_r[0][1] == per_r[1][1], jt.stdout  # the same DAG each
    assert set(s["realization"]) == {1, 2}
    ens = pd.read_csv(RES / "postprocess/ensemble.csv")
    # R = 0 where a metric has no value (participation of clean sand, q at 2 % of a 1.5 % run)
    some = ens[ens["R"] > 0]
    assert (some["R"] == 2).all() and set(some["metric"]) >= {"peak_q", "stiffness_E01", "S_h"}
    assert (some["ci_lo"] <= some["mean"]).all() and (some["mean"] <= some["ci_hi"]).all()
    pvo = (RES / "postprocess/paper-vs-ours.md").read_text()
    assert "R = 2 realizations" in pvo and "trend_noise" not in pvo
    first = digests()
    assert len(first) > 30
    run_smoke(threads=2)
    second = digests()
    assert first.keys() == second.keys()
    differ = [k for k in first if first[k] != second[k]]
    assert not differ, f"not reproducible: {differ}"
    shutil.rmtree(RES, ignore_errors=True)


def test_a_killed_workflow_reruns_only_what_is_missing():
    """SIGTERM in the middle of the fig05 target: finished outputs are kept, the rerun plans
    only the missing jobs, and finishing it leaves the kept outputs untouched."""
    import signal
    import time

    preset = "smoke-kill"
    res = ROOT / "results" / preset
    shutil.rmtree(res, ignore_errors=True)
    cmd = ["snakemake", "--cores", "1", "--configfile", "config/smoke.yaml", "--config", f"preset={preset}", "--", "fig05"]
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    first = res / "r1" / "triaxial" / "loose_1MPa"
    deadline = time.time() + 600
    while time.time() < deadline and len(list(first.glob("*.csv"))) < 1:
        time.sleep(0.2)
    assert list(first.glob("*.csv")), "no triaxial run finished in time"
    proc.send_signal(signal.SIGTERM)
    try:
        proc.wait(timeout=120)
    except subprocess.TimeoutExpired:
        # Snakemake 7.21 has been seen to hang after SIGTERM on a loaded machine (a
        # futex wait with no job left); the harsher kill of the whole process group
        # (power-loss-like) must leave a workflow that reruns just as well.
        print("snakemake did not exit within 120 s of SIGTERM: killing its process group")
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=60)
    assert proc.returncode != 0
    kept = {p: (p.stat().st_mtime_ns, hashlib.sha256(p.read_bytes()).hexdigest())
            for p in res.rglob("*") if p.is_file() and "logs" not in p.parts and ".partial" not in p.name
            and "checkpoint" not in p.name and p.suffix in (".h5", ".csv")}
    assert any("packing" in str(p) for p in kept) and any("triaxial" in str(p) for p in kept)
    subprocess.run(["snakemake", "--unlock", "--cores", "1", "--configfile", "config/smoke.yaml", "--config",
                    f"preset={preset}"], cwd=ROOT, capture_output=True)
    # A job killed after writing its outputs but before Snakemake booked it is incomplete:
    # Snakemake names it, and --rerun-incomplete (as tools/run-main.sh uses) redoes it.
    plain = subprocess.run(cmd[:1] + ["-n"] + cmd[1:], cwd=ROOT, capture_output=True, text=True)
    incomplete = set()
    if plain.returncode != 0:
        assert "IncompleteFilesException" in plain.stdout + plain.stderr, plain.stdout + plain.stderr
        listed = (plain.stdout + plain.stderr).split("Incomplete files:")[1]
        incomplete = {ln.strip() for ln in listed.splitlines() if ln.strip().startswith("results/")}
    kept = {p: v for p, v in kept.items() if str(p.relative_to(ROOT)) not in incomplete}
    rerun = cmd[:1] + ["--rerun-incomplete"] + cmd[1:]
    dry = subprocess.run(rerun[:1] + ["-n"] + rerun[1:], cwd=ROOT, capture_output=True, text=True)
    assert dry.returncode == 0, dry.stdout + dry.stderr
    planned = re.findall(r"^\s+output: (.*)$", dry.stdout, re.M)
    planned_files = {f.strip() for line in planned for f in line.split(",")}
    for p in kept:
        assert str(p.relative_to(ROOT)) not in planned_files, f"{p} would be rebuilt"
    assert incomplete <= planned_files, f"incomplete outputs not planned: {incomplete - planned_files}"
    done = subprocess.run(rerun, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    assert (res / "figures" / "fig05.png").is_file()
    for p, (mtime, digest) in kept.items():
        assert p.stat().st_mtime_ns == mtime and hashlib.sha256(p.read_bytes()).hexdigest() == digest, p
    shutil.rmtree(res, ignore_errors=True)
