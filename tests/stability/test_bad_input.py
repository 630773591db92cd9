"""Table-driven bad-input sweep (issue 8): every malformed scene, out-of-range value,
unknown key, damaged or foreign state file and bad text file gives a non-zero exit (never
a signal), a message naming the file and the key or line, writes nothing under the output
name, and leaves an existing result untouched.

Run: /usr/bin/python3 -m pytest tests/stability/test_bad_input.py  (HYDEM=path/to/hydem;
HYDEM_SAMPLE = a small state file, made by the CTest fixture)."""
import shutil
from pathlib import Path

import h5py
import numpy as np
import pytest

from conftest import ROOT, run_hydem
SCENE = (ROOT / "config/scenes/triaxial.yaml").read_text()
HYDRATE_SCENE = (ROOT / "config/scenes/triaxial_hydrate.yaml").read_text()

# name -> (how to make the input in dir d, command, texts the message must contain)
#   scene text replacements: (old, new) applied to config/scenes/triaxial.yaml
SCENE_CASES = {
    "malformed_yaml": (("effects:", "effects: [unclosed"), ["scene.yaml"]),
    "wrong_type": (("shear_modulus: 3.0e10", "shear_modulus: soft"), ["scene.yaml", "shear_modulus"]),
    "negative_modulus": (("shear_modulus: 3.0e10", "shear_modulus: -3.0e10"), ["scene.yaml", "shear_modulus"]),
    "poisson_half": (("poisson: 0.27", "poisson: 0.5"), ["scene.yaml", "poisson"]),
    "negative_density": (("density: 2600", "density: -1"), ["scene.yaml", "density"]),
    "friction_nan": (("friction: 0.75", "friction: .nan"), ["scene.yaml", "friction"]),
    "unknown_top_key": (("effects:", "effectz: {}\neffects:"), ["scene.yaml", "effectz"]),
    "unknown_effect": (("effects:", "effects:\n  warp_drive: {}"), ["scene.yaml", "warp_drive"]),
    "unknown_parameter": (("local_damping:    {coefficient: 0.7}", "local_damping:    {coefficent: 0.7}"),
                          ["scene.yaml", "coefficent"]),
    "damping_out_of_range": (("local_damping:    {coefficient: 0.7}", "local_damping:    {coefficient: 1.5}"),
                             ["scene.yaml", "coefficient"]),
    "safety_out_of_range": (("safety: 0.3", "safety: 0"), ["scene.yaml", "safety"]),
    "negative_skin": (("neighbor_list:    {skin: 0.5}", "neighbor_list:    {skin: -1}"), ["scene.yaml", "skin"]),
}


def run(*args):
    return run_hydem(*args, timeout=120)


def check(r, must_contain, out=None):
    msg = r.stdout + r.stderr
    assert r.returncode > 0, f"exit {r.returncode} (negative = killed by a signal): {msg}"
    assert r.returncode in (2, 3), f"exit {r.returncode}, expected 2 (bad input) or 3 (io): {msg}"
    for t in must_contain:
        assert t in msg, f"message does not name '{t}': {msg}"
    assert "Segmentation" not in msg and "terminate called" not in msg, msg
    if out is not None:
        assert not Path(out).exists(), f"{out} written despite the error"


def scene_file(d, text):
    scene = d / "scene.yaml"
    scene.write_text(text)
    return scene


def check_scene_case(d, sample, old, new, must):
    assert old in SCENE, f"test table out of date: '{old}' not in triaxial.yaml"
    scene = scene_file(d, SCENE.replace(old, new, 1))
    out = d / "out.h5"
    r = run("triaxial", "--scene", scene, "--in", sample, "--out", out, "--end-strain", 0.001, "--quiet")
    check(r, must, out)


@pytest.mark.parametrize("case", sorted(SCENE_CASES))
def test_bad_scene(case, tmp_path, sample):
    (old, new), must = SCENE_CASES[case]
    check_scene_case(tmp_path, sample, old, new, must)


def test_hydrate_friction_out_of_range_names_the_key(tmp_path, sample):
    out = tmp_path / "out.h5"
    r = run("triaxial", "--scene", ROOT / "config/scenes/triaxial_hydrate.yaml", "--in", sample, "--out", out,
            "--set", "materials.hydrate.friction=-0.1", "--quiet")
    check(r, ["friction"], out)


def test_set_of_an_unknown_key_is_rejected(tmp_path, sample):
    out = tmp_path / "out.h5"
    r = run("run", "--scene", ROOT / "config/scenes/isotropic_hold.yaml", "--in", sample, "--out", out,
            "--steps", 5, "--set", "effects.local_damping.cofficient=0.3", "--quiet")
    check(r, ["cofficient"], out)


@pytest.mark.parametrize("k", ["0", "-0.2", "nan"])
def test_seed_rejects_k_outside_its_range(k, tmp_path, sample):
    out = tmp_path / "seeded.h5"
    r = run("seed", "--in", sample, "--k", k, "--out", out)
    check(r, ["k"], out)


@pytest.mark.parametrize("porosity", ["0", "1", "1.2", "-0.1"])
def test_pack_rejects_porosity_outside_0_1(porosity, tmp_path):
    out = tmp_path / "pack.h5"
    r = run("pack", "--count", 50, "--porosity", porosity, "--out", out, "--quiet",
            "--scene", ROOT / "config/scenes/packing.yaml")
    check(r, ["porosity"], out)


def damaged_states(d, sample):
    """name -> (path of a bad state file, text the message must contain)."""
    cases = {}
    truncated = d / "truncated.h5"
    data = Path(sample).read_bytes()
    truncated.write_bytes(data[: len(data) // 2])
    cases["truncated"] = truncated
    foreign = d / "foreign.h5"
    with h5py.File(foreign, "w") as f:
        f["temperature"] = np.arange(10.0)
    cases["foreign"] = foreign
    newer = d / "newer.h5"
    shutil.copy(sample, newer)
    with h5py.File(newer, "r+") as f:
        f.attrs["format_version"] = np.int64(999)
    cases["newer_format"] = newer
    nan_state = d / "nan_radius.h5"
    shutil.copy(sample, nan_state)
    with h5py.File(nan_state, "r+") as f:
        key = "particles/radius"
        r = f[key][()]
        r[3] = np.nan
        f[key][...] = r
    cases["nan_radius"] = nan_state
    unsorted = d / "unsorted_contacts.h5"  # every row valid, the rows reversed
    shutil.copy(sample, unsorted)
    with h5py.File(unsorted, "r+") as f:
        rows = f["contacts/i"].shape[0]
        assert rows > 1, "the sample should hold contacts"
        for name in f["contacts"]:
            ds = f["contacts"][name]
            if ds.shape and ds.shape[0] == rows:
                ds[...] = ds[()][::-1]
    cases["unsorted_contacts"] = unsorted
    text = d / "not_hdf5.h5"
    text.write_text("# cell 1 1 1\n0.5 0.5 0.5 0.1\n")
    cases["text_as_state"] = text
    cases["missing"] = d / "does_not_exist.h5"
    return cases


@pytest.mark.parametrize("case", ["truncated", "foreign", "newer_format", "nan_radius", "unsorted_contacts", "text_as_state",
                                  "missing"])
@pytest.mark.parametrize("command", ["triaxial", "info", "seed", "export"])
def test_damaged_or_foreign_state(case, command, tmp_path, sample):
    bad = damaged_states(tmp_path, sample)[case]
    out = tmp_path / "out.h5"
    args = {
        "triaxial": ["triaxial", "--in", bad, "--out", out, "--end-strain", 0.001, "--quiet"],
        "info": ["info", bad],
        "seed": ["seed", "--in", bad, "--k", 0.2, "--out", out],
        "export": ["export", bad, "--out", tmp_path / "out.txt"],
    }[command]
    r = run(*args)
    check(r, [bad.name], out)
    if case == "newer_format":
        assert "format_version" in r.stdout + r.stderr
    if case == "unsorted_contacts":  # the force gather relies on the pair store's order
        assert "/contacts row" in r.stdout + r.stderr and "out of order" in r.stdout + r.stderr


TEXT_CASES = {
    "nan": ("# cell 1e-3 1e-3 1e-3\n1e-4 1e-4 1e-4 5e-5\nnan 5e-4 5e-4 5e-5\n", ["line 3"]),
    "negative_radius": ("# cell 1e-3 1e-3 1e-3\n1e-4 1e-4 1e-4 -5e-5\n", ["line 2"]),
    "duplicate": ("# cell 1e-3 1e-3 1e-3\n5e-4 5e-4 5e-4 5e-5\n5e-4 5e-4 5e-4 5e-5\n", ["overlap"]),
    "overlapping": ("# cell 1e-3 1e-3 1e-3\n3e-4 5e-4 5e-4 1e-4\n4.5e-4 5e-4 5e-4 1e-4\n", ["overlap"]),
    "missing_cell": ("1e-4 1e-4 1e-4 5e-5\n", ["cell"]),
    "too_few_columns": ("# cell 1e-3 1e-3 1e-3\n1e-4 1e-4 5e-5\n", ["line 2"]),
    "garbage": ("# cell 1e-3 1e-3 1e-3\nhello world foo bar\n", ["line 2"]),
    "empty": ("", []),
}


@pytest.mark.parametrize("case", sorted(TEXT_CASES))
def test_bad_text_packing(case, tmp_path):
    text, must = TEXT_CASES[case]
    src = tmp_path / "bad.txt"
    src.write_text(text)
    out = tmp_path / "out.h5"
    check(run("import", src, "--out", out), ["bad.txt"] + must, out)


def test_an_existing_result_is_never_overwritten(tmp_path, sample):
    out = tmp_path / "result.h5"
    out.write_bytes(b"earlier result")
    # refused without --overwrite ...
    r = run("triaxial", "--in", sample, "--out", out, "--end-strain", 0.001, "--quiet")
    check(r, ["result.h5"])
    assert out.read_bytes() == b"earlier result"
    # ... and a rejected input never reaches it, even with --overwrite.
    scene = scene_file(tmp_path, SCENE.replace("poisson: 0.27", "poisson: 0.7", 1))
    r = run("triaxial", "--scene", scene, "--in", sample, "--out", out, "--overwrite", "--end-strain", 0.001, "--quiet")
    check(r, ["poisson"])
    assert out.read_bytes() == b"earlier result"
