#!/usr/bin/python3
"""Writes a LIGGGHTS 3.8 input deck for hydem's bench scene (a), for a side-by-side
throughput comparison (bench/liggghts_side_by_side.sh). Not a project dependency.

Same spheres, cell, material (group 'sand' of the scene), strain path of the cell, time
step and neighbor skin as `hydem bench` prints; Hertz-Mindlin with tangential history and
Coulomb friction on both sides. The scene must prescribe the cell's motion (a diagonal
velocity gradient, no stress servo: LIGGGHTS 3.8 has none; config/scenes/bench_strain_path.yaml).
The deck prints the number of contacts ten times per timed run, so that a rate is read
together with the work behind it. What LIGGGHTS has no counterpart for is written into the
deck's header."""
import argparse
import math
import pathlib
import sys

import yaml


def fail(msg):
    sys.exit(f"liggghts_deck.py: {msg}")


def read_packing(path):
    lines = pathlib.Path(path).read_text().splitlines()
    head = lines[0].split()
    if len(head) != 5 or head[:2] != ["#", "cell"]:
        fail(f"{path}: line 1: expected '# cell Lx Ly Lz'")
    cell = [float(v) for v in head[2:5]]
    spheres = []
    for n, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        vals = line.split()
        if len(vals) != 4:
            fail(f"{path}: line {n}: expected 'x y z r'")
        spheres.append([float(v) for v in vals])
    return cell, spheres


def sand_material(scene, scene_path):
    try:
        mat = scene["materials"][scene["groups"]["sand"]["material"]]
        return {k: float(mat[k]) for k in ("shear_modulus", "poisson", "density", "friction")}
    except (KeyError, TypeError) as e:
        fail(f"{scene_path}: key {e}: need groups.sand.material and its shear_modulus, poisson, density, friction")


def strain_rates(scene, scene_path):
    """The cell's diagonal true strain rates [1/s]; the scene may not servo the stress."""
    effects = scene.get("effects") or {}
    if "servo_control" in effects:
        fail(f"{scene_path}: key effects.servo_control: LIGGGHTS 3.8 has no stress servo; "
             "use a scene whose cell follows a prescribed strain path (config/scenes/bench_strain_path.yaml)")
    try:
        grad = effects["cell_deformation"]["velocity_gradient"]
        rates = [[float(v) for v in row] for row in grad]
    except (KeyError, TypeError, ValueError):
        fail(f"{scene_path}: key effects.cell_deformation.velocity_gradient: need a 3x3 list of numbers")
    if len(rates) != 3 or any(len(row) != 3 for row in rates):
        fail(f"{scene_path}: key effects.cell_deformation.velocity_gradient: need a 3x3 list of numbers")
    if any(rates[a][b] != 0.0 for a in range(3) for b in range(3) if a != b):
        fail(f"{scene_path}: key effects.cell_deformation.velocity_gradient: off-diagonal entries must be 0 "
             "(the deck deforms an orthogonal box)")
    return [rates[a][a] for a in range(3)]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--packing", required=True)
    ap.add_argument("--scene", required=True)
    ap.add_argument("--dt", type=float, required=True, help="time step [s], as hydem bench prints it")
    ap.add_argument("--skin", type=float, required=True, help="neighbor skin [m], as hydem bench prints it")
    ap.add_argument("--warmup", type=int, default=200)
    ap.add_argument("--steps", type=int, required=True)
    ap.add_argument("--out", required=True, help="folder for sand.data and in.bench")
    a = ap.parse_args()
    if not (a.dt > 0 and math.isfinite(a.dt)) or not (a.skin > 0 and math.isfinite(a.skin)):
        fail("--dt and --skin must be positive")
    cell, spheres = read_packing(a.packing)
    scene = yaml.safe_load(pathlib.Path(a.scene).read_text())
    m = sand_material(scene, a.scene)
    rates = strain_rates(scene, a.scene)
    deform = " ".join(f"{axis} trate {r:.9g}" for axis, r in zip("xyz", rates) if r != 0.0)
    young = 2.0 * m["shear_modulus"] * (1.0 + m["poisson"])
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "sand.data", "w") as f:
        f.write(f"hydem bench scene (a) from {a.packing}\n\n{len(spheres)} atoms\n1 atom types\n\n")
        for length, axis in zip(cell, "xyz"):
            f.write(f"0 {length:.12e} {axis}lo {axis}hi\n")
        f.write("\nAtoms\n\n")  # atom_style granular: id type diameter density x y z
        for k, (x, y, z, r) in enumerate(spheres, start=1):
            f.write(f"{k} 1 {2 * r:.12e} {m['density']:.6g} {x:.12e} {y:.12e} {z:.12e}\n")
    deck = f"""# hydem bench scene (a) for LIGGGHTS 3.8 (written by bench/liggghts_deck.py).
# Same as hydem: spheres, periodic cell, E = 2G(1+nu) = {young:.6g} Pa, nu, density, friction,
# time step, neighbor skin, Hertz normal + Mindlin tangential spring with history, Coulomb cap,
# sphere rotation, the cell's strain path (true strain rates {", ".join(f"{r:g}" for r in rates)} /s, positions
# remapped affinely).
# Different: LIGGGHTS' Hertz model needs a coefficient of restitution (viscous damping, 0.9
# here; hydem's scene has none) and has no local (Cundall) damping; LIGGGHTS' relative
# velocity at a contact leaves out the cell's affine velocity across the pair. Work per step
# is therefore close but not equal: the thermo lines give the contacts behind the rate.
atom_style granular
atom_modify map array
boundary p p p
newton off
communicate single vel yes
units si
hard_particles yes
processors * * *
read_data sand.data
neighbor {a.skin:.9e} bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype {young:.9e}
fix m2 all property/global poissonsRatio peratomtype {m['poisson']}
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.9
fix m4 all property/global coefficientFriction peratomtypepair 1 {m['friction']}
pair_style gran model hertz tangential history
pair_coeff * *
timestep {a.dt:.9e}
fix integr all nve/sphere
{f"fix def all deform 1 {deform} remap x" if deform else "# the scene holds the cell still"}
compute contacts all contact/atom
compute contact_sum all reduce sum c_contacts
thermo_style custom step atoms c_contact_sum
thermo {max(a.steps // 10, 1)}
run {a.warmup}
run {a.steps}
"""
    (out / "in.bench").write_text(deck)


if __name__ == "__main__":
    main()
