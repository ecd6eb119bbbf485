#!/usr/bin/python3
"""Kt and Kt1 against dp of several studies on one plot, read from the tables that
states/convergence_report.py writes (its first table: variant, dp, Kt, Kt1, ...).

    /usr/bin/python3 tests/bench/compare_studies.py LABEL=STUDY.md [LABEL=STUDY.md ...] --out PLOT.png

Why: the same study before and after a change (the wavemaker's calibration, a scheme option)
is read best as two sets of lines on the same axes."""
import argparse
import sys


def study_rows(path):
    """{variant: [(dp, Kt, Kt1)]} from the report's per-dp table."""
    rows = {}
    with open(path) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) == 6 and cells[0] in ("A", "B"):
                try:
                    rows.setdefault(cells[0], []).append(tuple(float(c) for c in cells[1:4]))
                except ValueError:
                    continue  # the second table's rows: variant, quantity, ...
    return rows


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("studies", nargs="+", metavar="LABEL=STUDY.md")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    studies = []
    for spec in a.studies:
        label, _, path = spec.partition("=")
        try:
            rows = study_rows(path)
        except OSError as e:
            sys.exit("compare_studies: %s: %s" % (spec, e.strerror))
        if not path or not rows:
            sys.exit("compare_studies: %s: no per-dp table of convergence_report.py in it (LABEL=STUDY.md)" % spec)
        studies.append((label, rows))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, (column, name) in zip(axes, ((1, "Kt (zero up-crossing H_t / H_empty)"), (2, "Kt1 (first harmonics)"))):
        for style, (label, rows) in zip(("o-", "s--", "^:", "d-."), studies):
            for colour, variant in (("tab:blue", "A"), ("tab:orange", "B")):
                pts = sorted(rows.get(variant, []))
                ax.plot([r[0] for r in pts], [r[column] for r in pts], style, color=colour, label="%s, %s" % (variant, label))
        ax.set_title(name, fontsize=10)
        ax.set_xlabel("dp (m)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("transmission coefficient")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print("compare_studies: written to", a.out)


if __name__ == "__main__":
    main()
