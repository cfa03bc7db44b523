# SPDX-License-Identifier: GPL-3.0-or-later
# The Python module: the same plugins and numbers as the CLI, arrays in and out,
# errors as exceptions, progress and Ctrl+C, sweeps, the viewer.
import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

from conftest import DATA_DIR, meshqa_command

meshqa = pytest.importorskip("meshqa", reason="the Python module is not built")
pd = pytest.importorskip("pandas")

ARMADILLO = DATA_DIR / "armadillo.off"
SMOOTHED = DATA_DIR / "armadillo_lap_f0.3_i10.off"
BUNNY = DATA_DIR / "bunny2503.off"


@pytest.fixture(scope="module")
def pair():
    return meshqa.load(str(ARMADILLO)), meshqa.load(str(SMOOTHED))


def cli_json(*args):
    done = subprocess.run([meshqa_command(), *map(str, args), "--json", "--quiet"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def as_float(v):
    return float(v) if not isinstance(v, str) else float(v.replace("inf", "inf"))


@pytest.mark.parametrize("metric_id", [p.id for p in meshqa.plugins() if p.kind == "metric"])
def test_every_metric_gives_the_clis_value_exactly(pair, metric_id):
    ref, dist = pair
    ours = meshqa.metric(metric_id, ref, dist)
    theirs = cli_json("metric", metric_id, ARMADILLO, SMOOTHED)
    assert ours.value == as_float(theirs["value"])
    assert set(ours.scalars) == set(theirs["scalars"])
    for name, scalar in ours.scalars.items():
        assert scalar.value == as_float(theirs["scalars"][name]), name
    assert [m["name"] for m in theirs["maps"]] == list(ours.maps)


def test_compare_is_a_table_of_every_metric(pair):
    frame = meshqa.compare(*pair)
    assert list(frame.columns) == ["metric", "value", "unit", "direction", "seconds", "status", "reason"]
    assert set(frame["status"]) == {"done"}
    msdm2 = frame.set_index("metric").loc["msdm2"]
    assert msdm2["value"] == frame.attrs["results"]["msdm2"].value
    different = meshqa.compare(meshqa.load(str(DATA_DIR / "cow.off")), meshqa.load(str(DATA_DIR / "cow_simp.off")))
    rms = different.set_index("metric").loc["rms"]
    assert rms["status"] == "not-applicable" and np.isnan(rms["value"])
    assert "correspondence" in rms["reason"]


def test_arrays_round_trip_through_a_mesh_and_a_file(tmp_path):
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    m = meshqa.Mesh(v, f)
    assert m.vertex_count == 4 and m.face_count == 4
    np.testing.assert_array_equal(m.vertices, v)
    np.testing.assert_array_equal(m.faces, f)
    assert m.faces.dtype == np.int64 and m.vertices.dtype == np.float64
    m.vertices[0, 0] = 99  # a copy: the mesh does not change
    assert m.vertices[0, 0] == 0
    m.save(str(tmp_path / "t.ply"))
    back = meshqa.load(str(tmp_path / "t.ply"))
    np.testing.assert_array_equal(back.vertices, v)
    np.testing.assert_array_equal(back.faces, f)
    assert m.info()["closed"] and m.info()["manifold"]
    lo, hi = m.bbox
    assert list(lo) == [0, 0, 0] and list(hi) == [1, 1, 1]
    quad = meshqa.Mesh(np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0.0]]), [[0, 1, 2, 3]])
    assert quad.polygons == [[0, 1, 2, 3]]


@pytest.mark.parametrize("vertices, faces, message", [
    (np.zeros((3, 2)), [[0, 1, 2]], "N x 3"),
    (np.array([[0, 0, 0], [1, 0, 0], [0, np.nan, 0]]), [[0, 1, 2]], "vertices[2]"),
    (np.eye(3), [[0, 1, 5]], "faces[0] refers to vertex 5"),
    (np.eye(3), [[0, 1, 1]], "no faces left after dropping the degenerate ones"),
    (np.eye(3).astype(complex), [[0, 1, 2]], "real numbers"),
    (np.eye(3), np.array([[0.0, 1.0, 2.0]]), "integers"),
])
def test_bad_arrays_give_a_value_error_naming_the_row(vertices, faces, message):
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        meshqa.Mesh(vertices, faces)


def test_repairs_are_reported_and_strict_refuses():
    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [-1, 0, 0], [-1, -1, 0.0]])
    bowtie = [[0, 1, 2], [0, 3, 4]]
    with pytest.raises(ValueError, match="vertex 0 is a non-manifold vertex"):
        meshqa.Mesh(points, bowtie, strict=True)
    mesh = meshqa.Mesh(points, bowtie)
    assert mesh.repairs == {"duplicated_vertices": 1}
    assert mesh.repair_notes == ["duplicated 1 non-manifold vertex (the copy is appended after the file's vertices)"]
    assert mesh.vertex_count == 6
    np.testing.assert_array_equal(mesh.vertices[:5], points)
    np.testing.assert_array_equal(mesh.vertices[5], points[0])
    assert meshqa.Mesh(points, [[0, 1, 2]]).repairs == {}


def test_load_repairs_triangulates_and_reads_point_sets(tmp_path):
    quad = tmp_path / "quad.off"
    quad.write_text("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")
    assert meshqa.load(str(quad)).repairs == {}
    triangles = meshqa.load(str(quad), triangles=True)
    assert triangles.repairs == {"triangulated_polygons": 1}
    assert triangles.face_count == 2
    with pytest.raises(meshqa.FileError, match="only triangle meshes are supported"):
        meshqa.load(str(quad), triangles=True, strict=True)
    points = tmp_path / "points.off"
    points.write_text("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
    cloud = meshqa.load(str(points))
    assert cloud.repairs == {"point_set": True}
    assert (cloud.vertex_count, cloud.face_count) == (3, 0)


def test_filters_return_new_meshes_and_check_their_keywords(pair):
    ref, _ = pair
    before = ref.vertices
    smooth = meshqa.filter("laplacian", ref, factor=0.3, iterations=10)
    np.testing.assert_array_equal(ref.vertices, before)
    np.testing.assert_array_equal(smooth.vertices, meshqa.load(str(SMOOTHED)).vertices)  # MEPP's bits
    with pytest.raises(TypeError, match="'facter'; its parameters: factor, iterations, preserve_boundaries"):
        meshqa.filter("laplacian", ref, facter=0.3)
    with pytest.raises(TypeError, match="must be int"):
        meshqa.filter("laplacian", ref, iterations=2.5)
    assert meshqa.filters.laplacian(ref, factor=0.3, iterations=10).vertex_count == ref.vertex_count


def test_every_exception_class_with_the_clis_message(tmp_path):
    assert issubclass(meshqa.FileError, meshqa.Error)
    for cls in (meshqa.RequirementError, meshqa.ParameterError, meshqa.SpecError, meshqa.Cancelled):
        assert issubclass(cls, meshqa.Error)
    (tmp_path / "t.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    with pytest.raises(meshqa.FileError, match="t.off: header claims 3 vertices"):
        meshqa.load(str(tmp_path / "t.off"))  # the same message as the CLI's
    cow, simp = meshqa.load(str(DATA_DIR / "cow.off")), meshqa.load(str(DATA_DIR / "cow_simp.off"))
    with pytest.raises(meshqa.RequirementError, match="one-to-one vertex correspondence"):
        meshqa.metric("rms", cow, simp)
    with pytest.raises(meshqa.ParameterError, match="factor"):
        meshqa.filter("laplacian", cow, factor=2.0)
    with pytest.raises(meshqa.SpecError, match="no metric named 'nope'"):
        meshqa.sweep({"pairs": [{"reference": str(BUNNY), "distorted": str(BUNNY)}], "metrics": ["nope"]}, tmp_path)
    with pytest.raises(ValueError, match="no metric named"):
        meshqa.metric("nope", cow, cow)
    # The CLI prints the same text after "meshqa: error: ".
    done = subprocess.run([meshqa_command(), "metric", "rms", DATA_DIR / "cow.off", DATA_DIR / "cow_simp.off"],
                          capture_output=True, text=True)
    try:
        meshqa.metric("rms", cow, simp)
    except meshqa.RequirementError as e:
        assert done.stderr.strip() == f"meshqa: error: {e}"


def test_plugins_list_their_declarations():
    plugins = {p.id: p for p in meshqa.plugins()}
    lap = plugins["laplacian"]
    assert lap.kind == "filter" and lap.role == "smoothing" and lap.strength == "factor"
    factor = next(q for q in lap.parameters if q.name == "factor")
    assert (factor.type, factor.default, factor.min, factor.max) == ("real", 0.03, 0.0, 1.0)
    assert plugins["msdm2"].direction == "lower is better" and "Lavoue" in plugins["msdm2"].citation
    assert "direction" in str(__import__("inspect").signature(meshqa.metrics.msdm2))
    assert "curvature" in meshqa.metrics.msdm2.__doc__


def test_progress_is_reported_in_order_on_the_calling_thread(pair):
    seen = []
    caller = threading.get_ident()

    def progress(fraction, stage):
        assert threading.get_ident() == caller
        seen.append((fraction, stage))

    meshqa.metric("msdm", *pair, progress=progress)
    assert seen, "no progress at all"
    fractions = [f for f, _ in seen]
    assert fractions == sorted(fractions) and 0 <= fractions[0] and fractions[-1] <= 1
    assert any(stage.startswith("MSDM: ") for _, stage in seen)


def test_a_keyboard_interrupt_cancels_the_work_and_leaves_python_usable(pair):
    ref, _ = pair
    big = meshqa.filter("subdivide", ref, iterations=2)  # 416k vertices: msdm takes many seconds
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    started = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        meshqa.metric("msdm", big, big)
    latency = time.perf_counter() - started - 0.5
    print(f"cancelled {latency:.3f} s after Ctrl+C")
    assert meshqa.metric("rms", ref, ref).value == 0  # the interpreter and the module still work


def test_threads_bound_the_work_and_give_the_same_numbers(pair):
    assert meshqa.metric("hausdorff", *pair, threads=1).value == meshqa.metric("hausdorff", *pair).value


def test_a_sweep_from_python_gives_the_clis_rows(tmp_path):
    spec = {"models": [str(BUNNY)],
            "distortions": [{"filter": "laplacian", "grid": {"factor": [0.1, 0.3]}}],
            "metrics": ["msdm2", "hausdorff", {"metric": "rms", "label": "rms"}]}
    (tmp_path / "spec.json").write_text(json.dumps(spec))
    frame = meshqa.sweep(spec, tmp_path / "py")
    done = subprocess.run([meshqa_command(), "sweep", tmp_path / "spec.json", "-o", tmp_path / "cli", "--quiet"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    cli = pd.read_csv(tmp_path / "cli" / "results.csv", keep_default_na=False, dtype=str)
    assert list(frame.columns) == list(cli.columns)
    assert len(frame) == len(cli)
    for (_, a), (_, b) in zip(frame.iterrows(), cli.iterrows()):
        assert (a["model"], a["parameters"], a["metric"], a["quantity"]) == (b["model"], b["parameters"], b["metric"], b["quantity"])
        assert a["value"] == float(b["value"]), (a["quantity"], a["value"], b["value"])
    again = meshqa.sweep(spec, tmp_path / "py")
    assert again.attrs["counts"]["cached"] == 6 and again.attrs["counts"]["done"] == 0


def _non_blank(png):
    import matplotlib.pyplot as plt
    image = plt.imread(png)
    return image.ndim == 3 and image[..., :3].std() > 0.01


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="the viewer needs a display (run under xvfb-run)")
def test_screenshot_shows_a_numpy_map_beside_meshqas(pair, tmp_path):
    ref, dist = pair
    height = dist.vertices[:, 1]
    png = meshqa.screenshot(str(tmp_path / "shot.png"), ref, dist, maps={"height": height}, size=(900, 300))
    assert _non_blank(png)


@pytest.mark.skipif(not os.environ.get("DISPLAY"), reason="the viewer needs a display (run under xvfb-run)")
def test_show_opens_the_viewer_without_blocking(pair):
    ref, dist = pair
    process = meshqa.show(ref, dist, maps={"x": dist.vertices[:, 0]}, title="meshqa test")
    try:
        time.sleep(2)
        assert process.poll() is None, "the viewer ended at once"
    finally:
        process.terminate()
        process.wait(timeout=30)
