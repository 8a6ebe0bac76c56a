"""What the report scripts of sim/plots share: matplotlib on the Agg backend
(exit status 3 with what to install when it is missing), a report JSON and
the CSV series beside it, the command line, saving the figure."""

import argparse
import csv
import json
import math
import os
import sys

MATPLOTLIB_MISSING_STATUS = 3  # sim/plots/plot_script.cpp tells the user what to install


def pyplot():
    """matplotlib.pyplot on the Agg backend, or exit 3 saying what to install."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"{os.path.basename(sys.argv[0])}: {e}: install python3-matplotlib "
              "(sudo apt-get install python3-matplotlib)", file=sys.stderr)
        sys.exit(MATPLOTLIB_MISSING_STATUS)
    return plt


def command_line(description, report_help):
    """REPORT.json and OUT.png from the command line (--help explains both)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("report", help=report_help)
    parser.add_argument("png", help="the figure to write (PNG)")
    return parser.parse_args()


def load_report(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def plot_section(report, report_path, program):
    """The report's "plot" object: it is there when the program ran with --plot."""
    if "plot" not in report:
        sys.exit(f"{report_path}: no \"plot\" object: write the report with `{program} --plot FILE.png`")
    return report["plot"]


def read_series(report_path, name):
    """The CSV file `name` beside the report: {column: list of floats}."""
    path = os.path.join(os.path.dirname(os.path.abspath(report_path)), name)
    with open(path, newline="", encoding="utf-8") as f:
        rows = csv.reader(f)
        header = next(rows)
        columns = {h: [] for h in header}
        for row in rows:
            for h, v in zip(header, row):
                columns[h].append(float(v))
    return columns


def negate(values):
    return [-v for v in values]


def finite_or_nan(value):
    return value if isinstance(value, (int, float)) and math.isfinite(value) else float("nan")


def save(fig, png):
    fig.savefig(png, dpi=100)
    print(f"wrote {png}")
