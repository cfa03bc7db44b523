// SPDX-License-Identifier: GPL-3.0-or-later
// Pictures of a pane larger than the screen: the frame is drawn again into an
// offscreen framebuffer of `scale` times the pane's pixels (multisampled), with
// the overlay painted at the same scale, so text and lines stay sharp.
#include <QOpenGLFramebufferObject>
#include <QOpenGLPaintDevice>
#include <cmath>

#include "render/mesh_view.h"

namespace meshqa::viewer {

QImage MeshView::render_image(qreal scale) {
  if (!gl_ready() || !context() || !(scale > 0)) return {};
  const QSize pixels(static_cast<int>(std::lround(width() * scale)), static_cast<int>(std::lround(height() * scale)));
  makeCurrent();
  QOpenGLFramebufferObjectFormat format;
  format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  format.setSamples(4);
  QImage image;
  {
    QOpenGLFramebufferObject fbo(pixels, format);
    if (fbo.isValid() && fbo.bind()) {
      // Full resolution, whatever the camera was doing.
      const bool was_interacting = interacting_;
      interacting_ = false;
      QOpenGLPaintDevice device(pixels);
      device.setDevicePixelRatio(scale);
      render_frame(&device, pixels);
      interacting_ = was_interacting;
      fbo.release();
      image = fbo.toImage();
    }
  }
  doneCurrent();
  return image;
}

}  // namespace meshqa::viewer
