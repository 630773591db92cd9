"""The rolling-resistance study's plan (config key `rolling_study`; rules in
workflow/rules/rolling_study.smk, page by rolling_study.py): the hydrate case at every
loading rate, rolling friction and local damping of the config, and the rotation lock of
Fig. 11 at every rate and damping beside them. Run ids: I<rate>_mur<mu_r>_c<damping> and
I<rate>_lock_c<damping>."""
import re

KEYS = {"sample", "variant", "end_strain", "record_every", "checkpoint_every", "inertial", "rolling_friction",
        "damping", "lock"}
RUN = re.compile(r"^I(?P<I>[0-9.e+-]+)_(mur(?P<mu>[0-9.]+)|(?P<lock>lock))_c(?P<c>[0-9.]+)$")


def fmt(x):
    """Numbers in run ids: the shortest form that reads back to the same float."""
    return repr(float(x)).rstrip("0").rstrip(".") if "e" not in repr(float(x)) else repr(float(x))


def validate(section):
    """Problems with a config section, each naming its key and the allowed values."""
    errs = []
    unknown = set(section) - KEYS
    if unknown:
        errs.append(f"rolling_study: unknown keys {sorted(unknown)} (allowed: {sorted(KEYS)})")
    for key in ("inertial", "rolling_friction", "damping"):
        v = section.get(key)
        if not isinstance(v, list) or not v:
            errs.append(f"rolling_study.{key}: give a non-empty list")
            continue
        for x in v:
            if not isinstance(x, (int, float)) or isinstance(x, bool):
                errs.append(f"rolling_study.{key}: {x!r} is not a number")
            elif key == "inertial" and not 0 < x <= 1:
                errs.append(f"rolling_study.inertial: {x} outside (0, 1]")
            elif key == "rolling_friction" and not 0 <= x <= 1:
                errs.append(f"rolling_study.rolling_friction: {x} outside [0, 1]")
            elif key == "damping" and not 0 <= x < 1:
                errs.append(f"rolling_study.damping: {x} outside [0, 1)")
    if not re.match(r"^k[0-9.]+_d[0-9.]+$", str(section.get("variant", ""))):
        errs.append("rolling_study.variant: give a hydrate variant k<K>_d<DELTA>, e.g. k0.2_d0.63")
    for key in ("end_strain", "record_every", "checkpoint_every"):
        x = section.get(key)
        if not isinstance(x, (int, float)) or not 0 < x <= 1:
            errs.append(f"rolling_study.{key}: give a number in (0, 1]")
    if not isinstance(section.get("lock", False), bool):
        errs.append("rolling_study.lock: true or false")
    return errs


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
