# The rolling-resistance study's plan (rules in rolling_study.smk): its config section,
# results folder and the command settings of each run.
import rolling_plan  # noqa: E402  (workflow/scripts is on sys.path: accuracy_common.smk)

RS = config.get("rolling_study")  # checked by the config schema (common.smk)
if RS is not None:
    RS = {"realizations": len(REALIZATIONS), **RS}  # each run on the preset's realizations unless the study says
RS_REALIZATIONS = list(range(1, int(RS["realizations"]) + 1)) if RS else []
RSRES = f"{RES}/rolling_study"


def rs_inputs(w):
    run = rolling_plan.parse(w.run)
    variant = RS["variant"] + ("_lock" if run["lock"] else "")
    return triaxial_inputs(_Wild(RS["sample"], variant, w.r))


def rs_sets(w):
    run = rolling_plan.parse(w.run)
    rolling = []
    if run["mu_r"]:  # mu_r = 0 is the scene as it is: no rolling resistance declared
        mu = fmt(run["mu_r"])
        rolling.append(f"'effects.rolling_resistance={{coefficient: {{sand: {mu}, hydrate: {mu}}}}}'")
    return study_run_sets(RS, [f"effects.local_damping.coefficient={fmt(run['damping'])}"], TX["hydrate_mass_scaling"],
                          rolling)
