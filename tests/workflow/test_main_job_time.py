"""tools/main_job_time.py reads the main job's elapsed time from Snakemake logs: sittings
of the preset only, accuracy studies left out, overlapping sittings counted once, and
each finished job's own duration summed per rule."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import main_job_time  # noqa: E402


def job(stamp, rule, jobid, output):
    return (f"[{stamp}]\nrule {rule}:\n    input: build/hydem\n    output: {output}\n"
            f"    log: x.log\n    jobid: {jobid}\n    resources: tmpdir=/tmp\n\n")


def done(stamp, jobid):
    return f"[{stamp}]\nFinished job {jobid}.\n1 of 3 steps (33%) done\n"


def write_logs(d):
    d.mkdir()
    # sitting 1: a packing (60 s), then a triaxial run stopped at the end (no "Finished")
    (d / "2026-12-16T100000.000000.snakemake.log").write_text(
        "Building DAG of jobs...\n"
        + job("Wed Dec 16 10:00:00 2026", "pack", 3, "results/paper/packing/loose_1MPa.h5")
        + done("Wed Dec 16 10:01:00 2026", 3)
        + job("Wed Dec 16 10:01:00 2026", "triaxial", 2, "results/paper/triaxial/loose_1MPa/clean.csv")
        + "[Wed Dec 16 10:30:00 2026]\nError in rule triaxial:\n    jobid: 2\n")
    # an accuracy study at the same time (not part of the main job)
    (d / "2026-12-16T100500.000000.snakemake.log").write_text(
        job("Wed Dec 16 10:05:00 2026", "accuracy_run", 1, "results/paper/accuracy_rate/hydrate/I1e-05.csv")
        + done("Wed Dec 16 11:05:00 2026", 1))
    # sitting 2 started before sitting 1 ended (10:20 to 10:50): 10 min of it overlap
    (d / "2026-12-16T102000.000000.snakemake.log").write_text(
        job("Wed Dec 16 10:20:00 2026", "triaxial", 5, "results/paper/triaxial/loose_1MPa/k0.2_d0.75.csv")
        + done("Wed Dec 16 10:50:00 2026", 5))
    # an accuracy study's sized sample, packed by the shared rule (not the main job)
    (d / "2026-12-16T110000.000000.snakemake.log").write_text(
        job("Wed Dec 16 11:00:00 2026", "pack_sized", 1, "results/paper/packing/loose_1MPa_n650_s1.h5")
        + done("Wed Dec 16 11:02:00 2026", 1))
    # another preset's sitting
    (d / "2026-12-16T120000.000000.snakemake.log").write_text(
        job("Wed Dec 16 12:00:00 2026", "pack", 1, "results/smoke/packing/loose_1MPa.h5")
        + done("Wed Dec 16 12:01:00 2026", 1))


def test_sittings_union_and_per_rule_job_times(tmp_path):
    logs = tmp_path / "log"
    write_logs(logs)
    r = main_job_time.parse(logs / "2026-12-16T100000.000000.snakemake.log", "paper")
    assert r[2] == {"pack": 1, "triaxial": 1} and r[3] == {"pack": 60.0}
    assert main_job_time.parse(logs / "2026-12-16T100500.000000.snakemake.log", "paper") is None
    out = subprocess.run([sys.executable, str(ROOT / "tools/main_job_time.py"), "--logs", str(logs)],
                         capture_output=True, text=True, check=True).stdout
    lines = out.splitlines()
    assert len(lines) == 4, out  # two sittings, the total, the per-rule line
    assert "30.0 min;" in lines[0] and "30.0 min (overlaps the previous sitting)" in lines[1]
    assert "elapsed over 2 sittings (overlaps counted once): 0.83 h" in lines[2]  # 10:00 to 10:50
    assert lines[3].endswith("pack 1.0 min, triaxial 30.0 min")


def test_no_sitting_of_the_preset_is_an_error(tmp_path):
    logs = tmp_path / "log"
    write_logs(logs)
    r = subprocess.run([sys.executable, str(ROOT / "tools/main_job_time.py"), "--logs", str(logs), "--preset", "none"],
                       capture_output=True, text=True)
    assert r.returncode == 1 and "no sitting of preset 'none'" in r.stderr
