#!/usr/bin/env python3
"""Runs a program that writes figures and TUM trajectories, then checks them:
each --png exists, is a PNG and is not empty; each --tum has the TUM header,
8 numbers a line, strictly increasing time and unit quaternions; each
--standalone SCRIPT REPORT PNG draws the figure again from the report alone."""

import argparse
import math
import os
import subprocess
import sys

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def check_png(path):
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        return [f"{path}: missing or empty"]
    with open(path, "rb") as f:
        return [] if f.read(8) == PNG_SIGNATURE else [f"{path}: not a PNG"]


def check_tum(path):
    if not os.path.isfile(path):
        return [f"{path}: missing"]
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    if not lines or lines[0] != "# timestamp tx ty tz qx qy qz qw":
        return [f"{path}:1: not the TUM header"]
    errors, last_t = [], -math.inf
    for number, line in enumerate(lines[1:], 2):
        words = line.split()
        if len(words) != 8:
            errors.append(f"{path}:{number}: {len(words)} columns, not 8")
            continue
        t, *rest = (float(w) for w in words)
        if not all(math.isfinite(v) for v in (t, *rest)):
            errors.append(f"{path}:{number}: not finite")
        if t <= last_t:
            errors.append(f"{path}:{number}: time {t} not after {last_t}")
        last_t = t
        norm = math.sqrt(sum(q * q for q in rest[3:]))
        if abs(norm - 1.0) > 1e-6:
            errors.append(f"{path}:{number}: |q| = {norm}")
        if len(errors) > 5:
            break
    if len(lines) < 3:
        errors.append(f"{path}: fewer than 2 poses")
    return errors


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--png", action="append", default=[], help="a figure the command must write")
    parser.add_argument("--tum", action="append", default=[], help="a TUM trajectory the command must write")
    parser.add_argument("--python", default=sys.executable, help="the interpreter of --standalone scripts")
    parser.add_argument("--standalone", nargs=3, action="append", default=[], metavar=("SCRIPT", "REPORT", "PNG"),
                        help="run SCRIPT REPORT PNG afterwards and check PNG")
    parser.add_argument("command", nargs=argparse.REMAINDER, help="-- the program and its arguments")
    args = parser.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if command:  # what the command is to write must not be left from an earlier run
        for path in args.png + args.tum + [s[2] for s in args.standalone]:
            if os.path.exists(path):
                os.remove(path)
        print("running:", " ".join(command), flush=True)
        status = subprocess.run(command, check=False).returncode
        if status != 0:
            sys.exit(f"the command exited with status {status}")
    errors = []
    for script, report, png in args.standalone:
        status = subprocess.run([args.python, script, report, png], check=False).returncode
        if status != 0:
            errors.append(f"{script} {report} {png}: exit status {status}")
        args.png.append(png)
    for path in args.png:
        errors += check_png(path)
    for path in args.tum:
        errors += check_tum(path)
    for e in errors:
        print("FAILED:", e)
    if errors:
        sys.exit(1)
    print(f"ok: {len(args.png)} PNG(s), {len(args.tum)} TUM file(s)")


if __name__ == "__main__":
    main()
