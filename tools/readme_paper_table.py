"""Writes the README's short paper-vs-ours table from docs/paper-vs-ours.md (the generated
comparison), between the README's `paper-vs-ours:begin` and `:end` markers, so the
front page never holds a typed number. The workflow's `paper_doc` rule runs it after it
copies a new comparison in.

usage: /usr/bin/python3 tools/readme_paper_table.py [--doc docs/paper-vs-ours.md] [--readme README.md]
"""
import argparse
import re
import sys
from pathlib import Path

# Rows shown on the front page, by the start of their "quantity" cell. Rows that depend
# on the hydrate seeding are listed only while the doc says its run used today's rule.
CLEAN_ROWS = ("φ_peak, clean loose sand", "φ_peak, clean dense sand", "Mohr–Coulomb envelope of peak states, clean")
HYDRATE_ROWS = ("S_h at k = 0.2", "δ for 50 % participation", "Mohr–Coulomb envelope of peak states, k0.2_d0.75")
BEGIN = re.compile(r"<!-- paper-vs-ours:begin[^>]*-->")
END = "<!-- paper-vs-ours:end -->"
STALE = "seeding before 2026-12-21"  # the doc's banner while its run predates the seeding rule


def table(doc_text):
    rows = [line for line in doc_text.splitlines() if line.startswith("| ") and not line.startswith("| quantity")]
    stale = STALE in doc_text
    wanted = CLEAN_ROWS + (() if stale else HYDRATE_ROWS)
    keep = [r for r in rows if any(r[2:].startswith(w) for w in wanted)]
    out = ["| quantity | paper | ours | note |", "|---|---|---|---|", *keep]
    if stale:
        out.append("")
        out.append("*From the last full paper run, made with the seeding before 2026-12-21: its hydrate rows are "
                   "left out here until the reference run is redone; today's seeding numbers are in "
                   "`docs/seeding.md`.*")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--doc", type=Path, default=Path("docs/paper-vs-ours.md"))
    ap.add_argument("--readme", type=Path, default=Path("README.md"))
    a = ap.parse_args()
    readme = a.readme.read_text()
    m = BEGIN.search(readme)
    if not m or END not in readme[m.end():]:
        sys.exit(f"readme_paper_table: {a.readme} has no paper-vs-ours:begin/end markers")
    end = readme.index(END, m.end())
    new = readme[:m.end()] + "\n" + table(a.doc.read_text()) + "\n" + readme[end:]
    a.readme.write_text(new)


if __name__ == "__main__":
    main()
