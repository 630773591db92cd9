"""The accuracy-cost study as a list of runs (pure Python: the Snakefile and the tests use it).

The `accuracy_cost` config section sweeps one knob at a time around `defaults`:
  safety        time-step safety factor on the Rayleigh time
  stiffness     safety of the stiffness-based step (x the contact estimate); 0 = the
                Rayleigh rule with `safety` (the default: a run with stiffness > 0 ignores
                safety)
  mass_scaling  hydrate mass scaling factor (cases with hydrates only; 1 = off)
  inertial      inertial number I; the strain rate is I / (d_mean sqrt(rho / sigma3))
  damping       local damping coefficient
  skin          neighbor-list skin (x smallest radius)
  grains        sample size
  threads       worker threads
A run is named by its settings that differ from the defaults ("default" when none do), so
a point shared by several sweeps (the defaults above all) runs once. A case may override
some defaults (`cases.<case>.defaults`), e.g. to keep a sweep made around other settings
as a case of its own; its run ids are relative to its own defaults.
Every run is made on each of the study's `realizations` (1 to R): on realization r's
sample of the main workflow (its own packing, seed sand.seed + r - 1), or for another
grain count on a packing of that size made with the same seed; a point's error against
its reference is then a paired difference over the realizations.
"""
import re
from dataclasses import dataclass

KNOBS = ("safety", "stiffness", "mass_scaling", "inertial", "damping", "skin", "grains", "threads")
SETTINGS = KNOBS
# What each knob changes in the run's command line (documented in config/README.md).
HYDRATE_ONLY = {"mass_scaling"}
# Short tokens of run ids (letters only, so "I1e-05" splits into token and number).
TOKEN = {"safety": "sf", "stiffness": "st", "mass_scaling": "ms", "inertial": "I", "damping": "damp", "skin": "skin",
         "grains": "n", "threads": "t"}
SETTING_OF = {t: k for k, t in TOKEN.items()}


def fmt(x):
    return f"{float(x):g}"


@dataclass(frozen=True)
class Point:
    case: str
    knob: str
    value: float
    run: str  # run id


def run_id(settings, defaults):
    parts = [f"{TOKEN[k]}{fmt(settings[k])}" for k in SETTINGS if float(settings[k]) != float(defaults[k])]
    return "_".join(parts) if parts else "default"


def parse_run_id(rid, defaults):
    """Inverse of run_id: the full settings of a run."""
    s = dict(defaults)
    if rid == "default":
        return s
    for part in rid.split("_"):
        m = re.match(r"^([A-Za-z]+)([0-9].*)$", part)
        if not m or m.group(1) not in SETTING_OF:
            raise ValueError(f"accuracy_cost: run id '{rid}': unknown setting in '{part}'")
        s[SETTING_OF[m.group(1)]] = float(m.group(2))
    for k in ("grains", "threads"):
        s[k] = int(s[k])
    return s


def case_variant(case_spec):
    return case_spec["variant"] if isinstance(case_spec, dict) else case_spec


def case_defaults(section, case):
    """The defaults of one case: the study's, with the case's own overrides."""
    spec = section["cases"][case]
    own = spec.get("defaults", {}) if isinstance(spec, dict) else {}
    return {"stiffness": 0.0, **section["defaults"], **own}  # stiffness 0: the Rayleigh rule


def sweep_values(section, case, knob):
    spec = section["cases"][case]
    own = spec.get("sweeps", {}) if isinstance(spec, dict) else {}
    return own.get(knob, section["sweeps"].get(knob, []))


def points(section):
    """Every (case, knob, value) of the study with its run id, in a fixed order."""
    out = []
    for case in section["cases"]:
        d = case_defaults(section, case)
        hydrates = case_variant(section["cases"][case]) != "clean"
        for knob in KNOBS:
            if knob in HYDRATE_ONLY and not hydrates:
                continue
            for v in sweep_values(section, case, knob):
                out.append(Point(case, knob, float(v), run_id(dict(d, **{knob: v}), d)))
    return out


def realizations(section):
    """The realizations every run is made on: 1 .. `realizations` (default 1)."""
    return list(range(1, int(section.get("realizations", 1)) + 1))


def runs(section):
    """Unique (case, run id) pairs in a fixed order (each is made on every realization)."""
    seen, out = set(), []
    for p in points(section):
        if (p.case, p.run) not in seen:
            seen.add((p.case, p.run))
            out.append((p.case, p.run))
    return out


def reference(section, case, knob):
    """The reference point(s) of a sweep: (knob, value). A reference written "knob=value"
    points into another sweep (e.g. damping measured against the slowest-rate run)."""
    spec = section["cases"][case]
    own = spec.get("reference", {}) if isinstance(spec, dict) else {}
    ref = own.get(knob, section["reference"].get(knob))
    if isinstance(ref, str) and "=" in ref:
        k, v = ref.split("=", 1)
        return k.strip(), float(v)
    return knob, float(ref)


DEFAULT_STUDY = "accuracy_cost"


def study_name(section):
    """The study's name: its results go to results/<preset>/<name>/, its generated page
    (paper preset) to docs/<name with '-' for '_'>.md. Default: the accuracy-cost study."""
    return section.get("study", DEFAULT_STUDY)


def selected(section):
    """The section restricted to `run_cases` (default: every case). An overlay merged over
    the paper preset cannot delete the preset's cases, so a study of one case names it."""
    only = section.get("run_cases")
    if not only:
        return section
    return dict(section, cases={c: section["cases"][c] for c in only if c in section["cases"]})


def validate(section):
    """Errors naming the key; the schema checks types, this checks the cross-references."""
    errs = []
    for c in section.get("run_cases") or []:
        if c not in section["cases"]:
            errs.append(f"accuracy_cost.run_cases: '{c}' is not a case (cases: {', '.join(section['cases'])})")
    if errs:
        return errs
    section = selected(section)
    for k in section["sweeps"]:
        if k not in KNOBS:
            errs.append(f"accuracy_cost.sweeps.{k}: unknown knob (allowed: {', '.join(KNOBS)})")
    for k in KNOBS:
        if k not in section["defaults"]:
            errs.append(f"accuracy_cost.defaults.{k}: missing")
    for case in section["cases"]:
        spec = section["cases"][case]
        for k in (spec.get("defaults", {}) if isinstance(spec, dict) else {}):
            if k not in SETTINGS:
                errs.append(f"accuracy_cost.cases.{case}.defaults.{k}: unknown setting "
                            f"(allowed: {', '.join(SETTINGS)})")
        hydrates = case_variant(section["cases"][case]) != "clean"
        for knob in KNOBS:
            vals = sweep_values(section, case, knob)
            if not vals or (knob in HYDRATE_ONLY and not hydrates):
                continue
            spec = section["cases"][case]
            own = spec.get("reference", {}) if isinstance(spec, dict) else {}
            if knob not in section.get("reference", {}) and knob not in own:
                errs.append(f"accuracy_cost.reference.{knob}: missing (the sweep needs a reference)")
                continue
            rk, rv = reference(section, case, knob)
            if rv not in [float(x) for x in sweep_values(section, case, rk)]:
                errs.append(f"accuracy_cost.reference.{knob}: {rk} = {fmt(rv)} is not a value of the "
                            f"{rk} sweep of case '{case}'")
    return errs


def run_files(section):
    """(case, realization, run id) of every run the study makes, in a fixed order."""
    return [(case, r, run) for case, run in runs(section) for r in realizations(section)]
