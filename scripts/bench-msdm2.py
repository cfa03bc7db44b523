#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""MSDM2 of meshqa side by side with MEPP2's msdm2 filter, whole process.

Runs `meshqa metric msdm2` on the pairs whose MEPP2 values and times are recorded
below, loading included (as those times were taken), with 1 thread and with every
core; prints the median wall time of a few runs, the value, its difference from
MEPP2's, and the speed ratio. The armadillo f0.1/f0.5 copies and, with --large,
the 416k-vertex pair are made at run time with meshqa's MEPP Laplacian and CGAL's
Loop subdivision (the ways MEPP2's inputs were made).

    scripts/bench-msdm2.py [--large] [--runs N] [--build DIR] [--meshqa PATH]
                           [--mepp2 COMMAND [--mepp2-value REGEX]]

Without --mepp2 the MEPP2 column holds its recorded times, taken on a 2-core
virtual machine (see below): ratios then mean something only on that kind of
machine. With --mepp2, MEPP2 runs in the same run, taking turns with meshqa: the
COMMAND is a command line in which {original} and {distorted} stand for the two
files, e.g. --mepp2 "/opt/mepp2/msdm2_cli {original} {distorted}"; its median
wall time replaces the recorded one, and --mepp2-value, a regular expression with
one group, reads its MSDM2 from its output (else the recorded value is shown).
"""
import argparse
import json
import os
import re
import shlex
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "tests", "data")

# MEPP2's msdm2 filter (3 scales, distorted -> original), built Release from its public
# sources and timed on a machine of the kind meshqa is developed on (2 cores): the
# median of 3 whole-process runs (the 416k pair: one run, CPU seconds).
MEPP2 = {
    "cow": (0.51294271678, 0.03),
    "armadillo f0.1": (0.30855094915, 3.16),
    "armadillo f0.3": (0.54115195850, 2.42),
    "armadillo f0.5": (0.60583604473, 2.61),
    "armadillo 416k f0.3": (0.09142466567, 441.0),
}

# |meshqa − MEPP2| beyond which the script fails. The largest difference, from ties
# in the closest-point search broken differently, is 9.6e-5 (armadillo f0.5).
TOLERANCE = 2e-4


def run(command):
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"failed ({done.returncode}): {' '.join(command)}\n{done.stderr}")
    return done.stdout


def make_inputs(meshqa, work, large):
    os.makedirs(work, exist_ok=True)
    armadillo = os.path.join(DATA, "armadillo.off")
    pairs = [("cow", os.path.join(DATA, "cow.off"), os.path.join(DATA, "cow_simp.off"))]
    for factor in ("0.1", "0.3", "0.5"):
        smoothed = os.path.join(work, f"armadillo_lap_f{factor}_i10.off")
        if factor == "0.3":
            smoothed = os.path.join(DATA, "armadillo_lap_f0.3_i10.off")
        elif not os.path.exists(smoothed):
            run([meshqa, "filter", "laplacian", armadillo, "-o", smoothed, "--factor", factor, "--iterations", "10"])
        pairs.append((f"armadillo f{factor}", armadillo, smoothed))
    if large:
        fine = os.path.join(work, "armadillo_loop2.off")
        fine_smoothed = os.path.join(work, "armadillo_loop2_lap_f0.3_i10.off")
        if not os.path.exists(fine_smoothed):
            run([meshqa, "filter", "subdivide", armadillo, "-o", fine, "--scheme", "loop", "--iterations", "2"])
            run([meshqa, "filter", "laplacian", fine, "-o", fine_smoothed, "--factor", "0.3", "--iterations", "10"])
        pairs.append(("armadillo 416k f0.3", fine, fine_smoothed))
    return pairs


def msdm2_command(meshqa, reference, distorted, threads):
    command = [meshqa, "metric", "msdm2", reference, distorted, "--json"]
    if threads:
        command += ["--threads", str(threads)]
    return command


def timed_turns(commands, runs):
    """Runs the commands `runs` times, taking turns: the median wall seconds and last output of each."""
    walls = [[] for _ in commands]
    outputs = [None] * len(commands)
    for _ in range(runs):
        for k, command in enumerate(commands):
            start = time.perf_counter()
            outputs[k] = run(command)
            walls[k].append(time.perf_counter() - start)
    return [statistics.median(w) for w in walls], outputs


def mepp2_value(output, pattern):
    found = re.search(pattern, output) if pattern else None
    return float(found.group(1)) if found else None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--large", action="store_true", help="add the 416k-vertex pair (about a minute)")
    parser.add_argument("--runs", type=int, default=5, help="runs per timing, the median is kept (default 5)")
    parser.add_argument("--build", default=os.path.join(ROOT, "build"), help="build directory (default build/)")
    parser.add_argument("--meshqa", help="the meshqa program (default BUILD/bin/meshqa)")
    parser.add_argument("--mepp2", help="a command line running MEPP2's msdm2 on {original} and {distorted}")
    parser.add_argument("--mepp2-value", help="a regular expression whose group 1 is MSDM2 in MEPP2's output")
    args = parser.parse_args()
    meshqa = args.meshqa or os.path.join(args.build, "bin", "meshqa")
    if not os.access(meshqa, os.X_OK):
        sys.exit(f"{meshqa} not found: build meshqa first (scripts/build.sh)")
    pairs = make_inputs(meshqa, os.path.join(args.build, "bench"), args.large)
    cores = len(os.sched_getaffinity(0))  # what TBB uses by default
    mepp2_label = "MEPP2 s (measured)" if args.mepp2 else "MEPP2 s (recorded)"
    header = ("pair", "meshqa MSDM2", "MEPP2 MSDM2", "difference", mepp2_label, "1 thread s", "ratio",
              f"{cores} threads s", "ratio")
    rows = [header]
    beyond_tolerance = []
    for name, reference, distorted in pairs:
        expected, mepp2_seconds = MEPP2[name]
        runs = 1 if "416k" in name else args.runs
        commands = [msdm2_command(meshqa, reference, distorted, 1), msdm2_command(meshqa, reference, distorted, None)]
        if args.mepp2:
            commands.append([word.format(original=reference, distorted=distorted)
                             for word in shlex.split(args.mepp2)])
        seconds, outputs = timed_turns(commands, runs)
        one_thread_s, all_threads_s = seconds[0], seconds[1]
        value = json.loads(outputs[0])["value"]
        if args.mepp2:
            mepp2_seconds = seconds[2]
            measured = mepp2_value(outputs[2], args.mepp2_value)
            if measured is not None:
                expected = measured
        rows.append((name, f"{value:.10f}", f"{expected:.10f}", f"{value - expected:+.1e}", f"{mepp2_seconds:.3g}",
                     f"{one_thread_s:.3f}", f"{mepp2_seconds / one_thread_s:.1f}x", f"{all_threads_s:.3f}",
                     f"{mepp2_seconds / all_threads_s:.1f}x"))
        if not abs(value - expected) <= TOLERANCE:
            beyond_tolerance.append(name)
        print(f"done: {name}", file=sys.stderr)
    widths = [max(len(row[i]) for row in rows) for i in range(len(header))]
    for row in rows:
        print("  ".join(cell.ljust(width) for cell, width in zip(row, widths)).rstrip())
    if args.mepp2:
        print("median wall seconds of the runs, meshqa and MEPP2 taking turns (one run for the 416k pair)")
    else:
        print("meshqa: median wall seconds of the runs (one run for the 416k pair); MEPP2: recorded, median of 3\n"
              "whole-process runs, CPU seconds of one run for the 416k pair, on a 2-core virtual machine.")
    if beyond_tolerance:
        sys.exit(f"MSDM2 differs from MEPP2's by more than {TOLERANCE:g} on: {', '.join(beyond_tolerance)}")


if __name__ == "__main__":
    main()
