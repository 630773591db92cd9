# The quasi-static study's plan (rules in quasi_static.smk): its config section, results
# folder and the command settings of each run.
import quasi_static_plan  # noqa: E402  (workflow/scripts is on sys.path: accuracy_common.smk)

QS = config.get("quasi_static")  # checked by the config schema (common.smk)
if QS is not None:
    QS = {"realizations": len(REALIZATIONS), **QS}  # the preset's realizations unless the study says
QS_REALIZATIONS = list(range(1, int(QS["realizations"]) + 1)) if QS else []
QS_RUNS = quasi_static_plan.runs(QS) if QS else []
QSRES = f"{RES}/quasi_static"


def qs_inputs(w):
    return triaxial_inputs(_Wild(QS["sample"], QS["variant"], w.r))


def qs_sets(w):
    run = quasi_static_plan.parse(w.run)
    return study_run_sets(QS, quasi_static_plan.law_sets(QS["laws"][run["law"]]), run["mass"], ["effects.energy_ledger={}"])
