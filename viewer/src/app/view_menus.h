// SPDX-License-Identifier: GPL-3.0-or-later
// The View menu: layout, shading, lighting, colour map, colour range and scale,
// camera, flip and blink. Its actions drive the comparison view; sync() sets their
// checks from the view's state (after a session restored it).
#pragma once

#include <QKeySequence>
#include <QObject>
#include <QString>
#include <map>

#include "render/compare_view.h"

class QAction;
class QActionGroup;
class QMenu;
class QWidget;

namespace meshqa::viewer {

// The window's named actions ("undo", "layout-compare", ...), for the menus, the
// headless modes and the tests.
class ActionTable {
 public:
  QAction* add(QMenu* menu, const QString& name, const QString& text, const QKeySequence& keys = {},
               bool checkable = false, QActionGroup* group = nullptr, bool checked = false);
  QAction* find(const QString& name) const;
  QAction*& operator[](const QString& name) { return actions_[name]; }

 private:
  std::map<QString, QAction*> actions_;
};

class ViewMenus : public QObject {
  Q_OBJECT

 public:
  // Fills `view`; dialogs open over `window`.
  ViewMenus(QMenu* view, CompareView& compare, ActionTable& actions, QWidget* window);
  void sync();

 Q_SIGNALS:
  void colourAllToggled(bool on);

 private:
  void build_layout_menu(QMenu* menu);
  void build_style_menus(QMenu* view);
  void build_camera_actions(QMenu* view);
  void apply_style();
  void fixed_range_dialog();
  void clamp_percent_dialog();

  CompareView& compare_;
  ActionTable& actions_;
  QWidget* window_;
  QActionGroup* shading_group_ = nullptr;
  QActionGroup* colormap_group_ = nullptr;
  QActionGroup* range_group_ = nullptr;
  QActionGroup* layout_group_ = nullptr;
};

}  // namespace meshqa::viewer
