rule seed:
    input:
        hydem=ancient(HYDEM),
        sand=f"{RR}/packing/{{sample}}.h5",
    output:
        state=f"{RR}/seeding/{{sample}}/k{{k}}.h5",
    log:
        f"{RES}/logs/r{{r}}/seeding/{{sample}}_k{{k}}.log",
    benchmark:
        f"{RES}/logs/r{{r}}/seeding/{{sample}}_k{{k}}.time.tsv"
    wildcard_constraints:
        r=r"[0-9]+",
        k=r"[0-9.]+",
    shell:
        "{input.hydem} seed --in {input.sand} --k {wildcards.k} --overwrite --out {output.state} > {log} 2>&1"


rule alpha:
    """PDF/CDF of the critical friction of a seeded sample."""
    input:
        hydem=ancient(HYDEM),
        state=f"{RR}/seeding/{{sample}}/k{{k}}.h5",
    output:
        f"{RR}/seeding/{{sample}}/k{{k}}.alpha.csv",
    log:
        f"{RES}/logs/r{{r}}/seeding/{{sample}}_k{{k}}.alpha.log",
    benchmark:
        f"{RES}/logs/r{{r}}/seeding/{{sample}}_k{{k}}.alpha.time.tsv"
    wildcard_constraints:
        r=r"[0-9]+",
        k=r"[0-9.]+",
    shell:
        "{input.hydem} alpha {input.state} --csv {output} --overwrite > {log} 2>&1"


rule participation_delta:
    """The delta giving participation P, from our own CDF (one number in a file)."""
    input:
        hydem=ancient(HYDEM),
        state=f"{RR}/seeding/{{sample}}/k{{k}}.h5",
    output:
        f"{RR}/seeding/{{sample}}/k{{k}}_p{{p}}.delta",
    log:
        f"{RES}/logs/r{{r}}/seeding/{{sample}}_k{{k}}_p{{p}}.log",
    benchmark:
        f"{RES}/logs/r{{r}}/seeding/{{sample}}_k{{k}}_p{{p}}.time.tsv"
    wildcard_constraints:
        r=r"[0-9]+",
        k=r"[0-9.]+",
        p=r"[0-9.]+",
    shell:
        "{input.hydem} alpha {input.state} --participation {wildcards.p} --write-delta {output} --overwrite "
        "> {log} 2>&1"


rule seed_without_pore_filling:
    """The same seeding with the hydrates of tan(alpha) > delta_P removed (0 % pore filling)."""
    input:
        hydem=ancient(HYDEM),
        sand=f"{RR}/packing/{{sample}}.h5",
        delta=f"{RR}/seeding/{{sample}}/k{{k}}_p{{p}}.delta",
    output:
        state=f"{RR}/seeding/{{sample}}/k{{k}}_p{{p}}_pf0.h5",
    log:
        f"{RES}/logs/r{{r}}/seeding/{{sample}}_k{{k}}_p{{p}}_pf0.log",
    benchmark:
        f"{RES}/logs/r{{r}}/seeding/{{sample}}_k{{k}}_p{{p}}_pf0.time.tsv"
    wildcard_constraints:
        r=r"[0-9]+",
        k=r"[0-9.]+",
        p=r"[0-9.]+",
    shell:
        "{input.hydem} seed --in {input.sand} --k {wildcards.k} --remove-pore-filling $(cat {input.delta}) "
        "--overwrite --out {output.state} > {log} 2>&1"
