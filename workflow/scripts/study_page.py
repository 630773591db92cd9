"""What the studies' pages (rolling_study.py, quasi_static.py) write alike: a relative
estimate in words, the sentence on runs that still harden at their end, the figure's
line, and the Snakemake script's outputs (the table and the page)."""
from pathlib import Path


def pct(e):
    """An estimate of a relative quantity as '+x.x % [lo, hi]' (or '+x.x % (R = 1)')."""
    if not e.resolved:
        return f"{100 * e.mean:+.1f} % (R = {e.n})"
    return f"{100 * e.mean:+.1f} % [{100 * e.lo:+.1f}, {100 * e.hi:+.1f}]"


def still_hardening(df):
    """The sentence on the runs whose highest q is their last record (None when none is):
    their peak q is a lower bound."""
    at_end = df[df["strain_at_peak"] >= df["eps_a_end"] - 1e-9]
    if not len(at_end):
        return None
    return (f"{len(at_end)} of {len(df)} runs (each run on each realization) still harden at the end of the run "
            f"({', '.join(sorted(set(at_end['run'])))}): their peak q is q at the end strain, a lower bound.")


def figure_line(preset, name):
    """The paper preset's page shows the figure (docs/img/); another preset's names its file."""
    return (f"![peak q against the loading rate](img/{name}.png)" if preset == "paper" else
            f"Figure: `results/{preset}/figures/{name}.png`.")


def write(sm, table, page):
    """A study's Snakemake script: the table of every run (CSV) and the page made from it."""
    df = table(sm.params.runs, list(sm.input.series), list(sm.input.times), sm.params.realizations)
    df.to_csv(sm.output.csv, index=False)
    Path(sm.output.md).write_text(page(df, sm.params.preset, sm.params.section) + "\n")
