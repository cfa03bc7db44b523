// SPDX-License-Identifier: GPL-3.0-or-later
// Whether this machine can draw the panes: the OpenGL 3.3 core check every mode
// runs before it opens a window, and which renderers are software rasterisers.
#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include "render/mesh_view.h"

namespace meshqa::viewer {

bool MeshView::is_software_renderer(const QString& renderer) {
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "Software Rasterizer"})
    if (renderer.contains(QLatin1String(name), Qt::CaseInsensitive)) return true;
  return false;
}

QString MeshView::gl_problem(QString* renderer) {
  const QString platform = QGuiApplication::platformName();
  if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal"))
    return QStringLiteral(
               "the Qt platform '%1' has no OpenGL; run under an X display, e.g. "
               "xvfb-run -a -s \"-screen 0 1280x1024x24\" meshqa-viewer ...")
        .arg(platform);
  QOpenGLContext context;
  context.setFormat(QSurfaceFormat::defaultFormat());
  if (!context.create()) return QStringLiteral("no OpenGL context can be created on platform '%1'").arg(platform);
  QOffscreenSurface surface;
  surface.setFormat(context.format());
  surface.create();
  if (!surface.isValid() || !context.makeCurrent(&surface))
    return QStringLiteral("the OpenGL context cannot be made current on platform '%1'").arg(platform);
  const QSurfaceFormat f = context.format();
  if (renderer) {
    const auto* name = context.functions()->glGetString(GL_RENDERER);
    *renderer = name ? QString::fromLatin1(reinterpret_cast<const char*>(name)) : QString();
  }
  context.doneCurrent();
  const bool core_33 = f.majorVersion() > 3 || (f.majorVersion() == 3 && f.minorVersion() >= 3);
  if (!core_33 || f.profile() != QSurfaceFormat::CoreProfile)
    return QStringLiteral("OpenGL 3.3 core profile is needed, the system offers %1.%2")
        .arg(f.majorVersion())
        .arg(f.minorVersion());
  return QString();
}

}  // namespace meshqa::viewer
