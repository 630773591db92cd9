"""Shared by the stability suites (bad input, hard cases, energy ledger, bench command): where the binary
and the 200-grain sample are, a runner, and the sample fixture.

HYDEM = the hydem binary (default build/hydem); HYDEM_SAMPLE = a small packed state made by
the CTest fixture fixture.pack_sample200 (default build/test_data/sample200.h5), or by
the same command here when it is missing."""
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HYDEM = os.environ.get("HYDEM", str(ROOT / "build" / "hydem"))
SAMPLE = os.environ.get("HYDEM_SAMPLE", str(ROOT / "build" / "test_data" / "sample200.h5"))
SCENES = ROOT / "config" / "scenes"


def run_hydem(*args, timeout=900):
    """Runs hydem with the arguments (converted to str); returns the CompletedProcess."""
    return subprocess.run([HYDEM, *map(str, args)], capture_output=True, text=True, timeout=timeout)


def hydem(*args, check=True):
    """Runs hydem and, unless check=False, asserts exit 0 with the output's tail as message."""
    r = run_hydem(*args)
    if check:
        assert r.returncode == 0, f"exit {r.returncode}: {r.stdout[-3000:]}{r.stderr[-3000:]}"
    return r


def ensure_sample():
    """The 200-grain sample, packed here with the CTest fixture's command when it is
    missing (a run outside ctest), so that no test is skipped for the want of it."""
    if not Path(SAMPLE).is_file():
        Path(SAMPLE).parent.mkdir(parents=True, exist_ok=True)
        hydem("pack", "--count", 200, "--porosity", 0.42, "--seed", 3, "--quiet", "--overwrite", "--scene",
              SCENES / "packing.yaml", "--out", SAMPLE)
    return SAMPLE


@pytest.fixture(scope="module")
def sample():
    return ensure_sample()
