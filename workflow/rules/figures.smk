# One rule draws every paper figure (wildcard `fig`), pulling in only the runs that figure
# needs; a target rule per figure (`snakemake fig05`) names its two files.
FIGURE_SCRIPTS = {
    "fig04": "fig04_alpha_distribution.py",
    "fig05": "fig05_hydrate_friction.py",
    "fig06": "fig06_hydrate_size.py",
    "fig07": "fig07_participation.py",
    "fig08": "fig08_pore_filling.py",
    "fig09": "fig09_mohr_coulomb.py",
    "fig10": "fig10_clumped_pore_filling.py",
    "fig11": "fig11_rotation_lock.py",
    "fig12": "fig12_rowe.py",
}


rule figure:
    """A paper figure (PNG and PDF) from its runs, drawn by paper_figures/<script>."""
    input:
        series=lambda w: fig_runs(w.fig),
        alpha=lambda w: fig_alpha(w.fig),
        deltas=lambda w: fig_deltas(w.fig),
        metrics=lambda w: fig_metrics(w.fig),
    output:
        png=f"{RES}/figures/{{fig}}.png",
        pdf=f"{RES}/figures/{{fig}}.pdf",
    params:
        labels=lambda w: fig_labels(w.fig),
        spec=lambda w: FIG[w.fig],
        preset=PRESET,
        realizations=len(REALIZATIONS),
        realization_of=lambda w: [r for _ in runs_for(w.fig) for r in REALIZATIONS],
        script=lambda w: FIGURE_SCRIPTS[w.fig],
    wildcard_constraints:
        fig="|".join(FIGURE_SCRIPTS),
    log:
        f"{RES}/logs/figures/{{fig}}.log",
    benchmark:
        f"{RES}/logs/figures/{{fig}}.time.tsv"
    script:
        "../../paper_figures/{params.script}"


for _fig in FIGURE_SCRIPTS:

    rule:
        name:
            _fig
        input:
            figure_files(_fig) if _fig in FIG else [],
