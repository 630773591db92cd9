rule run_metrics:
    """Key numbers of one triaxial run (one CSV row)."""
    input:
        series=f"{RR}/triaxial/{{sample}}/{{variant}}.csv",
        state=f"{RR}/triaxial/{{sample}}/{{variant}}.h5",
    output:
        f"{RR}/postprocess/metrics/{{sample}}/{{variant}}.csv",
    log:
        f"{RES}/logs/r{{r}}/postprocess/{{sample}}/{{variant}}.log",
    benchmark:
        f"{RES}/logs/r{{r}}/postprocess/{{sample}}/{{variant}}.time.tsv"
    wildcard_constraints:
        r=r"[0-9]+",
    script:
        "../scripts/run_metrics.py"


rule summary:
    """Table of key numbers per run (CSV and Markdown); wall times in timing.csv."""
    input:
        metrics=every_realization(lambda r: [metrics(run, r) for run in all_runs()]),
        timings=every_realization(lambda r: [triaxial_timing(run, r) for run in all_runs()]),
    output:
        csv=f"{RES}/postprocess/summary.csv",
        ensemble=f"{RES}/postprocess/ensemble.csv",
        md=f"{RES}/postprocess/summary.md",
        timing=f"{RES}/postprocess/timing.csv",
    log:
        f"{RES}/logs/postprocess/summary.log",
    benchmark:
        f"{RES}/logs/postprocess/summary.time.tsv"
    script:
        "../scripts/summary.py"


rule paper_vs_ours:
    """Each number and claim the paper states next to ours, over the realizations
    (generated, never typed)."""
    input:
        summary=f"{RES}/postprocess/summary.csv",
        deltas=fig_deltas("fig07"),  # every realization's, as Fig. 7 reads them
        # the cohesion analyses read whole series (Mohr-Coulomb of Fig. 9, Rowe of Fig. 12)
        mohr_coulomb=every_realization(lambda r: [series(run, r) for run in enabled_runs("fig09")]),
        rowe=every_realization(lambda r: [series(run, r) for run in enabled_runs("fig12")]),
    output:
        f"{RES}/postprocess/paper-vs-ours.md",
    params:
        # only what the comparison reads, so an unrelated key reruns nothing
        config={k: config[k] for k in ("preset", "figures", "extra_runs") if k in config},
        delta_labels=[fmt(k) for k in FIG["fig07"]["k"] for _ in REALIZATIONS],
        mohr_coulomb_labels=every_realization(lambda r: [f"r{r}/{run[0]}/{run[1]}" for run in enabled_runs("fig09")]),
        rowe_labels=every_realization(lambda r: [f"r{r}/{run[0]}/{run[1]}" for run in enabled_runs("fig12")]),
    log:
        f"{RES}/logs/postprocess/paper-vs-ours.log",
    benchmark:
        f"{RES}/logs/postprocess/paper-vs-ours.time.tsv"
    script:
        "../scripts/paper_vs_ours.py"
