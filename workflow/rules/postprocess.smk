rule run_metrics:
    """Key numbers of one triaxial run (one CSV row)."""
    input:
        series=f"{RES}/triaxial/{{sample}}/{{variant}}.csv",
        state=f"{RES}/triaxial/{{sample}}/{{variant}}.h5",
    output:
        f"{RES}/postprocess/metrics/{{sample}}/{{variant}}.csv",
    log:
        f"{RES}/logs/postprocess/{{sample}}/{{variant}}.log",
    benchmark:
        f"{RES}/logs/postprocess/{{sample}}/{{variant}}.time.tsv"
    script:
        "../scripts/run_metrics.py"


rule summary:
    """Table of key numbers per run (CSV and Markdown); wall times in timing.csv."""
    input:
        metrics=[metrics(r) for r in all_runs()],
        timings=[f"{RES}/logs/triaxial/{r[0]}/{r[1]}.time.tsv" for r in all_runs()],
    output:
        csv=f"{RES}/postprocess/summary.csv",
        md=f"{RES}/postprocess/summary.md",
        timing=f"{RES}/postprocess/timing.csv",
    log:
        f"{RES}/logs/postprocess/summary.log",
    benchmark:
        f"{RES}/logs/postprocess/summary.time.tsv"
    script:
        "../scripts/summary.py"


rule paper_vs_ours:
    """Each number and trend the paper states next to ours (generated, never typed)."""
    input:
        summary=f"{RES}/postprocess/summary.csv",
        deltas=[f"{RES}/seeding/{sample_id(FIG['fig07']['density'], FIG['fig07']['stress_mpa'])}/k{fmt(k)}_p{fmt(FIG['fig07']['participation'])}.delta"
                for k in FIG["fig07"]["k"]],
        seeds=[f"{RES}/seeding/{sample_id(FIG['fig06']['density'], FIG['fig06']['stress_mpa'])}/k{fmt(k)}.h5"
               for k in FIG["fig06"]["k"]],
        # the cohesion analyses read whole series (Mohr-Coulomb of Fig. 9, Rowe of Fig. 12)
        mohr_coulomb=[series(r) for r in enabled_runs("fig09")],
        rowe=[series(r) for r in enabled_runs("fig12")],
    output:
        f"{RES}/postprocess/paper-vs-ours.md",
    params:
        # only what the comparison reads, so an unrelated key reruns nothing
        config={k: config[k] for k in ("preset", "figures", "extra_runs", "trend_noise") if k in config},
        mohr_coulomb_labels=[f"{r[0]}/{r[1]}" for r in enabled_runs("fig09")],
        rowe_labels=[f"{r[0]}/{r[1]}" for r in enabled_runs("fig12")],
    log:
        f"{RES}/logs/postprocess/paper-vs-ours.log",
    benchmark:
        f"{RES}/logs/postprocess/paper-vs-ours.time.tsv"
    script:
        "../scripts/paper_vs_ours.py"
