#!/usr/bin/python3
"""Writes a LIGGGHTS 3.8 input deck for a hydem bench scene, for a side-by-side
throughput comparison (bench/liggghts_side_by_side.sh). Not a project dependency.

The spheres come from a text packing (--packing, all of group 'sand': bench scene (a)) or
from a hydem state file (--state, e.g. a seeded sample that `hydem bench --write-seeded`
saved), one atom type per group, each with its material from the scene (--friction
MATERIAL=VALUE overrides a friction, as the bench does with each seeding's delta; the
scene's mass_scaling multiplies the density, as hydem scales both mass and inertia).
Same cell, strain path, time step and neighbor skin as `hydem bench` prints; Hertz-Mindlin
with tangential history and Coulomb friction (the smaller of the two) on both sides. The
scene must prescribe the cell's motion (a diagonal velocity gradient, no stress servo:
LIGGGHTS 3.8 has none; config/scenes/bench_strain_path.yaml,
bench_seeded_strain_path.yaml). The deck prints the number of contacts ten times per
timed run, so that a rate is read together with the work behind it. What LIGGGHTS has no
counterpart for is written into the deck's header."""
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


def read_state(path):
    """Cell edges and spheres (x, y z, r, group index) of a hydem state file, and its group names."""
    import h5py  # only this input needs it

    try:
        with h5py.File(path, "r") as f:
            H = f["cell/H"][()]
            x, r, g = f["particles/x"][()], f["particles/radius"][()], f["particles/group"][()]
            names = f["particles"].attrs["group_names"]
    except (OSError, KeyError) as e:
        fail(f"{path}: not a hydem state file ({e})")
    names = (names.decode() if isinstance(names, bytes) else str(names)).split("\n")
    if any(H[a][b] != 0.0 for a in range(3) for b in range(3) if a != b):
        fail(f"{path}: key /cell/H: the cell must be rectangular (LIGGGHTS' box is orthogonal here)")
    cell = [float(H[a][a]) for a in range(3)]
    # Wrapped into [0, L): the state's positions are wrapped at neighbor rebuilds only.
    spheres = [[float(p[a]) % cell[a] for a in range(3)] + [float(rad), int(gi)] for p, rad, gi in zip(x, r, g)]
    return cell, spheres, names


def group_materials(scene, scene_path, groups, friction):
    """One material per group (shear_modulus, poisson, density x mass scaling, friction)."""
    scaling = (scene.get("effects") or {}).get("mass_scaling") or {}
    out = []
    for g in groups:
        try:
            name = scene["groups"][g]["material"]
            mat = scene["materials"][name]
            m = {k: float(mat[k]) for k in ("shear_modulus", "poisson", "density", "friction")}
        except (KeyError, TypeError, ValueError) as e:
            fail(f"{scene_path}: key {e}: need groups.{g}.material and its shear_modulus, poisson, density, friction")
        if name in friction:
            m["friction"] = friction[name]
        factor = float(scaling.get(name, 1.0))
        m["density"] *= factor
        m["scaled"] = f" (x{factor:g}, the scene's mass_scaling)" if factor != 1.0 else ""
        m["name"] = name
        out.append(m)
    return out


def parse_friction(items):
    out = {}
    for item in items:
        name, _, value = item.partition("=")
        try:
            out[name] = float(value)
        except ValueError:
            fail(f"--friction {item}: expected MATERIAL=VALUE")
        if not (0 <= out[name] < math.inf):
            fail(f"--friction {item}: must be >= 0")
    return out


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
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--packing", help="text packing '# cell Lx Ly Lz' + 'x y z r' (all group 'sand')")
    src.add_argument("--state", help="hydem state file (HDF5), one atom type per group")
    ap.add_argument("--friction", action="append", default=[], metavar="MATERIAL=VALUE",
                    help="override a material's friction (repeatable)")
    ap.add_argument("--scene", required=True)
    ap.add_argument("--dt", type=float, required=True, help="time step [s], as hydem bench prints it")
    ap.add_argument("--skin", type=float, required=True, help="neighbor skin [m], as hydem bench prints it")
    ap.add_argument("--warmup", type=int, default=200)
    ap.add_argument("--steps", type=int, required=True)
    ap.add_argument("--out", required=True, help="folder for sand.data and in.bench")
    a = ap.parse_args()
    if not (a.dt > 0 and math.isfinite(a.dt)) or not (a.skin > 0 and math.isfinite(a.skin)):
        fail("--dt and --skin must be positive")
    if a.packing:
        cell, spheres = read_packing(a.packing)
        spheres = [sp + [0] for sp in spheres]
        groups, source = ["sand"], a.packing
    else:
        cell, spheres, names = read_state(a.state)
        source = a.state
        present = sorted({sp[4] for sp in spheres})
        if any(g >= len(names) for g in present):
            fail(f"{a.state}: key /particles/group: index beyond the group_names attribute")
        groups = [names[g] for g in present]
        type_of = {g: t for t, g in enumerate(present, start=1)}
        spheres = [sp[:4] + [type_of[sp[4]] - 1] for sp in spheres]
    scene = yaml.safe_load(pathlib.Path(a.scene).read_text())
    mats = group_materials(scene, a.scene, groups, parse_friction(a.friction))
    rates = strain_rates(scene, a.scene)
    deform = " ".join(f"{axis} trate {r:.9g}" for axis, r in zip("xyz", rates) if r != 0.0)
    young = [2.0 * m["shear_modulus"] * (1.0 + m["poisson"]) for m in mats]
    n_types = len(mats)
    pair_friction = " ".join(f"{min(p['friction'], q['friction']):.9g}" for p in mats for q in mats)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "sand.data", "w") as f:
        f.write(f"hydem bench spheres from {source}\n\n{len(spheres)} atoms\n{n_types} atom types\n\n")
        for length, axis in zip(cell, "xyz"):
            f.write(f"0 {length:.12e} {axis}lo {axis}hi\n")
        f.write("\nAtoms\n\n")  # atom_style granular: id type diameter density x y z
        for k, (x, y, z, r, t) in enumerate(spheres, start=1):
            f.write(f"{k} {t + 1} {2 * r:.12e} {mats[t]['density']:.9g} {x:.12e} {y:.12e} {z:.12e}\n")
    types = "".join(f"\n#   type {t} = group {g}, {m['name']}: E = 2G(1+nu) = {e:.6g} Pa, nu {m['poisson']:g}, "
                      f"density {m['density']:.6g}{m['scaled']}, friction {m['friction']:.6g}"
                      for t, (g, m, e) in enumerate(zip(groups, mats, young), start=1))
    deck = f"""# hydem bench spheres for LIGGGHTS 3.8 (written by bench/liggghts_deck.py from {source}).
# Same as hydem: spheres, periodic cell, materials (one atom type per group):{types}
# pair friction the smaller of the two, time step, neighbor skin, Hertz normal + Mindlin
# tangential spring with history, Coulomb cap, sphere rotation, the cell's strain path (true
# strain rates {", ".join(f"{r:g}" for r in rates)} /s, positions remapped affinely).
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
fix m1 all property/global youngsModulus peratomtype {" ".join(f"{e:.9e}" for e in young)}
fix m2 all property/global poissonsRatio peratomtype {" ".join(f"{m['poisson']:.9g}" for m in mats)}
fix m3 all property/global coefficientRestitution peratomtypepair {n_types} {" ".join(["0.9"] * n_types * n_types)}
fix m4 all property/global coefficientFriction peratomtypepair {n_types} {pair_friction}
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
