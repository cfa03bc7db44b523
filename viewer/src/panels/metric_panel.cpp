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
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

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

bool ComparedPair::same_as(const ComparedPair& o) const {
  return reference == o.reference && distorted == o.distorted && reference_serial == o.reference_serial &&
         distorted_serial == o.distorted_serial && preview == o.preview && labels.reference == o.labels.reference &&
         labels.distorted == o.labels.distorted;
}

MetricPanel::MetricPanel(const PluginRegistry& registry, JobRunner& jobs, ResultCache& cache, QWidget* parent)
    : QWidget(parent), registry_(registry), jobs_(jobs), cache_(cache), debounce_(new QTimer(this)) {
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
  recompute->setObjectName(QStringLiteral("recompute"));
  recompute->setToolTip(
      tr("Computes the metrics that were cancelled or failed. Shift+click computes every metric of this pair again."));
  auto* copy = new QPushButton(tr("Copy CSV"), this);
  auto* save = new QPushButton(tr("Export…"), this);
  copy->setObjectName(QStringLiteral("copyCsv"));
  buttons->addWidget(recompute);
  buttons->addWidget(copy);
  buttons->addWidget(save);
  buttons->addStretch(1);
  layout->addLayout(buttons);

  connect(recompute, &QPushButton::clicked, this,
          [this] { refresh(QApplication::keyboardModifiers().testFlag(Qt::ShiftModifier)); });
  debounce_->setSingleShot(true);
  debounce_->setInterval(kPreviewDebounceMs);
  connect(debounce_, &QTimer::timeout, this, &MetricPanel::start_refresh_job);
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

  for (const auto& metric : registry_.metrics()) {
    Row row;
    row.metric = metric;
    rows_.push_back(std::move(row));
  }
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

// "done", or the state and why: "not applicable: needs …"; "done · preview, cached".
QString MetricPanel::status_of(const Row& row) const {
  QString text = state_word(row.state);
  QStringList marks;
  if (!pair_.preview.isEmpty() && row.state != MetricState::Cancelled) marks << tr("preview");
  if (row.cached) marks << tr("cached");
  if (!marks.isEmpty()) text += QStringLiteral(" · ") + marks.join(QStringLiteral(", "));
  if (!row.note.isEmpty()) text += QStringLiteral(": ") + row.note;
  return text;
}

int MetricPanel::row_of(const std::string& id) const {
  for (std::size_t i = 0; i < rows_.size(); ++i)
    if (rows_[i].metric->info().id == id) return static_cast<int>(i);
  return -1;
}

void MetricPanel::set_row(std::size_t index, MetricState state, std::shared_ptr<const MetricResult> result,
                          const QString& note) {
  Row& row = rows_[index];
  row.state = state;
  row.result = std::move(result);
  row.note = note;
  if (row.result) row.last_seconds = row.result->seconds;
  show_row(index);
  const QString id = QString::fromStdString(row.metric->info().id);
  if (id == selected_metric_ && state == MetricState::Done) {
    fill_maps();
    Q_EMIT mapSelected(selected_metric_, selected_map_);
  }
  update_summary();
  emit_if_settled();
}

ResultKey MetricPanel::key_of(const Row& row) const {
  return {pair_.reference_serial, pair_.distorted_serial, row.metric->info().id, parameter_key(row.overrides)};
}

void MetricPanel::set_pair(ComparedPair pair) {
  if (pair.same_as(pair_)) {
    if (pair_.moving && !pair.moving && debounce_->isActive()) {
      debounce_->stop();
      start_refresh_job();
    }
    pair_.moving = pair.moving;
    return;
  }
  pair_ = std::move(pair);
  refresh();
}

void MetricPanel::refresh(bool everything) {
  debounce_->stop();
  if (refresh_job_) jobs_.cancel(refresh_job_);
  refresh_job_ = 0;
  const bool have_pair = pair_.reference && pair_.distorted;
  if (everything && have_pair) cache_.erase_pair(pair_.reference_serial, pair_.distorted_serial);
  bool missing = false;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    Row& row = rows_[i];
    row.ticket = 0;  // whatever still runs for this row belongs to another pair
    row.cached = false;
    row.result.reset();
    row.note = have_pair ? QString() : tr("no pair to compare");
    row.state = have_pair ? MetricState::Waiting : MetricState::Cancelled;
    if (const CachedOutcome* hit = have_pair ? cache_.find(key_of(row)) : nullptr) {
      row.state = state_of(hit->status);
      row.result = hit->result;
      row.note = hit->note;
      row.cached = true;
    }
    missing = missing || row.state == MetricState::Waiting;
    show_row(i);
  }
  settled_sent_ = false;
  fill_maps();
  Q_EMIT mapSelected(selected_metric_, selected_map_);
  update_summary();
  if (missing && pair_.moving)
    debounce_->start();  // the slider is likely to move again
  else if (missing)
    start_refresh_job();
  emit_if_settled();
}

void MetricPanel::update_summary() {
  if (!pair_.reference || !pair_.distorted) {
    summary_->setText(tr("Open a reference and a distorted mesh to compare them."));
    return;
  }
  std::size_t done = 0;
  for (const Row& row : rows_) done += row.state != MetricState::Waiting && row.state != MetricState::Running;
  QString text = tr("Comparing %L1 vs %L2 vertices; %3 of %4 metrics settled.")
                     .arg(vertex_count(*pair_.reference))
                     .arg(vertex_count(*pair_.distorted))
                     .arg(done)
                     .arg(rows_.size());
  if (!pair_.preview.isEmpty())
    text =
        tr("Preview, not applied: %1. The values describe the preview.").arg(pair_.preview) + QLatin1Char('\n') + text;
  summary_->setText(text);
}

// One background job evaluates the missing metrics in turn (core's evaluate()),
// the cheapest first, and posts each outcome as it comes.
void MetricPanel::start_refresh_job() {
  if (!pair_.reference || !pair_.distorted) return;
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < rows_.size(); ++i)
    if (rows_[i].state == MetricState::Waiting) order.push_back(i);
  if (order.empty()) return;
  // Never measured counts as cheap: the first run of a session is in registry order.
  std::stable_sort(order.begin(), order.end(), [this](std::size_t a, std::size_t b) {
    return std::max(0.0, rows_[a].last_seconds) < std::max(0.0, rows_[b].last_seconds);
  });
  const int ticket = ++last_ticket_;
  std::vector<MetricRequest> requests;
  std::vector<ResultKey> keys;
  for (std::size_t i : order) {
    rows_[i].ticket = ticket;
    requests.push_back({rows_[i].metric, rows_[i].overrides});
    keys.push_back(key_of(rows_[i]));
  }
  // Posted to the GUI thread; a null evaluation says the metric started.
  auto post = [this, ticket](std::size_t i, const ResultKey& key, std::shared_ptr<const Evaluation> e) {
    QMetaObject::invokeMethod(
        this,
        [this, ticket, i, key, e] {
          if (e)
            post_outcome(ticket, i, key, *e);
          else if (rows_[i].ticket == ticket)
            set_row(i, MetricState::Running, nullptr, QString());
        },
        Qt::QueuedConnection);
  };
  auto work = [requests, keys, order, pair = pair_, post](Progress& progress) -> JobRunner::Continuation {
    EvaluationObserver observer;
    observer.started = [&](std::size_t k) { post(order[k], keys[k], nullptr); };
    observer.finished = [&](std::size_t k, const Evaluation& e) {
      if (e.status == EvaluationStatus::Cancelled) return;  // the job's end marks what is left
      post(order[k], keys[k], std::make_shared<const Evaluation>(e));
    };
    evaluate(*pair.reference, *pair.distorted, requests, progress, observer, pair.labels);
    progress.check_cancel();
    return {};
  };
  refresh_job_ = jobs_.start(pair_.preview.isEmpty() ? tr("Metrics") : tr("Metrics of the preview"), work, true);
  job_tickets_[refresh_job_] = ticket;
}

void MetricPanel::post_outcome(int ticket, std::size_t index, const ResultKey& key, const Evaluation& e) {
  std::shared_ptr<const MetricResult> result = e.result ? std::make_shared<MetricResult>(*e.result) : nullptr;
  cache_.store(key, {e.status, result, QString::fromStdString(e.reason)});
  if (rows_[index].ticket != ticket) return;
  rows_[index].ticket = 0;
  set_row(index, state_of(e.status), std::move(result), QString::fromStdString(e.reason));
}

void MetricPanel::job_finished(int id, JobOutcome outcome, const QString& error) {
  auto it = job_tickets_.find(id);
  if (it == job_tickets_.end()) return;
  const int ticket = it->second;
  job_tickets_.erase(it);
  if (id == refresh_job_) refresh_job_ = 0;  // a failure is logged by the window, like any job's
  // What the job did not settle ends as the job did: cancelled, or failed with its error.
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    Row& row = rows_[i];
    if (row.ticket != ticket || (row.state != MetricState::Waiting && row.state != MetricState::Running)) continue;
    row.ticket = 0;
    const bool failed = outcome == JobOutcome::Failed;
    set_row(i, failed ? MetricState::Failed : MetricState::Cancelled, nullptr, failed ? error : QString());
  }
  emit_if_settled();
}

int MetricPanel::run_metric_with(const std::string& id, const std::map<std::string, ParamValue>& values) {
  const int index = row_of(id);
  if (index < 0 || !pair_.reference || !pair_.distorted) return 0;
  const auto i = static_cast<std::size_t>(index);
  Row& row = rows_[i];
  row.overrides = values;
  row.cached = false;
  const int ticket = ++last_ticket_;
  row.ticket = ticket;
  settled_sent_ = false;
  const auto metric = row.metric;
  if (auto reason = unmet_requirement(metric->info(), *pair_.reference, *pair_.distorted, pair_.labels)) {
    row.ticket = 0;
    set_row(i, MetricState::NotApplicable, nullptr, QString::fromStdString(*reason));
    Q_EMIT message(
        tr("%1 does not apply: %2").arg(QString::fromStdString(metric->info().name), QString::fromStdString(*reason)),
        true);
    return 0;
  }
  set_row(i, MetricState::Running, nullptr, QString());
  const ResultKey key = key_of(row);
  const int job =
      jobs_.start(tr("Metric: %1").arg(QString::fromStdString(metric->info().name)),
                  [this, metric, values, pair = pair_, i, key, ticket](Progress& progress) {
                    const ParamValues params = resolve_parameters(metric->parameters(), pair.reference.get(), values);
                    Evaluation e;
                    e.metric = metric->info().id;
                    e.status = EvaluationStatus::Done;
                    e.result = run_metric(*metric, *pair.reference, *pair.distorted, params, progress, pair.labels);
                    return JobRunner::Continuation([this, ticket, i, key, e] { post_outcome(ticket, i, key, e); });
                  });
  job_tickets_[job] = ticket;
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
  return i < 0 ? nullptr : rows_[static_cast<std::size_t>(i)].result.get();
}

std::vector<std::pair<const MetricInfo*, const MetricResult*>> MetricPanel::results() const {
  std::vector<std::pair<const MetricInfo*, const MetricResult*>> out;
  for (const Row& row : rows_)
    if (row.result) out.emplace_back(&row.metric->info(), row.result.get());
  return out;
}

bool MetricPanel::from_cache(const std::string& id) const {
  const int i = row_of(id);
  return i >= 0 && rows_[static_cast<std::size_t>(i)].cached;
}

const std::map<std::string, ParamValue>& MetricPanel::overrides(const std::string& id) const {
  static const std::map<std::string, ParamValue> none;
  const int i = row_of(id);
  return i < 0 ? none : rows_[static_cast<std::size_t>(i)].overrides;
}

bool MetricPanel::debouncing() const { return debounce_->isActive(); }

bool MetricPanel::busy() const {
  for (const Row& row : rows_)
    if (row.state == MetricState::Waiting || row.state == MetricState::Running) return true;
  return false;
}

void MetricPanel::emit_if_settled() {
  if (settled_sent_ || busy()) return;
  settled_sent_ = true;
  Q_EMIT settled();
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
  // Every row names the compared files and versions, so rows pasted from several
  // comparisons stay apart.
  QStringList lines{QStringLiteral("metric,name,value,unit,direction,seconds,status,reference,distorted")};
  const QString reference = QString::fromStdString(pair_.labels.reference);
  const QString distorted = QString::fromStdString(pair_.labels.distorted);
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
    f << status_of(row) << reference << distorted;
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
  QJsonObject table{{"metrics", metrics},
                    {"reference", QString::fromStdString(pair_.labels.reference)},
                    {"distorted", QString::fromStdString(pair_.labels.distorted)}};
  if (!pair_.preview.isEmpty()) table.insert(QStringLiteral("preview"), pair_.preview);
  return QString::fromUtf8(QJsonDocument(table).toJson(QJsonDocument::Indented));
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
