// SPDX-License-Identifier: GPL-3.0-or-later
#include "panels/models_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QMenu>
#include <QPoint>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "document/document.h"

namespace meshqa::viewer {
namespace {

// Item data: the model id and the version index (-1: the model itself).
constexpr int kModelRole = Qt::UserRole;
constexpr int kVersionRole = Qt::UserRole + 1;

}  // namespace

ModelsPanel::ModelsPanel(Document& document, QWidget* parent) : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* form = new QFormLayout;
  reference_ = new QComboBox(this);
  distorted_ = new QComboBox(this);
  reference_->setObjectName(QStringLiteral("referenceChooser"));
  distorted_->setObjectName(QStringLiteral("distortedChooser"));
  for (QComboBox* box : {reference_, distorted_})
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  form->addRow(tr("Reference:"), reference_);
  form->addRow(tr("Distorted:"), distorted_);
  layout->addLayout(form);
  tree_ = new QTreeWidget(this);
  tree_->setObjectName(QStringLiteral("modelTree"));
  tree_->setHeaderLabels({tr("Model / version"), tr("Vertices"), tr("Faces")});
  // The counts take what they need; the names get the rest of a narrow dock.
  tree_->header()->setStretchLastSection(false);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  tree_->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  tree_->setContextMenuPolicy(Qt::CustomContextMenu);
  tree_->setToolTip(tr("Double-click a version to make it current; right-click for more"));
  layout->addWidget(tree_, 1);

  connect(&document_, &Document::modelsChanged, this, &ModelsPanel::rebuild);
  connect(reference_, &QComboBox::activated, this, [this] { chosen(reference_, Role::Reference); });
  connect(distorted_, &QComboBox::activated, this, [this] { chosen(distorted_, Role::Distorted); });
  connect(tree_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) { activated(item); });
  connect(tree_, &QTreeWidget::customContextMenuRequested, this, &ModelsPanel::context_menu);
  rebuild();
}

void ModelsPanel::fill_chooser(QComboBox* box, Role role) {
  const QSignalBlocker block(box);
  box->clear();
  const SlotRef current = document_.slot(role);
  for (const Model& m : document_.models()) {
    box->addItem(tr("%1 (current version)").arg(m.name), QPoint(m.id, -1));
    for (std::size_t v = 0; v < m.versions.size(); ++v)
      box->addItem(version_title(m, v), QPoint(m.id, static_cast<int>(v)));
  }
  const int index = box->findData(QPoint(current.model, current.version));
  box->setCurrentIndex(index);
  box->setEnabled(box->count() > 0);
}

void ModelsPanel::rebuild() {
  fill_chooser(reference_, Role::Reference);
  fill_chooser(distorted_, Role::Distorted);
  const QSignalBlocker block(tree_);
  tree_->clear();
  for (const Model& m : document_.models()) {
    auto* top = new QTreeWidgetItem(tree_, {m.name});
    top->setData(0, kModelRole, m.id);
    top->setData(0, kVersionRole, -1);
    const QString& changes = m.versions.front().load_changes;
    top->setToolTip(0, changes.isEmpty() ? m.path : tr("%1\nOn load: %2").arg(m.path, changes));
    for (std::size_t v = 0; v < m.versions.size(); ++v) {
      const Version& version = m.versions[v];
      auto* item = new QTreeWidgetItem(top, {QStringLiteral("v%1 %2").arg(v).arg(version.label),
                                             QString::number(version.vertices), QString::number(version.faces)});
      item->setData(0, kModelRole, m.id);
      item->setData(0, kVersionRole, static_cast<int>(v));
      item->setToolTip(0, version.load_changes.isEmpty()
                              ? item->text(0)
                              : tr("%1\nOn load: %2").arg(item->text(0), version.load_changes));
      if (static_cast<int>(v) == m.current) {
        QFont bold = item->font(0);
        bold.setBold(true);
        item->setFont(0, bold);
        top->setText(1, QString::number(version.vertices));
        top->setText(2, QString::number(version.faces));
      }
    }
    top->setExpanded(true);
  }
}

void ModelsPanel::chosen(QComboBox* box, Role role) {
  const QPoint data = box->currentData().toPoint();
  document_.set_slot(role, SlotRef{data.x(), data.y()});
}

void ModelsPanel::activated(QTreeWidgetItem* item) {
  const int version = item->data(0, kVersionRole).toInt();
  if (version >= 0) document_.set_current(item->data(0, kModelRole).toInt(), version);
}

void ModelsPanel::context_menu(const QPoint& at) {
  QTreeWidgetItem* item = tree_->itemAt(at);
  if (!item) return;
  const int model = item->data(0, kModelRole).toInt();
  const int version = item->data(0, kVersionRole).toInt();
  // On a model (version -1) the slots follow its current version.
  QMenu menu(this);
  if (version >= 0)
    menu.addAction(tr("Make current"), this, [this, model, version] { document_.set_current(model, version); });
  menu.addAction(tr("Use as reference"), this, [this, model, version] {
    document_.set_slot(Role::Reference, {model, version});
  });
  menu.addAction(tr("Use as distorted"), this, [this, model, version] {
    document_.set_slot(Role::Distorted, {model, version});
  });
  if (version >= 0)
    menu.addAction(tr("Save this version…"), this, [this, model, version] { Q_EMIT saveRequested(model, version); });
  else
    menu.addAction(tr("Remove model"), this, [this, model] { document_.remove_model(model); });
  menu.exec(tree_->viewport()->mapToGlobal(at));
}

}  // namespace meshqa::viewer
