# SPDX-License-Identifier: GPL-3.0-or-later
"""Plugins as Python functions, results as data, tables as pandas frames."""

import builtins
import inspect
import json
import os
import warnings
from dataclasses import dataclass, field
from types import SimpleNamespace
from typing import Any, Callable, Dict, List, Optional

import numpy as np

from . import _meshqa

Progress = Optional[Callable[[float, str], Any]]


@dataclass(frozen=True)
class Parameter:
    """One declared parameter: the same declaration as the CLI flag and the viewer's dialog."""

    name: str  # the keyword (preserve_boundaries)
    flag: str  # the CLI flag (--preserve-boundaries)
    type: str  # bool, int, real or choice
    default: Any  # None when it depends on the mesh (see default_description)
    default_description: str
    min: Optional[float]
    max: Optional[float]
    choices: List[str]
    unit: str
    label: str
    help: str


@dataclass(frozen=True)
class Plugin:
    """A filter or a metric as the registry lists it."""

    id: str
    kind: str  # "filter" or "metric"
    name: str
    version: str
    description: str
    citation: str
    help: str
    requirements: List[str]
    role: str  # a filter's role (smoothing, distortion, remeshing, general); "metric"
    strength: str  # the keyword of a filter's strength parameter, or ""
    parameters: List[Parameter]
    source: str  # the module file it comes from
    cost: float = 1.0  # seconds per million vertices (of both meshes for a metric): sweeps balance shards by it
    cost_per_call: float = 0.0  # seconds per call whatever the size
    memory_per_vertex: float = 0.0  # bytes per vertex beyond the meshes (0: not declared)
    direction: str = ""  # metrics: "higher is better" or "lower is better"
    unit: str = ""  # metrics: unit of the headline value
    best: float = 0.0  # metrics: the value for identical meshes
    worst: float = 0.0


@dataclass(frozen=True)
class Scalar:
    value: float
    unit: str
    description: str


@dataclass(frozen=True)
class Map:
    """Per-vertex values of a result, on the reference or the distorted mesh (vertex order)."""

    name: str
    domain: str  # "reference" or "distorted"
    unit: str
    values: np.ndarray  # float64, one per vertex; owned by this object, not copied from the C++ result


@dataclass(frozen=True)
class Result:
    """What a metric returned: the headline value first, every named value, the maps."""

    metric: str
    value: float
    unit: str
    headline: str
    scalars: Dict[str, Scalar]
    maps: Dict[str, Map]
    notes: List[str]
    seconds: float

    def to_dict(self, maps: bool = False) -> dict:
        """Plain data (JSON-ready): the scalars, notes and time; the map values too when asked."""
        out = {
            "metric": self.metric,
            "value": self.value,
            "unit": self.unit,
            "scalars": {n: s.value for n, s in self.scalars.items()},
            "units": {n: s.unit for n, s in self.scalars.items() if s.unit},
            "notes": list(self.notes),
            "seconds": self.seconds,
            "maps": [{"name": m.name, "domain": m.domain, "unit": m.unit} for m in self.maps.values()],
        }
        if maps:
            for entry, m in zip(out["maps"], self.maps.values()):
                entry["values"] = m.values.tolist()
        return out


def _result(raw: dict) -> Result:
    scalars = {name: Scalar(*value) for name, value in raw["scalars"].items()}
    maps = {m["name"]: Map(m["name"], m["domain"], m["unit"], m["values"]) for m in raw["maps"]}
    head = scalars[raw["headline"]]
    return Result(raw["metric"], head.value, head.unit, raw["headline"], scalars, maps, raw["notes"], raw["seconds"])


def plugins() -> List[Plugin]:
    """Every filter and metric the module sees (the same folders as the CLI, and beside the module)."""
    for file, problem in _meshqa.plugin_problems():
        warnings.warn(f"plugin {file}: {problem}", RuntimeWarning, stacklevel=2)
    out = []
    for p in _meshqa.plugins():
        params = [Parameter(**q) for q in p.pop("parameters")]
        out.append(Plugin(parameters=params, **p))
    return out


def filter(id: str, mesh: _meshqa.Mesh, *, progress: Progress = None, threads: Optional[int] = None,
           **parameters) -> _meshqa.Mesh:
    """Applies a filter and returns a new mesh (the input never changes).

    Keywords are the filter's parameters (``meshqa.plugins()`` or ``help(meshqa.filters.ID)``
    lists them); an unknown one raises TypeError naming the valid ones.
    """
    return _meshqa.filter(id, mesh, progress=progress, threads=threads, **parameters)


def metric(id: str, reference: _meshqa.Mesh, distorted: _meshqa.Mesh, *, progress: Progress = None,
           threads: Optional[int] = None, **parameters) -> Result:
    """Compares two meshes with one metric and returns its Result."""
    return _result(_meshqa.metric(id, reference, distorted, progress=progress, threads=threads, **parameters))


def compare(reference: _meshqa.Mesh, distorted: _meshqa.Mesh, metrics: Optional[List[str]] = None, *,
            progress: Progress = None, threads: Optional[int] = None):
    """Every metric that applies (or the listed ones) with its defaults, as a pandas DataFrame.

    One row per metric: value, unit, direction, seconds, status (done, not-applicable,
    failed, cancelled) and the reason when it has no value. The Result objects are in
    ``frame.attrs["results"]`` by metric id.
    """
    import pandas as pd

    rows, results = [], {}
    for e in _meshqa.evaluate(reference, distorted, metrics, progress=progress, threads=threads):
        r = _result(e["result"]) if e["result"] is not None else None
        if r is not None:
            results[e["metric"]] = r
        rows.append({
            "metric": e["metric"],
            "value": r.value if r is not None else np.nan,
            "unit": r.unit if r is not None else e["unit"],
            "direction": e["direction"],
            "seconds": r.seconds if r is not None else np.nan,
            "status": e["status"],
            "reason": e["reason"],
        })
    frame = pd.DataFrame(rows, columns=["metric", "value", "unit", "direction", "seconds", "status", "reason"])
    frame.attrs["results"] = results
    return frame


RESULT_COLUMNS = ["model", "distortion", "filter", "parameters", "metric", "metric_id", "quantity", "headline",
                  "value", "unit", "status", "reason", "seconds", "group", "mos", "key"]


def sweep(spec, out: str, *, shard=None, maps: Optional[str] = None, progress: Progress = None,
          threads: Optional[int] = None, log: bool = False, client=None):
    """Runs an experiment as ``meshqa sweep SPEC -o OUT`` does and returns its rows as a DataFrame.

    ``spec`` is a spec file or a dict with the same keys (relative paths then start
    from the current folder). The cache and resume are the CLI's: the same folder
    serves both. ``shard=(k, n)`` runs the k-th (from 0) of n slices, ``maps`` a
    folder for the per-vertex maps; ``log=True`` prints a line per result on stderr.

    With ``client`` (a ``distributed.Client``) the jobs run as Dask tasks on that
    cluster's workers, longest first, with the same cache and the same tables: the
    workers read the meshes and write the cache at the same paths, so the spec's
    files and ``out`` must be on a file system they all see (docs/cluster.md).
    The frame has the columns of results.csv; ``frame.attrs`` holds ``counts`` and
    ``summary``. A failed result is a row with no value and status "failed".
    """
    import pandas as pd

    if isinstance(spec, (str, os.PathLike)):
        path = os.fspath(spec)
        try:
            with builtins.open(path, "rb") as f:
                text = f.read().decode("utf-8")
        except OSError as e:
            raise _meshqa.SpecError(f"{path}: cannot open ({e.strerror})") from None
        base, source = os.path.dirname(path) or ".", path
    elif isinstance(spec, dict):
        text, base, source = json.dumps(spec), os.getcwd(), "<dict>"
    else:
        raise TypeError("spec must be a file name or a dict")
    k, n = shard if shard is not None else (0, 1)
    if client is not None:
        from . import _dask

        raw = _dask.run(client, text, os.path.abspath(base), source, os.fspath(out), (k, n),
                        os.fspath(maps) if maps else "", progress)
    else:
        raw = _meshqa.sweep(text, base, source, os.fspath(out), k, n, os.fspath(maps) if maps else "", log,
                            progress=progress, threads=threads)
    for line in raw["warnings"]:
        warnings.warn(line, RuntimeWarning, stacklevel=2)
    frame = pd.DataFrame(raw["rows"], columns=RESULT_COLUMNS)
    frame.attrs.update(counts=raw["counts"], summary=raw["summary"], cancelled=raw["cancelled"])
    return frame


def _plugin_function(p: Plugin) -> Callable:
    """A function named after the plugin, with its parameters as keywords and its help as docstring."""
    keywords = [inspect.Parameter(q.name, inspect.Parameter.KEYWORD_ONLY,
                                  default=q.default if q.default is not None else q.default_description)
                for q in p.parameters]
    extra = [inspect.Parameter("progress", inspect.Parameter.KEYWORD_ONLY, default=None),
             inspect.Parameter("threads", inspect.Parameter.KEYWORD_ONLY, default=None)]
    if p.kind == "filter":
        positional = [inspect.Parameter("mesh", inspect.Parameter.POSITIONAL_OR_KEYWORD)]

        def call(mesh, **kwargs):
            return filter(p.id, mesh, **kwargs)
    else:
        positional = [inspect.Parameter(n, inspect.Parameter.POSITIONAL_OR_KEYWORD) for n in ("reference", "distorted")]

        def call(reference, distorted, **kwargs):
            return metric(p.id, reference, distorted, **kwargs)
    call.__name__ = call.__qualname__ = p.id.replace("-", "_")
    call.__signature__ = inspect.Signature(positional + keywords + extra)
    lines = [f"{p.name} ({p.kind}, {p.version}): {p.description}", "", f"Citation: {p.citation}", "", "Parameters:"]
    for q in p.parameters:
        bounds = "|".join(q.choices) if q.choices else (f"[{q.min:g}, {q.max:g}]" if q.min is not None and q.max is not None else "")
        lines.append(f"  {q.name} ({q.type}{', ' + bounds if bounds else ''}; default {q.default_description}): {q.help}")
    call.__doc__ = "\n".join(lines + ["", p.help])
    return call


class _Plugins(SimpleNamespace):
    """The installed plugins of one kind, each as a function (dir() lists them)."""

    def __init__(self, kind: str):
        super().__init__()
        self._kind = kind
        self._loaded = False

    def _load(self):
        if not self._loaded:
            for p in plugins():
                if p.kind == self._kind:
                    object.__setattr__(self, p.id.replace("-", "_"), _plugin_function(p))
            self._loaded = True

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        self._load()
        try:
            return self.__dict__[name]
        except KeyError:
            raise AttributeError(f"no {self._kind} named '{name}'") from None

    def __dir__(self):
        self._load()
        return [k for k in self.__dict__ if not k.startswith("_")]


filters = _Plugins("filter")
metrics = _Plugins("metric")
