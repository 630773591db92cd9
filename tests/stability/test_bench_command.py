"""`hydem bench` as a user runs it: both scenes at 1 and 2 threads with the bench's own
bit-identity check, the time step and skin it prints (which bench/liggghts_side_by_side.sh
hands to LIGGGHTS) against the scene's Rayleigh rule, scene overrides echoed and
validated, and the LIGGGHTS deck written from those numbers (no LIGGGHTS needed)."""
import math
import re
import subprocess
import sys

import pytest
import yaml

from conftest import ROOT, SCENES, hydem, run_hydem

PACKING = ROOT / "data" / "sand1300_loose.txt"
SCENE = SCENES / "bench_triaxial.yaml"


def approx(x):
    return pytest.approx(x, rel=1e-6)  # the bench prints 7 significant digits


def short_bench(*extra):
    return hydem("bench", "--skip-seeded", "--packing", PACKING, "--scene", SCENE, "--steps", 20, "--warmup", 5,
                 "--hydrates", 300, "--threads", "1,2", *extra).stdout


def sand_material(path=SCENE):
    scene = yaml.safe_load(path.read_text())
    mat = scene["materials"][scene["groups"]["sand"]["material"]]
    # float(): PyYAML reads YAML 1.1, where 3.0e10 (no sign in the exponent) is a string.
    return {k: float(v) for k, v in mat.items()}, scene


def smallest_radius():
    return min(float(line.split()[3]) for line in PACKING.read_text().splitlines()[1:] if line.strip())


def printed_step_and_skin(out):
    m = re.search(r"^time step (\S+) s, neighbor skin (\S+) m$", out, re.M)
    assert m, out
    return float(m.group(1)), float(m.group(2))


def test_bench_runs_both_scenes_bit_identically_and_prints_the_scene_step():
    out = short_bench()
    assert "(a) sand packing: 1300 particles" in out
    b = re.search(r"\(b\) sand \+ small spheres: (\d+) particles", out)
    assert b and int(b.group(1)) > 1300, out
    assert out.count("final states bit-identical across thread counts: yes") == 2, out
    rates = re.findall(r"^\s+([12])\s+([0-9.e+]+)\s", out, re.M)
    assert [t for t, _ in rates] == ["1", "2", "1", "2"], out
    assert all(float(r) > 0 for _, r in rates)
    mat, scene = sand_material()
    # Rayleigh time of the smallest sand sphere times the scene's safety factor (SPEC).
    r = smallest_radius()
    rayleigh = math.pi * r * math.sqrt(mat["density"] / mat["shear_modulus"]) / (0.1631 * mat["poisson"] + 0.8766)
    dt, skin = printed_step_and_skin(out)
    assert dt == approx(float(scene["timestep"]["safety"]) * rayleigh)
    assert skin == approx(float(scene["effects"]["neighbor_list"]["skin"]) * r)


def test_bench_applies_and_echoes_a_scene_override():
    out = short_bench("--set", "effects.coulomb_friction.spring_frame=project")
    assert "scene override: effects.coulomb_friction.spring_frame=project" in out
    assert out.count("final states bit-identical across thread counts: yes") == 2, out


def test_bench_rejects_a_bad_override_by_key():
    r = run_hydem("bench", "--skip-seeded", "--packing", PACKING, "--scene", SCENE, "--steps", 5, "--hydrates", 0,
                  "--set", "effects.coulomb_friction.spring_frame=sideways")
    assert r.returncode == 2, r.stdout + r.stderr
    assert "effects.coulomb_friction.spring_frame" in r.stderr and "rotate, project" in r.stderr, r.stderr


STRAIN_PATH = SCENES / "bench_strain_path.yaml"


def write_deck(out, scene, dt, skin):
    return subprocess.run([sys.executable, str(ROOT / "bench" / "liggghts_deck.py"), "--packing", str(PACKING),
                           "--scene", str(scene), "--dt", repr(dt), "--skin", repr(skin), "--steps", "100",
                           "--out", str(out)], capture_output=True, text=True)


def test_liggghts_deck_refuses_a_servo_scene(tmp_path):
    # LIGGGHTS 3.8 has no stress servo: a deck that left it out timed an unjamming packing.
    r = write_deck(tmp_path, SCENE, 2e-8, 3e-5)
    assert r.returncode != 0
    assert "effects.servo_control" in r.stderr and str(SCENE) in r.stderr, r.stderr
    assert not (tmp_path / "in.bench").exists()


def test_liggghts_deck_carries_the_bench_scene(tmp_path):
    dt, skin = printed_step_and_skin(short_bench())
    assert write_deck(tmp_path, STRAIN_PATH, dt, skin).returncode == 0
    deck = (tmp_path / "in.bench").read_text()
    data = (tmp_path / "sand.data").read_text()
    mat, _ = sand_material(STRAIN_PATH)
    assert "1300 atoms" in data
    atoms = data.split("Atoms\n\n", 1)[1].splitlines()
    assert len(atoms) == 1300
    first = atoms[0].split()
    x, y, z, r = (float(v) for v in PACKING.read_text().splitlines()[1].split())
    assert float(first[2]) == approx(2 * r) and float(first[4]) == approx(x)
    young = float(re.search(r"youngsModulus peratomtype (\S+)", deck).group(1))
    assert young == approx(2 * mat["shear_modulus"] * (1 + mat["poisson"]))
    assert float(re.search(r"^timestep (\S+)$", deck, re.M).group(1)) == approx(dt)
    assert float(re.search(r"^neighbor (\S+) bin$", deck, re.M).group(1)) == approx(skin)
    assert "pair_style gran model hertz tangential history" in deck
    # The scene's strain path, as true strain rates with affine remapping, and the contact
    # count the side-by-side script reads.
    grad = yaml.safe_load(STRAIN_PATH.read_text())["effects"]["cell_deformation"]["velocity_gradient"]
    m = re.search(r"^fix def all deform 1 x trate (\S+) y trate (\S+) z trate (\S+) remap x$", deck, re.M)
    assert m, deck
    assert [float(v) for v in m.groups()] == [float(grad[a][a]) for a in range(3)]
    assert "thermo_style custom step atoms c_contact_sum" in deck


SEEDED_STRAIN_PATH = SCENES / "bench_seeded_strain_path.yaml"


def seeded_bench_args(folder):
    return ("bench", "--seeded", 0.2, "--seeded-only", "--seeded-scene", SEEDED_STRAIN_PATH, "--hydrates", 0,
            "--steps", 2, "--warmup", 0, "--threads", 1, "--write-seeded", folder)


def write_seeded(folder):
    """The seeded k = 0.2 sample the bench saves: (bench output, path, hydrate friction, particles)."""
    out = hydem(*seeded_bench_args(folder)).stdout
    m = re.search(r"^seeded sample written: (\S+) \(k = 0.2, hydrate friction (\S+)\)$", out, re.M)
    assert m, out
    n = int(re.search(r"^\(s0.2\) seeded k = 0.2, delta = (\S+) .*: (\d+) particles$", out, re.M).group(2))
    return out, m.group(1), float(m.group(2)), n


def test_bench_saves_the_seeded_sample_it_measures_and_never_replaces_it(tmp_path):
    folder = tmp_path / "new"  # made if missing
    out, path, _, n = write_seeded(folder)
    assert path == str(folder / "seeded_k0.2.h5"), out
    assert "(a) sand packing" not in out  # --seeded-only
    info = hydem("info", path).stdout
    assert str(n) in info, info
    again = run_hydem(*seeded_bench_args(folder))
    assert again.returncode != 0 and "refusing to overwrite" in again.stderr and "seeded_k0.2.h5" in again.stderr


def test_bench_names_the_option_and_folder_it_cannot_write_to(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    r = run_hydem(*seeded_bench_args(blocker / "sub"))
    assert r.returncode != 0
    assert "--write-seeded" in r.stderr and str(blocker / "sub") in r.stderr, r.stderr


def test_liggghts_deck_of_a_seeded_state_has_one_type_per_group(tmp_path):
    _, state, delta, n = write_seeded(tmp_path)
    r = subprocess.run([sys.executable, str(ROOT / "bench" / "liggghts_deck.py"), "--state", state,
                        "--scene", str(SEEDED_STRAIN_PATH), "--friction", f"hydrate={delta!r}", "--dt", "2e-8",
                        "--skin", "1e-5", "--steps", "100", "--out", str(tmp_path / "deck")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    deck = (tmp_path / "deck" / "in.bench").read_text()
    data = (tmp_path / "deck" / "sand.data").read_text()
    assert f"{n} atoms\n2 atom types" in data
    atoms = [l.split() for l in data.split("Atoms\n\n", 1)[1].splitlines()]
    assert len(atoms) == n
    scene = yaml.safe_load(SEEDED_STRAIN_PATH.read_text())
    sand, hyd = (scene["materials"][m] for m in ("sand", "hydrate"))
    scale = float(scene["effects"]["mass_scaling"]["hydrate"])
    # The hydrates are type 2 with the scene's mass scaling in their density, as hydem
    # scales both mass and inertia; the sand keeps its own.
    densities = {a[1]: float(a[3]) for a in atoms}
    assert densities == {"1": approx(float(sand["density"])), "2": approx(scale * float(hyd["density"]))}
    assert sum(a[1] == "1" for a in atoms) == 1300
    young = [float(v) for v in re.search(r"youngsModulus peratomtype (\S+) (\S+)", deck).groups()]
    assert young == [approx(2 * float(m["shear_modulus"]) * (1 + float(m["poisson"]))) for m in (sand, hyd)]
    # Pair friction: the smaller of the two, with the hydrate's at the bench's delta.
    mu = [float(v) for v in re.search(r"coefficientFriction peratomtypepair 2 (.*)$", deck, re.M).group(1).split()]
    assert mu == [approx(float(sand["friction"])), approx(delta), approx(delta), approx(delta)]
    box = [float(l.split()[1]) for l in data.splitlines() if l.endswith("hi")]
    assert all(0 <= float(a[4 + d]) < box[d] for a in atoms for d in range(3))  # wrapped into the box


def test_thread_busy_splits_each_stage_by_thread():
    out = hydem("bench", "--skip-seeded", "--packing", PACKING, "--scene", SCENE, "--steps", 50, "--warmup", 5,
                "--hydrates", 0, "--threads", "1,2", "--thread-busy").stdout
    lines = [l for l in out.splitlines() if "thread busy [us/step]:" in l]
    assert len(lines) == 2, out  # one per thread count
    one, two = lines
    stages = dict(re.findall(r"(\w+) ([0-9.]+ \[[0-9. ]+\])", two))
    for name in ("neighbor_list", "contact_forces", "local_damping", "translation", "rotation"):
        wall, busy = stages[name].split(" ", 1)
        times = [float(b) for b in busy.strip("[]").split()]
        assert len(times) == 2, two  # one busy time per thread
        assert all(0 < b <= float(wall) * 1.05 + 0.1 for b in times), two  # inside the stage's wall time
    # At 1 thread the regions run inline and keep no busy times: walls only.
    assert "[" not in one.split(":", 1)[1], one


def test_rounds_print_each_thread_counts_median_run_and_its_range():
    out = hydem("bench", "--skip-seeded", "--packing", PACKING, "--scene", SCENE, "--steps", 20, "--warmup", 5,
                "--hydrates", 0, "--threads", "1,2", "--rounds", 3).stdout
    rows = re.findall(r"^\s+([12])\s+([0-9.e+]+)\s.*\n\s+median of 3 runs; particle-st/s from (\S+) to (\S+)$",
                      out, re.M)
    assert [t for t, *_ in rows] == ["1", "2"], out
    for _, rate, low, high in rows:
        assert float(low) * (1 - 1e-3) <= float(rate) <= float(high) * (1 + 1e-3), out
    # All six runs, not only the medians, end in the same state.
    assert "final states bit-identical across thread counts: yes" in out, out
    r = run_hydem("bench", "--skip-seeded", "--packing", PACKING, "--scene", SCENE, "--steps", 5, "--hydrates", 0, "--rounds", 0)
    assert r.returncode != 0 and "--rounds" in r.stderr, r.stderr


def test_bench_measures_the_seeded_samples_first_with_the_delta_hydem_alpha_gives(tmp_path):
    # The seeded sample is the one `hydem seed` makes from the imported packing, run with
    # the delta giving 50 % participation; both thread counts end in the same state.
    out = hydem("bench", "--packing", PACKING, "--seeded", "0.3", "--steps", 10, "--warmup", 2, "--hydrates", 0,
                "--threads", "1,2").stdout
    first = out.split("\n\n")[1]
    m = re.match(r"\(s0\.3\) seeded k = 0\.3, delta = ([0-9.]+) \(P = 50 %\), (\d+) hydrates: (\d+) particles", first)
    assert m, out
    hydem("import", PACKING, "--out", tmp_path / "sand.h5")
    seeded = hydem("seed", "--in", tmp_path / "sand.h5", "--k", "0.3", "--out", tmp_path / "k.h5").stdout
    assert int(re.search(r"hydrates placed\s+(\d+)", seeded).group(1)) == int(m.group(2))
    alpha = hydem("alpha", tmp_path / "k.h5", "--participation", "0.5").stdout
    assert float(re.search(r"delta for participation 0.5: ([0-9.]+)", alpha).group(1)) == pytest.approx(float(m.group(1)), abs=6e-5)
    assert int(m.group(3)) == 1300 + int(m.group(2))
    rows = re.findall(r"^\s+([12])\s+([0-9.e+]+)\s", first, re.M)
    assert [r[0] for r in rows] == ["1", "2"], first
    assert "final states bit-identical across thread counts: yes" in first
    assert re.search(r"^cost per particle-step, \(s0\.3\) / \(a\): [0-9.]+$", out, re.M), out
