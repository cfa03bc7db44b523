#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every metric at ten million faces: wall time and peak memory, one process each.

The pair is made at run time from the bundled armadillo (26,002 vertices, 52,000
faces): --loops Loop subdivisions (4 by default: 6,656,002 vertices, 13,312,000
faces), saved as binary PLY, and its Laplacian copy (MEPP's operator, factor 0.3,
10 iterations). Then:

  make       the subdivision and the smoothing, each a whole `meshqa filter` run;
  load       `meshqa bench --load` on the reference: read, parse, build and check
             in one process, beside CGAL's reader;
  metrics    `meshqa metric ID REF DIST` for every metric (or --metrics), each a
             whole process under /usr/bin/time -v (both loads included), with
             --threads threads: its wall time, its peak resident memory and its
             value. A metric that fails, or runs past --timeout, is reported as
             such, with the reason, never as a number, and the script then
             exits with status 1 after the table.

    scripts/bench-huge.py [--loops N] [--metrics ID,...] [--threads N]
                          [--timeout S] [--work DIR] [--build DIR] [--meshqa PATH]

With --work DIR the pair is kept there and made again only when missing.
"""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "tests", "data")
TIME = "/usr/bin/time"


def timed(command, timeout=None):
    """Runs command under /usr/bin/time -v: (seconds, peak MiB, stdout, error or None)."""
    start = time.perf_counter()
    # A process group of its own, so that a timeout stops the program and not only `time`.
    child = subprocess.Popen([TIME, "-v"] + command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             start_new_session=True)
    try:
        out, err = child.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(child.pid, signal.SIGKILL)
        child.communicate()
        return time.perf_counter() - start, None, "", f"stopped after {timeout:g} s"
    seconds = time.perf_counter() - start
    peak = re.search(r"Maximum resident set size \(kbytes\): (\d+)", err)
    peak_mib = int(peak.group(1)) / 1024 if peak else None
    error = None
    if child.returncode != 0:
        # The program's own last words, before time's report.
        report = err.find("\tCommand being timed")
        own = [l for l in (err[:report] if report >= 0 else err).splitlines()
               if l.strip() and not l.startswith("Command terminated by signal")]
        killed = re.search(r"Command terminated by signal (\d+)", err)
        error = f"exit {child.returncode}" + (f" (signal {killed.group(1)})" if killed else "")
        if own:
            error += ": " + own[-1]
    return seconds, peak_mib, out, error


def make_pair(meshqa, work, loops):
    ref = os.path.join(work, f"armadillo_loop{loops}.ply")
    dist = os.path.join(work, f"armadillo_loop{loops}_lap_f0.3_i10.ply")
    steps = [("subdivide", [meshqa, "filter", "subdivide", os.path.join(DATA, "armadillo.off"), "-o", ref,
                            "--iterations", str(loops)], ref),
             ("laplacian", [meshqa, "filter", "laplacian", ref, "-o", dist, "--factor", "0.3", "--iterations", "10"],
              dist)]
    rows = []
    for name, command, out in steps:
        if os.path.exists(out):
            rows.append([f"make: {name}", "kept", "-", os.path.basename(out)])
            continue
        seconds, peak, _, error = timed(command)
        if error:
            sys.exit(f"could not make {out}: {error}")
        rows.append([f"make: {name}", f"{seconds:.1f}", f"{peak:.0f}", os.path.basename(out)])
    return ref, dist, rows


def load_row(meshqa, ref):
    seconds, peak, text, error = timed([meshqa, "bench", "--load", ref, "--repeat", "1"])
    if error:
        return ["load", "failed", "-", error]
    line = [l for l in text.splitlines() if l.startswith(ref)][0].split()
    # file vertices faces read parse build check meshqa cgal ratio
    vertices, faces = line[1], line[2]
    read, parse, build, check, total, cgal = (float(v) / 1000 for v in line[3:9])
    return ["load (in process)", f"{total:.2f}", f"{peak:.0f}",
            f"{vertices} vertices, {faces} faces: read {read:.2f} + parse {parse:.2f} + build {build:.2f} + "
            f"check {check:.2f} s; CGAL's reader {cgal:.2f} s"]


def metric_ids(meshqa):
    text = subprocess.run([meshqa, "list"], stdout=subprocess.PIPE, text=True, check=True).stdout
    return [l.split()[1] for l in text.splitlines() if l.startswith("metric ")]


def metric_row(meshqa, metric, ref, dist, threads, timeout):
    seconds, peak, text, error = timed([meshqa, "metric", metric, ref, dist, "--json", "--quiet", "--threads",
                                        str(threads)], timeout)
    peak_label = f"{peak:.0f}" if peak is not None else "-"
    if error:
        return [metric, f"{seconds:.1f}", peak_label, "no value: " + error]
    result = json.loads(text)
    value = result["value"]
    notes = "; ".join(result.get("notes", []))
    return [metric, f"{seconds:.1f}", peak_label, f"{value}" + (f" ({notes})" if notes else "")]


def print_row(row):
    """One row as soon as it is known, so that a long run shows its results as it goes."""
    print(f"{row[0]:<18}  {row[1]:>7}  {row[2]:>8}  {row[3]}", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--loops", type=int, default=4, help="Loop subdivisions of the armadillo (4: 13.3M faces)")
    parser.add_argument("--metrics", help="comma-separated metric ids (default: every installed metric)")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=3600, help="seconds per metric")
    parser.add_argument("--work", help="folder to keep the generated pair in")
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--meshqa")
    args = parser.parse_args()
    meshqa = args.meshqa or os.path.join(args.build, "bin", "meshqa")
    if not os.access(meshqa, os.X_OK):
        sys.exit(f"no meshqa at {meshqa}: build first, or pass --meshqa")
    if not os.access(TIME, os.X_OK):
        sys.exit(f"{TIME} is needed for the peak memory (Debian package 'time')")
    work = args.work or tempfile.mkdtemp(prefix="meshqa-huge-")
    os.makedirs(work, exist_ok=True)
    try:
        print(f"armadillo after {args.loops} Loop subdivisions against its Laplacian copy; "
              f"metrics with {args.threads} threads, whole processes, both loads included", flush=True)
        print_row(["step", "wall s", "peak MiB", "value / notes"])
        ref, dist, rows = make_pair(meshqa, work, args.loops)
        rows.append(load_row(meshqa, ref))
        for row in rows:
            print_row(row)
        failed = False
        for metric in (args.metrics.split(",") if args.metrics else metric_ids(meshqa)):
            row = metric_row(meshqa, metric, ref, dist, args.threads, args.timeout)
            print_row(row)
            failed = failed or row[-1].startswith("no value")
        if failed:
            sys.exit(1)
    finally:
        if not args.work:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
