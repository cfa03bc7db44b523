# SPDX-License-Identifier: GPL-3.0-or-later
"""Files as scanners and exporters write them (tests/data/real-world): each loads,
with every repair reported, or is refused with its reason; --strict refuses what
needed repair with the reader's own message."""
import json
import os
import subprocess
from pathlib import Path

import pytest

MESHQA = os.environ["MESHQA_CLI"]
CORPUS = Path(__file__).resolve().parent.parent / "data" / "real-world"

# file: (repairs in `info --json`, vertices, faces, the warning's words, the strict refusal)
LOADED = {
    "nonmanifold-edge.off": ({"duplicated_vertices": 4}, 9, 3, "duplicated 4 non-manifold vertices",
                             "face 2 makes a non-manifold edge or vertex (edge 0-1 would get a third face)"),
    "bowtie.obj": ({"duplicated_vertices": 1}, 6, 2, "duplicated 1 non-manifold vertex",
                   "vertex 0 is a non-manifold vertex"),
    "pinched-polygon.obj": ({"split_faces": 1, "duplicated_vertices": 1}, 6, 2,
                            "split 1 face that passes through one point twice", "face 0 repeats vertex 0"),
    "repeated-corner.stl": ({"merged_corners": 1, "dropped_degenerate_faces": 1}, 4, 4,
                            "dropped 1 degenerate face", "face 4 repeats vertex 2 (degenerate face)"),
    "duplicate-face.ply": ({"dropped_duplicate_faces": 1}, 4, 4, "dropped 1 duplicate face",
                           "face 4 makes a non-manifold edge or vertex"),
    "flipped-face.off": ({"reoriented_faces": 1}, 4, 2, "reversed 1 face to orient the surface consistently",
                         "inconsistent orientation"),
    "points-only.ply": ({"point_set": True}, 5, 0, "no faces: loaded as a point set", "no faces"),
    "quad-cube.obj": ({}, 8, 6, "not kept: texture coordinates (1 vt line), normals (1 vn line)", None),
    "mixed-polygons.off": ({}, 5, 2, None, None),
    "coloured-comments.ply": ({}, 4, 4, "not kept: vertex properties red, green, blue", None),
    "coloured.off": ({}, 4, 4, "not kept: face colours (1 face), vertex colours (COFF)", None),
    "crlf.off": ({}, 4, 4, None, None),
}
REFUSED = {
    "truncated.off": "truncated: the header announces 4 faces but the file ends after 2",
    "nan-vertex.obj": "vertex 1 has a non-finite coordinate",
}


def meshqa(*args):
    return subprocess.run([MESHQA, *args], capture_output=True, text=True, timeout=60)


def test_the_corpus_is_covered():
    assert sorted(p.name for p in CORPUS.iterdir()) == sorted([*LOADED, *REFUSED])


@pytest.mark.parametrize("name", sorted(LOADED))
def test_loads_and_reports_each_repair(name):
    repairs, vertices, faces, warning, refusal = LOADED[name]
    path = str(CORPUS / name)
    run = meshqa("info", "--json", path)
    assert run.returncode == 0, run.stderr
    info = json.loads(run.stdout)
    assert info["repairs"] == repairs
    assert (info["vertices"], info["faces"]) == (vertices, faces)
    if repairs and not repairs.get("point_set"):
        assert info["manifold"] and info["non_manifold_vertices"] == 0
    if warning:
        assert f"meshqa: warning: {path}: " in run.stderr and warning in run.stderr
    else:
        assert run.stderr == ""
    strict = meshqa("info", "--strict", path)
    if refusal:
        assert strict.returncode == 1 and refusal in strict.stderr and path in strict.stderr
    else:
        assert strict.returncode == 0, strict.stderr


@pytest.mark.parametrize("name", sorted(REFUSED))
def test_refuses_what_cannot_be_repaired_with_the_reason(name):
    path = str(CORPUS / name)
    run = meshqa("info", path)
    assert run.returncode == 1
    assert run.stderr == f"meshqa: error: {path}: {REFUSED[name]}\n"


def test_metrics_triangulate_polygons_and_report_it_in_json():
    cube = str(CORPUS / "quad-cube.obj")
    run = meshqa("metric", "hausdorff", cube, cube, "--json")
    assert run.returncode == 0, run.stderr
    result = json.loads(run.stdout)
    assert result["repairs"]["reference"] == {"triangulated_polygons": 6}
    assert float(result["value"]) == 0.0
    assert "triangulated 6 polygons" in run.stderr
    refused = meshqa("metric", "hausdorff", cube, cube, "--strict")
    assert refused.returncode == 1 and "face 0 has 4 vertices; only triangle meshes are supported" in refused.stderr


def test_point_sets_pair_by_vertex_order_and_are_refused_where_a_surface_is_needed(tmp_path):
    points = CORPUS / "points-only.ply"
    moved = tmp_path / "moved.ply"
    moved.write_text(points.read_text().replace("0.2 0.2 0.2", "0.2 0.2 0.5"))
    rms = meshqa("metric", "rms", str(points), str(moved), "--json")
    assert rms.returncode == 0, rms.stderr
    assert float(json.loads(rms.stdout)["value"]) == pytest.approx(0.3 / 5 ** 0.5, rel=1e-9)
    hausdorff = meshqa("metric", "hausdorff", str(points), str(moved))
    assert hausdorff.returncode == 1
    assert f"the reference mesh ({points}) is a point set (no faces), and hausdorff needs a surface" in hausdorff.stderr
    msdm2 = meshqa("metric", "msdm2", str(CORPUS / "quad-cube.obj"), str(points))
    assert msdm2.returncode == 1
    assert f"the distorted mesh ({points}) is a point set (no faces), and msdm2 needs a surface" in msdm2.stderr


def test_hausdorff_measures_a_point_set_to_a_reference_surface():
    # Four points are corners of the unit cube, one is 0.2 inside it.
    run = meshqa("metric", "hausdorff", str(CORPUS / "quad-cube.obj"), str(CORPUS / "points-only.ply"), "--json")
    assert run.returncode == 0, run.stderr
    scalars = json.loads(run.stdout)["scalars"]
    assert scalars["hausdorff"] == pytest.approx(0.2, abs=1e-12)
    assert scalars["mean"] == pytest.approx(0.04, abs=1e-12)
    assert scalars["rms"] == pytest.approx((0.04 / 5) ** 0.5, abs=1e-12)
    assert scalars["dist_to_ref_min"] == pytest.approx(0.0, abs=1e-12)
    assert scalars["samples_dist"] == 5
    assert not any(name.startswith("ref_to_dist") for name in scalars)


def test_a_reordered_copy_is_refused_by_the_per_vertex_metrics(tmp_path):
    lines = (CORPUS / "crlf.off").read_text().splitlines()
    # Swap vertices 0 and 3 and renumber the faces: the same surface, another order.
    vertices = lines[2:6]
    vertices[0], vertices[3] = vertices[3], vertices[0]
    swap = {"0": "3", "3": "0"}
    faces = [" ".join([f.split()[0]] + [swap.get(i, i) for i in f.split()[1:]]) for f in lines[6:]]
    copy = tmp_path / "reordered.off"
    copy.write_text("\n".join(lines[:2] + vertices + faces) + "\n")
    reference = str(CORPUS / "crlf.off")
    assert meshqa("metric", "hausdorff", reference, str(copy), "--json").returncode == 0
    for metric in ("rms", "3drwpsnr", "msdm"):
        run = meshqa("metric", metric, reference, str(copy))
        assert run.returncode == 1, metric
        assert "the faces of the reference mesh" in run.stderr and "(a remeshed or reordered copy)" in run.stderr
