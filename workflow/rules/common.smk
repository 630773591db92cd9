# Shared definitions: config validation, result paths, and the runs each figure needs.
import os
import re

from snakemake.utils import validate

validate(config, "../schemas/config.schema.yaml")

PRESET = config["preset"]
RES = f"results/{PRESET}"
HYDEM = os.path.join(config.get("build_dir", "build"), "hydem")
THREADS = config["threads"]
TX = config["triaxial"]
FIG = config["figures"]
# Independent realizations: realization r packs its own sand (seed sand.seed + r - 1) at
# every density and stress, and every variant of r is seeded on that skeleton (a paired
# design). Every run, seeding and packing of r lives under {RES}/r{r}/.
REALIZATIONS = list(range(1, int(config.get("realizations", 1)) + 1))
RR = f"{RES}/r{{r}}"


def sand_seed(r):
    """The packing seed of realization r."""
    return int(config["sand"]["seed"]) + int(r) - 1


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
        return [(s, "clean"), (s, v), (s, f"{v}_lock")]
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


def stop_after_peak(sample, variant):
    """A hydrate run stops `stop_after_peak` past its peak only if every figure that uses
    it declares that distance (runs that feed only peak states, e.g. Fig. 9's), and it is
    not an extra run; otherwise (0) it runs to the end strain. Clean sand is never
    stopped: loose clean sand hardens to its critical state, so its highest q comes late
    (bench/log.md, "Fig. 9's hydrate runs stop 3 % past their peak")."""
    run = (sample, variant)
    if variant == "clean" or run in [tuple(x) for x in config.get("extra_runs", [])]:
        return 0.0
    users = [name for name in enabled_figures() if run in runs_for(name)]
    distances = {float(FIG[name].get("stop_after_peak", 0)) for name in users}
    return distances.pop() if len(distances) == 1 else 0.0


def series(run, r):
    return f"{RES}/r{r}/triaxial/{run[0]}/{run[1]}.csv"


def metrics(run, r):
    return f"{RES}/r{r}/postprocess/metrics/{run[0]}/{run[1]}.csv"


def triaxial_timing(run, r):
    return f"{RES}/logs/r{r}/triaxial/{run[0]}/{run[1]}.time.tsv"


def every_realization(paths_of):
    """paths_of(r) for each realization, realization-minor: [x(r1), x(r2), ..., y(r1), ...]
    for paths_of returning [x, y, ...]."""
    per_r = [paths_of(r) for r in REALIZATIONS]
    return [p for group in zip(*per_r) for p in group]


def clump_fraction(sample):
    return config.get("clump_fraction", {}).get(sample.rsplit("_", 1)[0], 0.0)


def sample_params(sample):
    """loose_0.5MPa -> (target porosity, stress in Pa)."""
    density, stress = sample.rsplit("_", 1)
    return config["densities"][density], float(stress[:-3]) * 1e6


def strain_rate_for(inertial, sample, scene):
    """The axial strain rate of an inertial number I = rate d_mean sqrt(rho / sigma3), with
    d_mean of the configured size distribution and rho the scene's sand density."""
    import yaml

    rho = yaml.safe_load(open(scene))["materials"]["sand"]["density"]
    d_mean = 0.5 * (config["sand"]["d_min"] + config["sand"]["d_max"])
    return inertial / (d_mean * (rho / sample_params(sample)[1]) ** 0.5)


# ---- triaxial runs: inputs and command settings of a (sample, variant)
# clean | k<K>_d<DELTA>[_lock] | k<K>_p<P>[_pf0][_lock]; _lock: hydrates translate only
VARIANT = re.compile(r"^(clean|k(?P<k>[0-9.]+)_(d(?P<d>[0-9.]+)|p(?P<p>[0-9.]+)(?P<pf0>_pf0)?)(?P<lock>_lock)?)$")


def triaxial_inputs(w):
    m = VARIANT.match(w.variant)
    if not m:
        raise ValueError(f"triaxial: variant '{w.variant}' is not clean | k<K>_d<DELTA>[_lock] | k<K>_p<P>[_pf0][_lock]")
    ins = {"hydem": ancient(HYDEM)}
    rr = f"{RES}/r{w.r}"
    clumped = "_clumped" if clump_fraction(w.sample) > 0 else ""
    if m.group(1) == "clean":
        ins["state"] = f"{rr}/packing/{w.sample}.h5"
        ins["scene"] = f"config/scenes/triaxial{clumped}.yaml"
        return ins
    k = m.group("k")
    if m.group("lock") and clumped:
        raise ValueError("triaxial: the rotation lock on clumped samples has no scene yet")
    ins["scene"] = ("config/scenes/triaxial_hydrate_locked.yaml" if m.group("lock")
                    else f"config/scenes/triaxial_hydrate{clumped}.yaml")
    if m.group("d") is not None:
        ins["state"] = f"{rr}/seeding/{w.sample}/k{k}.h5"
    else:
        p = m.group("p")
        ins["delta"] = f"{rr}/seeding/{w.sample}/k{k}_p{p}.delta"
        ins["state"] = (f"{rr}/seeding/{w.sample}/k{k}_p{p}_pf0.h5" if m.group("pf0")
                        else f"{rr}/seeding/{w.sample}/k{k}.h5")
    return ins


# The solver's default watchdog limit (GuardSettings, solver/core/guards.hpp), not passed so that
# the 1 MPa runs keep their command; the smoke test fails if the two drift apart.
SOLVER_MAX_OVERLAP = 0.5


def watchdog_limit(sample):
    """Overlap limit for a sample's triaxial runs: loaded contacts overlap as sigma^(2/3)
    (Hertz), so the limit follows the confining stress from its 1 MPa value, capped
    (docs/robustness.md). None: the solver's default applies (not passed)."""
    wd = config.get("watchdog_overlap")
    if not wd:
        return None
    sigma3 = sample_params(sample)[1]
    lim = float(f"{min(wd['max'], wd['at_1mpa'] * max(1.0, sigma3 / 1e6) ** (2.0 / 3.0)):.3g}")
    return None if lim == SOLVER_MAX_OVERLAP else lim


def timestep_sets(ts):
    """A config `timestep` as --set values. The Rayleigh rule is the scenes' own method, so
    only its safety is passed (the command a Rayleigh run had before the preset moved to
    the stiffness rule, so that its finished jobs stay valid)."""
    if ts["method"] == "rayleigh":
        return [f"timestep.safety={ts['safety']}"]
    return [f"timestep.method={ts['method']}", f"timestep.safety={ts['safety']}"]


# The triaxial command of a study's run (rolling_study, quasi_static): the rule's params give
# sigma3, rate, end, stop, record, checkpoint and sets.
STUDY_TRIAXIAL = (
    "{input.hydem} triaxial --scene {input.scene} --in {input.state} --sigma3 {params.sigma3} "
    "--strain-rate {params.rate} --end-strain {params.end} --stop-after-peak {params.stop} "
    "--record-every {params.record} --checkpoint-every {params.checkpoint} {params.sets} --threads {threads} --resume --overwrite "
    "--out {output.state} --series {output.series} > {log} 2>&1")


def study_run_sets(section, own, mass, after=()):
    """The --set values of a study's run on its hydrate case (rolling_study, quasi_static):
    the study's step rule, its own settings `own`, the case's hydrate friction, the
    sample's watchdog limit, the hydrate mass scaling (when not 1) and `after`."""
    delta = VARIANT.match(section["variant"]).group("d")
    sets = timestep_sets(section.get("timestep", TX["timestep"])) + list(own) + [f"materials.hydrate.friction={delta}"]
    lim = watchdog_limit(section["sample"])
    if lim is not None:
        sets.append(f"guards.max_overlap={lim}")
    if mass != 1:  # declares the effect (whole entry)
        sets.append(f"'effects.mass_scaling={{hydrate: {fmt(mass)}}}'")
    return " ".join(f"--set {s}" for s in list(sets) + list(after))


def triaxial_sets(w, input):
    m = VARIANT.match(w.variant)
    sets = timestep_sets(TX["timestep"]) + [f"effects.local_damping.coefficient={TX['damping']}"]
    lim = watchdog_limit(w.sample)
    if lim is not None:
        sets.append(f"guards.max_overlap={lim}")
    if m.group(1) != "clean":
        delta = m.group("d") if m.group("d") is not None else f"$(cat {input.delta})"
        sets.append(f"materials.hydrate.friction={delta}")
        if TX["hydrate_mass_scaling"] != 1:  # declares the effect (whole entry)
            sets.append(f"'effects.mass_scaling={{hydrate: {TX['hydrate_mass_scaling']}}}'")
    return " ".join(f"--set {s}" for s in sets)


# ---- figures
def enabled_runs(name):
    """A figure's runs, or none when the config disables it."""
    return runs_for(name) if name in enabled_figures() else []


def fig_runs(name):
    """Every realization's series of each of the figure's runs (realization-minor)."""
    return every_realization(lambda r: [series(run, r) for run in runs_for(name)])


def fig_metrics(name):
    return every_realization(lambda r: [metrics(run, r) for run in runs_for(name)])


def fig_labels(name):
    """'sample/variant' of each series of fig_runs (the same label for each realization)."""
    return [f"{run[0]}/{run[1]}" for run in runs_for(name) for _ in REALIZATIONS]


def fig_sample(name):
    return sample_id(FIG[name]["density"], FIG[name]["stress_mpa"])


def fig_alpha(name):
    if name == "fig04":
        return every_realization(lambda r: [f"{RES}/r{r}/seeding/{s}/k{k}.alpha.csv" for s, k in seedings_for(name)])
    if name == "fig07":
        return every_realization(
            lambda r: [f"{RES}/r{r}/seeding/{fig_sample(name)}/k{fmt(k)}.alpha.csv" for k in FIG[name]["k"]])
    return []


def fig_deltas(name):
    if name in ("fig07", "fig08", "fig10"):
        p = fmt(FIG[name]["participation"])
        return every_realization(
            lambda r: [f"{RES}/r{r}/seeding/{fig_sample(name)}/k{fmt(k)}_p{p}.delta" for k in FIG[name]["k"]])
    return []
