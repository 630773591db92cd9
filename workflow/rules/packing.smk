rule pack:
    input:
        hydem=ancient(HYDEM),
        scene=lambda w: ("config/scenes/packing_clumped.yaml" if clump_fraction(w.sample) > 0
                         else "config/scenes/packing.yaml"),
    output:
        state=f"{RR}/packing/{{sample}}.h5",
        path=f"{RR}/packing/{{sample}}.csv",
    log:
        f"{RES}/logs/r{{r}}/packing/{{sample}}.log",
    benchmark:
        f"{RES}/logs/r{{r}}/packing/{{sample}}.time.tsv"
    wildcard_constraints:
        sample=r"[a-z]+_[0-9.]+MPa",
        r=r"[0-9]+",
    threads: THREADS
    params:
        porosity=lambda w: sample_params(w.sample)[0],
        stress=lambda w: sample_params(w.sample)[1],
        sand=config["sand"],
        seed=lambda w: sand_seed(w.r),
        initial=config["packing"]["initial_porosity"],
        clumps=lambda w: clump_fraction(w.sample),
    shell:
        "{input.hydem} pack --scene {input.scene} --count {params.sand[count]} "
        "--d-min {params.sand[d_min]} --d-max {params.sand[d_max]} --seed {params.seed} "
        "--porosity {params.porosity} --stress {params.stress} --initial-porosity {params.initial} "
        "--clump-fraction {params.clumps} "
        "--threads {threads} --overwrite --out {output.state} --series {output.path} > {log} 2>&1"
