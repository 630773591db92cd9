"""Hard cases stay numerically stable (issue 8). Each case runs to its end with finite
values, kinetic energy bounded and the deepest overlap below a stated fraction of the
smaller radius; the limits are in the table and in docs/robustness.md.

Run: /usr/bin/python3 -m pytest tests/stability/test_hard_cases.py (HYDEM, HYDEM_SAMPLE: see
conftest.py)."""
import subprocess
from pathlib import Path

import h5py
import numpy as np
import pandas as pd
import pytest

from conftest import HYDEM, SCENES, hydem

# Kinetic energy bound: 1e-3 of sigma3 * V, the work of the confining stress over a
# volumetric strain of 0.1 %; a quasi-static test stays orders of magnitude below it.
KE_FRACTION = 1e-3


def overlaps(state):
    """Overlap / smaller radius of every touching listed pair, and the pair groups."""
    with h5py.File(state, "r") as f:
        x = f["particles/x"][()]
        r = f["particles/radius"][()]
        g = f["particles/group"][()]
        H = f["cell/H"][()]
        i = f["contacts/i"][()].astype(np.int64)
        j = f["contacts/j"][()].astype(np.int64)
        n = f["contacts/shift"][()]
    d = x[j] + n @ H.T - x[i]
    ov = (r[i] + r[j] - np.linalg.norm(d, axis=1)) / np.minimum(r[i], r[j])
    return ov[ov > 0], g


def assert_max_overlap(state, limit):
    ov, _ = overlaps(state)
    print(f"max overlap / smaller radius = {ov.max():.4f}")
    assert ov.max() < limit, ov.max()


def check_series(csv, sigma3, ke_fraction=KE_FRACTION):
    s = pd.read_csv(csv)
    assert len(s) >= 3
    num = s.select_dtypes("number")
    assert np.isfinite(num.to_numpy()).all(), "non-finite value in the series"
    with h5py.File(Path(csv).with_suffix(".h5"), "r") as f:
        vol = abs(np.linalg.det(f["cell/H"][()]))
    ke_max = float(s["kinetic_energy"].max())
    print(f"[{Path(csv).stem}] max kinetic energy / (sigma3 V) = {ke_max / (sigma3 * vol):.3g}", end="; ")
    assert ke_max < ke_fraction * sigma3 * vol, f"kinetic energy {ke_max:.3g} J > {ke_fraction} sigma3 V"
    return s


def triaxial(tmp, name, state, scene="triaxial.yaml", sigma3=1e6, rate=100, end=0.005, *sets):
    out, csv = tmp / f"{name}.h5", tmp / f"{name}.csv"
    args = ["triaxial", "--quiet", "--scene", SCENES / scene, "--in", state, "--out", out, "--series", csv,
            "--sigma3", sigma3, "--strain-rate", rate, "--end-strain", end, "--record-every", end / 10]
    for s in sets:
        args += ["--set", s]
    hydem(*args)
    return out, csv


def seeded(tmp, sample, k, extra=()):
    out = tmp / f"seeded_k{k}.h5"
    hydem("seed", "--quiet", "--in", sample, "--k", k, "--out", out, *extra)
    return out


def test_small_hydrates_k008_radius_ratio_1_to_12(tmp_path, sample):
    # R_hyd = 0.008 mm against sand radii 0.075-0.125 mm: size ratio 1:9 to 1:16.
    st = seeded(tmp_path, sample, 0.08)
    with h5py.File(st, "r") as f:
        r = f["particles/radius"][()]
    assert r.max() / r.min() > 12
    out, csv = triaxial(tmp_path, "k008", st, "triaxial_hydrate.yaml", 1e6, 100, 0.003,
                        "materials.hydrate.friction=0.75")
    check_series(csv, 1e6)
    assert_max_overlap(out, 0.1)


def test_confining_stress_10_mpa(tmp_path, sample):
    out, csv = triaxial(tmp_path, "s10", sample, "triaxial.yaml", 1e7, 100, 0.005)
    s = check_series(csv, 1e7)
    last = s.iloc[-1]
    assert abs(last["sigma_xx"] - 1e7) < 0.02e7 and abs(last["sigma_yy"] - 1e7) < 0.02e7
    assert_max_overlap(out, 0.1)


@pytest.mark.parametrize("delta", [0.0, 0.75, 2.0])
def test_hydrate_friction_0_075_and_2(tmp_path, sample, delta):
    st = seeded(tmp_path, sample, 0.2)
    out, csv = triaxial(tmp_path, f"d{delta}", st, "triaxial_hydrate.yaml", 1e6, 100, 0.004,
                        f"materials.hydrate.friction={delta}")
    s = check_series(csv, 1e6)
    assert s["q"].iloc[-1] > 0
    assert_max_overlap(out, 0.25)


def test_thirty_percent_axial_strain(tmp_path, sample):
    out, csv = triaxial(tmp_path, "e30", sample, "triaxial.yaml", 1e6, 300, 0.30)
    s = check_series(csv, 1e6, ke_fraction=1e-2)  # 300 /s: a fast test, looser bound
    assert s["eps_a"].iloc[-1] >= 0.30 - 1e-9
    with h5py.File(out, "r") as f:
        H = f["cell/H"][()]
    assert H[2, 2] / H[0, 0] < 0.75  # the cell is far from cubic and still searched right
    assert_max_overlap(out, 0.1)


def test_deep_initial_overlaps_relax_under_control(tmp_path, sample):
    # Every sphere of the 1 MPa sample grown by 5 %: contacts overlap by ~5 % of the radius.
    # Documented behaviour: accepted with a raised import tolerance, then relaxed by the
    # stress servo (isotropic hold) without blowing up.
    txt = tmp_path / "grown.txt"
    hydem("export", sample, "--out", txt)
    lines = txt.read_text().splitlines()
    body = []
    for ln in lines:
        if ln.startswith("#") or not ln.strip():
            body.append(ln)
            continue
        x, y, z, r = map(float, ln.split())
        body.append(f"{x!r} {y!r} {z!r} {1.05 * r!r}")
    txt.write_text("\n".join(body) + "\n")
    st = tmp_path / "grown.h5"
    r = subprocess.run([HYDEM, "import", txt, "--out", st], capture_output=True, text=True)
    assert r.returncode == 2 and "overlap" in r.stdout + r.stderr  # refused by default
    hydem("import", txt, "--out", st, "--overlap-tolerance", 0.2)
    ov0, _ = overlaps_from_import(st)
    assert ov0.max() > 0.05
    out = tmp_path / "relaxed.h5"
    csv = tmp_path / "relaxed.csv"
    # The servo may expand the cell at up to 200 /s: 40000 steps of 23 ns reach ~18 %.
    hydem("run", "--quiet", "--scene", SCENES / "isotropic_hold.yaml", "--in", st, "--out", out,
          "--steps", 40000, "--series", csv, "--every", 4000, "--set", "effects.servo_control.max_strain_rate=200")
    s = pd.read_csv(csv)
    assert np.isfinite(s.select_dtypes("number").to_numpy()).all()
    ov1, _ = overlaps(out)
    assert ov1.max() < 0.05, (ov1.max(), ov0.max())
    assert abs(s["p"].iloc[-1] - 1e6) < 0.05e6, s["p"].iloc[-1]


def overlaps_from_import(state):
    """An imported state has no contact list yet: all pairs within reach (small N)."""
    with h5py.File(state, "r") as f:
        x = f["particles/x"][()]
        r = f["particles/radius"][()]
        L = np.diag(f["cell/H"][()])
    d = x[None, :, :] - x[:, None, :]
    d -= L * np.round(d / L)
    dist = np.linalg.norm(d, axis=2)
    iu = np.triu_indices(len(r), 1)
    ov = (r[:, None] + r[None, :] - dist)[iu] / np.minimum(r[:, None], r[None, :])[iu]
    return ov[ov > 0], None


def test_hydrates_wedged_between_grains_at_high_stress(tmp_path, sample):
    # Large hydrates (k = 0.3) fill the throats; at 4 MPa they are wedged between several
    # grains and carry load.
    st = seeded(tmp_path, sample, 0.3)
    out, csv = triaxial(tmp_path, "wedge", st, "triaxial_hydrate.yaml", 4e6, 100, 0.004,
                        "materials.hydrate.friction=0.75")
    s = check_series(csv, 4e6)
    assert s["hydrates_loaded"].iloc[-1] > 0
    assert_max_overlap(out, 0.25)


def test_jammed_clumps(tmp_path):
    st = tmp_path / "clumped.h5"
    hydem("pack", "--quiet", "--scene", SCENES / "packing_clumped.yaml", "--count", 200, "--seed", 5,
          "--porosity", 0.45, "--clump-fraction", 0.88, "--out", st)
    # Dense-side loading at 4 MPa and 300 /s: clumps interlock and jam.
    out, csv = triaxial(tmp_path, "jam", st, "triaxial_clumped.yaml", 4e6, 300, 0.02)
    check_series(csv, 4e6, ke_fraction=1e-2)
    assert_max_overlap(out, 0.1)


def test_locked_rotation_hydrates_carry_load(tmp_path, sample):
    st = seeded(tmp_path, sample, 0.2)
    out, csv = triaxial(tmp_path, "lock", st, "triaxial_hydrate_locked.yaml", 1e6, 100, 0.004,
                        "materials.hydrate.friction=0.75")
    s = check_series(csv, 1e6)
    assert s["hydrates_loaded"].iloc[-1] > 0
    with h5py.File(out, "r") as f:
        w = f["particles/omega"][()]
        names = f["particles"].attrs["group_names"]
        groups = (names.decode() if isinstance(names, bytes) else str(names)).split("\n")
        g = f["particles/group"][()]
    hyd = g == groups.index("hydrate")
    assert hyd.any() and np.all(w[hyd] == 0.0)
    assert np.abs(w[~hyd]).max() > 0


@pytest.mark.parametrize("zeta", [0.5, 1.0])
def test_critically_damped_contact_dashpots_at_the_stiffness_step(tmp_path, sample, zeta):
    # Contact dashpots up to critical damping of every contact, no local damping, at the
    # stiffness step's safety 1: the step shrinks by each particle's own damping ratio
    # (a hydrate spinning against several contacts is damped past critical) and the stress
    # servo counts the dashpots' viscous stiffness, so neither the leapfrog nor the servo rings.
    st = seeded(tmp_path, sample, 0.2)
    out, csv = triaxial(tmp_path, f"dashpot{zeta}", st, "triaxial_hydrate.yaml", 1e6, 100, 0.004,
                        "materials.hydrate.friction=0.63", f"effects.contact_damping={{damping_ratio: {zeta}}}",
                        "effects.local_damping.coefficient=0", "timestep.method=stiffness", "timestep.safety=1.0")
    s = check_series(csv, 1e6)
    last = s.iloc[-1]
    lateral = max(abs(last["sigma_xx"] - 1e6), abs(last["sigma_yy"] - 1e6)) / 1e6
    print(f"lateral stress off sigma3 by {100 * lateral:.3f} % at the end", end="; ")
    assert s["q"].iloc[-1] > 0
    assert lateral < 0.02
    assert_max_overlap(out, 0.25)
