# The cross-check's contact probe (run by tools/cross_check_yade.sh as `yade -n -x`):
# one sand-hydrate pair at a small overlap in YADE's Hertz-Mindlin, its normal and
# tangential stiffness printed next to hydem's closed forms (solver/effects/
# hertz_mindlin.hpp) for the job's materials, so the page states how the two codes
# combine the materials as a measurement. The job is a JSON file named by HYDEM_YADE_JOB.
import json
import math
import os

job = json.load(open(os.environ["HYDEM_YADE_JOB"]))
m = job["materials"]
mats = {}
for name in ("sand", "hydrate"):
    g, nu = m[name]["shear_modulus"], m[name]["poisson"]
    mats[name] = O.materials.append(FrictMat(young=2 * g * (1 + nu), poisson=nu, density=m[name]["density"],
                                             frictionAngle=math.atan(0.5)))
R1, R2, u = 1.0e-4, 2.0e-5, 1.0e-8
O.bodies.append(utils.sphere((0, 0, 0), R1, material=mats["sand"]))
O.bodies.append(utils.sphere((R1 + R2 - u, 0, 0), R2, material=mats["hydrate"]))
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_MindlinPhys()],
                             [Law2_ScGeom_MindlinPhys_Mindlin()]),
             NewtonIntegrator(damping=0)]
O.dt = 1e-12
O.run(1, True)
phys = O.interactions[0, 1].phys
s, h = m["sand"], m["hydrate"]
r_star = R1 * R2 / (R1 + R2)
e = lambda x: 2 * x["shear_modulus"] * (1 + x["poisson"])
e_star = 1 / ((1 - s["poisson"] ** 2) / e(s) + (1 - h["poisson"] ** 2) / e(h))
g_star = 1 / ((2 - s["poisson"]) / s["shear_modulus"] + (2 - h["poisson"]) / h["shear_modulus"])
kn, kt = 2 * e_star * math.sqrt(r_star * u), 8 * g_star * math.sqrt(r_star * u)
with open(job["probe"], "w") as f:
    f.write(f"kn_yade {phys.kn!r}\nkn_hydem {kn!r}\nks_yade {phys.ks!r}\nks_hydem {kt!r}\n")
