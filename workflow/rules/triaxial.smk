rule triaxial:
    input:
        unpack(triaxial_inputs),
    output:
        series=f"{RR}/triaxial/{{sample}}/{{variant}}.csv",
        state=f"{RR}/triaxial/{{sample}}/{{variant}}.h5",
    log:
        f"{RES}/logs/r{{r}}/triaxial/{{sample}}/{{variant}}.log",
    benchmark:
        f"{RES}/logs/r{{r}}/triaxial/{{sample}}/{{variant}}.time.tsv"
    wildcard_constraints:
        sample=r"[a-z]+_[0-9.]+MPa",
        r=r"[0-9]+",
    threads: THREADS
    params:
        sets=lambda w, input: triaxial_sets(w, input),
        rate=TX["strain_rate"],
        end=TX["end_strain"],
        record=TX["record_every"],
        checkpoint=TX["checkpoint_every"],
        sigma3=lambda w: sample_params(w.sample)[1],
        stop=lambda w: stop_after_peak(w.sample, w.variant),
    shell:
        "{input.hydem} triaxial --scene {input.scene} --in {input.state} --sigma3 {params.sigma3} "
        "--strain-rate {params.rate} --end-strain {params.end} "
        "--record-every {params.record} --checkpoint-every {params.checkpoint} --stop-after-peak {params.stop} "
        "{params.sets} --threads {threads} --resume --overwrite --out {output.state} --series {output.series} "
        "> {log} 2>&1"
