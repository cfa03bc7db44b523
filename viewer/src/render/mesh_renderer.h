// SPDX-License-Identifier: GPL-3.0-or-later
// The line between a pane and the graphics API. MeshView decides what a frame
// shows (which level of detail, which values in which colours, from where); a
// MeshRenderer puts it on the bound framebuffer. The OpenGL 3.3 core renderer is
// in gl_mesh_renderer.cpp; tests put a recording renderer in its place to check
// a pane's decisions without reading pixels back.
#pragma once

#include <QColor>
#include <QMatrix4x4>
#include <QSize>
#include <QString>
#include <functional>
#include <memory>

#include "render/legend.h"
#include "render/render_data.h"

namespace meshqa::viewer {

enum class Shading { Flat, Smooth, Wireframe };
constexpr Shading kShadings[] = {Shading::Flat, Shading::Smooth, Shading::Wireframe};

struct ViewStyle {
  Shading shading = Shading::Smooth;
  bool lighting = true;
  ColormapId colormap = ColormapId::Viridis;
  bool reversed = false;
  bool log_scale = false;  // colours by log10 of the value
};

// Everything one frame needs besides the geometry and the values.
struct Frame {
  QSize pixels;  // of the framebuffer
  QMatrix4x4 mvp;
  QMatrix4x4 modelview;
  ViewStyle style;
  ShownScale scale;  // the range the colour map spans, and whether it is log10
  QColor material;   // where no value is drawn
  int level = 0;     // 0: the full mesh; k: its k-th proxy (RenderData::proxy chain)
};

class MeshRenderer {
 public:
  virtual ~MeshRenderer() = default;
  // Called with the pane's context current, before anything else; returns why
  // the renderer cannot draw, or an empty string.
  virtual QString initialise() = 0;
  // The mesh (with its proxy levels) frames draw from now on; null: none.
  virtual void set_geometry(const std::shared_ptr<const RenderData>& data) = 0;
  // One value per vertex of the full mesh, or null: the material colour.
  virtual void set_values(const std::shared_ptr<const ScalarField>& field) = 0;
  // Clears the framebuffer and draws the background and the mesh.
  virtual void draw(const Frame& frame) = 0;
  // Frees what it holds on the GPU; the context is current and about to go.
  virtual void release() = 0;
  // Meshes sent to the GPU so far (a flip back to the previous mesh sends none).
  virtual int meshes_uploaded() const = 0;
};

using RendererFactory = std::function<std::unique_ptr<MeshRenderer>()>;
std::unique_ptr<MeshRenderer> make_gl_renderer();

}  // namespace meshqa::viewer
