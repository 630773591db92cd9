# The solver, built once per checkout. Downstream rules take it as ancient() input:
# editing a source file does not silently rerun the whole study (rebuild and use
# --forcerun on the rules you want to redo).
# On a cluster it is built on the submit host, in the shared checkout; there Snakemake has
# no --cores (workflow.cores would raise), and ninja picks its own parallelism anyway.
localrules: build


rule build:
    output:
        HYDEM,
    log:
        f"{RES}/logs/build.log",
    threads: workflow.global_resources["_cores"] or 1
    shell:
        "bash tools/build.sh > {log} 2>&1"
