// SPDX-License-Identifier: GPL-3.0-or-later
#include "panels/metric_panel.h"

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/job_runner.h"
#include "document/save_file.h"
#include "meshqa/colormap.h"
#include "meshqa/error.h"
#include "meshqa/evaluation.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "render/legend.h"

namespace meshqa::viewer {
namespace {

enum Column { kName, kValue, kUnit, kBetter, kTime, kStatus, kColumns };

QString direction_arrow(ScoreDirection d) {
  return d == ScoreDirection::HigherIsBetter ? QStringLiteral("↑ higher") : QStringLiteral("↓ lower");
}

QString state_word(MetricState s) {
  switch (s) {
    case MetricState::Waiting:
      return QStringLiteral("waiting");
    case MetricState::Running:
      return QStringLiteral("computing…");
    case MetricState::Done:
      return QStringLiteral("done");
    case MetricState::NotApplicable:
      return QStringLiteral("not applicable");
    case MetricState::Failed:
      return QStringLiteral("failed");
    case MetricState::Cancelled:
      return QStringLiteral("cancelled");
  }
  return QString();
}

// True when the map has two different finite values: a constant map shows nothing.
bool varies(const VertexMap& map) {
  const ValueRange range = finite_range(map.values);
  return range.hi > range.lo;
}

// The map on the distorted mesh, unless it is constant and another one is not
// (a simplified mesh whose vertices lie on the reference has zero distances).
QString default_map(const MetricResult& result) {
  const VertexMap* best = nullptr;
  bool best_varies = false;
  for (const VertexMap& m : result.maps) {
    const bool m_varies = varies(m);
    const bool better =
        !best || (m_varies && !best_varies) ||
        (m_varies == best_varies && m.domain == MapDomain::Distorted && best->domain != MapDomain::Distorted);
    if (better) {
      best = &m;
      best_varies = m_varies;
    }
  }
  return best ? QString::fromStdString(best->name) : QString();
}

}  // namespace

MetricPanel::MetricPanel(const PluginRegistry& registry, JobRunner& jobs, QWidget* parent)
    : QWidget(parent), registry_(registry), jobs_(jobs) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  summary_ = new QLabel(tr("Open a reference and a distorted mesh to compare them."), this);
  summary_->setWordWrap(true);
  layout->addWidget(summary_);
  table_ = new QTableWidget(0, kColumns, this);
  table_->setObjectName(QStringLiteral("metricTable"));
  table_->setHorizontalHeaderLabels({tr("Metric"), tr("Value"), tr("Unit"), tr("Better"), tr("Time"), tr("Status")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // The status takes what the other columns leave and is elided there (a reason a
  // metric does not apply can be a sentence); its tooltip has the whole text.
  table_->horizontalHeader()->setSectionResizeMode(kStatus, QHeaderView::Stretch);
  table_->setWordWrap(false);
  table_->setTextElideMode(Qt::ElideRight);
  layout->addWidget(table_, 1);

  auto* map_row = new QHBoxLayout;
  map_row->addWidget(new QLabel(tr("Map:"), this));
  maps_ = new QComboBox(this);
  maps_->setObjectName(QStringLiteral("mapChooser"));
  maps_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  map_row->addWidget(maps_, 1);
  layout->addLayout(map_row);

  auto* buttons = new QHBoxLayout;
  auto* recompute = new QPushButton(tr("Recompute"), this);
  auto* copy = new QPushButton(tr("Copy CSV"), this);
  auto* save = new QPushButton(tr("Export…"), this);
  copy->setObjectName(QStringLiteral("copyCsv"));
  buttons->addWidget(recompute);
  buttons->addWidget(copy);
  buttons->addWidget(save);
  buttons->addStretch(1);
  layout->addLayout(buttons);

  connect(recompute, &QPushButton::clicked, this, &MetricPanel::refresh);
  connect(copy, &QPushButton::clicked, this, &MetricPanel::copy_csv);
  connect(save, &QPushButton::clicked, this, &MetricPanel::export_table);
  connect(table_, &QTableWidget::itemSelectionChanged, this, &MetricPanel::row_selected);
  connect(&jobs_, &JobRunner::finished, this,
          [this](int id, const QString&, JobOutcome outcome, const QString& error, double, bool) {
            job_finished(id, outcome, error);
          });
  connect(maps_, &QComboBox::activated, this, [this](int index) {
    selected_map_ = maps_->itemData(index).toString();
    Q_EMIT mapSelected(selected_metric_, selected_map_);
  });

  for (const auto& metric : registry_.metrics()) rows_.push_back(Row{metric, MetricState::Waiting, {}, {}, {}});
  build_table();
}

void MetricPanel::build_table() {
  table_->setRowCount(static_cast<int>(rows_.size()));
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const MetricInfo& info = rows_[i].metric->info();
    for (int c = 0; c < kColumns; ++c) table_->setItem(static_cast<int>(i), c, new QTableWidgetItem);
    auto* name = table_->item(static_cast<int>(i), kName);
    name->setText(QString::fromStdString(info.name));
    name->setData(Qt::UserRole, QString::fromStdString(info.id));
    name->setToolTip(QStringLiteral("%1\n\n%2")
                         .arg(QString::fromStdString(info.description), QString::fromStdString(info.citation)));
    table_->item(static_cast<int>(i), kUnit)->setText(QString::fromStdString(info.unit));
    table_->item(static_cast<int>(i), kBetter)->setText(direction_arrow(info.direction));
    table_->item(static_cast<int>(i), kValue)->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table_->item(static_cast<int>(i), kTime)->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    show_row(i);
  }
}

void MetricPanel::show_row(std::size_t index) {
  const Row& row = rows_[index];
  const int r = static_cast<int>(index);
  QTableWidgetItem* value = table_->item(r, kValue);
  QTableWidgetItem* time = table_->item(r, kTime);
  QTableWidgetItem* status = table_->item(r, kStatus);
  if (row.state == MetricState::Done && row.result) {
    const Scalar& headline = row.result->headline();
    value->setText(short_number(headline.value));
    value->setToolTip(QStringLiteral("%1 = %2").arg(QString::fromStdString(headline.name),
                                                    QString::fromStdString(format_number(headline.value))));
    time->setText(QStringLiteral("%1 s").arg(row.result->seconds, 0, 'f', row.result->seconds < 10 ? 2 : 1));
  } else {
    value->setText(QString());
    value->setToolTip(QString());
    time->setText(QString());
  }
  const QString text = status_of(row);
  status->setText(text);
  status->setToolTip(text);
  const bool dim = row.state == MetricState::NotApplicable || row.state == MetricState::Failed;
  for (int c = 0; c < kColumns; ++c)
    table_->item(r, c)->setForeground(dim ? palette().color(QPalette::Disabled, QPalette::Text)
                                          : palette().color(QPalette::Text));
}

// "done", or the state and why: "not applicable: needs …".
QString MetricPanel::status_of(const Row& row) {
  QString text = state_word(row.state);
  if (!row.note.isEmpty()) text += QStringLiteral(": ") + row.note;
  return text;
}

int MetricPanel::row_of(const std::string& id) const {
  for (std::size_t i = 0; i < rows_.size(); ++i)
    if (rows_[i].metric->info().id == id) return static_cast<int>(i);
  return -1;
}

void MetricPanel::set_row(std::size_t index, MetricState state, std::optional<MetricResult> result,
                          const QString& note) {
  Row& row = rows_[index];
  row.state = state;
  row.result = std::move(result);
  row.note = note;
  show_row(index);
  const QString id = QString::fromStdString(row.metric->info().id);
  if (id == selected_metric_ && state == MetricState::Done) {
    fill_maps();
    Q_EMIT mapSelected(selected_metric_, selected_map_);
  }
  emit_if_settled();
}

void MetricPanel::set_pair(MeshPtr reference, MeshPtr distorted, PairLabels labels) {
  reference_ = std::move(reference);
  distorted_ = std::move(distorted);
  labels_ = std::move(labels);
  refresh();
}

void MetricPanel::refresh() {
  ++generation_;
  if (refresh_job_) jobs_.cancel(refresh_job_);
  refresh_job_ = 0;
  const bool have_pair = reference_ && distorted_;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    rows_[i].state = have_pair ? MetricState::Waiting : MetricState::Cancelled;
    rows_[i].result.reset();
    rows_[i].note = have_pair ? QString() : tr("no pair to compare");
    show_row(i);
  }
  fill_maps();
  Q_EMIT mapSelected(selected_metric_, QString());
  summary_->setText(
      have_pair ? tr("Comparing %L1 vs %L2 vertices.").arg(vertex_count(*reference_)).arg(vertex_count(*distorted_))
                : tr("Open a reference and a distorted mesh to compare them."));
  if (have_pair && !rows_.empty()) start_refresh_job();
}

namespace {

MetricState state_of(EvaluationStatus status) {
  switch (status) {
    case EvaluationStatus::Done:
      return MetricState::Done;
    case EvaluationStatus::NotApplicable:
      return MetricState::NotApplicable;
    case EvaluationStatus::Failed:
      return MetricState::Failed;
    case EvaluationStatus::Cancelled:
      return MetricState::Cancelled;
  }
  return MetricState::Failed;
}

}  // namespace

// One background job evaluates the metrics in turn (core's evaluate()) and posts
// each row as it is done; rows of an older pair (another generation) are dropped on
// arrival.
void MetricPanel::start_refresh_job() {
  std::vector<MetricRequest> requests;
  for (const Row& row : rows_) requests.push_back({row.metric, row.overrides});
  const int generation = generation_;
  auto post = [this, generation](std::size_t i, MetricState state, std::shared_ptr<MetricResult> result, QString note) {
    QMetaObject::invokeMethod(
        this,
        [this, generation, i, state, result, note] {
          if (generation != generation_) return;
          set_row(i, state, result ? std::optional<MetricResult>(std::move(*result)) : std::nullopt, note);
        },
        Qt::QueuedConnection);
  };
  auto work = [requests, ref = reference_, dist = distorted_, labels = labels_,
               post](Progress& progress) -> JobRunner::Continuation {
    EvaluationObserver observer;
    observer.started = [&](std::size_t i) { post(i, MetricState::Running, nullptr, QString()); };
    observer.finished = [&](std::size_t i, const Evaluation& e) {
      if (e.status == EvaluationStatus::Cancelled) return;  // the job's end marks what is left
      post(i, state_of(e.status), e.result ? std::make_shared<MetricResult>(*e.result) : nullptr,
           QString::fromStdString(e.reason));
    };
    evaluate(*ref, *dist, requests, progress, observer, labels);
    progress.check_cancel();
    return {};
  };
  refresh_job_ = jobs_.start(tr("Metrics"), work, true);
}

void MetricPanel::job_finished(int id, JobOutcome outcome, const QString& error) {
  if (id == refresh_job_) {
    refresh_job_ = 0;  // a failure is logged by the window, like any job's
    for (std::size_t i = 0; i < rows_.size(); ++i)
      if (rows_[i].state == MetricState::Waiting || rows_[i].state == MetricState::Running) {
        rows_[i].state = MetricState::Cancelled;
        show_row(i);
      }
    emit_if_settled();
    return;
  }
  auto it = single_jobs_.find(id);
  if (it == single_jobs_.end()) return;
  const SingleJob job = it->second;
  single_jobs_.erase(it);
  if (job.generation != generation_ || outcome == JobOutcome::Finished) return;
  set_row(job.row, outcome == JobOutcome::Cancelled ? MetricState::Cancelled : MetricState::Failed, std::nullopt,
          outcome == JobOutcome::Failed ? error : QString());
}

int MetricPanel::run_metric_with(const std::string& id, const std::map<std::string, ParamValue>& values) {
  const int index = row_of(id);
  if (index < 0 || !reference_ || !distorted_) return 0;
  Row& row = rows_[static_cast<std::size_t>(index)];
  row.overrides = values;
  const auto metric = row.metric;
  if (auto reason = unmet_requirement(metric->info(), *reference_, *distorted_, labels_)) {
    set_row(static_cast<std::size_t>(index), MetricState::NotApplicable, std::nullopt, QString::fromStdString(*reason));
    Q_EMIT message(
        tr("%1 does not apply: %2").arg(QString::fromStdString(metric->info().name), QString::fromStdString(*reason)),
        true);
    return 0;
  }
  set_row(static_cast<std::size_t>(index), MetricState::Running, std::nullopt, QString());
  const int generation = generation_;
  MeshPtr ref = reference_, dist = distorted_;
  const int job = jobs_.start(
      tr("Metric: %1").arg(QString::fromStdString(metric->info().name)),
      [this, metric, values, ref, dist, labels = labels_, index, generation](Progress& progress) {
        const ParamValues params = resolve_parameters(metric->parameters(), ref.get(), values);
        auto result = std::make_shared<MetricResult>(run_metric(*metric, *ref, *dist, params, progress, labels));
        return JobRunner::Continuation([this, result, index, generation] {
          if (generation == generation_)
            set_row(static_cast<std::size_t>(index), MetricState::Done, std::move(*result), QString());
        });
      });
  single_jobs_[job] = SingleJob{static_cast<std::size_t>(index), generation};
  return job;
}

MetricState MetricPanel::state(const std::string& id) const {
  const int i = row_of(id);
  return i < 0 ? MetricState::Cancelled : rows_[static_cast<std::size_t>(i)].state;
}

QString MetricPanel::status_text(const std::string& id) const {
  const int i = row_of(id);
  return i < 0 ? QString() : status_of(rows_[static_cast<std::size_t>(i)]);
}

const MetricResult* MetricPanel::result(const std::string& id) const {
  const int i = row_of(id);
  if (i < 0 || !rows_[static_cast<std::size_t>(i)].result) return nullptr;
  return &*rows_[static_cast<std::size_t>(i)].result;
}

const std::map<std::string, ParamValue>& MetricPanel::overrides(const std::string& id) const {
  static const std::map<std::string, ParamValue> none;
  const int i = row_of(id);
  return i < 0 ? none : rows_[static_cast<std::size_t>(i)].overrides;
}

bool MetricPanel::busy() const {
  for (const Row& row : rows_)
    if (row.state == MetricState::Waiting || row.state == MetricState::Running) return true;
  return false;
}

void MetricPanel::emit_if_settled() {
  if (!busy()) Q_EMIT settled();
}

void MetricPanel::select(const QString& metric_id, const QString& map_name) {
  const int i = row_of(metric_id.toStdString());
  if (i < 0) return;
  selected_metric_ = metric_id;
  selected_map_ = map_name;
  table_->selectRow(i);
  fill_maps();
  Q_EMIT mapSelected(selected_metric_, selected_map_);
}

void MetricPanel::select_default_map() {
  if (!selected_metric_.isEmpty()) return;
  QString fallback;
  for (const Row& row : rows_) {
    if (!row.result || row.result->maps.empty()) continue;
    const QString id = QString::fromStdString(row.metric->info().id);
    if (id == QLatin1String("hausdorff")) return select(id);
    if (fallback.isEmpty()) fallback = id;
  }
  if (!fallback.isEmpty()) select(fallback);
}

void MetricPanel::row_selected() {
  const auto items = table_->selectedItems();
  if (items.isEmpty()) return;
  const QString id = table_->item(items.front()->row(), kName)->data(Qt::UserRole).toString();
  if (id == selected_metric_) return;
  selected_metric_ = id;
  selected_map_.clear();
  fill_maps();
  Q_EMIT mapSelected(selected_metric_, selected_map_);
}

// Lists the selected result's maps and settles which one is shown.
void MetricPanel::fill_maps() {
  maps_->clear();
  const MetricResult* r = result(selected_metric_.toStdString());
  if (!r || r->maps.empty()) {
    maps_->addItem(selected_metric_.isEmpty() ? tr("select a metric") : tr("no per-vertex map"), QString());
    maps_->setEnabled(false);
    return;
  }
  maps_->setEnabled(true);
  bool found = false;
  for (const VertexMap& m : r->maps) {
    const QString name = QString::fromStdString(m.name);
    maps_->addItem(QStringLiteral("%1 (on %2)").arg(name, QString::fromLatin1(domain_name(m.domain))), name);
    found = found || name == selected_map_;
  }
  if (!found) selected_map_ = default_map(*r);
  maps_->setCurrentIndex(maps_->findData(selected_map_));
}

QString MetricPanel::to_csv() const {
  QStringList lines{QStringLiteral("metric,name,value,unit,direction,seconds,status")};
  for (const Row& row : rows_) {
    const MetricInfo& info = row.metric->info();
    QStringList f{QString::fromStdString(info.id), QString::fromStdString(info.name)};
    if (row.result) {
      const Scalar& h = row.result->headline();
      f << QString::fromStdString(format_number(h.value)) << QString::fromStdString(h.unit);
    } else {
      f << QString() << QString::fromStdString(info.unit);
    }
    f << QString::fromLatin1(direction_text(info.direction))
      << (row.result ? QString::number(row.result->seconds, 'g', 6) : QString());
    f << status_of(row);
    for (QString& field : f) field = QString::fromStdString(csv_field(field.toStdString()));
    lines << f.join(QLatin1Char(','));
  }
  return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

QString MetricPanel::to_json() const {
  QJsonArray metrics;
  for (const Row& row : rows_) {
    QJsonObject o;
    if (row.result) o = QJsonDocument::fromJson(QByteArray::fromStdString(meshqa::to_json(*row.result))).object();
    o.insert(QStringLiteral("metric"), QString::fromStdString(row.metric->info().id));
    o.insert(QStringLiteral("direction"), QString::fromLatin1(direction_text(row.metric->info().direction)));
    o.insert(QStringLiteral("status"), state_word(row.state));
    if (!row.note.isEmpty()) o.insert(QStringLiteral("reason"), row.note);
    metrics.append(o);
  }
  return QString::fromUtf8(QJsonDocument(QJsonObject{{"metrics", metrics}}).toJson(QJsonDocument::Indented));
}

void MetricPanel::copy_csv() {
  QApplication::clipboard()->setText(to_csv());
  Q_EMIT message(tr("Metric table copied to the clipboard as CSV."), false);
}

void MetricPanel::export_table() {
  const QString file = QFileDialog::getSaveFileName(this, tr("Export metric table"), QStringLiteral("metrics.csv"),
                                                    tr("CSV (*.csv);;JSON (*.json)"));
  if (file.isEmpty()) return;
  const QByteArray data = (file.endsWith(QLatin1String(".json"), Qt::CaseInsensitive) ? to_json() : to_csv()).toUtf8();
  if (QString error; !save_file(file, data, &error)) {
    Q_EMIT message(tr("Cannot write %1: %2").arg(file, error), true);
    return;
  }
  Q_EMIT message(tr("Metric table written to %1").arg(file), false);
}

}  // namespace meshqa::viewer
