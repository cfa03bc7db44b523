// SPDX-License-Identifier: GPL-3.0-or-later
// Parameter forms generated from a plugin's ParamList. A registry maps each
// parameter type to an editor factory, so a new type needs one factory and no
// plugin ever gets a hand-written dialog.
#pragma once

#include <QDialog>
#include <QWidget>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "meshqa/mesh_fwd.h"
#include "meshqa/parameters.h"
#include "meshqa/plugin.h"

class QFormLayout;

namespace meshqa::viewer {

// The widget that edits one parameter.
class ParamEditor {
 public:
  virtual ~ParamEditor() = default;
  virtual QWidget* widget() = 0;
  virtual ParamValue value() const = 0;
  virtual void set_value(const ParamValue& value) = 0;
};

class EditorRegistry {
 public:
  using Factory = std::function<std::unique_ptr<ParamEditor>(const ParamSpec& spec, QWidget* parent,
                                                             std::function<void()> changed)>;

  // Editors for Bool (check box), Int (spin box), Real (double spin box) and
  // Choice (combo box).
  static const EditorRegistry& standard();

  void add(ParamType type, Factory factory) { factories_[type] = std::move(factory); }
  // Throws meshqa::ParameterError for a type without a factory.
  std::unique_ptr<ParamEditor> create(const ParamSpec& spec, QWidget* parent, std::function<void()> changed) const;

 private:
  std::map<ParamType, Factory> factories_;
};

class ParamForm : public QWidget {
  Q_OBJECT

 public:
  // mesh (may be null) gives the mesh-dependent defaults. Parameters named in
  // `hidden` get no editor (a panel that drives them with its own widget).
  ParamForm(const ParamList& specs, const Mesh* mesh, QWidget* parent = nullptr,
            const std::set<std::string>& hidden = {}, const EditorRegistry& registry = EditorRegistry::standard());
  ~ParamForm() override;

  std::map<std::string, ParamValue> values() const;
  void set_value(const std::string& name, const ParamValue& value);
  void set_values(const std::map<std::string, ParamValue>& values);
  void restore_defaults();
  bool empty() const { return editors_.empty(); }

 Q_SIGNALS:
  void changed();

 private:
  ParamList specs_;
  const Mesh* mesh_;
  std::map<std::string, std::unique_ptr<ParamEditor>> editors_;
};

// A plugin's dialog: its name, description and citation above the generated form.
class ParamDialog : public QDialog {
  Q_OBJECT

 public:
  ParamDialog(const PluginInfo& info, const ParamList& specs, const Mesh* mesh, QWidget* parent = nullptr);
  ParamForm* form() const { return form_; }

 private:
  ParamForm* form_;
};

}  // namespace meshqa::viewer
