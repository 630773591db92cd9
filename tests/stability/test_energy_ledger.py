"""Energy ledger (issue 8): boundary work = elastic + kinetic + friction + damping
dissipation - spring booking, closing within 1 % over a hydrate-bearing triaxial and to
1e-6 in an undamped frictionless elastic box over 1e5 steps and within 1 % over a triaxial of
clumped sand; it resumes exactly, exists only when a scene declares it and never changes the
motion."""
import signal
import subprocess
import time
from pathlib import Path

import pandas as pd
import pytest

from conftest import HYDEM, SCENES, hydem
PARTS = ["sand_translation", "sand_spin", "hydrate_translation", "hydrate_spin"]
LEDGER = ["boundary_work", "elastic_energy", "ledger_kinetic_energy", "friction_dissipation",
          "damping_dissipation", "spring_change", "ledger_residual"] + [f"{kind}_{p}" for kind in ("kinetic", "damping")
                                                                         for p in PARTS]


@pytest.fixture(scope="module")
def seeded(tmp_path_factory, sample):
    out = tmp_path_factory.mktemp("ledger") / "seeded.h5"
    hydem("seed", "--quiet", "--in", sample, "--k", 0.2, "--out", out)
    return out


def hydrate_args(seeded, out, csv, ledger=True):
    """The hydrate triaxial of these tests (k = 0.2, delta = 0.63, 100 /s to 1 %)."""
    return ["triaxial", "--quiet", "--scene", SCENES / "triaxial_hydrate.yaml", "--in", seeded, "--out", out,
            "--series", csv, "--strain-rate", 100, "--end-strain", 0.01, "--record-every", 0.001,
            "--checkpoint-every", 0.002, "--set", "materials.hydrate.friction=0.63",
            *(["--set", "effects.energy_ledger={}"] if ledger else [])]


def hydrate_triaxial(tmp, seeded, name, ledger=True):
    out, csv = tmp / f"{name}.h5", tmp / f"{name}.csv"
    hydem(*hydrate_args(seeded, out, csv, ledger))
    return out, csv


def test_ledger_closes_within_one_percent_over_a_hydrate_triaxial(tmp_path, seeded):
    _, csv = hydrate_triaxial(tmp_path, seeded, "h")
    s = pd.read_csv(csv)
    later = s[s["eps_a"] >= 0.001]
    assert len(later) >= 9
    W = later["boundary_work"]
    assert (W > 0).all() and W.is_monotonic_increasing
    assert (later["friction_dissipation"] > 0).all() and (later["damping_dissipation"] > 0).all()
    rel = (later["ledger_residual"].abs() / W).max()
    print(f"hydrate triaxial: max |residual| / W = {rel:.3g}; at 1 %: friction {later['friction_dissipation'].iloc[-1] / W.iloc[-1]:.3f} W, "
          f"damping {later['damping_dissipation'].iloc[-1] / W.iloc[-1]:.3f} W, spring booking {later['spring_change'].iloc[-1] / W.iloc[-1]:.4f} W")
    assert rel < 0.01


def against_the_plain_run(tmp_path, seeded, name, *settings):
    """The hydrate triaxial with these --set settings and without them: (its series, the
    plain series, its records from 0.1 % on, their largest |residual| / W)."""
    _, plain = hydrate_triaxial(tmp_path, seeded, "plain")
    out, csv = tmp_path / f"{name}.h5", tmp_path / f"{name}.csv"
    hydem(*hydrate_args(seeded, out, csv), *[a for s in settings for a in ("--set", s)])
    s, p = pd.read_csv(csv), pd.read_csv(plain)
    later = s[s["eps_a"] >= 0.001]
    return s, p, later, (later["ledger_residual"].abs() / later["boundary_work"]).max()


def test_ledger_books_rolling_resistance_and_still_closes_within_one_percent(tmp_path, seeded):
    """The rolling springs' energy, their changes without work and their losses at the cap
    (effect rolling_resistance, mu_r = 0.1 on every contact) enter the same books."""
    s, p, later, rel = against_the_plain_run(tmp_path, seeded, "rolling",
                                             "effects.rolling_resistance={coefficient: {sand: 0.1, hydrate: 0.1}}")
    print(f"hydrate triaxial with rolling resistance: max |residual| / W = {rel:.3g}; q at 1 %: "
          f"{s['q'].iloc[-1] / 1e6:.3f} MPa against {p['q'].iloc[-1] / 1e6:.3f} without")
    assert rel < 0.01
    assert s["q"].iloc[-1] > p["q"].iloc[-1]  # the rolling springs stiffen the sample
    assert s["friction_dissipation"].iloc[-1] != p["friction_dissipation"].iloc[-1]


def test_ledger_closes_within_one_percent_with_translation_only_damping(tmp_path, seeded):
    """Local damping that leaves the torques alone (acts_on: translation) books only the
    translational damping work, and the books still close; spin is then damped by the
    contacts alone, so the run differs from the default law's."""
    s, p, later, rel = against_the_plain_run(tmp_path, seeded, "translation", "effects.local_damping.acts_on=translation")
    W = later["boundary_work"]
    print(f"hydrate triaxial, translation-only damping: max |residual| / W = {rel:.3g}; damping "
          f"{later['damping_dissipation'].iloc[-1] / W.iloc[-1]:.3f} W against "
          f"{p['damping_dissipation'].iloc[-1] / p['boundary_work'].iloc[-1]:.3f} W with both")
    assert rel < 0.01
    assert (later["damping_dissipation"] > 0).all()
    assert s["q"].iloc[-1] != p["q"].iloc[-1]
    # no spin is damped: the split books rotational damping only under the default law
    assert (s["damping_sand_spin"] == 0).all() and (s["damping_hydrate_spin"] == 0).all()
    assert (p["damping_hydrate_spin"].iloc[-1] > 0) and (p["damping_sand_spin"].iloc[-1] > 0)



def test_ledger_books_the_contact_dashpots_and_still_closes_within_one_percent(tmp_path, seeded):
    """Viscous contact damping (contact_damping, zeta = 0.2, beside the local damping, with
    the stiffness step that follows the dashpots): what the dashpots take is its own
    column, positive and growing, and the books close."""
    s, p, later, rel = against_the_plain_run(tmp_path, seeded, "dashpot", "effects.contact_damping={damping_ratio: 0.2}",
                                             "timestep.method=stiffness", "timestep.safety=1.0")
    W = later["boundary_work"]
    print(f"hydrate triaxial with contact dashpots: max |residual| / W = {rel:.3g}; dashpots "
          f"{later['viscous_dissipation'].iloc[-1] / W.iloc[-1]:.3f} W, local damping "
          f"{later['damping_dissipation'].iloc[-1] / W.iloc[-1]:.3f} W")
    assert rel < 0.01
    assert (later["viscous_dissipation"] > 0).all() and later["viscous_dissipation"].is_monotonic_increasing
    assert "viscous_dissipation" not in p.columns  # only where the dashpot is declared
    assert s["q"].iloc[-1] != p["q"].iloc[-1]


def test_the_split_of_kinetic_energy_and_damping_adds_up_to_the_totals(tmp_path, seeded):
    """Grains and hydrates, translation and spin apart: the four parts of K and of D_d add
    up to the ledger's totals, and each is non-negative (D_d) or positive (K)."""
    _, csv = hydrate_triaxial(tmp_path, seeded, "split")
    s = pd.read_csv(csv)
    later = s[s["eps_a"] >= 0.001]
    K = sum(later[f"kinetic_{p}"] for p in PARTS)
    D = sum(later[f"damping_{p}"] for p in PARTS)
    assert ((K - later["ledger_kinetic_energy"]).abs() <= 1e-9 * later["ledger_kinetic_energy"]).all()
    assert ((D - later["damping_dissipation"]).abs() <= 1e-9 * later["damping_dissipation"]).all()
    for p in PARTS:
        assert (later[f"kinetic_{p}"] > 0).all() and (later[f"damping_{p}"] >= 0).all(), p
    last = later.iloc[-1]
    print("at 1 %: damping by part " + ", ".join(f"{p} {last[f'damping_{p}'] / last['damping_dissipation']:.3f}" for p in PARTS)
          + "; kinetic by part " + ", ".join(f"{p} {last[f'kinetic_{p}'] / last['ledger_kinetic_energy']:.3f}" for p in PARTS))


def test_ledger_closes_to_1e6_in_an_undamped_frictionless_elastic_box(tmp_path, sample):
    # The 1 MPa sample, friction and damping removed, the cell squeezed at a constant
    # rate: boundary work goes only into elastic and kinetic energy. The leapfrog's energy
    # error is O(dt^2): safety 0.01 of the Rayleigh time (measured: 0.3 -> 9e-4,
    # 0.1 -> 3e-5, 0.03 -> 2e-6).
    scene = tmp_path / "elastic_box.yaml"
    scene.write_text("""
materials:
  sand: {shear_modulus: 3.0e10, poisson: 0.27, density: 2600, friction: 0.0}
groups:
  sand: {material: sand}
effects:
  neighbor_list:    {skin: 0.5}
  contact_forces:   {}
  translation:      {}
  cell_deformation: {velocity_gradient: [[0, 0, 0], [0, 0, 0], [0, 0, -2.0]]}
  energy_ledger:    {}
timestep: {method: rayleigh, safety: 0.01}
""")
    csv = tmp_path / "box.csv"
    hydem("run", "--quiet", "--scene", scene, "--in", sample, "--out", tmp_path / "box.h5", "--steps", 100000,
          "--series", csv, "--every", 10000)
    s = pd.read_csv(csv)
    assert (s["friction_dissipation"] == 0).all() and (s["damping_dissipation"] == 0).all()
    energy = s["elastic_energy"] + s["ledger_kinetic_energy"]
    rel = (s["ledger_residual"].abs() / energy).max()
    print(f"elastic box: max |residual| / (E_el + K) = {rel:.3g} over {int(s['step'].iloc[-1] - s['step'].iloc[0])} steps; "
          f"boundary work {s['boundary_work'].iloc[-1]:.3g} J")
    assert s["boundary_work"].iloc[-1] > 0
    assert rel < 1e-6


def test_ledger_resumes_exactly_after_sigterm(tmp_path, seeded):
    _, full = hydrate_triaxial(tmp_path, seeded, "full")
    out, csv = tmp_path / "cut.h5", tmp_path / "cut.csv"
    args = [HYDEM, *hydrate_args(seeded, out, csv)]
    proc = subprocess.Popen([str(a) for a in args], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    ck = Path(str(out) + ".checkpoint.h5")
    deadline = time.time() + 300
    while time.time() < deadline and not ck.exists() and proc.poll() is None:
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    proc.wait(timeout=120)
    assert proc.returncode == 130, proc.returncode
    r = subprocess.run([str(a) for a in args] + ["--resume"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert Path(csv).read_bytes() == Path(full).read_bytes()


def test_ledger_only_when_declared(tmp_path, seeded):
    csv = tmp_path / "plain.csv"
    r = hydem("triaxial", "--scene", SCENES / "triaxial_hydrate.yaml", "--in", seeded, "--out", tmp_path / "p.h5",
              "--series", csv, "--strain-rate", 100, "--end-strain", 0.001)
    assert "energy_ledger" not in r.stdout
    cols = pd.read_csv(csv).columns
    assert not any(c in cols for c in LEDGER)


@pytest.fixture(scope="module")
def clumped(tmp_path_factory):
    out = tmp_path_factory.mktemp("clumped") / "clumped.h5"
    hydem("pack", "--quiet", "--scene", SCENES / "packing_clumped.yaml", "--count", 200, "--seed", 2,
          "--porosity", 0.45, "--clump-fraction", 0.88, "--out", out)
    return out


def clumped_triaxial(tmp, clumped, name, ledger=True, *sets):
    csv = tmp / f"{name}.csv"
    hydem("triaxial", "--quiet", "--scene", SCENES / "triaxial_clumped.yaml", "--in", clumped, "--out", tmp / f"{name}.h5",
          "--series", csv, "--strain-rate", 100, "--end-strain", 0.01, "--record-every", 0.001,
          *(["--set", "effects.energy_ledger={}"] if ledger else []), *[a for s in sets for a in ("--set", s)])
    return csv


def test_ledger_closes_within_one_percent_over_a_clumped_triaxial(tmp_path, clumped):
    # Rigid clumps: kinetic energy and damping per clump, boundary work carried by the
    # clump centres. Closing needs the kernel's affine slip to be that of the centres too
    # (before: the members' rigid arms slipped with the cell, booking ~3 % of W as friction
    # that no motion did).
    s = pd.read_csv(clumped_triaxial(tmp_path, clumped, "c"))
    later = s[s["eps_a"] >= 0.001]
    W = later["boundary_work"]
    assert (W > 0).all() and (later["friction_dissipation"] > 0).all() and (later["damping_dissipation"] > 0).all()
    rel = (later["ledger_residual"].abs() / W).max()
    print(f"clumped triaxial: max |residual| / W = {rel:.3g}")
    assert rel < 0.01


def test_ledger_closes_within_one_percent_over_a_clumped_triaxial_with_dashpots(tmp_path, clumped):
    # A member's dashpots take its clump's mass and its contact velocity from the clump's
    # motion; their work on the bodies is what the books must find.
    s = pd.read_csv(clumped_triaxial(tmp_path, clumped, "cd", True, "effects.contact_damping={damping_ratio: 0.3}",
                                     "timestep.method=stiffness", "timestep.safety=1.0"))
    later = s[s["eps_a"] >= 0.001]
    W = later["boundary_work"]
    rel = (later["ledger_residual"].abs() / W).max()
    print(f"clumped triaxial with dashpots: max |residual| / W = {rel:.3g}; dashpots "
          f"{later['viscous_dissipation'].iloc[-1] / W.iloc[-1]:.4f} W")
    assert rel < 0.01 and (later["viscous_dissipation"] > 0).all()


@pytest.mark.parametrize("scene", ["hydrate", "clumped"])
def test_declaring_the_ledger_leaves_the_motion_bit_identical(tmp_path, seeded, clumped, scene):
    # The ledger only observes: the same run with and without it records the same bits
    # (it once damped clump members twice, as spheres and as bodies).
    if scene == "hydrate":
        on, off = (hydrate_triaxial(tmp_path, seeded, name, ledger)[1] for name, ledger in (("on", True), ("off", False)))
    else:
        on, off = (clumped_triaxial(tmp_path, clumped, name, ledger) for name, ledger in (("on", True), ("off", False)))
    on, off = pd.read_csv(on, dtype=str), pd.read_csv(off, dtype=str)  # text: bit for bit
    assert list(off.columns) == [c for c in on.columns if c not in LEDGER]
    pd.testing.assert_frame_equal(on[off.columns], off)
