"""hydem as a stranger gets it: an install to a fresh prefix that runs from anywhere with
its shipped scenes, and a clone in an empty directory that holds every file its tests
read (nothing outside the repository)."""
import os
import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ["HYDEM_BUILD_DIR"])
SAMPLE = os.environ["HYDEM_SAMPLE"]


def run(cmd, **kw):
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
    assert r.returncode == 0, f"{cmd}\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return r.stdout


def test_an_install_runs_version_and_a_triaxial_with_no_scene_from_an_empty_directory(tmp_path):
    prefix = tmp_path / "prefix"
    run(["cmake", "--install", BUILD, "--prefix", prefix])
    hydem = prefix / "bin" / "hydem"
    out = run([hydem, "--version"])
    assert re.fullmatch(r"hydem \d+\.\d+\.\d+ \(commit [0-9a-f]{7,}\)\n", out), out
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k != "HYDEM_DATA_DIR"}
    out = run([hydem, "triaxial", "--in", SAMPLE, "--out", "t.h5", "--end-strain", "0.0002",
               "--record-every", "0.0002"], cwd=work, env=env)
    scene = re.search(r"^scene\s+(\S+)$", out, re.M).group(1)
    assert Path(scene) == prefix / "share" / "hydem" / "scenes" / "triaxial.yaml"
    assert (work / "t.h5").is_file()
    # The bench's default packing and scene come from the install too.
    out = run([hydem, "bench", "--seeded", "0.3", "--steps", 5, "--warmup", 1, "--hydrates", 50, "--threads", 1],
              cwd=work, env=env)
    assert re.search(r"^time step \S+ s, neighbor skin \S+ m$", out, re.M), out


def test_a_clone_in_an_empty_directory_passes_the_bench_test(tmp_path):
    clone = tmp_path / "clone"
    run(["git", "clone", "-q", "--no-hardlinks", ROOT, clone])
    grep = subprocess.run(["git", "-C", str(clone), "grep", "-n", "-e", "\\.\\./shared"], capture_output=True, text=True)
    assert grep.stdout == "", f"the repository names a path outside itself:\n{grep.stdout}"
    env = dict(os.environ, HYDEM=str(BUILD / "hydem"))
    run(["/usr/bin/python3", "-m", "pytest", "-q", "-p", "no:cacheprovider",
         clone / "tests" / "stability" / "test_bench_command.py"], cwd=clone, env=env)
