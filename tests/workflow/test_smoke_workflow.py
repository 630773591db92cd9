"""End-to-end smoke run (CI): the smoke preset from clean twice; every figure and the
summary exist, summary numbers are finite and physical, and result files (states, CSVs,
figures) are identical byte for byte between the two runs (wall times and logs excepted)."""
import hashlib
import math
import shutil
import subprocess
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[2]
PRESET = "smoke-ci"
RES = ROOT / "results" / PRESET
FIGS = ["fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10", "fig11", "fig12"]


def run_smoke():
    shutil.rmtree(RES, ignore_errors=True)
    r = subprocess.run(["snakemake", "--cores", "2", "--configfile", "config/smoke.yaml", "--config", f"preset={PRESET}",
                        "--", "all", "accuracy_cost"],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-4000:]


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
    ac = pd.read_csv(RES / "accuracy_cost/accuracy_cost.csv")
    assert set(ac["case"]) == {"clean", "hydrate"} and len(ac) >= 8
    assert (ac[ac["reference"]]["err_peak_q"] == 0).all()
    assert ac["wall_s"].gt(0).all() and ac["err_peak_q"].map(math.isfinite).all()
    for name in ("accuracy_cost", "accuracy_cost_stages"):
        assert (RES / "figures" / f"{name}.png").stat().st_size > 1000
    first = digests()
    assert len(first) > 30
    run_smoke()
    second = digests()
    assert first.keys() == second.keys()
    differ = [k for k in first if first[k] != second[k]]
    assert not differ, f"not reproducible: {differ}"
    shutil.rmtree(RES, ignore_errors=True)
