# The solver, built once per checkout. Downstream rules take it as ancient() input:
# editing a source file does not silently rerun the whole study (rebuild and use
# --forcerun on the rules you want to redo).
rule build:
    output:
        HYDEM,
    log:
        f"{RES}/logs/build.log",
    threads: workflow.cores
    shell:
        "bash tools/build.sh > {log} 2>&1"
