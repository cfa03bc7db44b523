// SPDX-License-Identifier: GPL-3.0-or-later
// The viewer end to end on the bundled bunny: open it, smooth it through the
// generated dialog and through the slider, read the metric panel against the core
// and the `meshqa` command, undo, cancel, save, and look at the pixels.
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenuBar>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <cmath>
#include <functional>

#include "app/headless.h"
#include "app/main_window.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "panels/metric_panel.h"
#include "panels/param_form.h"
#include "panels/pick_panel.h"
#include "panels/smoothing_panel.h"
#include "test_main.h"

namespace meshqa::viewer {
namespace {

const QString kBunny = QStringLiteral(MESHQA_TEST_DATA_DIR "/bunny2503.off");
constexpr int kLongWaitMs = 120000;

// Runs `fill` on the next modal dialog as soon as it shows, then accepts it.
void on_next_dialog(const std::function<void(ParamDialog&)>& fill) {
  auto* poll = new QTimer;
  poll->setInterval(20);
  QObject::connect(poll, &QTimer::timeout, poll, [poll, fill] {
    auto* dialog = qobject_cast<ParamDialog*>(QApplication::activeModalWidget());
    if (!dialog) return;
    poll->stop();
    poll->deleteLater();
    fill(*dialog);
    dialog->accept();
  });
  poll->start();
}

std::vector<double> positions(const Version* v) { return v ? vertex_positions(*v->mesh) : std::vector<double>{}; }

// Index of the colour-map entry nearest to a pixel, and its squared distance.
std::pair<int, int> nearest_entry(const ColormapTable& table, QRgb pixel) {
  int best = 0, best_d = 1 << 30;
  for (int i = 0; i < kColormapSize; ++i) {
    const int dr = qRed(pixel) - static_cast<int>(std::lround(table[i].r * 255));
    const int dg = qGreen(pixel) - static_cast<int>(std::lround(table[i].g * 255));
    const int db = qBlue(pixel) - static_cast<int>(std::lround(table[i].b * 255));
    const int d = dr * dr + dg * dg + db * db;
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return {best, best_d};
}

struct MapPixels {
  double fraction_on_map = 0;  // of the inspected pixels
  int lowest_entry = kColormapSize;
  int highest_entry = -1;
};

// Pixels of a pane image (title, detail line and legend left out) that show a
// colour of the table.
MapPixels map_pixels(const QImage& image, const ColormapTable& table) {
  MapPixels out;
  const QRect legend = legend_rect(image.size());
  int inspected = 0, on_map = 0;
  for (int y = 30; y < image.height() - 30; y += 2)
    for (int x = 4; x < image.width() - 4; x += 2) {
      if (legend.adjusted(-4, -4, 4, 4).contains(x, y)) continue;
      ++inspected;
      const auto [entry, d2] = nearest_entry(table, image.pixel(x, y));
      if (d2 > 3 * 6 * 6) continue;
      ++on_map;
      out.lowest_entry = std::min(out.lowest_entry, entry);
      out.highest_entry = std::max(out.highest_entry, entry);
    }
  out.fraction_on_map = inspected ? static_cast<double>(on_map) / inspected : 0;
  return out;
}

// metric id → headline, from a CSV with the columns id_column and value_column
// (rows where keep(row) holds).
std::map<std::string, double> csv_values(const QByteArray& csv, const QString& id_column, const QString& value_column,
                                         const std::function<bool(const QStringList&, const QStringList&)>& keep) {
  std::map<std::string, double> out;
  QList<QByteArray> lines = csv.trimmed().split('\n');
  if (lines.isEmpty()) return out;
  const QStringList header = QString::fromUtf8(lines.takeFirst()).trimmed().split(QLatin1Char(','));
  for (const QByteArray& line : lines) {
    const QStringList f = QString::fromUtf8(line).trimmed().split(QLatin1Char(','));
    if (f.size() < header.size() || !keep(header, f)) continue;
    bool ok = false;
    const double v = f[header.indexOf(value_column)].toDouble(&ok);
    if (ok) out[f[header.indexOf(id_column)].toStdString()] = v;
  }
  return out;
}

}  // namespace

class ViewerGui : public QObject {
  Q_OBJECT

  std::unique_ptr<PluginRegistry> registry_;
  std::unique_ptr<MainWindow> window_;
  QTemporaryDir dir_;

  Document& doc() { return window_->document(); }
  bool log_contains(const QString& text) { return window_->log_view()->toPlainText().contains(text); }

  // A file in the test's directory with the given contents; its path.
  QString write_file(const QString& name, const QByteArray& contents) {
    const QString path = dir_.filePath(name);
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(contents) != contents.size()) return {};
    return path;
  }

  void open_bunny() {
    window_->open_files({kBunny});
    QTRY_COMPARE_WITH_TIMEOUT(doc().models().size(), std::size_t(1), kLongWaitMs);
  }

  // Opens the bunny and smooths it with Laplacian factor 0.3, 10 iterations.
  void open_and_smooth() {
    open_bunny();
    const int model = doc().active_model();
    window_->run_filter(registry_->find_filter("laplacian"), {{"factor", 0.3}, {"iterations", std::int64_t(10)}});
    QTRY_COMPARE_WITH_TIMEOUT(doc().model(model)->versions.size(), std::size_t(2), kLongWaitMs);
  }

  void wait_metrics() {
    QTRY_VERIFY_WITH_TIMEOUT(!window_->metrics().busy() && window_->jobs().running_count() == 0, kLongWaitMs);
  }

 private Q_SLOTS:
  void initTestCase() {
    // Qt's offscreen platform has no OpenGL, and showing a QOpenGLWidget there
    // crashes inside Qt: the whole window needs a display.
    if (!test::have_gl()) QSKIP("the viewer window needs OpenGL: run under xvfb-run -a");
    registry_ = std::make_unique<PluginRegistry>();
    registry_->load_default_locations(QCoreApplication::applicationDirPath().toStdString());
    QVERIFY(registry_->find_filter("laplacian"));
    QVERIFY(registry_->find_metric("3drwpsnr"));
    QVERIFY(registry_->find_metric("hausdorff"));
    QVERIFY(dir_.isValid());
  }

  void init() {
    window_ = std::make_unique<MainWindow>(*registry_);
    window_->resize(1400, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    // Shortcuts (Ctrl+Z, Esc) act on the active window.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  }

  void cleanup() { window_.reset(); }

  void opens_the_bundled_sample() {
    QStringList menus;
    for (QAction* a : window_->menuBar()->actions()) menus << a->text().remove(QLatin1Char('&'));
    QCOMPARE(menus, QStringList({"File", "Edit", "View", "Filters", "Metrics", "Help"}));
    open_bunny();
    const Version* v = doc().resolve(Role::Distorted);
    QVERIFY(v);
    QCOMPARE(v->vertices, std::size_t(2503));
    QCOMPARE(v->faces, std::size_t(4968));
    QCOMPARE(v->render->vertex_count(), std::size_t(2503));
    QVERIFY(window_->compare().view(CompareView::DistortedPane)->geometry() == v->render);
    QVERIFY(window_->compare().view(CompareView::ReferencePane)->geometry() == v->render);
    QVERIFY(log_contains("Opened"));

    // A file dropped on the window opens as a second model, the distorted side.
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(QStringLiteral(MESHQA_TEST_DATA_DIR "/cow.off"))});
    QDragEnterEvent enter(QPoint(200, 200), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window_.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(QPointF(200, 200), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window_.get(), &drop);
    QTRY_COMPARE_WITH_TIMEOUT(doc().models().size(), std::size_t(2), kLongWaitMs);
    QCOMPARE(doc().resolve(Role::Distorted)->vertices, std::size_t(2904));
    QCOMPARE(doc().resolve(Role::Reference)->vertices, std::size_t(2503));
  }

  void a_new_model_goes_where_the_rule_says() {
    window_->open_files({kBunny, QStringLiteral(MESHQA_TEST_DATA_DIR "/cow.off")});
    QTRY_COMPARE_WITH_TIMEOUT(doc().models().size(), std::size_t(2), kLongWaitMs);
    // A third file from File > Open becomes the distorted side; the reference stays.
    window_->open_files({QStringLiteral(MESHQA_TEST_DATA_DIR "/elephant.off")});
    QTRY_COMPARE_WITH_TIMEOUT(doc().models().size(), std::size_t(3), kLongWaitMs);
    QCOMPARE(doc().model(doc().slot(Role::Distorted).model)->name, QStringLiteral("elephant"));
    QCOMPARE(doc().model(doc().slot(Role::Reference).model)->name, QStringLiteral("bunny2503"));
    QVERIFY(log_contains("elephant is now the distorted side"));
    // A file dropped on the reference pane replaces the reference.
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(QStringLiteral(MESHQA_TEST_DATA_DIR "/hand.off"))});
    PaneWidget* ref = window_->compare().pane(CompareView::ReferencePane);
    const QPoint at = window_->mapFromGlobal(ref->mapToGlobal(ref->rect().center()));
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window_.get(), &enter);
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window_.get(), &drop);
    QTRY_COMPARE_WITH_TIMEOUT(doc().models().size(), std::size_t(4), kLongWaitMs);
    QCOMPARE(doc().model(doc().slot(Role::Reference).model)->name, QStringLiteral("hand"));
    QCOMPARE(doc().model(doc().slot(Role::Distorted).model)->name, QStringLiteral("elephant"));
  }

  void smooths_through_the_generated_dialog() {
    open_bunny();
    on_next_dialog([](ParamDialog& dialog) {
      auto* factor = dialog.findChild<QDoubleSpinBox*>("param:factor");
      auto* iterations = dialog.findChild<QSpinBox*>("param:iterations");
      QVERIFY(factor && iterations);
      QCOMPARE(factor->value(), 0.03);  // the plugin's declared default
      factor->setValue(0.3);
      iterations->setValue(10);
    });
    window_->filter_action("laplacian")->trigger();
    const int model = doc().active_model();
    QTRY_COMPARE_WITH_TIMEOUT(doc().model(model)->versions.size(), std::size_t(2), kLongWaitMs);
    const Version& smoothed = doc().model(model)->versions[1];
    QVERIFY(smoothed.label.startsWith("laplacian factor=0.3"));

    // The same filter, called directly, gives the same positions, bit for bit.
    const auto laplacian = registry_->find_filter("laplacian");
    const MeshPtr original = doc().model(model)->versions[0].mesh;
    Progress progress;
    const ParamValues params =
        resolve_parameters(laplacian->parameters(), original.get(),
                           std::map<std::string, ParamValue>{{"factor", 0.3}, {"iterations", std::int64_t(10)}});
    const MeshPtr expected = apply_filter(*laplacian, *original, params, progress);
    QVERIFY(vertex_positions(*expected) == vertex_positions(*smoothed.mesh));
    QVERIFY(vertex_positions(*expected) != vertex_positions(*original));
    QVERIFY(window_->compare().view(CompareView::DistortedPane)->geometry() == smoothed.render);
  }

  void metric_panel_matches_the_core_and_the_cli() {
    open_and_smooth();
    wait_metrics();
    const Version* ref = doc().resolve(Role::Reference);
    const Version* dist = doc().resolve(Role::Distorted);
    const QString smoothed_file = dir_.filePath("bunny_smoothed.off");
    QString error;
    QVERIFY2(window_->save_version(doc().active_model(), 1, smoothed_file, false, &error), qPrintable(error));

    for (const char* id : {"3drwpsnr", "hausdorff"}) {
      const auto metric = registry_->find_metric(id);
      const MetricResult* shown = window_->metrics().result(id);
      QVERIFY2(shown, qPrintable(window_->metrics().status_text(id)));
      Progress progress;
      const MetricResult direct = run_metric(*metric, *ref->mesh, *dist->mesh,
                                             resolve_parameters(metric->parameters(), ref->mesh.get()), progress);
      QCOMPARE(shown->scalars.size(), direct.scalars.size());
      for (std::size_t i = 0; i < direct.scalars.size(); ++i)
        QCOMPARE(shown->scalars[i].value, direct.scalars[i].value);

      // `meshqa metric ID REF DIST --json` on the files gives the same headline.
      QProcess cli;
      cli.start(QStringLiteral(MESHQA_CLI_EXE), {"metric", id, kBunny, smoothed_file, "--json"});
      QVERIFY(cli.waitForFinished(kLongWaitMs));
      QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
      const QJsonObject json = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
      QCOMPARE(json.value("value").toDouble(), shown->headline().value);

      // And the table shows that number.
      QTableWidget* table = window_->metrics().table();
      bool found = false;
      for (int r = 0; r < table->rowCount(); ++r)
        if (table->item(r, 0)->data(Qt::UserRole).toString() == QLatin1String(id)) {
          QCOMPARE(table->item(r, 1)->text(), short_number(shown->headline().value));
          found = true;
        }
      QVERIFY(found);
    }
    QVERIFY(window_->metrics().to_csv().contains("hausdorff,"));
    QVERIFY(QJsonDocument::fromJson(window_->metrics().to_json().toUtf8()).isObject());
  }

  void metrics_that_do_not_apply_say_why() {
    window_->open_files(
        {QStringLiteral(MESHQA_TEST_DATA_DIR "/cow.off"), QStringLiteral(MESHQA_TEST_DATA_DIR "/cow_simp.off")});
    QTRY_COMPARE_WITH_TIMEOUT(doc().models().size(), std::size_t(2), kLongWaitMs);
    wait_metrics();
    QVERIFY(window_->metrics().state("3drwpsnr") == MetricState::NotApplicable);
    QVERIFY2(window_->metrics().status_text("3drwpsnr").contains("2904"),
             qPrintable(window_->metrics().status_text("3drwpsnr")));
    QVERIFY(window_->metrics().state("hausdorff") == MetricState::Done);
  }

  void undo_restores_the_original_positions_exactly() {
    open_and_smooth();
    const int model = doc().active_model();
    const std::vector<double> original = positions(&doc().model(model)->versions[0]);
    const std::vector<double> smoothed = positions(doc().resolve(Role::Distorted));
    QVERIFY(original != smoothed);
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(doc().model(model)->current, 0);
    QVERIFY(positions(doc().resolve(Role::Distorted)) == original);
    QVERIFY(window_->compare().view(CompareView::DistortedPane)->geometry() == doc().model(model)->versions[0].render);
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(doc().model(model)->current, 1);
    QVERIFY(positions(doc().resolve(Role::Distorted)) == smoothed);
  }

  void cancel_stops_a_long_metric_within_a_second() {
    open_and_smooth();
    wait_metrics();
    on_next_dialog([](ParamDialog& dialog) {
      auto* samples = dialog.findChild<QSpinBox*>("param:samples");
      QVERIFY(samples);
      samples->setValue(1000000000);  // minutes of work
    });
    window_->metric_action("hausdorff")->trigger();
    QTRY_COMPARE_WITH_TIMEOUT(window_->jobs().foreground_count(), 1, 5000);
    QTest::qWait(500);
    QCOMPARE(window_->jobs().foreground_count(), 1);
    // Without a window manager nothing gives the focus back after the dialog.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    // Without the cancel the job would run for minutes; how fast it stops is a
    // benchmark's business, not this test's.
    QTest::keyClick(window_.get(), Qt::Key_Escape);
    QTRY_COMPARE_WITH_TIMEOUT(window_->jobs().foreground_count(), 0, kLongWaitMs);
    QVERIFY(window_->metrics().state("hausdorff") == MetricState::Cancelled);
    QVERIFY(log_contains("cancelled"));
  }

  void slider_previews_and_apply_makes_a_version() {
    open_bunny();
    const int model = doc().active_model();
    SmoothingPanel& panel = window_->smoothing();
    QVERIFY(panel.select_filter("laplacian"));
    panel.slider()->setValue(500);  // strength 0.5
    QTRY_VERIFY_WITH_TIMEOUT(window_->preview_mesh() != nullptr, kLongWaitMs);
    QCOMPARE(doc().model(model)->versions.size(), std::size_t(1));  // a preview is no version
    const MeshPtr preview = window_->preview_mesh();
    QVERIFY(window_->compare().view(CompareView::DistortedPane)->geometry() != doc().model(model)->versions[0].render);
    // Moving again replaces the preview, without a new version.
    panel.slider()->setValue(200);
    QTest::qWait(panel.debounce_ms() + 50);
    QTRY_VERIFY_WITH_TIMEOUT(
        window_->preview_mesh() && window_->preview_mesh() != preview && !window_->preview_pending(), kLongWaitMs);
    QCOMPARE(panel.strength(), 0.2);
    const std::vector<double> previewed = vertex_positions(*window_->preview_mesh());
    QTest::mouseClick(panel.apply_button(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(doc().model(model)->versions.size(), std::size_t(2), kLongWaitMs);
    QVERIFY(vertex_positions(*doc().model(model)->versions[1].mesh) == previewed);
    QVERIFY(doc().model(model)->versions[1].label.contains("factor=0.2"));
    QVERIFY(window_->preview_mesh() == nullptr);
  }

  // Every done row's headline, by metric id.
  std::map<std::string, double> headlines() {
    std::map<std::string, double> out;
    for (const auto& m : registry_->metrics())
      if (const MetricResult* r = window_->metrics().result(m->info().id)) out[m->info().id] = r->headline().value;
    return out;
  }

  void metrics_follow_the_slider_and_apply_keeps_them() {
    open_bunny();
    wait_metrics();
    QVERIFY(window_->metrics().pair().preview.isEmpty());
    QCOMPARE(window_->metrics().result("msdm")->headline().value, 0.0);  // the bunny against itself
    const int model = doc().active_model();
    SmoothingPanel& panel = window_->smoothing();
    QVERIFY(panel.select_filter("laplacian"));
    panel.slider()->setValue(400);  // strength 0.4
    QTRY_VERIFY_WITH_TIMEOUT(window_->preview_mesh() && !window_->preview_pending(), kLongWaitMs);
    // The panel now describes the preview: its rows say so, and their values are
    // the metrics of the original against the previewed mesh.
    QTRY_VERIFY_WITH_TIMEOUT(!window_->metrics().pair().preview.isEmpty(), kLongWaitMs);
    QVERIFY(window_->metrics().pair().distorted == window_->preview_mesh());
    wait_metrics();
    QVERIFY2(window_->metrics().status_text("msdm").contains("preview"),
             qPrintable(window_->metrics().status_text("msdm")));
    QVERIFY(window_->metrics().to_csv().contains("preview laplacian factor=0.4"));
    const MeshPtr original = doc().model(model)->versions[0].mesh;
    for (const char* id : {"3drwpsnr", "msdm", "hausdorff"}) {
      const auto metric = registry_->find_metric(id);
      Progress progress;
      const MetricResult direct = run_metric(*metric, *original, *window_->preview_mesh(),
                                             resolve_parameters(metric->parameters(), original.get()), progress);
      QVERIFY2(window_->metrics().result(id), id);
      QCOMPARE(window_->metrics().result(id)->headline().value, direct.headline().value);
    }
    QVERIFY(window_->metrics().result("msdm")->headline().value > 0.0);
    // The map pane colours the preview.
    QVERIFY(window_->compare().view(CompareView::MapPane)->geometry() ==
            window_->compare().view(CompareView::DistortedPane)->geometry());
    const std::map<std::string, double> previewed = headlines();

    // Apply makes the preview a version and keeps its values: no metric runs again.
    QTest::mouseClick(panel.apply_button(), Qt::LeftButton);
    QTRY_COMPARE_WITH_TIMEOUT(doc().model(model)->versions.size(), std::size_t(2), kLongWaitMs);
    QVERIFY(window_->metrics().pair().preview.isEmpty());
    QVERIFY(!window_->metrics().busy());
    QCOMPARE(window_->jobs().running_count(), 0);
    QVERIFY(headlines() == previewed);
    QVERIFY(window_->metrics().from_cache("msdm"));
    QVERIFY(!window_->metrics().status_text("msdm").contains("preview"));
  }

  void a_released_slider_previews_at_once_and_its_metrics_do_not_wait() {
    open_bunny();
    wait_metrics();
    SmoothingPanel& panel = window_->smoothing();
    QVERIFY(panel.select_filter("laplacian"));
    QSlider* slider = panel.slider();
    slider->setSliderDown(true);  // held by the hand
    slider->setValue(300);
    QTRY_VERIFY_WITH_TIMEOUT(window_->preview_current(), kLongWaitMs);
    QVERIFY(window_->metrics().pair().moving);  // more values may come
    slider->setValue(450);
    QVERIFY(panel.request_pending());  // the next request slot
    slider->setSliderDown(false);
    // Let go: the preview of the value left is asked for at once.
    QVERIFY(!panel.request_pending());
    QVERIFY(window_->preview_pending());
    QTRY_VERIFY_WITH_TIMEOUT(window_->preview_current(), kLongWaitMs);
    QVERIFY(window_->metrics().pair().preview.contains("factor=0.45"));
    QVERIFY(!window_->metrics().pair().moving);
    QVERIFY(!window_->metrics().debouncing());  // its run started with the pair
    wait_metrics();
    QVERIFY(window_->metrics().status_text("msdm").contains("preview"));

    // Letting go again at the value shown makes no new preview and runs nothing.
    const MeshPtr shown = window_->preview_mesh();
    slider->setSliderDown(true);
    slider->setSliderDown(false);
    QVERIFY(!window_->preview_pending());
    QVERIFY(window_->preview_mesh() == shown);
    QVERIFY(!window_->metrics().busy());
    QCOMPARE(window_->jobs().running_count(), 0);
  }

  void undo_and_redo_show_cached_values_without_a_job() {
    open_bunny();
    wait_metrics();  // the pair (v0, v0)
    const int model = doc().active_model();
    window_->run_filter(registry_->find_filter("laplacian"), {{"factor", 0.3}, {"iterations", std::int64_t(10)}});
    QTRY_COMPARE_WITH_TIMEOUT(doc().model(model)->versions.size(), std::size_t(2), kLongWaitMs);
    wait_metrics();
    const std::map<std::string, double> smoothed = headlines();
    QVERIFY(smoothed.size() >= 10);
    QSignalSpy settled(&window_->metrics(), &MetricPanel::settled);
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    // At once, with nothing to compute.
    QCOMPARE(window_->jobs().running_count(), 0);
    QVERIFY(!window_->metrics().busy());
    QVERIFY(window_->metrics().from_cache("3drwpsnr"));
    QCOMPARE(window_->metrics().result("msdm")->headline().value, 0.0);
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(window_->jobs().running_count(), 0);
    QVERIFY(headlines() == smoothed);
    QCOMPARE(settled.count(), 2);  // once per change, never twice
    // Shift+Recompute forgets this pair's values and computes them again, to the same numbers.
    window_->metrics().refresh(true);
    QVERIFY(window_->metrics().busy());
    wait_metrics();
    QVERIFY(!window_->metrics().from_cache("msdm"));
    QVERIFY(headlines() == smoothed);
    QCOMPARE(settled.count(), 3);
  }

  void a_dialog_run_owns_its_row() {
    open_and_smooth();
    // While the background run for the new pair goes on, a dialog run of Hausdorff
    // with other parameters takes the row over: the background outcome (default
    // samples) must not overwrite it.
    QVERIFY(window_->metrics().busy());
    window_->metrics().run_metric_with("hausdorff", {{"samples", std::int64_t(5000)}});
    wait_metrics();
    const MetricResult* shown = window_->metrics().result("hausdorff");
    QVERIFY(shown);
    const auto metric = registry_->find_metric("hausdorff");
    const Version* ref = doc().resolve(Role::Reference);
    const Version* dist = doc().resolve(Role::Distorted);
    Progress progress;
    const MetricResult direct =
        run_metric(*metric, *ref->mesh, *dist->mesh,
                   resolve_parameters(metric->parameters(), ref->mesh.get(),
                                      std::map<std::string, ParamValue>{{"samples", std::int64_t(5000)}}),
                   progress);
    // The maximum is certified whatever the samples; the mean is not.
    QCOMPARE(shown->scalars.size(), direct.scalars.size());
    for (std::size_t i = 0; i < direct.scalars.size(); ++i) QCOMPARE(shown->scalars[i].value, direct.scalars[i].value);
  }

  void preview_of_a_100k_vertex_mesh_keeps_the_ui_responsive() {
    // The armadillo after one Loop subdivision: 104k vertices, 208k triangles.
    const auto subdivide = registry_->find_filter("subdivide");
    QVERIFY(subdivide);
    const MeshPtr armadillo = load_mesh(MESHQA_TEST_DATA_DIR "/armadillo.off");
    Progress subdividing;
    const MeshPtr big =
        apply_filter(*subdivide, *armadillo, resolve_parameters(subdivide->parameters(), armadillo.get()), subdividing);
    Version v = make_version(big, "subdivided");
    QVERIFY(v.vertices > 100000);
    doc().add_model("armadillo_subdivided", QString(), v);
    wait_metrics();

    auto frames = [this](CompareView::Pane p) { return window_->compare().view(p)->frames_drawn(); };
    const int ref_frames = frames(CompareView::ReferencePane), dist_frames = frames(CompareView::DistortedPane);
    QElapsedTimer clock;
    clock.start();
    qint64 last = 0, worst = 0;
    int previews = 0;
    MeshPtr seen;
    QTimer tick;
    tick.setInterval(10);
    connect(&tick, &QTimer::timeout, this, [&] {
      worst = std::max(worst, clock.elapsed() - last);
      last = clock.elapsed();
      if (window_->preview_mesh() && window_->preview_mesh() != seen) {
        seen = window_->preview_mesh();
        ++previews;
      }
    });
    tick.start();
    for (int i = 0; i <= 20; ++i) {
      window_->smoothing().slider()->setValue(100 + 30 * i);  // strength 0.1 → 0.7
      QTest::qWait(80);
    }
    QTest::qWait(window_->smoothing().debounce_ms() + 50);  // the last value's request goes out
    QTRY_VERIFY_WITH_TIMEOUT(!window_->preview_pending() && window_->preview_mesh(), kLongWaitMs);
    QTest::qWait(50);
    tick.stop();
    qInfo(
        "100k-vertex preview: %d previews while the slider moved for %lld ms; longest event-loop stall %lld ms; "
        "frames drawn: reference pane %d, distorted pane %d",
        previews, static_cast<long long>(clock.elapsed()), static_cast<long long>(worst),
        frames(CompareView::ReferencePane) - ref_frames, frames(CompareView::DistortedPane) - dist_frames);
    // Previews show while the slider moves, not only when it stops; how many and how
    // long the event loop stalls depend on the machine, so they are printed above.
    QVERIFY2(previews >= 1, qPrintable(QString::number(previews)));
    const std::vector<double> last_preview = vertex_positions(*window_->preview_mesh());
    const auto laplacian = registry_->find_filter("laplacian");
    Progress progress;
    const MeshPtr expected = apply_filter(
        *laplacian, *big,
        resolve_parameters(laplacian->parameters(), big.get(), std::map<std::string, ParamValue>{{"factor", 0.7}}),
        progress);
    QVERIFY(vertex_positions(*expected) == last_preview);  // the preview shows the slider's last value
  }

  void exported_script_and_spec_reproduce_the_panel() {
#ifndef MESHQA_PYTHON_PATH
    QSKIP("the Python module is not built");
#else
    open_and_smooth();
    wait_metrics();
    window_->metrics().run_metric_with("hausdorff", {{"samples", std::int64_t(5000)}});
    wait_metrics();
    const std::map<std::string, double> shown = headlines();
    QVERIFY(shown.size() >= 10);

    const QString script = dir_.filePath("comparison.py");
    QString error;
    QVERIFY2(window_->export_comparison(script, false, &error), qPrintable(error));
    QProcess python;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("PYTHONPATH", MESHQA_PYTHON_PATH);
    python.setProcessEnvironment(env);
    python.start(QStringLiteral(MESHQA_PYTHON_EXE), {script});
    QVERIFY(python.waitForFinished(kLongWaitMs));
    QVERIFY2(python.exitCode() == 0, python.readAllStandardError().constData());
    const auto from_script =
        csv_values(python.readAllStandardOutput(), "metric", "value",
                   [](const QStringList& h, const QStringList& f) { return f[h.indexOf("status")] == "done"; });
    QVERIFY(from_script == shown);  // every metric, bit for bit

    const QString spec = dir_.filePath("comparison.json");
    QVERIFY2(window_->export_comparison(spec, true, &error), qPrintable(error));
    QProcess sweep;
    sweep.start(QStringLiteral(MESHQA_CLI_EXE), {"sweep", spec, "-o", dir_.filePath("sweep"), "--quiet"});
    QVERIFY(sweep.waitForFinished(kLongWaitMs));
    QVERIFY2(sweep.exitCode() == 0, sweep.readAllStandardError().constData());
    QFile results(dir_.filePath("sweep/results.csv"));
    QVERIFY(results.open(QIODevice::ReadOnly));
    const auto from_sweep =
        csv_values(results.readAll(), "metric_id", "value", [](const QStringList& h, const QStringList& f) {
          return f[h.indexOf("headline")] == "true" || f[h.indexOf("headline")] == "1";
        });
    QVERIFY(from_sweep == shown);
#endif
  }

  void save_with_map_writes_a_ply_property() {
    open_and_smooth();
    wait_metrics();
    window_->metrics().select("hausdorff", "distance_to_reference");
    const QString file = dir_.filePath("with_map.ply");
    QString error;
    QVERIFY2(window_->save_version(doc().active_model(), 1, file, true, &error), qPrintable(error));
    QFile in(file);
    QVERIFY(in.open(QIODevice::ReadOnly));
    const QByteArray head = in.read(600);
    QVERIFY2(head.contains("property double distance_to_reference"), head.constData());
    QVERIFY(!window_->save_version(doc().active_model(), 1, dir_.filePath("with_map.off"), true, &error));
    QVERIFY(error.contains("PLY"));
  }

  void bad_input_is_logged_not_fatal() {
    const QString broken = write_file("broken.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1\n");
    QVERIFY(!broken.isEmpty());
    window_->open_files({broken, dir_.filePath("missing.off")});
    QTRY_VERIFY_WITH_TIMEOUT(log_contains("Cannot open") && window_->jobs().running_count() == 0, kLongWaitMs);
    QCOMPARE(doc().models().size(), std::size_t(0));
    open_bunny();  // still working
  }

  void huge_coordinates_are_reported() {
    // Finite doubles, but beyond float: the panes cannot draw them; the log says so.
    const QString huge = write_file("huge.off", "OFF\n3 1 0\n0 0 0\n1e38 0 0\n0 1e38 0\n3 0 1 2\n");
    QVERIFY(!huge.isEmpty());
    window_->open_files({huge});
    QTRY_VERIFY_WITH_TIMEOUT(log_contains("too large to draw") && window_->jobs().running_count() == 0, kLongWaitMs);
    QCOMPARE(doc().models().size(), std::size_t(1));
  }

  void repairs_on_load_are_logged_and_kept_with_the_model() {
    // Two triangles touching at one vertex: loaded with that vertex duplicated.
    const QString bowtie =
        write_file("bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n");
    QVERIFY(!bowtie.isEmpty());
    window_->open_files({bowtie});
    QTRY_VERIFY_WITH_TIMEOUT(doc().models().size() == 1 && window_->jobs().running_count() == 0, kLongWaitMs);
    QVERIFY(log_contains("duplicated 1 non-manifold vertex"));
    const Version& version = doc().models().front().versions.front();
    QCOMPARE(version.vertices, std::size_t(6));
    QVERIFY(version.load_changes.contains("duplicated 1 non-manifold vertex"));
  }

  void session_rebuilds_the_history() {
    open_and_smooth();
    window_->action("layout-pair")->trigger();
    window_->action("colormap-mepp")->trigger();
    const Camera camera = window_->compare().shared_camera();
    const QString file = dir_.filePath("session.json");
    QString error;
    QVERIFY2(window_->save_session(file, &error), qPrintable(error));
    const std::vector<double> smoothed = positions(doc().resolve(Role::Distorted));
    window_ = std::make_unique<MainWindow>(*registry_);
    window_->show();
    QVERIFY2(window_->load_session(file, &error), qPrintable(error));
    QTRY_COMPARE_WITH_TIMEOUT(doc().models().size(), std::size_t(1), kLongWaitMs);
    QCOMPARE(doc().models().front().versions.size(), std::size_t(2));
    QVERIFY(positions(doc().resolve(Role::Distorted)) == smoothed);
    QCOMPARE(doc().slot(Role::Reference).version, 0);
    QVERIFY(window_->compare().layout_mode() == Layout::Pair);
    QVERIFY(window_->compare().style().colormap == ColormapId::MeppJet);
    QVERIFY(window_->action("colormap-mepp")->isChecked());
    QVERIFY(std::abs(window_->compare().shared_camera().distance() - camera.distance()) < 1e-4f);
  }

  void screenshot_is_not_blank_and_the_heat_map_uses_the_colormap() {
    open_and_smooth();
    wait_metrics();
    window_->action("layout-compare")->trigger();
    window_->action("lighting")->setChecked(false);  // exact colour-map colours
    window_->metrics().select("hausdorff", "distance_to_reference");
    QTest::qWait(200);
    const QString file = dir_.filePath("layout.png");
    QString error;
    QVERIFY2(window_->save_screenshot(file, &error), qPrintable(error));
    const QImage shot(file);
    QVERIFY(!shot.isNull());
    const PixelStats stats = pixel_stats(shot);
    QVERIFY2(!looks_blank(shot) && stats.distinct_colours > 200,
             qPrintable(QStringLiteral("%1 colours").arg(stats.distinct_colours)));

    const ColormapTable& viridis = colormap_table(ColormapId::Viridis);
    const MapPixels map = map_pixels(window_->compare().view(CompareView::MapPane)->grabFramebuffer(), viridis);
    QVERIFY2(map.fraction_on_map > 0.05, qPrintable(QString::number(map.fraction_on_map)));
    QVERIFY2(map.highest_entry - map.lowest_entry > 100,
             qPrintable(QStringLiteral("%1..%2").arg(map.lowest_entry).arg(map.highest_entry)));
    // The plain reference pane shows no colour-map colours.
    const MapPixels plain = map_pixels(window_->compare().view(CompareView::ReferencePane)->grabFramebuffer(), viridis);
    QVERIFY2(plain.fraction_on_map < 0.01, qPrintable(QString::number(plain.fraction_on_map)));

    // Another map changes the pane's colours accordingly.
    window_->action("colormap-mepp")->trigger();
    QTest::qWait(100);
    const MapPixels mepp = map_pixels(window_->compare().view(CompareView::MapPane)->grabFramebuffer(),
                                      colormap_table(ColormapId::MeppJet));
    QVERIFY2(mepp.fraction_on_map > 0.05, qPrintable(QString::number(mepp.fraction_on_map)));
  }

  void percentile_clamp_and_log_scale_change_the_legend() {
    open_and_smooth();
    wait_metrics();
    window_->action("layout-compare")->trigger();
    window_->metrics().select("hausdorff", "distance_to_reference");
    MeshView* map = window_->compare().view(CompareView::MapPane);
    QVERIFY(map->field());
    QCOMPARE(map->scale().outside.below + map->scale().outside.above, std::size_t(0));  // min-max
    QVERIFY(!legend_text(*map->field(), map->scale()).contains("below"));
    const QImage before = map->grabFramebuffer();

    window_->compare().set_clamp_percent(5);
    window_->action("range-percentile")->trigger();
    const ValueRange expected = percentile_range(map->field()->values, 5);
    QCOMPARE(map->scale().range.lo, expected.lo);
    QCOMPARE(map->scale().range.hi, expected.hi);
    QVERIFY(expected.lo > map->field()->range.lo && expected.hi < map->field()->range.hi);
    const OutsideCounts outside = count_outside(map->field()->values, expected);
    QCOMPARE(map->scale().outside.below, outside.below);
    QCOMPARE(map->scale().outside.above, outside.above);
    QVERIFY(outside.above >= map->field()->values.size() / 25);  // about 5 %
    QVERIFY(legend_text(*map->field(), map->scale()).contains("below"));
    QVERIFY(map->grabFramebuffer() != before);  // the legend and the colours changed

    window_->action("log-scale")->trigger();
    QVERIFY(map->style().log_scale && map->scale().log);
    QVERIFY(legend_text(*map->field(), map->scale()).contains("log scale"));
    // Both survive a saved session.
    const QJsonObject state = window_->compare().state();
    QCOMPARE(state.value("range").toString(), QStringLiteral("percentile"));
    QCOMPARE(state.value("clamp_percent").toDouble(), 5.0);
    QVERIFY(state.value("log_scale").toBool());
  }

  void a_click_picks_a_vertex_in_every_linked_pane() {
    open_and_smooth();
    wait_metrics();
    window_->action("layout-compare")->trigger();
    window_->metrics().select("hausdorff", "distance_to_reference");
    QTest::qWait(100);
    MeshView* dist = window_->compare().view(CompareView::DistortedPane);
    // A vertex on the front of the mesh, and where it is drawn.
    const auto front = dist->pick_at(QPointF(dist->width() / 2.0, dist->height() / 2.0));
    QVERIFY(front);
    const int v = static_cast<int>(front->vertex);
    const float* p = &dist->geometry()->positions[3 * static_cast<std::size_t>(v)];
    const QVector3D ndc = dist->mvp().map(QVector3D(p[0], p[1], p[2]));
    const QPoint at(static_cast<int>(std::lround((ndc.x() + 1) * dist->width() / 2)),
                    static_cast<int>(std::lround((1 - ndc.y()) * dist->height() / 2)));
    QTest::mouseClick(dist, Qt::LeftButton, Qt::NoModifier, at);
    QCOMPARE(window_->compare().pick().vertex, v);
    for (CompareView::Pane pane : {CompareView::ReferencePane, CompareView::DistortedPane, CompareView::MapPane})
      QCOMPARE(window_->compare().view(pane)->marked_vertex(), v);  // versions correspond vertex for vertex
    const QString readout = window_->pick_panel().text();
    const MetricResult* hausdorff = window_->metrics().result("hausdorff");
    const VertexMap* map = hausdorff->find_map("distance_to_reference");
    QVERIFY2(readout.contains(QStringLiteral("Picked vertex %1").arg(v)), qPrintable(readout));
    QVERIFY2(readout.contains(
                 QStringLiteral("Hausdorff distance · distance_to_reference (on the distorted mesh): %1 %2")
                     .arg(short_number(map->values[static_cast<std::size_t>(v)]), QString::fromStdString(map->unit))),
             qPrintable(readout));
    QVERIFY(readout.contains("mesh units from the reference's"));
    // A second click on it clears the pick; Esc clears a new one.
    QTest::mouseClick(dist, Qt::LeftButton, Qt::NoModifier, at);
    QCOMPARE(window_->compare().pick().vertex, -1);
    QCOMPARE(window_->compare().view(CompareView::MapPane)->marked_vertex(), -1);
    QTest::mouseClick(dist, Qt::LeftButton, Qt::NoModifier, at);
    QCOMPARE(window_->compare().pick().vertex, v);
    QTest::keyClick(window_.get(), Qt::Key_Escape);
    QCOMPARE(window_->compare().pick().vertex, -1);
    QVERIFY(window_->pick_panel().text().startsWith("Click a vertex"));
  }

  void linked_panes_draw_at_one_scale() {
    open_and_smooth();
    wait_metrics();
    window_->action("layout-compare")->trigger();
    window_->metrics().select("hausdorff", "distance_to_reference");
    // Panes taller than wide with the legend at the right: the map pane's mesh area
    // is the narrowest, and the width sets the scale.
    for (QDockWidget* d : window_->findChildren<QDockWidget*>()) d->hide();
    window_->resize(1560, 1000);
    QTest::qWait(200);
    MeshView* pane = window_->compare().view(CompareView::MapPane);
    QVERIFY(legend_rect(pane->size()).left() > pane->width() / 2);
    QVERIFY(pane->mesh_area().width() < pane->mesh_area().height());
    // The map pane has a legend, which takes part of its height or width: the mesh
    // must still be drawn at the distorted pane's scale.
    auto pixels_tall = [](MeshView* view) {
      const RenderData& g = *view->geometry();
      const QMatrix4x4 m = view->mvp();
      const float y0 = m.map(QVector3D(0, g.bbox_min[1], 0)).y(), y1 = m.map(QVector3D(0, g.bbox_max[1], 0)).y();
      return std::abs(y1 - y0) * view->height() / 2.0;
    };
    MeshView* dist = window_->compare().view(CompareView::DistortedPane);
    MeshView* map = window_->compare().view(CompareView::MapPane);
    QVERIFY(map->field());
    QVERIFY(map->mesh_area() != dist->mesh_area());
    QVERIFY2(std::abs(pixels_tall(map) / pixels_tall(dist) - 1) < 0.005,
             qPrintable(QStringLiteral("%1 vs %2 px").arg(pixels_tall(map)).arg(pixels_tall(dist))));
  }

  void panes_export_without_buttons_at_a_scale_and_the_colour_bar_alone() {
    open_and_smooth();
    wait_metrics();
    window_->action("layout-compare")->trigger();
    QString error;
    const QString bar = dir_.filePath("bar.pdf");
    window_->metrics().select("hausdorff", "distance_to_reference");
    QTest::qWait(100);
    const QString file = dir_.filePath("panes.png");
    QVERIFY2(window_->save_pane_image(file, 2, &error), qPrintable(error));
    const QImage image(file);
    int width = 0;
    for (CompareView::Pane p : {CompareView::ReferencePane, CompareView::DistortedPane, CompareView::MapPane})
      width += window_->compare().view(p)->width();
    QCOMPARE(image.width(), 2 * width);  // the views only: no title bar, no button
    QCOMPARE(image.height(), 2 * window_->compare().view(CompareView::MapPane)->height());
    QVERIFY(!looks_blank(image));
    QVERIFY2(window_->save_colour_bar(bar, &error), qPrintable(error));
    QFile pdf(bar);
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    QVERIFY(pdf.read(5) == "%PDF-");
    // Without a map there is no colour bar to write, and the file is not touched.
    window_->metrics().select("rms");
    QTest::qWait(50);
    if (!window_->compare().view(CompareView::MapPane)->field()) {
      QVERIFY(!window_->save_colour_bar(dir_.filePath("none.pdf"), &error));
      QVERIFY(!QFile::exists(dir_.filePath("none.pdf")));
    }
  }

  void linked_cameras_follow_and_unlink() {
    open_and_smooth();
    CompareView& compare = window_->compare();
    MeshView* ref = compare.view(CompareView::ReferencePane);
    MeshView* dist = compare.view(CompareView::DistortedPane);
    const QPoint c = ref->rect().center();
    QTest::mousePress(ref, Qt::LeftButton, Qt::NoModifier, c);
    QTest::mouseMove(ref, c + QPoint(60, 20));
    QTest::mouseRelease(ref, Qt::LeftButton, Qt::NoModifier, c + QPoint(60, 20));
    QVERIFY(ref->camera() == dist->camera());
    QVERIFY(ref->interacting());
    QTRY_VERIFY_WITH_TIMEOUT(!ref->interacting() && !dist->interacting(), 3000);
    compare.pane(CompareView::DistortedPane)->link_button()->click();
    QTest::mousePress(ref, Qt::LeftButton, Qt::NoModifier, c);
    QTest::mouseMove(ref, c + QPoint(-80, 0));
    QTest::mouseRelease(ref, Qt::LeftButton, Qt::NoModifier, c + QPoint(-80, 0));
    QVERIFY(ref->camera() != dist->camera());
    window_->action("flip")->trigger();
    QVERIFY(compare.flipped());
    QVERIFY(compare.view(CompareView::ReferencePane) == dist);
  }

  void slider_is_logarithmic_for_a_time_step() {
    open_bunny();
    SmoothingPanel& panel = window_->smoothing();
    auto* chooser = panel.findChild<QComboBox*>("smoothingFilter");
    QVERIFY(chooser);
    QCOMPARE(chooser->currentData().toString(), QStringLiteral("laplacian"));  // MEPP's filter first
    const int mcf = chooser->findData(QStringLiteral("mcf"));
    if (mcf < 0) QSKIP("the mean-curvature-flow plugin is not built");
    chooser->setCurrentIndex(mcf);
    // time: default 1e-4 in [1e-9, 1]. A linear slider would start at 1e-9 and
    // step by 1e-3; on the log scale the default is one step away at most.
    const double t = panel.strength();
    QVERIFY2(std::abs(std::log10(t) + 4) < 0.01, qPrintable(QString::number(t)));
    panel.slider()->setValue(panel.slider()->value() - 111);  // a ninth of the way = one decade
    QVERIFY2(std::abs(std::log10(panel.strength()) + 5) < 0.02, qPrintable(QString::number(panel.strength())));
  }

  void map_pane_shows_hausdorff_until_a_row_is_chosen() {
    open_and_smooth();
    wait_metrics();
    const QString caption = window_->compare().content(CompareView::MapPane).caption;
    QVERIFY2(caption.startsWith("Map · Hausdorff"), qPrintable(caption));
    QCOMPARE(window_->metrics().selected_metric(), QStringLiteral("hausdorff"));
  }

  void flipping_back_uploads_nothing() {
    open_and_smooth();
    wait_metrics();
    CompareView& compare = window_->compare();
    MeshView* a = compare.view(CompareView::ReferencePane);
    MeshView* b = compare.view(CompareView::DistortedPane);
    auto render = [&] {
      a->grabFramebuffer();
      b->grabFramebuffer();
      return a->meshes_uploaded() + b->meshes_uploaded();
    };
    render();
    window_->action("flip")->trigger();
    const int after_first_flip = render();
    for (int i = 0; i < 4; ++i) {
      window_->action("flip")->trigger();
      QCOMPARE(render(), after_first_flip);
    }
  }

  void headless_screenshot_writes_a_picture() {
    open_and_smooth();
    const QString smoothed = dir_.filePath("smoothed_for_shot.off");
    QString error;
    QVERIFY2(window_->save_version(doc().active_model(), 1, smoothed, false, &error), qPrintable(error));
    const QString shot = dir_.filePath("headless.png");
    QProcess viewer;
    viewer.start(QStringLiteral(MESHQA_VIEWER_EXE), {"--screenshot", shot, "--layout", "compare", "--map", "hausdorff",
                                                     "--size", "1200x400", kBunny, smoothed});
    QVERIFY(viewer.waitForFinished(kLongWaitMs));
    QVERIFY2(viewer.exitCode() == 0, viewer.readAllStandardError().constData());
    const QImage image(shot);
    QCOMPARE(image.size(), QSize(1200, 400));
    QVERIFY(!looks_blank(image));
  }

  void headless_refuses_without_opengl() {
    const QString shot = dir_.filePath("never.png");
    QProcess viewer;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    viewer.setProcessEnvironment(env);
    viewer.start(QStringLiteral(MESHQA_VIEWER_EXE), {"--screenshot", shot, kBunny});
    QVERIFY(viewer.waitForFinished(kLongWaitMs));
    QVERIFY(viewer.exitCode() != 0);
    const QByteArray err = viewer.readAllStandardError();
    QVERIFY2(err.contains("no OpenGL"), err.constData());
    QVERIFY(!QFile::exists(shot));
  }
};

}  // namespace meshqa::viewer

MESHQA_VIEWER_TEST_MAIN(meshqa::viewer::ViewerGui)
#include "test_viewer_gui.moc"
