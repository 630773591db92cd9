# Shared definitions: config validation, result paths, and the runs each figure needs.
import os

from snakemake.utils import validate

validate(config, "../schemas/config.schema.yaml")

PRESET = config["preset"]
RES = f"results/{PRESET}"
HYDEM = os.path.join(config.get("build_dir", "build"), "hydem")
THREADS = config["threads"]
TX = config["triaxial"]
FIG = config["figures"]


def fmt(x):
    """Numbers in file names: shortest exact form (0.2, 1, 0.5)."""
    return f"{float(x):g}"


def sample_id(density, stress_mpa):
    return f"{density}_{fmt(stress_mpa)}MPa"


def enabled_figures():
    return [name for name, spec in FIG.items() if spec.get("enabled", True)]


def figure_files(name):
    return [f"{RES}/figures/{name}.png", f"{RES}/figures/{name}.pdf"]


# ---- runs per figure: (sample, variant) pairs; variant in
#   clean | k{k}_d{delta} | k{k}_p{P} | k{k}_p{P}_pf0
def runs_for(name):
    f = FIG[name]
    if name == "fig05":
        s = sample_id(f["density"], f["stress_mpa"])
        return [(s, "clean")] + [(s, f"k{fmt(f['k'])}_d{fmt(d)}") for d in f["delta"]]
    if name == "fig06":
        s = sample_id(f["density"], f["stress_mpa"])
        return [(s, "clean")] + [(s, f"k{fmt(k)}_d{fmt(f['delta'])}") for k in f["k"]]
    if name == "fig07":
        s = sample_id(f["density"], f["stress_mpa"])
        return [(s, f"k{fmt(k)}_p{fmt(f['participation'])}") for k in f["k"]]
    if name in ("fig08", "fig10"):
        s = sample_id(f["density"], f["stress_mpa"])
        p = fmt(f["participation"])
        runs = [(s, f"k{fmt(k)}_p{p}{pf}") for k in f["k"] for pf in ("", "_pf0")]
        return runs if name == "fig08" else [(s, "clean")] + runs
    if name == "fig12":
        return [r for r in runs_for("fig10") if r[1] != "clean"]
    if name == "fig09":
        runs = []
        for st in f["stress_mpa"]:
            s = sample_id(f["density"], st)
            runs.append((s, "clean"))
            runs += [(s, f"k{fmt(k)}_d{fmt(f['delta'])}") for k in f["k"]]
        return runs
    if name == "fig11":
        s = sample_id(f["density"], f["stress_mpa"])
        v = f"k{fmt(f['k'])}_d{fmt(f['delta'])}"
        return [(s, "clean"), (s, v), (s, v + "_lock")]
    return []  # fig04 needs seeding only; figs 10 and 12 wait for clumps (issue 6)


def seedings_for(name):
    f = FIG[name]
    if name == "fig04":
        return [(sample_id(d, f["stress_mpa"]), fmt(k)) for d in f["densities"] for k in f["k"]]
    return []


def all_runs():
    """Every triaxial run of the enabled figures plus config extra_runs, in a fixed order."""
    seen, out = set(), []
    wanted = [r for name in enabled_figures() for r in runs_for(name)]
    wanted += [tuple(x) for x in config.get("extra_runs", [])]
    for r in wanted:
        if r not in seen:
            seen.add(r)
            out.append(r)
    return out


def series(run):
    return f"{RES}/triaxial/{run[0]}/{run[1]}.csv"


def metrics(run):
    return f"{RES}/postprocess/metrics/{run[0]}/{run[1]}.csv"


def clump_fraction(sample):
    return config.get("clump_fraction", {}).get(sample.rsplit("_", 1)[0], 0.0)


def sample_params(sample):
    """loose_0.5MPa -> (target porosity, stress in Pa)."""
    density, stress = sample.rsplit("_", 1)
    return config["densities"][density], float(stress[:-3]) * 1e6
