// SPDX-License-Identifier: GPL-3.0-or-later
#include "document/history_export.h"

#include <QDateTime>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>
#include <cctype>
#include <cmath>

#include "meshqa/result.h"

namespace meshqa::viewer {
namespace {

// Python's r"..." cannot end in a backslash or hold a quote; escape instead.
QString python_string(const QString& text) {
  QString out = QStringLiteral("\"");
  for (const QChar c : text) {
    if (c == QLatin1Char('\\') || c == QLatin1Char('"')) out += QLatin1Char('\\');
    out += c;
  }
  return out + QLatin1Char('"');
}

// A parameter name that Python takes as a keyword argument as it is.
bool plain_keyword(const std::string& name) {
  static const char* const reserved[] = {"False",  "None",   "True",    "and",      "as",       "assert", "async",
                                         "await",  "break",  "class",   "continue", "def",      "del",    "elif",
                                         "else",   "except", "finally", "for",      "from",     "global", "if",
                                         "import", "in",     "is",      "lambda",   "nonlocal", "not",    "or",
                                         "pass",   "raise",  "return",  "try",      "while",    "with",   "yield"};
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  for (const char* word : reserved)
    if (name == word) return false;
  return true;
}

// name=value for plain names; the others ("preserve-boundaries") go in a **{...},
// which the module takes under the declared name.
QString keyword_arguments(const std::map<std::string, ParamValue>& params) {
  QStringList args, others;
  for (const auto& [name, value] : params) {
    const QString literal = QString::fromStdString(python_literal(value));
    if (plain_keyword(name))
      args << QStringLiteral("%1=%2").arg(QString::fromStdString(name), literal);
    else
      others << QStringLiteral("%1: %2").arg(python_string(QString::fromStdString(name)), literal);
  }
  if (!others.isEmpty()) args << QStringLiteral("**{%1}").arg(others.join(QStringLiteral(", ")));
  return args.join(QStringLiteral(", "));
}

// Lines that make `variable` from the side's file and steps.
QStringList build_lines(const QString& variable, const SideHistory& side) {
  QStringList lines{QStringLiteral("# %1").arg(side.title),
                    QStringLiteral("%1 = meshqa.load(%2)").arg(variable, python_string(side.file))};
  for (const SideHistory::Step& step : side.steps) {
    const QString args = keyword_arguments(step.params);
    lines << QStringLiteral("%1 = meshqa.filter(%2, %1%3)")
                 .arg(variable, python_string(step.filter), args.isEmpty() ? QString() : QStringLiteral(", ") + args);
  }
  return lines;
}

QJsonValue json_value(const ParamValue& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b;
  if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<qint64>(*i);
  if (const double* d = std::get_if<double>(&value)) return *d;
  return QString::fromStdString(std::get<std::string>(value));
}

QJsonObject json_params(const std::map<std::string, ParamValue>& params) {
  QJsonObject o;
  for (const auto& [name, value] : params) o.insert(QString::fromStdString(name), json_value(value));
  return o;
}

}  // namespace

std::optional<SideHistory> side_history(const Document& document, Role role) {
  const Model* model = document.model(document.slot(role).model);
  const Version* version = document.resolve(role);
  if (!model || !version || model->path.isEmpty()) return std::nullopt;
  SideHistory side;
  side.file = QFileInfo(model->path).absoluteFilePath();
  const auto index = static_cast<std::size_t>(version - model->versions.data());
  side.title = version_title(*model, index);
  for (std::size_t v = 1; v <= index; ++v) {
    const Version& step = model->versions[v];
    if (step.filter_id.isEmpty()) return std::nullopt;  // not made by a filter: cannot be replayed
    side.steps.push_back({step.filter_id, step.params});
  }
  return side;
}

std::string python_literal(const ParamValue& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "True" : "False";
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const double* d = std::get_if<double>(&value)) {
    if (std::isnan(*d)) return "float('nan')";
    if (std::isinf(*d)) return *d > 0 ? "float('inf')" : "-float('inf')";
    std::string text = format_number(*d);                             // the shortest text that reads back exactly
    if (text.find_first_of(".e") == std::string::npos) text += ".0";  // a float, not an int
    return text;
  }
  return python_string(QString::fromStdString(std::get<std::string>(value))).toStdString();
}

QString python_script(const SideHistory& reference, const SideHistory& distorted, const MetricOverrides& overrides) {
  QStringList lines{
      QStringLiteral("#!" MESHQA_PYTHON),
      QStringLiteral("# The comparison shown in meshqa-viewer on %1, rebuilt from its files and filter steps.")
          .arg(QDateTime::currentDateTime().toString(Qt::ISODate)),
      QStringLiteral("# Run it with the interpreter the meshqa module was built for (docs/python.md),"),
      QStringLiteral("# with the module on PYTHONPATH;"),
      QStringLiteral("# it prints the metric table as CSV."),
      QStringLiteral("import sys"),
      QString(),
      QStringLiteral("import meshqa"),
      QString()};
  lines << build_lines(QStringLiteral("reference"), reference) << QString()
        << build_lines(QStringLiteral("distorted"), distorted) << QString()
        << QStringLiteral("table = meshqa.compare(reference, distorted)");
  if (!overrides.empty()) lines << QStringLiteral("# Metrics run with other values than their defaults:");
  for (const auto& [id, params] : overrides) {
    const QString args = keyword_arguments(params);
    lines << QStringLiteral("result = meshqa.metric(%1, reference, distorted%2)")
                 .arg(python_string(QString::fromStdString(id)),
                      args.isEmpty() ? QString() : QStringLiteral(", ") + args)
          << QStringLiteral("table.loc[table.metric == %1, [\"value\", \"seconds\"]] = [result.value, result.seconds]")
                 .arg(python_string(QString::fromStdString(id)));
  }
  lines << QStringLiteral("table.to_csv(sys.stdout, index=False, float_format=\"%.17g\")");
  return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

std::optional<QString> sweep_spec(const SideHistory& reference, const SideHistory& distorted,
                                  const std::vector<std::string>& metric_ids, const MetricOverrides& overrides,
                                  QString* why) {
  auto refuse = [why](const QString& reason) -> std::optional<QString> {
    if (why) *why = reason;
    return std::nullopt;
  };
  if (!reference.steps.empty())
    return refuse(QStringLiteral("the reference is not a file as loaded (%1): a sweep compares with the model's file")
                      .arg(reference.title));
  QJsonObject spec{{"name", QStringLiteral("viewer-comparison")}};
  if (distorted.steps.empty()) {
    spec.insert(QStringLiteral("pairs"),
                QJsonArray{QJsonObject{{"reference", reference.file}, {"distorted", distorted.file}}});
  } else {
    if (distorted.file != reference.file)
      return refuse(QStringLiteral("the distorted side is made from another file than the reference"));
    if (distorted.steps.size() > 1)
      return refuse(QStringLiteral("the distorted side is %1 filter steps from its file; a sweep applies one")
                        .arg(distorted.steps.size()));
    const SideHistory::Step& step = distorted.steps.front();
    spec.insert(QStringLiteral("models"), QJsonArray{reference.file});
    spec.insert(
        QStringLiteral("distortions"),
        QJsonArray{QJsonObject{{"label", step.filter}, {"filter", step.filter}, {"grid", json_params(step.params)}}});
  }
  QJsonArray metrics;
  for (const std::string& id : metric_ids) {
    const QString name = QString::fromStdString(id);
    const auto set = overrides.find(id);
    if (set == overrides.end() || set->second.empty())
      metrics.append(name);
    else
      metrics.append(QJsonObject{{"metric", name}, {"label", name}, {"params", json_params(set->second)}});
  }
  spec.insert(QStringLiteral("metrics"), metrics);
  return QString::fromUtf8(QJsonDocument(spec).toJson(QJsonDocument::Indented));
}

}  // namespace meshqa::viewer
