"""The quasi-static study's plan (config key `quasi_static`; rules in
workflow/rules/quasi_static.smk, page by quasi_static.py): the hydrate case at every
loading rate, damping law and hydrate mass scaling of the config, each on the study's
realizations, with the energy ledger on. Run ids: I<rate>_<law>_m<mass>.

A damping law is a name and its settings:
  local_damping  local (Cundall) damping coefficient, [0, 1) (0: none)
  acts_on        translation_and_rotation (default) or translation
  dashpot        contact_damping's damping ratio, (0, 1] (absent: no dashpots)
Every law runs at every rate with the hydrate mass scaling `mass_scaling`; `mass_study`
adds its own mass factors for some laws at some rates (mass scaling changes the hydrates'
inertia and not the sand's, so its effect can grow as loading slows). The config schema
(workflow/schemas) checks keys, types and ranges.
"""
import re

from accuracy_plan import fmt  # run ids name numbers as the accuracy study's do

RUN = re.compile(r"^I(?P<I>[0-9.e+-]+)_(?P<law>[a-z]+[0-9.]*)_m(?P<m>[0-9.]+)$")
LAW_NAME = re.compile(r"^[a-z]+[0-9.]*$")


def run_id(inertial, law, mass):
    return f"I{fmt(inertial)}_{law}_m{fmt(mass)}"


def runs(section):
    """Every run of the study in a fixed order: fastest rates first, then the config's
    order of laws, the main mass first."""
    for law in section["laws"]:
        if not LAW_NAME.match(law):
            raise ValueError(f"quasi_static.laws: '{law}' is not a name of lower-case letters and a number (e.g. local0.7)")
    extra = section.get("mass_study") or {}
    for law in extra.get("laws", []):
        if law not in section["laws"]:
            raise ValueError(f"quasi_static.mass_study.laws: '{law}' is not one of quasi_static.laws ({', '.join(section['laws'])})")
    rates = sorted(set(section["inertial"]) | set(extra.get("inertial", [])), reverse=True)
    out = []
    for i in rates:
        for law in section["laws"]:
            if i in section["inertial"]:
                out.append(run_id(i, law, section["mass_scaling"]))
            if law in extra.get("laws", []) and i in extra.get("inertial", []):
                out += [run_id(i, law, m) for m in extra["mass_scaling"] if m != section["mass_scaling"]]
    return out


def parse(run):
    """Run id -> {inertial, law, mass}."""
    m = RUN.match(run)
    if not m:
        raise ValueError(f"quasi-static study: '{run}' is not I<rate>_<law>_m<mass>")
    return {"inertial": float(m.group("I")), "law": m.group("law"), "mass": float(m.group("m"))}


def law_sets(law):
    """The --set assignments of a damping law (without the --set flags)."""
    sets = [f"effects.local_damping.coefficient={fmt(law.get('local_damping', 0.0))}"]
    if law.get("acts_on", "translation_and_rotation") != "translation_and_rotation":
        sets.append(f"effects.local_damping.acts_on={law['acts_on']}")
    if "dashpot" in law:
        sets.append(f"'effects.contact_damping={{damping_ratio: {fmt(law['dashpot'])}}}'")
    return sets


def describe(law):
    """A law in words, for the page."""
    parts = []
    c = float(law.get("local_damping", 0.0))
    if c > 0:
        parts.append(f"local damping {c:g}" + (" on translation only" if law.get("acts_on") == "translation" else ""))
    if "dashpot" in law:
        parts.append(f"contact dashpots at {float(law['dashpot']):g} of critical")
    return " + ".join(parts) if parts else "no damping"
