// SPDX-License-Identifier: GPL-3.0-or-later
// The viewer's parts that need no OpenGL: colour maps, the motion proxy, the
// version history, generated parameter forms, the camera, the job runner, the
// command line and sessions.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <cmath>

#include "app/app_options.h"
#include "app/job_runner.h"
#include "document/document.h"
#include "document/history_export.h"
#include "document/session.h"
#include "meshqa/colormap.h"
#include "meshqa/error.h"
#include "meshqa/progress.h"
#include "panels/param_form.h"
#include "render/camera.h"
#include "render/legend.h"
#include "render/lod_proxy.h"
#include "render/picking.h"
#include "test_main.h"
#include "test_shapes.h"

namespace meshqa::viewer {
namespace {

int byte(float v) { return static_cast<int>(std::lround(v * 255)); }

Version version(int vertices, const QString& label) {
  Version v;
  v.vertices = static_cast<std::size_t>(vertices);
  v.label = label;
  return v;
}

}  // namespace

class ViewerUnits : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void colormap_ends() {
    const ColormapTable& viridis = colormap_table(ColormapId::Viridis);
    QCOMPARE(byte(viridis.front().r), 68);  // matplotlib's viridis: #440154 … #fde725
    QCOMPARE(byte(viridis.front().g), 1);
    QCOMPARE(byte(viridis.front().b), 84);
    QCOMPARE(byte(viridis.back().r), 253);
    QCOMPARE(byte(viridis.back().g), 231);
    QCOMPARE(byte(viridis.back().b), 37);
    // viridis(0.5) is #21918c; the 33 knots interpolate it within 2/255.
    const Rgb mid = colormap_sample(ColormapId::Viridis, 0.5);
    QVERIFY(std::abs(byte(mid.r) - 0x21) <= 2 && std::abs(byte(mid.g) - 0x91) <= 2 &&
            std::abs(byte(mid.b) - 0x8c) <= 2);
  }

  void mepp_lut_matches_its_table() {
    const ColormapTable& lut = colormap_table(ColormapId::MeppJet);
    auto near = [](const Rgb& c, double r, double g, double b) {
      return std::abs(c.r - r) < 6e-5 && std::abs(c.g - g) < 6e-5 && std::abs(c.b - b) < 6e-5;
    };
    // Entries of MEPP's LUT_CourbureClust (4 decimals there).
    QVERIFY(near(lut[0], 0, 0, 0.5156));
    QVERIFY(near(lut[31], 0, 0, 1.0));
    QVERIFY(near(lut[32], 0, 0.0156, 1.0));
    QVERIFY(near(lut[95], 0, 1.0, 1.0));
    QVERIFY(near(lut[96], 0.0156, 1.0, 1.0));
    QVERIFY(near(lut[97], 0.0313, 1.0, 0.9844));
    QVERIFY(near(lut[160], 1.0, 1.0, 0.0));
    QVERIFY(near(lut[161], 1.0, 0.9844, 0.0));
    QVERIFY(near(lut[224], 1.0, 0.0, 0.0));
    QVERIFY(near(lut[255], 0.5156, 0.0, 0.0));
  }

  void cool_warm_is_diverging() {
    const ColormapTable& cw = colormap_table(ColormapId::CoolWarm);
    QCOMPARE(byte(cw.front().r), 59);
    QCOMPARE(byte(cw.front().g), 76);
    QCOMPARE(byte(cw.front().b), 192);
    QCOMPARE(byte(cw.back().r), 180);
    QCOMPARE(byte(cw.back().g), 4);
    QCOMPARE(byte(cw.back().b), 38);
    // Moreland's map passes through a light neutral grey (221, 221, 221) in the middle.
    const Rgb mid = colormap_sample(ColormapId::CoolWarm, 0.5);
    QVERIFY2(std::abs(byte(mid.r) - 221) <= 3 && std::abs(byte(mid.g) - 221) <= 3 && std::abs(byte(mid.b) - 221) <= 3,
             qPrintable(QStringLiteral("%1 %2 %3").arg(byte(mid.r)).arg(byte(mid.g)).arg(byte(mid.b))));
    QVERIFY(cw[64].b > cw[64].r);    // blue half
    QVERIFY(cw[192].r > cw[192].b);  // red half
  }

  void reversed_and_clamped() {
    const Rgb low = colormap_sample(ColormapId::Viridis, 0.0);
    const Rgb high_rev = colormap_sample(ColormapId::Viridis, 1.0, true);
    QCOMPARE(low.r, high_rev.r);
    QCOMPARE(low.b, high_rev.b);
    const Rgb under = colormap_sample(ColormapId::Viridis, -3.0);
    const Rgb nan = colormap_sample(ColormapId::Viridis, std::nan(""));
    QCOMPARE(under.g, low.g);
    QCOMPARE(nan.g, low.g);
    QCOMPARE(colormap_rgba8(ColormapId::MeppJet).size(), std::size_t(4 * kColormapSize));
    QVERIFY(colormap_from_key("mepp").has_value());
    QVERIFY(!colormap_from_key("jet").has_value());
  }

  void ranges_skip_non_finite() {
    const ValueRange r = finite_range({3.0, -1.0, INFINITY, NAN, 2.0});
    QCOMPARE(r.lo, -1.0);
    QCOMPARE(r.hi, 3.0);
    const ValueRange none = finite_range({NAN, INFINITY});
    QCOMPARE(none.lo, 0.0);
    QCOMPARE(none.hi, 0.0);
    const ValueRange m = merge({0, 1}, {-2, 0.5});
    QCOMPARE(m.lo, -2.0);
    QCOMPARE(m.hi, 1.0);
  }

  void percentile_clamp_and_log_scale() {
    // 1..100 and one outlier: the 1st percentile (nearest rank, 101 values) is the
    // 2nd smallest, the 99th the 100th smallest.
    std::vector<double> v;
    for (int i = 1; i <= 100; ++i) v.push_back(i);
    v.push_back(1e6);
    v.push_back(NAN);
    const ValueRange r = percentile_range(v, 1.0);
    QCOMPARE(r.lo, 2.0);
    QCOMPARE(r.hi, 100.0);
    const ValueRange whole = percentile_range(v, 0.0);
    QCOMPARE(whole.lo, 1.0);
    QCOMPARE(whole.hi, 1e6);
    const ValueRange middle = percentile_range(v, 50.0);
    QCOMPARE(middle.lo, middle.hi);  // the median, 51
    QCOMPARE(middle.lo, 51.0);
    const OutsideCounts out = count_outside(v, r);
    QCOMPARE(out.below, std::size_t(1));  // 1
    QCOMPARE(out.above, std::size_t(1));  // the outlier; NaN is neither
    QCOMPARE(percentile_range({NAN}, 1.0).hi, 0.0);

    // A log scale over a range that reaches zero starts at the smallest positive value.
    const auto field = make_field({"d", MapDomain::Distorted, {0.0, 0.001, 0.01, 0.1, 1.0}, "mm"}, "Metric", "m");
    const ShownScale log = shown_scale(*field, field->range, true);
    QVERIFY(log.log);
    QCOMPARE(log.range.lo, 0.001);
    QCOMPARE(log.outside.below, std::size_t(1));  // the zero, drawn in the low end colour
    const ShownScale none =
        shown_scale(*make_field({"d", MapDomain::Distorted, {-2.0, 0.0}, ""}, "M", "m"), {-2.0, 0.0}, true);
    QVERIFY(!none.log);  // nothing positive: linear after all
    const QString text = legend_text(*field, log);
    QVERIFY2(
        text.contains("Metric") && text.contains("d [mm]") && text.contains("log scale") && text.contains("1 below"),
        qPrintable(text));
  }

  void picking_finds_the_front_vertex() {
    // Two unit squares facing the viewer, at z = 0 and, behind it, z = 0.5; the
    // identity maps them straight to normalised device coordinates (z: near -1).
    std::vector<float> p = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 0.5f, 1, 0, 0.5f, 1, 1, 0.5f, 0, 1, 0.5f};
    std::vector<std::uint32_t> t = {4, 5, 6, 4, 6, 7, 0, 1, 2, 0, 2, 3};
    const auto squares = render_data_from_arrays(p, t);
    const auto hit = pick_vertex(*squares, QMatrix4x4(), QPointF(0.9, 0.8));
    QVERIFY(hit);
    QCOMPARE(hit->vertex, 2u);  // (1, 1, 0): the front square's corner nearest to the hit
    QVERIFY(std::abs(hit->point.z()) < 1e-6f);
    QCOMPARE(pick_vertex(*squares, QMatrix4x4(), QPointF(0.1, 0.05))->vertex, 0u);
    QVERIFY(!pick_vertex(*squares, QMatrix4x4(), QPointF(1.5, 0.5)));  // off the mesh
    QVERIFY(!pick_vertex(*squares, QMatrix4x4(), QPointF(-0.2, 0.5)));
    // A camera looking from behind (z flipped) sees the back square first.
    QMatrix4x4 behind;
    behind.scale(1, 1, -1);
    QCOMPARE(pick_vertex(*squares, behind, QPointF(0.9, 0.8))->vertex, 6u);

    // Correspondence: the same index between versions, the nearest vertex otherwise.
    const auto front = render_data_from_arrays({0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 1, 2});
    QCOMPARE(corresponding_vertex(*squares, 5, *squares), 5u);
    QCOMPARE(corresponding_vertex(*squares, 6, *front), 2u);  // (1, 1, 0.5) → (1, 1, 0)
  }

  void history_exports_as_script_and_spec() {
    QCOMPARE(python_literal(0.3), std::string("0.3"));
    QCOMPARE(python_literal(2.0), std::string("2.0"));  // a float, not an int
    QCOMPARE(python_literal(0.1 + 0.2), std::string("0.30000000000000004"));
    QCOMPARE(python_literal(std::int64_t(10)), std::string("10"));
    QCOMPARE(python_literal(true), std::string("True"));
    QCOMPARE(python_literal(std::string("a\"b")), std::string("\"a\\\"b\""));
    SideHistory ref{"/data/bunny.off", "bunny · v0 loaded", {}};
    SideHistory dist = ref;
    dist.steps.push_back({"laplacian", {{"factor", 0.3}, {"preserve-boundaries", false}}});
    const QString script = python_script(ref, dist, {{"hausdorff", {{"samples", std::int64_t(5000)}}}});
    QVERIFY2(script.contains("distorted = meshqa.filter(\"laplacian\", distorted, factor=0.3, "
                             "**{\"preserve-boundaries\": False})"),
             qPrintable(script));
    QVERIFY(script.contains("meshqa.metric(\"hausdorff\", reference, distorted, samples=5000)"));
    QString why;
    const auto spec =
        sweep_spec(ref, dist, {"msdm2", "hausdorff"}, {{"hausdorff", {{"samples", std::int64_t(5000)}}}}, &why);
    QVERIFY2(spec, qPrintable(why));
    const QJsonObject json = QJsonDocument::fromJson(spec->toUtf8()).object();
    QCOMPARE(json.value("distortions").toArray()[0].toObject().value("grid").toObject().value("factor").toDouble(),
             0.3);
    QCOMPARE(json.value("metrics").toArray()[0].toString(), QStringLiteral("msdm2"));
    QCOMPARE(json.value("metrics").toArray()[1].toObject().value("params").toObject().value("samples").toInt(), 5000);
    // Two filter steps are not one distortion: no spec, and the reason.
    dist.steps.push_back(dist.steps.front());
    QVERIFY(!sweep_spec(ref, dist, {"msdm2"}, {}, &why));
    QVERIFY2(why.contains("2 filter steps"), qPrintable(why));
  }

  void proxy_is_near_its_budget() {
    const auto full = test::sphere(400, 800);  // 638 400 triangles
    QVERIFY(full->triangle_count() > 600000);
    const auto proxy = make_proxy(*full, 60000);
    const double ratio = static_cast<double>(proxy->triangle_count()) / 60000.0;
    QVERIFY2(ratio > 0.5 && ratio < 1.6, qPrintable(QString::number(proxy->triangle_count())));
    QCOMPARE(proxy->source_vertex.size(), proxy->vertex_count());
    for (std::uint32_t v : proxy->source_vertex) QVERIFY(v < full->vertex_count());
    for (std::uint32_t i : proxy->triangles) QVERIFY(i < proxy->vertex_count());
    // Proxy vertices stay on (near) the unit sphere, and cover all of it.
    float lo_z = 1, hi_z = -1;
    for (std::size_t v = 0; v < proxy->vertex_count(); ++v) {
      const float* p = &proxy->positions[3 * v];
      const float r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      QVERIFY(r > 0.97f && r < 1.001f);
      lo_z = std::min(lo_z, p[2]);
      hi_z = std::max(hi_z, p[2]);
    }
    QVERIFY(lo_z < -0.97f && hi_z > 0.97f);
    // No degenerate or repeated triangle is kept.
    std::set<std::array<std::uint32_t, 3>> seen;
    for (std::size_t t = 0; t < proxy->triangle_count(); ++t) {
      std::array<std::uint32_t, 3> k{proxy->triangles[3 * t], proxy->triangles[3 * t + 1], proxy->triangles[3 * t + 2]};
      QVERIFY(k[0] != k[1] && k[1] != k[2] && k[0] != k[2]);
      std::sort(k.begin(), k.end());
      QVERIFY(seen.insert(k).second);
    }
  }

  void normals_point_outwards() {
    const auto s = test::sphere(20, 40);
    for (std::size_t v = 0; v < s->vertex_count(); ++v) {
      const float* p = &s->positions[3 * v];
      const float* n = &s->normals[3 * v];
      QVERIFY(p[0] * n[0] + p[1] * n[1] + p[2] * n[2] > 0.95f);
    }
    QCOMPARE(s->radius(), std::sqrt(3.0f));
  }

  void history_undo_redo_and_truncation() {
    Document doc;
    QSignalSpy changed(&doc, &Document::comparisonChanged);
    const int id = doc.add_model("bunny", "bunny.off", version(10, "loaded"));
    QCOMPARE(doc.slot(Role::Reference), (SlotRef{id, 0}));   // the original, pinned
    QCOMPARE(doc.slot(Role::Distorted), (SlotRef{id, -1}));  // follows the current version
    doc.push_version(id, version(10, "a"));
    doc.push_version(id, version(10, "b"));
    QCOMPARE(doc.resolve(Role::Distorted)->label, QStringLiteral("b"));
    QCOMPARE(doc.resolve(Role::Reference)->label, QStringLiteral("loaded"));
    QVERIFY(doc.undo(id));
    QCOMPARE(doc.resolve(Role::Distorted)->label, QStringLiteral("a"));
    QVERIFY(doc.can_redo(id));
    doc.push_version(id, version(10, "c"));  // drops "b"
    QVERIFY(!doc.can_redo(id));
    QCOMPARE(doc.model(id)->versions.size(), std::size_t(3));
    QVERIFY(doc.undo(id) && doc.undo(id));
    QVERIFY(!doc.undo(id));
    QCOMPARE(doc.resolve(Role::Distorted)->label, QStringLiteral("loaded"));
    QVERIFY(doc.redo(id));
    QCOMPARE(doc.resolve(Role::Distorted)->label, QStringLiteral("a"));
    QVERIFY(changed.count() >= 6);
  }

  void second_model_becomes_distorted() {
    Document doc;
    const int a = doc.add_model("ref", "ref.off", version(10, "loaded"));
    const int b = doc.add_model("dist", "dist.off", version(10, "loaded"));
    QCOMPARE(doc.slot(Role::Reference), (SlotRef{a, -1}));
    QCOMPARE(doc.slot(Role::Distorted), (SlotRef{b, -1}));
    QCOMPARE(doc.active_model(), b);
    doc.remove_model(b);
    QCOMPARE(doc.slot(Role::Distorted).model, a);
    doc.remove_model(a);
    QVERIFY(doc.resolve(Role::Reference) == nullptr);
    QCOMPARE(doc.active_model(), -1);
  }

  void generated_form_has_an_editor_per_type() {
    const ParamList params = {
        real_param("factor", 0.03).with_label("Factor").with_range(0, 1),
        int_param("iterations", 10).with_range(0, 1000),
        bool_param("preserve", true),
        choice_param("variant", {"paper", "invariant"}, "paper"),
        int_param("seed", 1).with_range(0, 9007199254740992.0),
    };
    ParamForm form(params, nullptr);
    auto* factor = form.findChild<QDoubleSpinBox*>("param:factor");
    auto* iterations = form.findChild<QSpinBox*>("param:iterations");
    auto* preserve = form.findChild<QCheckBox*>("param:preserve");
    auto* variant = form.findChild<QComboBox*>("param:variant");
    QVERIFY(factor && iterations && preserve && variant);
    QCOMPARE(factor->value(), 0.03);
    QCOMPARE(factor->maximum(), 1.0);
    QCOMPARE(iterations->value(), 10);
    QVERIFY(preserve->isChecked());
    QCOMPARE(variant->count(), 2);
    QSignalSpy changed(&form, &ParamForm::changed);
    factor->setValue(0.3);
    iterations->setValue(7);
    preserve->setChecked(false);
    variant->setCurrentIndex(1);
    QVERIFY(changed.count() >= 4);
    const auto values = form.values();
    QCOMPARE(std::get<double>(values.at("factor")), 0.3);
    QCOMPARE(std::get<std::int64_t>(values.at("iterations")), std::int64_t(7));
    QCOMPARE(std::get<bool>(values.at("preserve")), false);
    QCOMPARE(std::get<std::string>(values.at("variant")), std::string("invariant"));
    // The values pass the core's own checks.
    const ParamValues resolved = resolve_parameters(params, nullptr, values);
    QCOMPARE(resolved.get_real("factor"), 0.3);
    form.restore_defaults();
    QCOMPARE(factor->value(), 0.03);
    QCOMPARE(describe_values(params, resolved, nullptr),
             QStringLiteral("factor=0.3 iterations=7 preserve=false variant=invariant seed=1"));
  }

  void hidden_parameters_get_no_editor() {
    const ParamList params = {real_param("factor", 0.5).with_range(0, 1), int_param("iterations", 3)};
    ParamForm form(params, nullptr, nullptr, {"factor"});
    QVERIFY(!form.findChild<QDoubleSpinBox*>("param:factor"));
    QVERIFY(form.findChild<QSpinBox*>("param:iterations"));
    QCOMPARE(form.values().count("factor"), std::size_t(0));
  }

  void registry_refuses_unknown_types() {
    EditorRegistry empty;
    QWidget parent;
    QVERIFY_THROWS_EXCEPTION(ParameterError, empty.create(bool_param("x", true), &parent, [] {}));
  }

  void result_cache_keys_budget_and_states() {
    auto done = [](std::size_t values) {
      MetricResult r;
      r.scalars.push_back({"v", 1.5, "", ""});
      r.maps.push_back({"m", MapDomain::Distorted, std::vector<double>(values, 0.25), ""});
      return CachedOutcome{EvaluationStatus::Done, std::make_shared<const MetricResult>(std::move(r)), {}};
    };
    ResultCache cache(3 * 1000 * sizeof(double));  // room for about two maps of 1000 values
    const ResultKey a{1, 2, "hausdorff", parameter_key({})};
    const ResultKey a_params{1, 2, "hausdorff", parameter_key({{"samples", std::int64_t(10)}})};
    const ResultKey b{1, 3, "hausdorff", parameter_key({})};
    cache.store(a, done(1000));
    QVERIFY(cache.find(a) && cache.find(a)->result->scalars[0].value == 1.5);
    QVERIFY(!cache.find(a_params));                 // other parameter values, another number
    QVERIFY(!cache.find({2, 1, "hausdorff", ""}));  // the pair is ordered
    cache.store(b, done(1000));
    QVERIFY(cache.find(a));  // a is now the most recently used
    cache.store(a_params, done(1000));
    QCOMPARE(cache.size(), std::size_t(2));
    QVERIFY(cache.find(a) && cache.find(a_params) && !cache.find(b));  // b went first
    // Failures and cancels are computed again; "not applicable" stays.
    cache.store(b, {EvaluationStatus::Failed, nullptr, "out of memory"});
    cache.store(b, {EvaluationStatus::Cancelled, nullptr, {}});
    QVERIFY(!cache.find(b));
    cache.store(b, {EvaluationStatus::NotApplicable, nullptr, "vertex counts differ"});
    QVERIFY(cache.find(b) && cache.find(b)->note == "vertex counts differ");
    cache.erase_pair(1, 2);
    QVERIFY(!cache.find(a) && !cache.find(a_params) && cache.find(b));
    QCOMPARE(parameter_key({{"b", 2.5}, {"a", true}}), std::string("a=true;b=2.5;"));
  }

  void camera_roundtrip_and_fit() {
    Camera c;
    c.reset(QVector3D(1, 2, 3), 2.0f);
    QCOMPARE(c.target(), QVector3D(1, 2, 3));
    QVERIFY(c.distance() > 2.0f * 2);
    c.rotate(QPointF(100, 100), QPointF(140, 90), QSize(400, 300));
    c.pan(QPointF(10, -5), QSize(400, 300));
    c.zoom(1.3f);
    Camera d;
    d.from_json(c.to_json());
    QVERIFY(qFuzzyCompare(d.distance(), c.distance()));
    QVERIFY((d.target() - c.target()).length() < 1e-5f);
    QVERIFY(std::abs(QQuaternion::dotProduct(d.rotation(), c.rotation())) > 0.99999f);
    // The fitted sphere lies inside the view frustum.
    Camera f;
    f.fit(QVector3D(0, 0, 0), 1.0f);
    const QVector4D edge = f.projection(1.0f) * f.view() * QVector4D(0, 1, 0, 1);
    QVERIFY(std::abs(edge.y() / edge.w()) < 1.0f);
    d.from_json(QJsonObject{{"distance", -4}, {"radius", "x"}});
    QVERIFY(d.distance() > 0);
  }

  void jobs_finish_fail_and_cancel() {
    JobRunner jobs;
    QSignalSpy finished(&jobs, &JobRunner::finished);
    bool continued = false;
    jobs.start("ok", [&continued](Progress&) { return JobRunner::Continuation([&continued] { continued = true; }); });
    jobs.start("bad", [](Progress&) -> JobRunner::Continuation { throw PreconditionError("no triangles"); });
    const int slow = jobs.start("slow", [](Progress& p) -> JobRunner::Continuation {
      for (;;) {
        p.check_cancel();
        QThread::msleep(5);
      }
    });
    QTRY_COMPARE(finished.count(), 2);
    QVERIFY(continued);
    QVERIFY(jobs.running(slow));
    jobs.cancel(slow);
    QTRY_COMPARE(finished.count(), 3);  // the endless job stops: cancel works
    std::map<QString, JobOutcome> outcomes;
    for (const auto& args : finished) outcomes[args.at(1).toString()] = args.at(2).value<JobOutcome>();
    QVERIFY(outcomes["ok"] == JobOutcome::Finished);
    QVERIFY(outcomes["bad"] == JobOutcome::Failed);
    QVERIFY(outcomes["slow"] == JobOutcome::Cancelled);
    QCOMPARE(finished.at(1).at(3).toString().contains("no triangles") ||
                 finished.at(0).at(3).toString().contains("no triangles"),
             true);
  }

  void jobs_after_shut_down_do_not_start() {
    JobRunner jobs;
    const int slow = jobs.start("slow", [](Progress& p) -> JobRunner::Continuation {
      for (;;) {
        p.check_cancel();
        QThread::msleep(5);
      }
    });
    QVERIFY(jobs.running(slow));
    jobs.shut_down();
    bool ran = false;
    QCOMPARE(jobs.start("late",
                        [&ran](Progress&) {
                          ran = true;
                          return JobRunner::Continuation();
                        }),
             0);
    QVERIFY(jobs.wait_idle(2000));
    QVERIFY(!ran);
  }

  void options_parse_and_refuse() {
    QString error;
    bool help = false;
    auto o = parse_options({"--screenshot", "a.png", "--layout", "compare", "--map", "hausdorff", "r.off", "d.off"},
                           &error, &help);
    QVERIFY(o.has_value());
    QCOMPARE(o->screenshot, QStringLiteral("a.png"));
    QVERIFY(o->layout == Layout::Compare);
    QCOMPARE(o->files.size(), 2);
    QVERIFY(!parse_options({"--layout", "four"}, &error, &help));
    QVERIFY(error.contains("four"));
    QVERIFY(!parse_options({"--screenshot", "a.png"}, &error, &help));
    QVERIFY(!parse_options({"a", "b", "c"}, &error, &help));
    QVERIFY(!parse_options({"--size", "10x10", "a"}, &error, &help));
    QVERIFY(!parse_options({"--bogus"}, &error, &help));
    QVERIFY(parse_options({"--help"}, &error, &help) && help);
  }

  void session_roundtrip() {
    Document doc;
    const int id = doc.add_model("bunny", "/data/bunny.off", version(10, "loaded"));
    Version smoothed = version(10, "laplacian factor=0.3");
    smoothed.filter_id = "laplacian";
    smoothed.params = {{"factor", 0.3}, {"iterations", std::int64_t(10)}, {"preserve-boundaries", true}};
    doc.push_version(id, smoothed);
    SessionState state;
    state.document = &doc;
    state.view = QJsonObject{{"layout", "pair"}};
    state.metric = "hausdorff";
    QTemporaryDir dir;
    const QString file = dir.filePath("s.json");
    QString error;
    QVERIFY2(write_session(file, state, &error), qPrintable(error));
    const auto back = read_session(file, &error);
    QVERIFY2(back.has_value(), qPrintable(error));
    const auto models = session_models(*back);
    QCOMPARE(models.size(), std::size_t(1));
    QCOMPARE(models[0].path, QStringLiteral("/data/bunny.off"));
    QCOMPARE(models[0].current, 1);
    QCOMPARE(models[0].steps.size(), std::size_t(1));
    QCOMPARE(models[0].steps[0].filter_id, QStringLiteral("laplacian"));
    QCOMPARE(models[0].steps[0].params.at("factor"), std::string("0.3"));
    QCOMPARE(models[0].steps[0].params.at("preserve-boundaries"), std::string("true"));
    QCOMPARE(session_slot(*back, Role::Reference), (SlotRef{0, 0}));
    QCOMPARE(session_slot(*back, Role::Distorted), (SlotRef{0, -1}));
    QFile junk(dir.filePath("junk.json"));
    QVERIFY(junk.open(QIODevice::WriteOnly));
    junk.write("{\"format\": \"something else\"}");
    junk.close();
    QVERIFY(!read_session(junk.fileName(), &error));
    QVERIFY(error.contains("not a meshqa viewer session"));
  }
};

}  // namespace meshqa::viewer

MESHQA_VIEWER_TEST_MAIN(meshqa::viewer::ViewerUnits)
#include "test_viewer_units.moc"
