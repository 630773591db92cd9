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
    delta = VARIANT.match(QS["variant"]).group("d")
    sets = timestep_sets(QS.get("timestep", TX["timestep"])) + quasi_static_plan.law_sets(QS["laws"][run["law"]]) + [
        f"materials.hydrate.friction={delta}", "effects.energy_ledger={}"]
    lim = watchdog_limit(QS["sample"])
    if lim is not None:
        sets.append(f"guards.max_overlap={lim}")
    if run["mass"] != 1:
        sets.append(f"'effects.mass_scaling={{hydrate: {quasi_static_plan.fmt(run['mass'])}}}'")
    return " ".join(f"--set {s}" for s in sets)
