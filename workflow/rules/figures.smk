# One rule per paper figure; each pulls in only the runs its figure needs. (Written out
# rule by rule: Snakemake resolves `script:` lazily, so a rule loop would give every rule
# the last script.)
def fig_runs(name):
    return [series(r) for r in runs_for(name)]


def fig_labels(name):
    return [f"{r[0]}/{r[1]}" for r in runs_for(name)]


def fig_sample(name):
    return sample_id(FIG[name]["density"], FIG[name]["stress_mpa"])


def fig_alpha(name):
    if name == "fig04":
        return [f"{RES}/seeding/{s}/k{k}.alpha.csv" for s, k in seedings_for(name)]
    if name == "fig07":
        return [f"{RES}/seeding/{fig_sample(name)}/k{fmt(k)}.alpha.csv" for k in FIG[name]["k"]]
    return []


def fig_deltas(name):
    if name in ("fig07", "fig08", "fig10"):
        p = fmt(FIG[name]["participation"])
        return [f"{RES}/seeding/{fig_sample(name)}/k{fmt(k)}_p{p}.delta" for k in FIG[name]["k"]]
    return []


rule fig04:
    input:
        series=fig_runs("fig04"),
        alpha=fig_alpha("fig04"),
        deltas=fig_deltas("fig04"),
    output:
        png=f"{RES}/figures/fig04.png",
        pdf=f"{RES}/figures/fig04.pdf",
    params:
        labels=fig_labels("fig04"),
        spec=FIG["fig04"],
        preset=PRESET,
    log:
        f"{RES}/logs/figures/fig04.log",
    script:
        "../../paper_figures/fig04_alpha_distribution.py"

rule fig05:
    input:
        series=fig_runs("fig05"),
        alpha=fig_alpha("fig05"),
        deltas=fig_deltas("fig05"),
    output:
        png=f"{RES}/figures/fig05.png",
        pdf=f"{RES}/figures/fig05.pdf",
    params:
        labels=fig_labels("fig05"),
        spec=FIG["fig05"],
        preset=PRESET,
    log:
        f"{RES}/logs/figures/fig05.log",
    script:
        "../../paper_figures/fig05_hydrate_friction.py"

rule fig06:
    input:
        series=fig_runs("fig06"),
        alpha=fig_alpha("fig06"),
        deltas=fig_deltas("fig06"),
    output:
        png=f"{RES}/figures/fig06.png",
        pdf=f"{RES}/figures/fig06.pdf",
    params:
        labels=fig_labels("fig06"),
        spec=FIG["fig06"],
        preset=PRESET,
    log:
        f"{RES}/logs/figures/fig06.log",
    script:
        "../../paper_figures/fig06_hydrate_size.py"

rule fig07:
    input:
        series=fig_runs("fig07"),
        alpha=fig_alpha("fig07"),
        deltas=fig_deltas("fig07"),
    output:
        png=f"{RES}/figures/fig07.png",
        pdf=f"{RES}/figures/fig07.pdf",
    params:
        labels=fig_labels("fig07"),
        spec=FIG["fig07"],
        preset=PRESET,
    log:
        f"{RES}/logs/figures/fig07.log",
    script:
        "../../paper_figures/fig07_participation.py"

rule fig08:
    input:
        series=fig_runs("fig08"),
        alpha=fig_alpha("fig08"),
        deltas=fig_deltas("fig08"),
    output:
        png=f"{RES}/figures/fig08.png",
        pdf=f"{RES}/figures/fig08.pdf",
    params:
        labels=fig_labels("fig08"),
        spec=FIG["fig08"],
        preset=PRESET,
    log:
        f"{RES}/logs/figures/fig08.log",
    script:
        "../../paper_figures/fig08_pore_filling.py"

rule fig09:
    input:
        series=fig_runs("fig09"),
        alpha=fig_alpha("fig09"),
        deltas=fig_deltas("fig09"),
    output:
        png=f"{RES}/figures/fig09.png",
        pdf=f"{RES}/figures/fig09.pdf",
    params:
        labels=fig_labels("fig09"),
        spec=FIG["fig09"],
        preset=PRESET,
    log:
        f"{RES}/logs/figures/fig09.log",
    script:
        "../../paper_figures/fig09_mohr_coulomb.py"


rule fig11:
    input:
        series=fig_runs("fig11"),
        alpha=[],
        deltas=[],
    output:
        png=f"{RES}/figures/fig11.png",
        pdf=f"{RES}/figures/fig11.pdf",
    params:
        labels=fig_labels("fig11"),
        spec=FIG["fig11"],
        preset=PRESET,
    log:
        f"{RES}/logs/figures/fig11.log",
    script:
        "../../paper_figures/fig11_rotation_lock.py"


rule fig10:
    input:
        series=fig_runs("fig10"),
        alpha=[],
        deltas=fig_deltas("fig10"),
    output:
        png=f"{RES}/figures/fig10.png",
        pdf=f"{RES}/figures/fig10.pdf",
    params:
        labels=fig_labels("fig10"),
        spec=FIG["fig10"],
        preset=PRESET,
    log:
        f"{RES}/logs/figures/fig10.log",
    script:
        "../../paper_figures/fig10_clumped_pore_filling.py"


rule fig12:
    input:
        series=fig_runs("fig12"),
        alpha=[],
        deltas=fig_deltas("fig12"),
    output:
        png=f"{RES}/figures/fig12.png",
        pdf=f"{RES}/figures/fig12.pdf",
    params:
        labels=fig_labels("fig12"),
        spec=FIG["fig12"],
        preset=PRESET,
    log:
        f"{RES}/logs/figures/fig12.log",
    script:
        "../../paper_figures/fig12_rowe.py"
