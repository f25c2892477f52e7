#!/usr/bin/env python3
"""The ablation table of the fit's decision procedure (#38 item 2): what turning off each attempt of
CornerRefinement::kFinishAttempts (corner_refine.cpp) changes in the studies' tables.

    python3 scripts/ablation.py OUT_DIR BASELINE_NAME NAME...

OUT_DIR/<name>/ holds each configuration's tables (scripts/ablation.sh writes them). For each table:
the cells that differ from the baseline's, and the change of the sum of its failure columns ("fail");
the change of the silently wrong fits (SILENT's columns).
The main job: the model's (cornerSubPixModel EXACT) RMS reprojection error on OpenCV's photos."""
import os
import sys

TABLES = ["accuracy", "lcorner", "robustness", "neighbours", "markers", "features"]
# the columns that count fits neither status nor covariance tell: (table, column)
SILENT = [("markers", "off"), ("lcorner", "d² > 13.8"), ("features", "model fits")]


def rows(path):
    """the table rows of a markdown file (header rows included, separator rows left out), as cell lists"""
    out = []
    for line in open(path, encoding="utf-8"):
        if line.startswith("|") and not line.startswith("|---"):
            out.append([c.strip() for c in line.strip().strip("|").split("|")])
    return out


def column_sum(table, name):
    """the sum of the columns headed name over the rows under each header"""
    total, cols = 0, []
    for r in table:
        if name in r:
            cols = [i for i, c in enumerate(r) if c == name]
            continue
        for i in cols:
            if i < len(r):
                try:
                    total += int(r[i])
                except ValueError:
                    pass
    return total


def failed_tests(path):
    """the names of the tests a gtest run (tests.txt) reports failed"""
    names = []
    for line in open(path, encoding="utf-8"):
        if line.startswith("[  FAILED  ] ") and "," not in line and "listed below" not in line:
            name = line[len("[  FAILED  ] "):].split()[0]
            if name not in names:
                names.append(name)
    return names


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
    head = (["turned off"] + [f"{t}: cells moved / fail Δ" for t in TABLES] + ["silently wrong Δ"]
            + ["main job: EXACT RMS px", "tests failed"])
    print("| " + " | ".join(head) + " |\n|" + "---|" * len(head))
    failed = {}
    for name in [base] + names:
        cells = [name if name != base else "none (the default)"]
        tabs = {t: rows(os.path.join(out, name, t + ".md")) for t in TABLES}
        for t in TABLES:
            moved = sum(a != b for ra, rb in zip(tabs[t], ref[t]) for a, b in zip(ra, rb))
            moved += abs(len(tabs[t]) - len(ref[t]))
            cells.append(f"{moved} / {column_sum(tabs[t], 'fail') - column_sum(ref[t], 'fail'):+d}")
        cells.append(f"{sum(column_sum(tabs[t], c) - column_sum(ref[t], c) for t, c in SILENT):+d}")
        cells.append(main_rms(os.path.join(out, name, "main.txt")))
        failed[name] = failed_tests(os.path.join(out, name, "tests.txt"))
        cells.append(str(len(failed[name])))
        print("| " + " | ".join(cells) + " |")
    print("\nThe tests that fail:")
    for name in [base] + names:
        if failed[name]:
            print(f"- {name}: " + ", ".join(f"`{t}`" for t in failed[name]))


if __name__ == "__main__":
    main()
