# The quasi-static study (config key quasi_static; docs/quasi-static.md): the hydrate case at
# each loading rate, damping law and hydrate mass scaling of the config, on the study's
# realizations, with the energy ledger on; the page fits peak q against the rate per law
# and mass and names the cheapest setting within tolerance of the quasi-static limit.
#   snakemake --cores 2 quasi_static                      (paper scale; not part of `all`)
#   snakemake --cores 2 quasi_static --configfile config/smoke.yaml

rule quasi_static_run:
    """One point of the quasi-static study: a triaxial test with the energy ledger, to the
    study's end strain or stop_after_peak past its peak."""
    input:
        unpack(qs_inputs),
    output:
        series=f"{QSRES}/r{{r}}/{{run}}.csv",
        state=f"{QSRES}/r{{r}}/{{run}}.h5",
    log:
        f"{RES}/logs/quasi_static/r{{r}}/{{run}}.log",
    benchmark:
        f"{RES}/logs/quasi_static/r{{r}}/{{run}}.time.tsv"
    wildcard_constraints:
        r=r"[0-9]+",
        run=r"I[0-9.e+-]+_[a-z]+[0-9.]*_m[0-9.]+",
    threads: THREADS
    params:
        sets=lambda w: qs_sets(w),
        rate=lambda w, input: strain_rate_for(quasi_static_plan.parse(w.run)["inertial"], QS["sample"], input.scene),
        sigma3=lambda w: sample_params(QS["sample"])[1],
        end=QS["end_strain"] if QS else 0,
        stop=QS.get("stop_after_peak", 0) if QS else 0,
        record=QS["record_every"] if QS else 0,
        checkpoint=QS["checkpoint_every"] if QS else 0,
    shell:
        STUDY_TRIAXIAL


rule quasi_static_table:
    """Peak q, the energy split and the wall time of every run; the fits and the page."""
    input:
        series=[f"{QSRES}/r{r}/{run}.csv" for run in QS_RUNS for r in QS_REALIZATIONS],
        times=[f"{RES}/logs/quasi_static/r{r}/{run}.time.tsv" for run in QS_RUNS for r in QS_REALIZATIONS],
    output:
        csv=f"{QSRES}/quasi_static.csv",
        md=f"{QSRES}/quasi-static.md",
    params:
        section=QS,
        preset=PRESET,
        runs=[run for run in QS_RUNS for _ in QS_REALIZATIONS],
        realizations=[r for _ in QS_RUNS for r in QS_REALIZATIONS],
    log:
        f"{RES}/logs/quasi_static/table.log",
    script:
        "../scripts/quasi_static.py"


rule quasi_static_figure:
    """Peak q against the inertial number per damping law and mass, with the fits."""
    input:
        table=f"{QSRES}/quasi_static.csv",
    output:
        png=f"{RES}/figures/quasi_static.png",
        pdf=f"{RES}/figures/quasi_static.pdf",
    params:
        preset=PRESET,
        section=QS,
    log:
        f"{RES}/logs/figures/quasi_static.log",
    script:
        "../../paper_figures/quasi_static.py"


rule quasi_static_doc:
    """The paper preset's page becomes docs/quasi-static.md (generated, never typed)."""
    input:
        page="results/paper/quasi_static/quasi-static.md",
        png="results/paper/figures/quasi_static.png",
    output:
        page="docs/quasi-static.md",
        png="docs/img/quasi_static.png",
    log:
        f"{RES}/logs/quasi_static/doc.log",
    shell:
        "cp {input.page} {output.page} 2> {log} && cp {input.png} {output.png} 2>> {log}"


rule quasi_static:
    input:
        f"{QSRES}/quasi_static.csv",
        f"{QSRES}/quasi-static.md",
        f"{RES}/figures/quasi_static.png",
        ["docs/quasi-static.md"] if PRESET == "paper" else [],
