"""The rolling-resistance study's plan (config key `rolling_study`; rules in
workflow/rules/rolling_study.smk, page by rolling_study.py): the hydrate case at every
loading rate, rolling friction and local damping of the config, and the rotation lock of
Fig. 11 at every rate and damping beside them. Run ids: I<rate>_mur<mu_r>_c<damping> and
I<rate>_lock_c<damping>. The config schema (workflow/schemas) checks the section's keys,
types and ranges."""
import re

from accuracy_plan import fmt  # run ids name numbers as the accuracy study's do

RUN = re.compile(r"^I(?P<I>[0-9.e+-]+)_(mur(?P<mu>[0-9.]+)|(?P<lock>lock))_c(?P<c>[0-9.]+)$")


def run_id(inertial, damping, mu_r=None):
    """mu_r None: the rotation-locked run."""
    middle = "lock" if mu_r is None else f"mur{fmt(mu_r)}"
    return f"I{fmt(inertial)}_{middle}_c{fmt(damping)}"


def runs(section):
    """Every run of the study, in a fixed order (slowest rates last)."""
    out = []
    for inertial in sorted(section["inertial"], reverse=True):
        for damping in section["damping"]:
            for mu_r in section["rolling_friction"]:
                out.append(run_id(inertial, damping, mu_r))
            if section.get("lock", False):
                out.append(run_id(inertial, damping))
    return out


def parse(run):
    """Run id -> {inertial, damping, mu_r (None when locked), lock}."""
    m = RUN.match(run)
    if not m:
        raise ValueError(f"rolling study: '{run}' is not I<rate>_mur<mu_r>_c<damping> or I<rate>_lock_c<damping>")
    lock = m.group("lock") is not None
    return {"inertial": float(m.group("I")), "damping": float(m.group("c")),
            "mu_r": None if lock else float(m.group("mu")), "lock": lock}
