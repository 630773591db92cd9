# The rolling-resistance study (config key rolling_study; docs/rolling-resistance.md): the
# hydrate case at each loading rate, rolling friction and local damping of the config,
# with the rotation lock of Fig. 11 beside them.
#   snakemake --cores 2 rolling_study                      (paper scale; not part of `all`)
#   snakemake --cores 2 rolling_study --configfile config/smoke.yaml

rule rolling_run:
    """One point of the rolling-resistance study: a triaxial test to the study's end strain, or
    stop_after_peak past its peak if the study sets one."""
    input:
        unpack(rs_inputs),
    output:
        series=f"{RSRES}/r{{r}}/{{run}}.csv",
        state=f"{RSRES}/r{{r}}/{{run}}.h5",
    log:
        f"{RES}/logs/rolling_study/r{{r}}/{{run}}.log",
    benchmark:
        f"{RES}/logs/rolling_study/r{{r}}/{{run}}.time.tsv"
    wildcard_constraints:
        r=r"[0-9]+",
        run=r"I[0-9.e+-]+_(mur[0-9.]+|lock)_c[0-9.]+",
    threads: THREADS
    params:
        sets=lambda w: rs_sets(w),
        rate=lambda w, input: strain_rate_for(rolling_plan.parse(w.run)["inertial"], RS["sample"], input.scene),
        sigma3=lambda w: sample_params(RS["sample"])[1],
        end=RS["end_strain"] if RS else 0,
        stop=RS.get("stop_after_peak", 0) if RS else 0,
        record=RS["record_every"] if RS else 0,
        checkpoint=RS["checkpoint_every"] if RS else 0,
    shell:
        STUDY_TRIAXIAL


rule rolling_table:
    """Peak q of every run, the damping gap per rate and the page written from them."""
    input:
        series=[f"{RSRES}/r{r}/{run}.csv" for run in (rolling_plan.runs(RS) if RS else []) for r in RS_REALIZATIONS],
        times=[f"{RES}/logs/rolling_study/r{r}/{run}.time.tsv" for run in (rolling_plan.runs(RS) if RS else [])
               for r in RS_REALIZATIONS],
    output:
        csv=f"{RSRES}/rolling_study.csv",
        md=f"{RSRES}/rolling-resistance.md",
    params:
        section=RS,
        preset=PRESET,
        runs=[run for run in (rolling_plan.runs(RS) if RS else []) for _ in RS_REALIZATIONS],
        realizations=[r for _ in (rolling_plan.runs(RS) if RS else []) for r in RS_REALIZATIONS],
    log:
        f"{RES}/logs/rolling_study/table.log",
    script:
        "../scripts/rolling_study.py"


rule rolling_figure:
    """Peak q against the loading rate per rolling friction and damping."""
    input:
        table=f"{RSRES}/rolling_study.csv",
    output:
        png=f"{RES}/figures/rolling_study.png",
        pdf=f"{RES}/figures/rolling_study.pdf",
    params:
        preset=PRESET,
    log:
        f"{RES}/logs/figures/rolling_study.log",
    script:
        "../../paper_figures/rolling_study.py"


rule rolling_doc:
    """The paper preset's page becomes docs/rolling-resistance.md (generated, never typed)."""
    input:
        page="results/paper/rolling_study/rolling-resistance.md",
        png="results/paper/figures/rolling_study.png",
    output:
        page="docs/rolling-resistance.md",
        png="docs/img/rolling_study.png",
    log:
        f"{RES}/logs/rolling_study/doc.log",
    shell:
        "cp {input.page} {output.page} 2> {log} && cp {input.png} {output.png} 2>> {log}"


rule rolling_study:
    input:
        f"{RSRES}/rolling_study.csv",
        f"{RSRES}/rolling-resistance.md",
        f"{RES}/figures/rolling_study.png",
        ["docs/rolling-resistance.md"] if PRESET == "paper" else [],
