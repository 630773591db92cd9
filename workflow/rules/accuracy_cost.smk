# The accuracy-cost study (docs/accuracy-cost.md): one knob at a time around the defaults,
# errors against the most accurate setting of each sweep, cost in wall time and particle-steps.
#   snakemake --cores 2 accuracy_cost
import sys

import yaml

sys.path.insert(0, os.path.join(workflow.basedir, "scripts"))
import accuracy_plan  # noqa: E402

AC = config.get("accuracy_cost")
if AC is not None:
    _errs = accuracy_plan.validate(AC)
    if _errs:
        raise ValueError("config: " + "; ".join(_errs))
    AC = accuracy_plan.selected(AC)  # only the cases in `run_cases`, if given
# A study other than the default (key `study`, e.g. the hydrate rate-convergence study of
# config/accuracy-rate.yaml) has its own results folder, figures and generated page.
STUDY = accuracy_plan.study_name(AC) if AC else accuracy_plan.DEFAULT_STUDY
ACRES = f"{RES}/{STUDY}"
STUDY_DOC = f"docs/{STUDY.replace('_', '-')}.md"


def ac_sample(settings):
    """The packing of a run: the study's base sample, or a sized/seeded sibling of it."""
    if int(settings["grains"]) == config["sand"]["count"] and int(settings["seed"]) == config["sand"]["seed"]:
        return AC["sample"]
    return f"{AC['sample']}_n{int(settings['grains'])}_s{int(settings['seed'])}"


def ac_settings(w):
    return accuracy_plan.parse_run_id(w.run, accuracy_plan.case_defaults(AC, w.case))


class _Wild:
    def __init__(self, sample, variant):
        self.sample, self.variant = sample, variant


def ac_inputs(w):
    s = ac_settings(w)
    variant = accuracy_plan.case_variant(AC["cases"][w.case])
    return triaxial_inputs(_Wild(ac_sample(s), variant))


def ac_strain_rate(settings, scene):
    """I = rate d_mean sqrt(rho / sigma3) with d_mean of the configured distribution."""
    rho = yaml.safe_load(open(scene))["materials"]["sand"]["density"]
    d_mean = 0.5 * (config["sand"]["d_min"] + config["sand"]["d_max"])
    sigma3 = sample_params(AC["sample"])[1]
    return settings["inertial"] / (d_mean * (rho / sigma3) ** 0.5)


def ac_command_sets(w, input):
    s = ac_settings(w)
    variant = accuracy_plan.case_variant(AC["cases"][w.case])
    sets = [f"timestep.safety={s['safety']}", f"effects.local_damping.coefficient={s['damping']}",
            f"effects.neighbor_list.skin={s['skin']}"]
    if variant != "clean":
        m = VARIANT.match(variant)
        delta = m.group("d") if m.group("d") is not None else "$(cat " + input.delta + ")"
        sets.append(f"materials.hydrate.friction={delta}")
        if s["mass_scaling"] != 1:
            sets.append(f"'effects.mass_scaling={{hydrate: {fmt(s['mass_scaling'])}}}'")
    return " ".join(f"--set {x}" for x in sets)


rule pack_sized:
    """A sibling of a study sample with another grain count and seed (same protocol)."""
    input:
        hydem=ancient(HYDEM),
        scene="config/scenes/packing.yaml",
    output:
        state=f"{RES}/packing/{{sample}}_n{{grains}}_s{{seed}}.h5",
        path=f"{RES}/packing/{{sample}}_n{{grains}}_s{{seed}}.csv",
    log:
        f"{RES}/logs/packing/{{sample}}_n{{grains}}_s{{seed}}.log",
    wildcard_constraints:
        sample=r"[a-z]+_[0-9.]+MPa",
        grains=r"[0-9]+",
        seed=r"[0-9]+",
    threads: THREADS
    params:
        porosity=lambda w: sample_params(w.sample)[0],
        stress=lambda w: sample_params(w.sample)[1],
        sand=config["sand"],
        initial=config["packing"]["initial_porosity"],
    shell:
        "{input.hydem} pack --scene {input.scene} --count {wildcards.grains} "
        "--d-min {params.sand[d_min]} --d-max {params.sand[d_max]} --seed {wildcards.seed} "
        "--porosity {params.porosity} --stress {params.stress} --initial-porosity {params.initial} "
        "--threads {threads} --overwrite --out {output.state} --series {output.path} > {log} 2>&1"


rule accuracy_run:
    """One point of the study: a triaxial test to the study's end strain, with its cost."""
    input:
        unpack(ac_inputs),
    output:
        series=f"{ACRES}/{{case}}/{{run}}.csv",
        state=f"{ACRES}/{{case}}/{{run}}.h5",
        timing=f"{ACRES}/{{case}}/{{run}}.timing.csv",
    log:
        f"{RES}/logs/{STUDY}/{{case}}/{{run}}.log",
    wildcard_constraints:
        case=r"[a-z0-9_]+",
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


def ac_all_runs():
    return accuracy_plan.runs(AC) if AC else []


rule accuracy_table:
    """Errors against each sweep's reference and the cost of every point (CSV + Markdown)."""
    input:
        series=[f"{ACRES}/{c}/{r}.csv" for c, r in ac_all_runs()],
        timing=[f"{ACRES}/{c}/{r}.timing.csv" for c, r in ac_all_runs()],
    output:
        csv=f"{ACRES}/accuracy_cost.csv",
        md=f"{ACRES}/accuracy-cost.md",
    params:
        section=AC,
        preset=PRESET,
        root=ACRES,
    log:
        f"{RES}/logs/{STUDY}/table.log",
    script:
        "../scripts/accuracy_cost.py"


rule accuracy_figure:
    """Error against wall time per metric (one line per knob) and the default run's stages."""
    input:
        table=f"{ACRES}/accuracy_cost.csv",
        timing=[f"{ACRES}/{c}/default.timing.csv" for c in (AC["cases"] if AC else [])],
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
    shell:
        "cp {input} {output}"


rule accuracy_cost:
    input:
        f"{ACRES}/accuracy_cost.csv",
        f"{ACRES}/accuracy-cost.md",
        f"{RES}/figures/{STUDY}.png",
        f"{RES}/figures/{STUDY}_stages.png",
        [STUDY_DOC] if PRESET == "paper" else [],
