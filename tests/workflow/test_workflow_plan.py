"""The workflow's DAG: every figure is planned, each figure target pulls in only its own
runs, and the config schema rejects a bad key. Dry runs only (fast)."""
import re
import subprocess
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
PAPER = yaml.safe_load((ROOT / "config/paper.yaml").read_text())


def planned_jobs(*args):
    """rule -> count from a dry run's job table, into a preset folder that does not exist
    (so every job is planned whatever results/ holds)."""
    r = subprocess.run(["snakemake", "-n", "--cores", "2", *args, "--config", "preset=plan-test"], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    jobs = {}
    table = r.stdout.split("Job stats:")[1].split("\n\n")[0]
    for line in table.splitlines():
        m = re.match(r"^(\w+)\s+(\d+)\s+\d+\s+\d+\s*$", line.strip())
        if m:
            jobs[m.group(1)] = int(m.group(2))
    return jobs


def enabled(cfg):
    return [k for k, v in cfg["figures"].items() if v.get("enabled", True)]


def test_paper_config_plans_every_enabled_figure_and_the_summary():
    jobs = planned_jobs("all")
    # one job of the figure rule per enabled figure (`all` names their files)
    assert jobs.get("figure") == len(enabled(PAPER)), jobs
    assert jobs.get("summary") == 1 and jobs.get("paper_vs_ours") == 1
    # 1300-grain samples: one per density/stress the figures need, in each realization.
    assert jobs["pack"] == 6 * PAPER["realizations"]


def expected_triaxial(fig):
    f = PAPER["figures"][fig]
    count = {
        "fig04": lambda: 0,
        "fig05": lambda: 1 + len(f["delta"]),
        "fig06": lambda: 1 + len(f["k"]),
        "fig07": lambda: len(f["k"]),
        "fig08": lambda: 2 * len(f["k"]),
        "fig09": lambda: len(f["stress_mpa"]) * (1 + len(f["k"])),
        "fig10": lambda: 1 + 2 * len(f["k"]),
        "fig11": lambda: 3,
        "fig12": lambda: 2 * len(PAPER["figures"]["fig10"]["k"]),
    }
    return count[fig]()


@pytest.mark.parametrize("fig", ["fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10", "fig11", "fig12"])
def test_each_figure_target_pulls_in_only_its_runs(fig):
    jobs = planned_jobs(fig)
    assert jobs.get(fig) == 1 and jobs.get("figure") == 1, jobs
    assert jobs.get("triaxial", 0) == expected_triaxial(fig) * PAPER["realizations"], jobs
    # fig12 is drawn from fig10's runs, so fig10's own figure is not pulled in.
    others = [f for f in enabled(PAPER) if f != fig]
    assert not any(jobs.get(o) for o in others), jobs
    assert "summary" not in jobs
    if fig == "fig04":
        assert jobs.get("seed") == len(PAPER["figures"]["fig04"]["k"]) * 2 * PAPER["realizations"]
        assert jobs.get("pack") == 2 * PAPER["realizations"]


def test_schema_rejects_a_bad_key_with_a_clear_message():
    r = subprocess.run(["snakemake", "-n", "--cores", "1", "--config", "strain_rat=5"], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode != 0
    out = r.stdout + r.stderr
    assert "strain_rat" in out and "Additional properties" in out, out


def test_schema_rejects_an_out_of_range_value():
    r = subprocess.run(["snakemake", "-n", "--cores", "1", "--config", "threads=0"], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode != 0
    assert "threads" in (r.stdout + r.stderr)


def test_smoke_config_is_the_same_dag_at_small_scale():
    smoke = yaml.safe_load((ROOT / "config/smoke.yaml").read_text())
    assert enabled(smoke) == enabled(PAPER)
    assert smoke["sand"]["count"] < PAPER["sand"]["count"]
    jobs = planned_jobs("all", "--configfile", "config/smoke.yaml")
    assert jobs.get("figure") == len(enabled(smoke)), jobs


@pytest.mark.parametrize("config", ["config/paper.yaml", "config/smoke.yaml"])
def test_lint_finds_nothing_but_the_software_deployment_it_does_not_use(config):
    # hydem's rules run Debian's packages (tools/setup-debian.sh), not conda or containers,
    # so the one lint left is "Specify a conda environment or container"; any other fails.
    r = subprocess.run(["snakemake", "--lint", "--configfile", config], cwd=ROOT, capture_output=True, text=True)
    lints = [line.strip() for line in (r.stdout + r.stderr).splitlines() if line.startswith("    * ")]
    assert lints, "the lint printed nothing: is --lint still parsed?"
    other = [x for x in lints if not x.startswith("* Specify a conda environment or container")]
    assert not other, "\n".join(other)


def test_watchdog_limit_follows_the_confining_stress():
    """Loaded contacts overlap as sigma^(2/3): the paper preset's 2 and 4 MPa triaxial runs get
    a raised overlap limit (0.5 x 2^(2/3), capped 0.9); 1 MPa runs keep the solver's default."""
    res = "results/plan-test/r1/triaxial"
    targets = [f"{res}/loose_{s}MPa/k0.15_d0.75.csv" for s in ("0.5", "1", "2", "4")]
    r = subprocess.run(["snakemake", "-n", "-p", "--cores", "2", "--config", "preset=plan-test", "--", *targets],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    limits = {}
    for cmd in re.findall(r"^build/hydem triaxial .*$", r.stdout, flags=re.M):
        stress = re.search(r"--sigma3 ([0-9.e+]+)", cmd).group(1)
        m = re.search(r"guards\.max_overlap=([0-9.]+)", cmd)
        limits[float(stress)] = float(m.group(1)) if m else None
    assert limits == {0.5e6: None, 1e6: None, 2e6: 0.794, 4e6: 0.9}, limits


def test_triaxial_runs_take_the_presets_step_rule_and_the_rolling_study_keeps_its_own():
    """The paper preset's triaxial runs use the stiffness-based step at its safety; the
    rolling study declares the Rayleigh rule it was run with, passed as the safety alone
    (the command its runs had before the preset changed)."""
    res = "results/plan-test"
    r = subprocess.run(["snakemake", "-n", "-p", "--cores", "2", "--config", "preset=plan-test", "--",
                        f"{res}/r1/triaxial/loose_1MPa/k0.2_d0.63.csv", "rolling_study"],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    tx = PAPER["triaxial"]["timestep"]
    assert tx["method"] == "stiffness"
    steps = {re.search(r"--out (\S+)", c).group(1): re.findall(r"--set (timestep\.\S+)", c)
             for c in re.findall(r"^build/hydem triaxial .*$", r.stdout, flags=re.M)}
    assert steps.pop(f"{res}/r1/triaxial/loose_1MPa/k0.2_d0.63.h5") == [
        "timestep.method=stiffness", f"timestep.safety={tx['safety']}"]
    assert steps and all(s == ["timestep.safety=0.3"] for s in steps.values()), steps


@pytest.mark.parametrize("rule, ok", [({"method": "stiffness", "safety": 1.4}, True),
                                      ({"method": "rayleigh", "safety": 1.4}, False),
                                      ({"method": "stiff", "safety": 1.0}, False),
                                      ({"method": "stiffness", "safety": 2.0}, False)])
def test_schema_checks_the_step_rule(tmp_path, rule, ok):
    overlay = tmp_path / "step.yaml"
    overlay.write_text(yaml.safe_dump({"triaxial": {**PAPER["triaxial"], "timestep": rule}}))
    r = subprocess.run(["snakemake", "-n", "--cores", "1", "--configfile", "config/paper.yaml", str(overlay),
                        "--config", "preset=plan-test"], cwd=ROOT, capture_output=True, text=True)
    assert (r.returncode == 0) == ok, r.stdout + r.stderr
    if not ok:
        assert "is not valid under any of the given schemas" in r.stdout + r.stderr, r.stdout + r.stderr


def test_each_realization_packs_its_own_sand_and_seeds_every_variant_on_it():
    """Realization r packs with seed sand.seed + r - 1 at every density and stress; its
    seedings and runs read only its own packing."""
    r = subprocess.run(["snakemake", "-n", "-p", "--cores", "2", "--config", "preset=plan-test", "--", "fig08"],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    seeds = {}
    for cmd in re.findall(r"^build/hydem pack .*$", r.stdout, flags=re.M):
        out = re.search(r"--out results/plan-test/r(\d+)/packing/(\S+)\.h5", cmd)
        seeds[(int(out.group(1)), out.group(2))] = int(re.search(r"--seed (\d+)", cmd).group(1))
    R = PAPER["realizations"]
    assert seeds == {(r, "loose_1MPa"): PAPER["sand"]["seed"] + r - 1 for r in range(1, R + 1)}, seeds
    for cmd in re.findall(r"^build/hydem (?:seed|triaxial) .*$", r.stdout, flags=re.M):
        rs = set(re.findall(r"results/plan-test/r(\d+)/", cmd))
        assert len(rs) == 1, cmd
