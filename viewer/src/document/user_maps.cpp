// SPDX-License-Identifier: GPL-3.0-or-later
#include "document/user_maps.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/sdk.h"

namespace meshqa::viewer {
namespace {

std::vector<VertexMap> read_maps(const QString& file, QString* title) {
  QFile in(file);
  if (!in.open(QIODevice::ReadOnly)) throw FileError(file.toStdString(), "cannot open");
  QJsonParseError error{};
  const QJsonDocument doc = QJsonDocument::fromJson(in.readAll(), &error);
  if (doc.isNull()) throw FileError(file.toStdString(), "not valid JSON: " + error.errorString().toStdString());
  const QJsonObject root = doc.object();
  *title = root.value("title").toString(QStringLiteral("Your maps"));
  std::vector<VertexMap> maps;
  for (const QJsonValue& entry : root.value("maps").toArray()) {
    const QJsonObject m = entry.toObject();
    VertexMap map;
    map.name = m.value("name").toString().toStdString();
    if (map.name.empty()) throw FileError(file.toStdString(), "a map without a name");
    const QString domain = m.value("domain").toString(QStringLiteral("distorted"));
    if (domain != "distorted" && domain != "reference")
      throw FileError(file.toStdString(), "map '" + map.name + "': domain must be reference or distorted");
    map.domain = domain == "reference" ? MapDomain::Reference : MapDomain::Distorted;
    map.unit = m.value("unit").toString().toStdString();
    for (const QJsonValue& v : m.value("values").toArray()) map.values.push_back(v.isDouble() ? v.toDouble() : NAN);
    maps.push_back(std::move(map));
  }
  if (maps.empty()) throw FileError(file.toStdString(), "no map in it");
  return maps;
}

}  // namespace

std::shared_ptr<const Metric> user_maps_metric(const QString& file) {
  QString title;
  std::vector<VertexMap> maps = read_maps(file, &title);
  MetricInfo info;
  info.id = "user-maps";
  info.name = title.toStdString();
  info.version = "1";
  info.description = "Per-vertex values given from outside (" + file.toStdString() + ")";
  info.citation = "given by the user";
  auto run = [maps](const Mesh& reference, const Mesh& distorted, NoParams, Progress&) {
    MetricResult result;
    result.add("maps", static_cast<double>(maps.size()), "", "maps given");
    for (const VertexMap& m : maps) {
      const Mesh& on = m.domain == MapDomain::Reference ? reference : distorted;
      if (m.values.size() != on.number_of_vertices())
        throw PreconditionError("map '" + m.name + "' has " + std::to_string(m.values.size()) + " values, but the " +
                                domain_name(m.domain) + " mesh has " + std::to_string(on.number_of_vertices()) +
                                " vertices");
      result.maps.push_back(m);
    }
    return result;
  };
  info.worst = HUGE_VAL;
  return make_metric(info, ParamBinding<NoParams>(), run);
}

}  // namespace meshqa::viewer
