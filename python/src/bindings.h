// SPDX-License-Identifier: GPL-3.0-or-later
// The pieces of the meshqa Python module (`meshqa._meshqa`), bound in separate
// files: meshes, plugins, long work. No algorithm lives here: it binds what core
// and the plugins offer.
#pragma once

#include <pybind11/pybind11.h>

#include <functional>
#include <memory>
#include <optional>

#include "meshqa/io.h"
#include "meshqa/mesh_fwd.h"

namespace meshqa {
class PluginRegistry;
class Progress;
}  // namespace meshqa

namespace meshqa::python {

namespace py = pybind11;

// What a Python Mesh holds: an immutable mesh, shared by every object that refers to
// it (filters return new meshes, they never change their input).
struct PyMesh {
  std::shared_ptr<const Mesh> mesh;
  std::string source;  // the file it was read from, or "<arrays>"
  LoadReport repairs;  // what loading changed (nothing for a filter's result)
};

// The plugins the module sees: those of MESHQA_PLUGIN_PATH, the per-user folder,
// beside the module and in the install prefix, loaded once.
const PluginRegistry& registry();

// Runs `work` on a worker thread with the GIL released, while the calling thread
// calls `progress` (fraction, stage) about ten times a second and watches for Ctrl+C,
// which cancels the work and raises KeyboardInterrupt once it has stopped. `threads`
// bounds the threads the work may use. Exceptions of the work are raised in Python.
void run_interruptible(const std::function<void(Progress&)>& work, const py::object& progress,
                       std::optional<int> threads);

// meshqa.Error and its subclasses, and the translation of C++ errors into them.
void bind_errors(py::module_& m);
void bind_mesh(py::module_& m);
void bind_plugins(py::module_& m);
void bind_sweep(py::module_& m);

}  // namespace meshqa::python
