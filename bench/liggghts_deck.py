#!/usr/bin/python3
"""Writes a LIGGGHTS 3.8 input deck for hydem's bench scene (a), for a side-by-side
throughput comparison (bench/liggghts_side_by_side.sh). Not a project dependency.

Same spheres, cell, material (group 'sand' of the scene), time step and neighbor skin as
`hydem bench` prints; Hertz-Mindlin with tangential history and Coulomb friction on both
sides. What LIGGGHTS 3.8 has no counterpart for is written into the deck's header."""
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


def axial_rate(scene):
    try:
        return float(scene["effects"]["cell_deformation"]["velocity_gradient"][2][2])
    except (KeyError, TypeError, IndexError):
        return 0.0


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
# sphere rotation, axial compression of the cell at the scene's rate.
# Different: LIGGGHTS' Hertz model needs a coefficient of restitution (viscous damping, 0.9
# here; hydem's scene has none) and has no local (Cundall) damping and no stress servo (the
# lateral cell sides stay fixed). Work per step is therefore close but not equal.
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
fix def all deform 1 z erate {axial_rate(scene)} remap v
thermo {max(a.steps, 1)}
run {a.warmup}
run {a.steps}
"""
    (out / "in.bench").write_text(deck)


if __name__ == "__main__":
    main()
