# The cross-code check's YADE side (run by tools/cross_check_yade.sh as
# `yade -n -x tools/yade/triaxial_yade.py`; never a hydem dependency).
# It reads a hydem state file (positions, radii, groups, cell), builds the same
# spheres in YADE's periodic cell with the same materials, Hertz-Mindlin, local damping,
# hydrate mass scaling and time step, settles them under an isotropic stress servo,
# then shears them at a constant axial rate with the lateral stress servo-held, and
# writes one CSV row per record. The servo is hydem's own law (docs/modelling-choices.md):
#   L_kk = clamp(g (sigma_kk - target) / (K_k dt), +-max_rate),  K_k = (1/V) sum k_n d_k^4/|d|^2,
# so both codes hold sigma3 the same way. The job is a JSON file named by HYDEM_YADE_JOB.
import csv
import json
import math
import os
import sys

import h5py
import numpy as np
from yade import utils  # O, Matrix3, Vector3 and the engine classes are yade's globals

job = json.load(open(os.environ["HYDEM_YADE_JOB"]))
state = h5py.File(job["state"], "r")
H = state["cell/H"][()]
x = state["particles/x"][()]
radius = state["particles/radius"][()]
group = state["particles/group"][()]
names = state["particles"].attrs["group_names"]
names = (names.decode() if isinstance(names, bytes) else str(names)).split("\n")

O.periodic = True
O.cell.hSize = Matrix3(*[float(v) for v in H.flatten()])  # columns are the cell vectors, as in hydem
mats = {}
for name in sorted(set(names[g] for g in group)):
    m = job["materials"][name]
    young = 2 * m["shear_modulus"] * (1 + m["poisson"])
    mats[name] = O.materials.append(FrictMat(young=young, poisson=m["poisson"], density=m["density"],
                                             frictionAngle=math.atan(m["friction"]), label=name))
mass_scale = job.get("mass_scaling", {})
for k in range(len(radius)):
    name = names[group[k]]
    b = utils.sphere(Vector3(*[float(v) for v in x[k]]), float(radius[k]), material=mats[name])
    s = mass_scale.get(name, 1.0)
    b.state.mass *= s
    b.state.inertia *= s
    O.bodies.append(b)

gain = job["gain"]
sigma_target = job["sigma3"]
# hydem's settle scene caps the servo at max_strain_rate; its triaxial protocol at
# 10 x the axial rate (shear_max_strain_rate).
phase = {"controlled": [True, True, True], "axial_rate": 0.0, "rate_cap": job["max_strain_rate"]}


def cell_stiffness():
    V = O.cell.volume
    k = np.zeros(3)
    for i in O.interactions:
        if not i.isReal or i.phys.kn <= 0:
            continue
        d = np.array(O.bodies[i.id2].state.pos + O.cell.hSize * i.cellDist - O.bodies[i.id1].state.pos)
        k += i.phys.kn * d**4 / d.dot(d)
    return k / V


stiffness = np.zeros(3)


def servo():
    global stiffness
    if O.iter % job["stiffness_every"] == 0 or not stiffness.any():
        stiffness = cell_stiffness()
    sigma = -np.array(utils.getStress())  # soil sign: compression positive
    L = Matrix3.Zero
    rate_cap = phase["rate_cap"]
    for k in range(3):
        if phase["controlled"][k]:
            err = sigma[k, k] - sigma_target
            K = stiffness[k]
            r = gain * err / (K * O.dt) if K > 0 else math.copysign(rate_cap, err)
            L[k, k] = max(-rate_cap, min(rate_cap, r))
    if not phase["controlled"][2]:
        L[2, 2] = -phase["axial_rate"]
    O.cell.velGrad = L


O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=job["verlet_dist"]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_MindlinPhys()],
                    [Law2_ScGeom_MindlinPhys_Mindlin()]),
    PyRunner(command="servo()", iterPeriod=1),
    NewtonIntegrator(damping=job["damping"]),
]
O.dt = job["dt"]

# Settle: isotropic servo for a fixed number of steps (hydem runs the same count).
O.run(job["settle_steps"], True)

hyd_group = names.index("hydrate") if "hydrate" in names else -1
n_sand = int(sum(1 for g in group if g != hyd_group))


def record(H0, V0, writer):
    Hz = O.cell.hSize[2, 2]
    eps_a = -math.log(Hz / H0)
    eps_v = -math.log(O.cell.volume / V0)
    sigma = -np.array(utils.getStress())
    touching = {}
    for i in O.interactions:
        if not i.isReal or i.phys.normalForce.norm() <= 0:
            continue
        for b in (i.id1, i.id2):
            if group[b] == hyd_group:
                touching[b] = touching.get(b, 0) + 1
    loaded = sum(1 for c in touching.values() if c >= 2)
    q = sigma[2, 2] - 0.5 * (sigma[0, 0] + sigma[1, 1])
    p = np.trace(sigma) / 3
    writer.writerow([O.iter, O.time, eps_a, eps_v, sigma[0, 0], sigma[1, 1], sigma[2, 2], q, p, loaded,
                     utils.unbalancedForce()])
    return eps_a


# Shear: lateral servo, constant axial rate, strains from the start of the shear.
phase.update(controlled=[True, True, False], axial_rate=job["strain_rate"], rate_cap=job["shear_max_strain_rate"])
H0, V0 = O.cell.hSize[2, 2], O.cell.volume
steps_per_record = max(1, int(round(job["record_every"] / job["strain_rate"] / O.dt)))
with open(job["series"], "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["step", "time", "eps_a", "eps_v", "sigma_xx", "sigma_yy", "sigma_zz", "q", "p", "hydrates_loaded",
                "unbalanced_force"])
    eps = record(H0, V0, w)
    while eps < job["end_strain"] - 1e-12:
        O.run(steps_per_record, True)
        eps = record(H0, V0, w)
        f.flush()
        print(f"yade: step {O.iter} eps_a {eps:.4f}", flush=True)
sys.exit(0)
