// SPDX-License-Identifier: GPL-3.0-or-later
// The list of loaded models and their versions, and the choice of which model
// version is the reference and which the distorted mesh.
#pragma once

#include <QWidget>

class QComboBox;
class QTreeWidget;
class QTreeWidgetItem;

namespace meshqa::viewer {

class Document;
enum class Role;

class ModelsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ModelsPanel(Document& document, QWidget* parent = nullptr);

 Q_SIGNALS:
  void saveRequested(int model_id, int version);

 private:
  void rebuild();
  void fill_chooser(QComboBox* box, Role role);
  void chosen(QComboBox* box, Role role);
  void activated(QTreeWidgetItem* item);
  void context_menu(const QPoint& at);

  Document& document_;
  QComboBox* reference_;
  QComboBox* distorted_;
  QTreeWidget* tree_;
};

}  // namespace meshqa::viewer
