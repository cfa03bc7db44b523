// SPDX-License-Identifier: GPL-3.0-or-later
// The loaded models and their histories. A filter never changes a mesh: it adds a
// version after the current one (dropping the versions that had been undone), and
// undo/redo only move the current index, so they restore positions exactly.
//
// The comparison pair (reference, distorted) names a model and either a fixed
// version or "whatever is current", so smoothing a copy while comparing it with
// its original is one model with the reference pinned to version 0.
#pragma once

#include <QObject>
#include <QString>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/result_cache.h"
#include "document/viewer_mesh.h"
#include "meshqa/parameters.h"
#include "render/render_data.h"

namespace meshqa::viewer {

struct Version {
  MeshPtr mesh;
  std::shared_ptr<const RenderData> render;
  QString label;         // how it was made: "loaded", "laplacian factor=0.3 iterations=10"
  QString load_changes;  // what loading repaired or did not keep; empty when read as it is
  std::size_t vertices = 0;
  std::size_t faces = 0;
  int serial = 0;  // unique over the document, for caches and tests
  // The filter that made it from the previous version (empty for a loaded file),
  // so a saved session can make it again.
  QString filter_id;
  std::map<std::string, ParamValue> params;
};

struct Model {
  int id = 0;
  QString name;
  QString path;  // file it was loaded from
  std::vector<Version> versions;
  int current = 0;
  const Version& current_version() const { return versions[static_cast<std::size_t>(current)]; }
};

// "name · vN label": how a version is named in choosers, titles and captions.
QString version_title(const Model& model, std::size_t version);

// One side of the comparison. version < 0 follows the model's current version.
struct SlotRef {
  int model = -1;
  int version = -1;
  bool operator==(const SlotRef& o) const { return model == o.model && version == o.version; }
  bool operator!=(const SlotRef& o) const { return !(*this == o); }
};

// A version of `mesh` with its arrays for the renderer, built here unless given.
Version make_version(MeshPtr mesh, const QString& label, std::shared_ptr<const RenderData> render = nullptr);

// "factor=0.3 iterations=10": every number and choice, and the switches that
// differ from their defaults.
QString describe_values(const ParamList& specs, const ParamValues& values, const Mesh* mesh);
// "laplacian factor=0.3 iterations=10": how a filter made a version.
QString filter_label(const Filter& filter, const ParamValues& params, const Mesh* input);
// What the filter makes of `input`, as a version that remembers the filter and its
// parameters, so that a saved session can make it again.
Version filtered_version(const Filter& filter, const MeshPtr& input, const ParamValues& params, Progress& progress,
                         const QString& label);

enum class Role { Reference, Distorted };

class Document : public QObject {
  Q_OBJECT

 public:
  explicit Document(QObject* parent = nullptr);

  // Adds a model with its first version and returns its id. The first model
  // becomes both sides of the comparison (reference pinned to its first version);
  // every later one becomes the distorted side, or the side asked for.
  int add_model(const QString& name, const QString& path, Version first, std::optional<Role> side = std::nullopt);
  void remove_model(int id);
  // Adds a version after the current one of the model and makes it current.
  void push_version(int model_id, Version version);
  bool undo(int model_id);
  bool redo(int model_id);
  bool can_undo(int model_id) const;
  bool can_redo(int model_id) const;
  void set_current(int model_id, int version);

  const std::vector<Model>& models() const { return models_; }
  const Model* model(int id) const;

  void set_slot(Role role, SlotRef slot);
  SlotRef slot(Role role) const { return role == Role::Reference ? reference_ : distorted_; }
  // The version a slot shows now, or null.
  const Version* resolve(Role role) const;
  // The model filters and undo act on: the distorted side's, else the reference's.
  int active_model() const;
  QString describe(Role role) const;  // "bunny · v1 laplacian …"

  int next_serial() { return ++serial_; }
  // Metric outcomes per version pair, for as long as the document lives.
  ResultCache& results() { return results_; }

 Q_SIGNALS:
  void modelsChanged();
  // Either side of the comparison now resolves to another version.
  void comparisonChanged();

 private:
  Model* find(int id);
  void fix_slots();
  struct Snapshot {
    int reference = 0;
    int distorted = 0;
  };
  Snapshot snapshot() const;
  void finish_change(const Snapshot& before);

  std::vector<Model> models_;
  SlotRef reference_;
  SlotRef distorted_;
  int next_id_ = 1;
  int serial_ = 0;
  ResultCache results_;
};

}  // namespace meshqa::viewer
