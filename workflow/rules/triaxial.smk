import re

# clean | k<K>_d<DELTA>[_lock] | k<K>_p<P>[_pf0][_lock]; _lock: hydrates translate only
VARIANT = re.compile(r"^(clean|k(?P<k>[0-9.]+)_(d(?P<d>[0-9.]+)|p(?P<p>[0-9.]+)(?P<pf0>_pf0)?)(?P<lock>_lock)?)$")


def triaxial_inputs(w):
    m = VARIANT.match(w.variant)
    if not m:
        raise ValueError(f"triaxial: variant '{w.variant}' is not clean | k<K>_d<DELTA>[_lock] | k<K>_p<P>[_pf0][_lock]")
    ins = {"hydem": ancient(HYDEM)}
    clumped = "_clumped" if clump_fraction(w.sample) > 0 else ""
    if m.group(1) == "clean":
        ins["state"] = f"{RES}/packing/{w.sample}.h5"
        ins["scene"] = f"config/scenes/triaxial{clumped}.yaml"
        return ins
    k = m.group("k")
    if m.group("lock") and clumped:
        raise ValueError("triaxial: the rotation lock on clumped samples has no scene yet")
    ins["scene"] = ("config/scenes/triaxial_hydrate_locked.yaml" if m.group("lock")
                    else f"config/scenes/triaxial_hydrate{clumped}.yaml")
    if m.group("d") is not None:
        ins["state"] = f"{RES}/seeding/{w.sample}/k{k}.h5"
    else:
        p = m.group("p")
        ins["delta"] = f"{RES}/seeding/{w.sample}/k{k}_p{p}.delta"
        ins["state"] = (f"{RES}/seeding/{w.sample}/k{k}_p{p}_pf0.h5" if m.group("pf0")
                        else f"{RES}/seeding/{w.sample}/k{k}.h5")
    return ins


# The solver's default watchdog limit (GuardSettings, solver/core/guards.hpp), not passed so that
# the 1 MPa runs keep their command; the smoke test fails if the two drift apart.
SOLVER_MAX_OVERLAP = 0.5


def watchdog_limit(sample):
    """Overlap limit for a sample's triaxial runs: loaded contacts overlap as sigma^(2/3)
    (Hertz), so the limit follows the confining stress from its 1 MPa value, capped
    (docs/robustness.md). None: the solver's default applies (not passed)."""
    wd = config.get("watchdog_overlap")
    if not wd:
        return None
    sigma3 = sample_params(sample)[1]
    lim = float(f"{min(wd['max'], wd['at_1mpa'] * max(1.0, sigma3 / 1e6) ** (2.0 / 3.0)):.3g}")
    return None if lim == SOLVER_MAX_OVERLAP else lim


def triaxial_sets(w, input):
    m = VARIANT.match(w.variant)
    sets = [f"timestep.safety={TX['safety']}", f"effects.local_damping.coefficient={TX['damping']}"]
    lim = watchdog_limit(w.sample)
    if lim is not None:
        sets.append(f"guards.max_overlap={lim}")
    if m.group(1) != "clean":
        delta = m.group("d") if m.group("d") is not None else "$(cat " + input.delta + ")"
        sets.append(f"materials.hydrate.friction={delta}")
        if TX["hydrate_mass_scaling"] != 1:  # declares the effect (whole entry)
            sets.append(f"'effects.mass_scaling={{hydrate: {TX['hydrate_mass_scaling']}}}'")
    return " ".join(f"--set {s}" for s in sets)


rule triaxial:
    input:
        unpack(triaxial_inputs),
    output:
        series=f"{RES}/triaxial/{{sample}}/{{variant}}.csv",
        state=f"{RES}/triaxial/{{sample}}/{{variant}}.h5",
    log:
        f"{RES}/logs/triaxial/{{sample}}/{{variant}}.log",
    benchmark:
        f"{RES}/logs/triaxial/{{sample}}/{{variant}}.time.tsv"
    wildcard_constraints:
        sample=r"[a-z]+_[0-9.]+MPa",
    threads: THREADS
    params:
        sets=lambda w, input: triaxial_sets(w, input),
        tx=TX,
        sigma3=lambda w: sample_params(w.sample)[1],
    shell:
        "{input.hydem} triaxial --scene {input.scene} --in {input.state} --sigma3 {params.sigma3} "
        "--strain-rate {params.tx[strain_rate]} --end-strain {params.tx[end_strain]} "
        "--record-every {params.tx[record_every]} --checkpoint-every {params.tx[checkpoint_every]} "
        "{params.sets} --threads {threads} --resume --overwrite --out {output.state} --series {output.series} "
        "> {log} 2>&1"
