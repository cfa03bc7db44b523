// SPDX-License-Identifier: GPL-3.0-or-later
// The File menu's work: opening meshes (menu, recent files, drops, the command
// line) on a worker thread, saving versions with or without a map, screenshots and
// pictures of the panes and the colour bar, sessions (saved, and replayed by
// running the filters again), and the comparison exported as a script or a spec.
#pragma once

#include <QJsonObject>
#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>

#include "document/document.h"

class QMenu;
class QWidget;

namespace meshqa {
class PluginRegistry;
}

namespace meshqa::viewer {

class ActionTable;
class CompareView;
class JobRunner;
class LivePreview;
class MetricPanel;
class PaneContents;
class SmoothingPanel;
class ViewMenus;

// The window's pieces the file actions read and change.
struct WindowParts {
  QWidget* window;  // parent of the dialogs
  const PluginRegistry& registry;
  Document& document;
  JobRunner& jobs;
  CompareView& compare;
  MetricPanel& metrics;
  SmoothingPanel& smoothing;
  PaneContents& panes;
  LivePreview& preview;
};

class FileActions : public QObject {
  Q_OBJECT

 public:
  FileActions(const WindowParts& parts, QObject* parent = nullptr);
  // A session restores the View menu's checks too.
  void set_view_menus(ViewMenus* menus) { view_menus_ = menus; }
  void fill_menu(QMenu* file, ActionTable& actions);

  // Loads the files in order on a worker thread; each becomes a model. After the
  // first, each new model becomes the distorted side, or the side asked for.
  void open_files(const QStringList& paths, std::optional<Role> side = std::nullopt);
  // Saves a version; with_map adds the selected metric's map on that mesh (PLY).
  bool save_version(int model_id, int version, const QString& file, bool with_map, QString* error);
  void save_version_dialog(int model_id, int version, bool with_map);
  bool save_screenshot(const QString& file, QString* error);
  bool save_pane_image(const QString& file, qreal scale, QString* error);
  bool save_colour_bar(const QString& file, QString* error);
  bool save_session(const QString& file, QString* error);
  bool load_session(const QString& file, QString* error);
  bool export_comparison(const QString& file, bool as_spec, QString* error);

 Q_SIGNALS:
  void filesOpened(int count);
  void logged(const QString& line, bool error);
  void colourAllRequested(bool on);

 private:
  void log(const QString& text, bool error = false);
  void open_dialog();
  void remember_recent(const QStringList& paths);
  void fill_recent_menu();
  void save_dialog(bool with_map);
  void screenshot_dialog();
  void pane_image_dialog();
  void colour_bar_dialog();
  void session_dialog(bool save);
  void export_dialog(bool as_spec);
  void replay_session(const QJsonObject& session);
  // A mesh file as the first version of a model (worker thread), and that model
  // added to the document (GUI thread), for files and sessions alike.
  static Version loaded_version(const QString& path);
  int add_loaded_model(const QString& name, const QString& path, Version version,
                       std::optional<Role> side = std::nullopt);

  QWidget* window_;
  const PluginRegistry& registry_;
  Document& document_;
  JobRunner& jobs_;
  CompareView* compare_;
  MetricPanel* metrics_;
  SmoothingPanel* smoothing_;
  PaneContents* panes_;
  LivePreview* preview_;
  ViewMenus* view_menus_ = nullptr;
  QMenu* recent_menu_ = nullptr;
};

}  // namespace meshqa::viewer
