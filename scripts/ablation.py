#!/usr/bin/env python3
"""The ablation table of the fit's decision procedure (#38 item 2): what turning off each attempt of
CornerRefinement::kFinishAttempts (corner_refine.cpp) changes in the studies' tables.

    python3 scripts/ablation.py OUT_DIR BASELINE_NAME NAME...

OUT_DIR/<name>/ holds each configuration's tables (scripts/ablation.sh writes them). For each table:
the cells that differ from the baseline's, and the change of the sum of its failure columns ("fail").
The main job: the model's (cornerSubPixModel EXACT) RMS reprojection error on OpenCV's photos."""
import os
import sys

TABLES = ["accuracy", "lcorner", "robustness", "neighbours", "features"]


def rows(path):
    """the table rows of a markdown file (header rows included, separator rows left out), as cell lists"""
    out = []
    for line in open(path, encoding="utf-8"):
        if line.startswith("|") and not line.startswith("|---"):
            out.append([c.strip() for c in line.strip().strip("|").split("|")])
    return out


def fails(table):
    """the sum of the failure columns ("fail") over the rows under each header"""
    total, cols = 0, []
    for r in table:
        if "fail" in r:
            cols = [i for i, c in enumerate(r) if c == "fail"]
            continue
        for i in cols:
            if i < len(r):
                try:
                    total += int(r[i])
                except ValueError:
                    pass
    return total


def main_rms(path):
    for line in open(path, encoding="utf-8"):
        if line.startswith("| cornerSubPixModel EXACT |"):
            return line.split("|")[2].strip()
    return "?"


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, base, names = sys.argv[1], sys.argv[2], sys.argv[3:]
    ref = {t: rows(os.path.join(out, base, t + ".md")) for t in TABLES}
    head = ["attempt turned off"] + [f"{t}: cells moved / fail Δ" for t in TABLES] + ["main job: EXACT RMS px"]
    print("| " + " | ".join(head) + " |\n|" + "---|" * len(head))
    for name in [base] + names:
        cells = [name if name != base else "none (the default)"]
        for t in TABLES:
            tab = rows(os.path.join(out, name, t + ".md"))
            moved = sum(a != b for ra, rb in zip(tab, ref[t]) for a, b in zip(ra, rb))
            moved += abs(len(tab) - len(ref[t]))
            cells.append(f"{moved} / {fails(tab) - fails(ref[t]):+d}")
        cells.append(main_rms(os.path.join(out, name, "main.txt")))
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
