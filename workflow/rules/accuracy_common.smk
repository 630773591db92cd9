# The accuracy-cost study's plan (rules in accuracy_cost.smk): the study section of the
# config, its results folder, and the settings of each run.
import sys

sys.path.insert(0, os.path.join(workflow.basedir, "scripts"))
import accuracy_plan  # noqa: E402

AC = config.get("accuracy_cost")
if AC is not None:
    _errs = accuracy_plan.validate(AC)
    if _errs:
        raise ValueError(f"config: {'; '.join(_errs)}")
    AC = accuracy_plan.selected(AC)  # only the cases in `run_cases`, if given
    AC = {"realizations": len(REALIZATIONS), **AC}  # each run on the preset's realizations unless the study says
# A study other than the default (key `study`, e.g. the hydrate rate-convergence study of
# config/accuracy-rate.yaml) has its own results folder, figures and generated page.
STUDY = accuracy_plan.study_name(AC) if AC else accuracy_plan.DEFAULT_STUDY
ACRES = f"{RES}/{STUDY}"
STUDY_DOC = f"docs/{STUDY.replace('_', '-')}.md"


def ac_sample(settings):
    """The packing of a run in its realization: the study's base sample of the main
    workflow, or a sibling of it with another grain count (packed with the same seed)."""
    if int(settings["grains"]) == config["sand"]["count"]:
        return AC["sample"]
    return f"{AC['sample']}_n{int(settings['grains'])}"


def ac_settings(w):
    return accuracy_plan.parse_run_id(w.run, accuracy_plan.case_defaults(AC, w.case))


class _Wild:
    """The wildcards of a main-workflow triaxial run, for a study's run on the same inputs
    (realization 1 unless named)."""

    def __init__(self, sample, variant, r=1):
        self.sample, self.variant, self.r = sample, variant, r


def ac_inputs(w):
    s = ac_settings(w)
    variant = accuracy_plan.case_variant(AC["cases"][w.case])
    return triaxial_inputs(_Wild(ac_sample(s), variant, w.r))


def ac_strain_rate(settings, scene):
    return strain_rate_for(settings["inertial"], AC["sample"], scene)


def ac_command_sets(w, input):
    s = ac_settings(w)
    variant = accuracy_plan.case_variant(AC["cases"][w.case])
    step = ({"method": "stiffness", "safety": s["stiffness"]} if s["stiffness"] > 0
            else {"method": "rayleigh", "safety": s["safety"]})
    sets = timestep_sets(step) + [f"effects.local_damping.coefficient={s['damping']}",
                                  f"effects.neighbor_list.skin={s['skin']}"]
    if variant != "clean":
        m = VARIANT.match(variant)
        delta = m.group("d") if m.group("d") is not None else f"$(cat {input.delta})"
        sets.append(f"materials.hydrate.friction={delta}")
        if s["mass_scaling"] != 1:
            sets.append(f"'effects.mass_scaling={{hydrate: {fmt(s['mass_scaling'])}}}'")
    return " ".join(f"--set {x}" for x in sets)


def ac_all_runs():
    """(case, realization, run id) of every run of the study."""
    return accuracy_plan.run_files(AC) if AC else []
