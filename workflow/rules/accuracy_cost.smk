# The accuracy-cost study (docs/accuracy-cost.md): one knob at a time around the defaults,
# errors against the most accurate setting of each sweep, cost in wall time and particle-steps.
#   snakemake --cores 2 accuracy_cost
rule pack_sized:
    """A sibling of a study sample with another grain count, packed with its realization's
    seed (same protocol)."""
    input:
        hydem=ancient(HYDEM),
        scene="config/scenes/packing.yaml",
    output:
        state=f"{RR}/packing/{{sample}}_n{{grains}}.h5",
        path=f"{RR}/packing/{{sample}}_n{{grains}}.csv",
    log:
        f"{RES}/logs/r{{r}}/packing/{{sample}}_n{{grains}}.log",
    wildcard_constraints:
        r=r"[0-9]+",
        sample=r"[a-z]+_[0-9.]+MPa",
        grains=r"[0-9]+",
    threads: THREADS
    params:
        porosity=lambda w: sample_params(w.sample)[0],
        stress=lambda w: sample_params(w.sample)[1],
        sand=config["sand"],
        initial=config["packing"]["initial_porosity"],
        seed=lambda w: sand_seed(w.r),
    shell:
        "{input.hydem} pack --scene {input.scene} --count {wildcards.grains} "
        "--d-min {params.sand[d_min]} --d-max {params.sand[d_max]} --seed {params.seed} "
        "--porosity {params.porosity} --stress {params.stress} --initial-porosity {params.initial} "
        "--threads {threads} --overwrite --out {output.state} --series {output.path} > {log} 2>&1"


rule accuracy_run:
    """One point of the study: a triaxial test to the study's end strain, with its cost."""
    input:
        unpack(ac_inputs),
    output:
        series=f"{ACRES}/{{case}}/r{{r}}/{{run}}.csv",
        state=f"{ACRES}/{{case}}/r{{r}}/{{run}}.h5",
        timing=f"{ACRES}/{{case}}/r{{r}}/{{run}}.timing.csv",
    log:
        f"{RES}/logs/{STUDY}/{{case}}/r{{r}}/{{run}}.log",
    wildcard_constraints:
        case=r"[a-z0-9_]+",
        r=r"[0-9]+",
        run=r"[A-Za-z0-9.+_-]+",
    # Each run reserves `reserve_cores` cores so that timings are not shared with a
    # neighbor job; the solver itself uses the run's own thread count.
    threads: lambda w: max(int(ac_settings(w)["threads"]), int(AC.get("reserve_cores", 1)))
    params:
        sets=lambda w, input: ac_command_sets(w, input),
        rate=lambda w, input: ac_strain_rate(ac_settings(w), input.scene),
        nthreads=lambda w: int(ac_settings(w)["threads"]),
        sigma3=lambda w: sample_params(AC["sample"])[1],
        end=AC["end_strain"] if AC else 0,
        record=AC["record_every"] if AC else 0,
        checkpoint=AC.get("checkpoint_every", 0.01) if AC else 0,
    shell:
        "{input.hydem} triaxial --scene {input.scene} --in {input.state} --sigma3 {params.sigma3} "
        "--strain-rate {params.rate} --end-strain {params.end} --record-every {params.record} "
        "--checkpoint-every {params.checkpoint} {params.sets} --threads {params.nthreads} --resume --overwrite "
        "--out {output.state} --series {output.series} --timing {output.timing} > {log} 2>&1"


rule accuracy_table:
    """Errors against each sweep's reference and the cost of every point (CSV + Markdown)."""
    input:
        series=[f"{ACRES}/{c}/r{r}/{run}.csv" for c, r, run in ac_all_runs()],
        timing=[f"{ACRES}/{c}/r{r}/{run}.timing.csv" for c, r, run in ac_all_runs()],
    output:
        csv=f"{ACRES}/accuracy_cost.csv",
        md=f"{ACRES}/accuracy-cost.md",
    params:
        section=AC,
        preset=PRESET,
    log:
        f"{RES}/logs/{STUDY}/table.log",
    script:
        "../scripts/accuracy_cost.py"


rule accuracy_figure:
    """Error against wall time per metric (one line per knob) and the default run's stages."""
    input:
        table=f"{ACRES}/accuracy_cost.csv",
        timing=[f"{ACRES}/{c}/r1/default.timing.csv" for c in (AC["cases"] if AC else [])],
    output:
        png=f"{RES}/figures/{STUDY}.png",
        pdf=f"{RES}/figures/{STUDY}.pdf",
        stages_png=f"{RES}/figures/{STUDY}_stages.png",
        stages_pdf=f"{RES}/figures/{STUDY}_stages.pdf",
    params:
        cases=list(AC["cases"]) if AC else [],
        preset=PRESET,
    log:
        f"{RES}/logs/figures/{STUDY}.log",
    script:
        "../../paper_figures/accuracy_cost.py"


rule accuracy_doc:
    """The paper preset's study becomes docs/<study>.md (generated, never typed)."""
    input:
        f"results/paper/{STUDY}/accuracy-cost.md",
    output:
        STUDY_DOC,
    log:
        f"{RES}/logs/{STUDY}/doc.log",
    shell:
        "cp {input} {output} 2> {log}"


rule accuracy_cost:
    input:
        f"{ACRES}/accuracy_cost.csv",
        f"{ACRES}/accuracy-cost.md",
        f"{RES}/figures/{STUDY}.png",
        f"{RES}/figures/{STUDY}_stages.png",
        [STUDY_DOC] if PRESET == "paper" else [],
