"""Snakemake script: key numbers of one triaxial run -> one-row CSV.

Inputs: the run's series and final state; the seeded state (from the state's
provenance command) gives S_h, hydrate count and the participation at the run's delta.
"""
import re
import sys
from pathlib import Path

import h5py
import numpy as np
import pandas as pd
import yaml

sys.path.insert(0, snakemake.scriptdir if "snakemake" in globals() else str(Path(__file__).parent))  # noqa: F821
from triaxial_metrics import metrics  # noqa: E402


def scene_friction(scene_yaml: str) -> float:
    mats = yaml.safe_load(scene_yaml).get("materials", {})
    return float(mats["hydrate"]["friction"]) if "hydrate" in mats else float("nan")


def seeded_numbers(state_path: str, delta: float):
    with h5py.File(state_path, "r") as f:
        if "hydrates" not in f:
            return 0, 0.0, float("nan")
        ta = f["hydrates/tan_alpha"][()]
        prot = f["protocol"].attrs
        sh = float(prot["saturation"]) if "saturation" in prot else float("nan")
        return len(ta), sh, float(np.mean(ta <= delta)) if len(ta) else float("nan")


def main(series, state, out, sample, variant, realization):
    row = {"sample": sample, "variant": variant, "realization": int(realization)}
    m = re.match(r"k([0-9.]+)_", variant)
    row["k"] = float(m.group(1)) if m else 0.0
    with h5py.File(state, "r") as f:
        prov = f["provenance"].attrs
        scene = prov["scene"].decode() if isinstance(prov["scene"], bytes) else str(prov["scene"])
        command = prov["command"].decode() if isinstance(prov["command"], bytes) else str(prov["command"])
        inertial = float(f["protocol"].attrs.get("inertial_number", float("nan")))
    seeded = re.search(r"--in (\S+)", command).group(1)
    delta = scene_friction(scene) if variant != "clean" else float("nan")
    row["delta"] = delta
    n, sh, part = seeded_numbers(seeded, delta) if variant != "clean" else (0, 0.0, float("nan"))
    row.update({"hydrates": n, "S_h": sh, "participation": part, "inertial_number": inertial})
    row.update(metrics(pd.read_csv(series)))
    pd.DataFrame([row]).to_csv(out, index=False, float_format="%.10g")


if __name__ == "__main__" and "snakemake" in globals():
    sm = snakemake  # noqa: F821
    sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
    main(sm.input.series, sm.input.state, sm.output[0], sm.wildcards.sample, sm.wildcards.variant, sm.wildcards.r)
