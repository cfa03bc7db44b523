// SPDX-License-Identifier: GPL-3.0-or-later
// meshqa-viewer: opens meshes side by side with their metrics, or renders a
// screenshot / measures frame rates and exits.
#include <sys/stat.h>
#include <unistd.h>

#include <QApplication>
#include <QDir>
#include <QSurfaceFormat>
#include <cerrno>
#include <cstdio>

#include "app/app_options.h"
#include "app/headless.h"
#include "app/main_window.h"
#include "document/user_maps.h"
#include "meshqa/registry.h"
#include "panels/metric_panel.h"

namespace {

using namespace meshqa::viewer;

// The window, with what the command line asked to open and show.
int run_window(const meshqa::PluginRegistry& registry, const AppOptions& options) {
  MainWindow window(registry);
  apply_view_options(window, options);
  if (!options.title.isEmpty()) window.setWindowTitle(options.title);
  window.show();
  QString error;
  if (!options.session.isEmpty() && !window.load_session(options.session, &error)) window.log(error, true);
  if (options.turn_degrees != 0)
    QObject::connect(
        &window, &MainWindow::filesOpened, &window,
        [&window, turn = options.turn_degrees] { turn_camera(window, turn); }, Qt::SingleShotConnection);
  window.open_files(options.files);
  if (!options.map.isEmpty())
    QObject::connect(
        &window.metrics(), &MetricPanel::settled, &window,
        [&window, spec = options.map] {
          if (QString error; !select_map(window, spec, &error)) window.log(error, true);
        },
        Qt::SingleShotConnection);
  return QApplication::exec();
}

// Qt warns on every start when XDG_RUNTIME_DIR is unset (containers, CI, ssh
// sessions without a login manager); a private folder of our own silences it.
void ensure_runtime_dir() {
  if (!qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) return;
  const QByteArray dir = QDir::tempPath().toLocal8Bit() + "/meshqa-runtime-" + QByteArray::number(::getuid());
  if (::mkdir(dir.constData(), 0700) != 0 && errno != EEXIST) return;
  struct stat info {};
  if (::lstat(dir.constData(), &info) != 0 || !S_ISDIR(info.st_mode) || info.st_uid != ::getuid() ||
      (info.st_mode & 077) != 0)
    return;  // not ours, or open to others: leave the warning rather than use it
  qputenv("XDG_RUNTIME_DIR", dir);
}

}  // namespace

int main(int argc, char** argv) {
  ensure_runtime_dir();
  // Without any display Qt's default platform (xcb) aborts the process before
  // main() can say anything useful; the offscreen platform starts, prints --help,
  // and lets the OpenGL check below refuse with a clear message.
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
      qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  // The surface format must be the default before the application exists, or the
  // first context is made with another one.
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(format);
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  // Read before QApplication exists: it takes some options for itself (--session
  // is X session management's) out of the argument list.
  QStringList arguments;
  for (int i = 1; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("meshqa-viewer"));
  QApplication::setOrganizationName(QStringLiteral("meshqa"));

  QString error;
  bool help = false;
  const auto options = parse_options(arguments, &error, &help);
  if (help) {
    std::printf("%s", usage_text().toLocal8Bit().constData());
    return 0;
  }
  if (!options) {
    say(error);
    return 2;
  }
  // One OpenGL check for every mode; each says what it could not do.
  QString renderer;
  if (const QString problem = MeshView::gl_problem(&renderer); !problem.isEmpty()) {
    if (!options->screenshot.isEmpty())
      say(QStringLiteral("cannot render %1: %2").arg(options->screenshot, problem));
    else if (!options->benchmark_mesh.isEmpty())
      say(QStringLiteral("cannot measure frame rates: %1").arg(problem));
    else
      say(problem);
    return 2;
  }
  MeshView::set_samples(choose_samples(*options, renderer));
  meshqa::PluginRegistry registry;
  registry.load_default_locations(QCoreApplication::applicationDirPath().toStdString());
  if (!options->maps_file.isEmpty()) {
    try {
      registry.add(user_maps_metric(options->maps_file), options->maps_file.toStdString());
    } catch (const std::exception& e) {
      say(QString::fromUtf8(e.what()));
      return 2;
    }
  }
  if (!options->screenshot.isEmpty()) return run_screenshot(registry, *options);
  if (!options->benchmark_mesh.isEmpty()) return run_benchmark(registry, *options, renderer);
  if (!options->live_mesh.isEmpty()) return run_live_benchmark(registry, *options);
  return run_window(registry, *options);
}
