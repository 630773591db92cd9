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

# Rows shown on the front page, by the start of their "quantity" cell.
ROWS = ("φ_peak, clean loose sand", "φ_peak, clean dense sand", "S_h at k = 0.2", "Mohr–Coulomb envelope of peak states, clean",
        "Mohr–Coulomb envelope of peak states, k0.2_d0.75", "δ for 50 % participation")
# Claims shown on the front page, by the start of their "paper says" cell.
CLAIMS = ("higher δ ⇒ higher peak q (Fig. 5), end to end", "smaller k ⇒ higher peak q (Fig. 6), end to end",
          "equal participation ⇒ similar response (Fig. 7): the spread of peak q", "locking hydrate rotation",
          "hydrates raise the apparent friction angle", "hydrates add no cohesion")
BEGIN = re.compile(r"<!-- paper-vs-ours:begin[^>]*-->")
END = "<!-- paper-vs-ours:end -->"


def table(doc_text):
    """The front page's rows of the comparison (ours: mean [95 % CI] over the realizations),
    with the number of realizations from the doc's title."""
    rows = [line for line in doc_text.splitlines() if line.startswith("| ") and not line.startswith("| quantity")]
    keep = [r for r in rows if any(r[2:].startswith(w) for w in ROWS)]
    m = re.search(r"R = (\d+) realization", doc_text)
    out = ["| quantity | paper | ours" + (f" (mean [95 % CI], R = {m.group(1)})" if m else "") + " | note |",
           "|---|---|---|---|", *keep]
    claims = [r for r in rows if any(r[2:].startswith(c) for c in CLAIMS)]
    if claims:
        out += ["", "| paper says | A − B (paired on each realization) | R | mean [95 % CI] | verdict |",
                "|---|---|---|---|---|", *claims]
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
