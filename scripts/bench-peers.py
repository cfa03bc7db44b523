#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""meshqa side by side with MeshLab, whole processes, interleaved, with ratios.

For each pair (the bundled armadillo against its Laplacian copy; with --large also
armadillo after two Loop subdivisions, 416,002 vertices, against its Laplacian
copy, both made at run time) it times:

  hausdorff  both directions, N area samples on the faces of each mesh (1,000,000
             by default): `meshqa metric hausdorff --samples N` with 2 threads and
             with 1, against MeshLab's "Hausdorff Distance" filter twice (face
             sampling only, N samples, no distance cap), through meshlabserver;
             the mean and RMS of both must agree within 1 %.
  laplacian  10 iterations of Laplacian smoothing with loading and saving:
             `meshqa filter laplacian` (MEPP's operator, factor 0.3) against
             MeshLab's "Laplacian Smooth" (10 steps): not the same operator, the
             same kind of work.
  load       reading the reference: meshqa's stages in one process
             (`meshqa bench --load`), against meshlabserver opening it (whole
             process, start-up included).

Each command runs --runs times (3 by default), meshqa and MeshLab taking turns,
and the median wall time is kept. meshlabserver needs an X display for its OpenGL
context: without DISPLAY the script starts one Xvfb for the whole run (its start is
not timed). Without meshlabserver it prints meshqa's figures beside MeshLab's
recorded ones, labelled as recorded.

    scripts/bench-peers.py [--large] [--runs N] [--samples N] [--build DIR]
                           [--meshqa PATH] [--meshlabserver PATH]

MSDM2 against MEPP2 has its own script, scripts/bench-msdm2.py (--mepp2 COMMAND runs
MEPP2 beside it).
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "tests", "data")

# MeshLab 2020.09 (Debian 12's meshlabserver), whole process, on a quiet 2-core
# machine of the kind meshqa is developed on: median of 3 runs.
RECORDED = {
    ("armadillo", "hausdorff"): 8.0,
    ("armadillo 416k", "hausdorff"): 29.7,
    ("armadillo 416k", "laplacian"): 2.2,
}

HAUSDORFF_STEP = """ <filter name="Hausdorff Distance">
  <Param type="RichMesh" value="{sampled}" name="SampledMesh"/>
  <Param type="RichMesh" value="{target}" name="TargetMesh"/>
  <Param type="RichBool" value="false" name="SaveSample"/>
  <Param type="RichBool" value="false" name="SampleVert"/>
  <Param type="RichBool" value="false" name="SampleEdge"/>
  <Param type="RichBool" value="false" name="SampleFauxEdge"/>
  <Param type="RichBool" value="true" name="SampleFace"/>
  <Param type="RichInt" value="{samples}" name="SampleNum"/>
  <Param type="RichAbsPerc" value="{cap}" min="0" max="{cap}" name="MaxDist"/>
 </filter>
"""

LAPLACIAN_STEP = """ <filter name="Laplacian Smooth">
  <Param type="RichInt" value="10" name="stepSmoothNum"/>
  <Param type="RichBool" value="true" name="Boundary"/>
  <Param type="RichBool" value="true" name="cotangentWeight"/>
  <Param type="RichBool" value="false" name="Selected"/>
 </filter>
"""


def script(steps):
    return "<!DOCTYPE FilterScript>\n<FilterScript>\n" + "".join(steps) + "</FilterScript>\n"


def run(command, env=None):
    start = time.perf_counter()
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"failed ({done.returncode}): {' '.join(command)}\n{done.stdout[-2000:]}")
    return seconds, done.stdout


def make_pairs(meshqa, work, large):
    pairs = [("armadillo", os.path.join(DATA, "armadillo.off"), os.path.join(DATA, "armadillo_lap_f0.3_i10.off"))]
    if large:
        ref = os.path.join(work, "armadillo_loop2.off")
        dist = os.path.join(work, "armadillo_loop2_lap_f0.3_i10.off")
        run([meshqa, "filter", "subdivide", pairs[0][1], "-o", ref, "--iterations", "2"])
        run([meshqa, "filter", "laplacian", ref, "-o", dist, "--factor", "0.3", "--iterations", "10"])
        pairs.append(("armadillo 416k", ref, dist))
    return pairs


def start_display():
    """A private Xvfb for meshlabserver's OpenGL context; returns (process, env)."""
    if os.environ.get("DISPLAY"):
        return None, dict(os.environ)
    xvfb = shutil.which("Xvfb")
    if not xvfb:
        sys.exit("meshlabserver needs an X display: set DISPLAY or install xvfb")
    # Xvfb picks a free display itself and writes its number to the pipe once ready.
    read_end, write_end = os.pipe()
    server = subprocess.Popen([xvfb, "-displayfd", str(write_end), "-screen", "0", "640x480x24", "-nolisten", "tcp"],
                              pass_fds=(write_end,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_end)
    with os.fdopen(read_end) as pipe:
        number = pipe.readline().strip()
    if not number:
        server.terminate()
        sys.exit("Xvfb did not start")
    return server, dict(os.environ, DISPLAY=f":{number}")


def meshlab_distances(log, sampled_names):
    """(mean, rms) of each direction, by the name of the sampled mesh, in the order given."""
    found = {}
    pattern = (r"^\s*Sampled \d+ pts \(rng: \d+\) on (\S+) searched closest on \S+\n\s*min : [\d.e+-]+\s+"
               r"max [\d.e+-]+\s+mean : ([\d.e+-]+)\s+RMS : ([\d.e+-]+)")
    for sampled, mean, rms in re.findall(pattern, log, re.MULTILINE):  # the lines without "LOG:"
        found.setdefault(sampled, (float(mean), float(rms)))
    return [found[n] for n in sampled_names if n in found]


def median_runs(runs, commands):
    """Runs each command `runs` times, taking turns; the median seconds and last output of each."""
    times = [[] for _ in commands]
    outputs = [None] * len(commands)
    for _ in range(runs):
        for k, (command, env) in enumerate(commands):
            seconds, outputs[k] = run(command, env)
            times[k].append(seconds)
    return [statistics.median(t) for t in times], outputs


def row(table, *cells):
    table.append([str(c) for c in cells])


def print_table(table):
    widths = [max(len(r[k]) for r in table) for k in range(len(table[0]))]
    for r in table:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip())


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--large", action="store_true", help="add the 416k-vertex pair")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--samples", type=int, default=1000000)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--meshqa")
    parser.add_argument("--meshlabserver", default=shutil.which("meshlabserver"))
    args = parser.parse_args()
    meshqa = args.meshqa or os.path.join(args.build, "bin", "meshqa")
    if not os.access(meshqa, os.X_OK):
        sys.exit(f"no meshqa at {meshqa}: build first, or pass --meshqa")
    meshlab = args.meshlabserver
    work = tempfile.mkdtemp(prefix="meshqa-peers-")
    server, env = start_display() if meshlab else (None, None)
    try:
        pairs = make_pairs(meshqa, work, args.large)
        table = [["pair", "task", "meshqa 2 thr s", "meshqa 1 thr s", "MeshLab s", "ratio 2 thr", "ratio 1 thr",
                  "agreement"]]
        for name, ref, dist in pairs:
            bench_hausdorff(table, name, ref, dist, meshqa, meshlab, env, args, work)
            bench_laplacian(table, name, ref, meshqa, meshlab, env, args, work)
            bench_load(table, name, ref, meshqa, meshlab, env, args)
        print(f"median of {args.runs} runs each, taking turns; ratio = MeshLab / meshqa "
              f"({'MeshLab measured in this run' if meshlab else 'MeshLab figures recorded, not measured'})")
        print_table(table)
    finally:
        if server:
            server.terminate()
        shutil.rmtree(work, ignore_errors=True)


def ratio(theirs, ours):
    return f"{theirs / ours:.2f}" if theirs and ours else "-"


def bench_hausdorff(table, name, ref, dist, meshqa, meshlab, env, args, work):
    ours = [meshqa, "metric", "hausdorff", ref, dist, "--samples", str(args.samples), "--json"]
    commands = [(ours + ["--threads", "2"], None), (ours + ["--threads", "1"], None)]
    if meshlab:
        # No cap on the distance searched: twice the bounding-box diagonal.
        diagonal = json.loads(run(ours + ["--samples", "1000"])[1])["scalars"]["bbox_diagonal"]
        mlx = os.path.join(work, "hausdorff.mlx")
        cap = f"{2 * diagonal:.6f}"
        with open(mlx, "w") as f:
            f.write(script([HAUSDORFF_STEP.format(sampled=0, target=1, samples=args.samples, cap=cap),
                            HAUSDORFF_STEP.format(sampled=1, target=0, samples=args.samples, cap=cap)]))
        commands.append(([meshlab, "-i", ref, "-i", dist, "-s", mlx], env))
    times, outputs = median_runs(args.runs, commands)
    scalars = json.loads(outputs[0])["scalars"]
    agreement = "-"
    if meshlab:
        theirs = meshlab_distances(outputs[2], [os.path.basename(ref), os.path.basename(dist)])
        if len(theirs) != 2:
            sys.exit("could not read MeshLab's Hausdorff output:\n" + outputs[2][-2000:])
        mine = [(scalars["ref_to_dist_mean"], scalars["ref_to_dist_rms"]),
                (scalars["dist_to_ref_mean"], scalars["dist_to_ref_rms"])]
        worst = max(abs(a - b) / b for m, t in zip(mine, theirs) for a, b in zip(m, t))
        agreement = f"mean, RMS within {100 * worst:.2f} %"
        if worst > 0.01:
            agreement += " (over 1 %!)"
    theirs_s = times[2] if meshlab else RECORDED.get((name, "hausdorff"))
    label = f"{theirs_s:.2f}" if theirs_s else "-"
    if theirs_s and not meshlab:
        label += " (recorded)"
    row(table, name, f"hausdorff {args.samples} samples", f"{times[0]:.2f}", f"{times[1]:.2f}", label,
        ratio(theirs_s, times[0]), ratio(theirs_s, times[1]), agreement)


def bench_laplacian(table, name, ref, meshqa, meshlab, env, args, work):
    out_ours = os.path.join(work, "meshqa_laplacian.off")
    ours = [meshqa, "filter", "laplacian", ref, "-o", out_ours, "--factor", "0.3", "--iterations", "10"]
    commands = [(ours + ["--threads", "2"], None), (ours + ["--threads", "1"], None)]
    if meshlab:
        mlx = os.path.join(work, "laplacian.mlx")
        with open(mlx, "w") as f:
            f.write(script([LAPLACIAN_STEP]))
        commands.append(([meshlab, "-i", ref, "-o", os.path.join(work, "meshlab_laplacian.off"), "-s", mlx], env))
    times, _ = median_runs(args.runs, commands)
    theirs_s = times[2] if meshlab else RECORDED.get((name, "laplacian"))
    label = f"{theirs_s:.2f}" if theirs_s else "-"
    if theirs_s and not meshlab:
        label += " (recorded)"
    row(table, name, "laplacian 10 it., load + save", f"{times[0]:.2f}", f"{times[1]:.2f}", label,
        ratio(theirs_s, times[0]), ratio(theirs_s, times[1]), "other operator")


def bench_load(table, name, ref, meshqa, meshlab, env, args):
    _, text = run([meshqa, "bench", "--load", ref, "--repeat", str(args.runs)])
    line = [l for l in text.splitlines() if l.startswith(ref)][0].split()
    # file vertices faces read parse build check meshqa cgal ratio
    read, parse, build, check, total = (float(v) / 1000 for v in line[3:8])
    theirs_s = None
    if meshlab:
        times, _ = median_runs(args.runs, [([meshlab, "-i", ref], env)])
        theirs_s = times[0]
    split = f"read {read:.3f} + parse {parse:.3f} + build {build:.3f} + check {check:.3f} s"
    row(table, name, "load the reference", f"{total:.3f} (in process)", "-",
        f"{theirs_s:.2f} (whole process)" if theirs_s else "-", "-", "-", split)


if __name__ == "__main__":
    main()
