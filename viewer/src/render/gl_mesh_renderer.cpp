// SPDX-License-Identifier: GPL-3.0-or-later
// The OpenGL 3.3 core renderer of a pane: one VAO with position, normal and scalar
// buffers per level of detail, a colour-map texture, and the mesh shaders.
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <vector>

#include "render/mesh_renderer.h"
#include "render/mesh_shaders.h"

namespace meshqa::viewer {
namespace {

class GlMeshRenderer final : public MeshRenderer, protected QOpenGLFunctions_3_3_Core {
 public:
  QString initialise() override;
  void set_geometry(const std::shared_ptr<const RenderData>& data) override;
  void set_values(const std::shared_ptr<const ScalarField>& field) override;
  void draw(const Frame& frame) override;
  void release() override;
  int meshes_uploaded() const override { return meshes_uploaded_; }

 private:
  struct GpuMesh {
    unsigned vao = 0;
    unsigned positions = 0;
    unsigned normals = 0;
    unsigned scalars = 0;
    unsigned indices = 0;
    int index_count = 0;
    bool has_scalars = false;
  };
  struct Uploaded {
    std::shared_ptr<const RenderData> data;
    std::vector<GpuMesh> levels;  // the full mesh, its proxy, the proxy's proxy, ...
  };

  void upload_mesh(GpuMesh& gpu, const RenderData& data);
  void upload_scalars_to(GpuMesh& gpu, const std::vector<float>& values);
  void release_mesh(GpuMesh& gpu);
  void release_uploaded(Uploaded& uploaded);
  void upload_lut(ColormapId colormap);
  void draw_background(const QSize& pixels);
  void draw_mesh(const GpuMesh& gpu, const Frame& frame);

  bool functions_ = false;
  std::unique_ptr<QOpenGLShaderProgram> program_;
  unsigned lut_texture_ = 0;
  ColormapId lut_loaded_ = ColormapId::Viridis;
  bool lut_valid_ = false;
  Uploaded uploaded_;  // what is drawn
  Uploaded spare_;     // the geometry drawn before
  int meshes_uploaded_ = 0;
};

QString GlMeshRenderer::initialise() {
  functions_ = initializeOpenGLFunctions();
  if (!functions_) return QStringLiteral("OpenGL 3.3 core functions are not available in this context");
  auto program = std::make_unique<QOpenGLShaderProgram>();
  if (!program->addShaderFromSourceCode(QOpenGLShader::Vertex, kMeshVertexShader) ||
      !program->addShaderFromSourceCode(QOpenGLShader::Fragment, kMeshFragmentShader) || !program->link())
    return QStringLiteral("shader: %1").arg(program->log());
  program_ = std::move(program);
  glGenTextures(1, &lut_texture_);
  lut_valid_ = false;
  return QString();
}

void GlMeshRenderer::release_mesh(GpuMesh& gpu) {
  const unsigned buffers[] = {gpu.positions, gpu.normals, gpu.scalars, gpu.indices};
  for (unsigned b : buffers)
    if (b) glDeleteBuffers(1, &b);
  if (gpu.vao) glDeleteVertexArrays(1, &gpu.vao);
  gpu = GpuMesh{};
}

void GlMeshRenderer::release_uploaded(Uploaded& uploaded) {
  for (GpuMesh& level : uploaded.levels) release_mesh(level);
  uploaded = Uploaded{};
}

void GlMeshRenderer::release() {
  if (!program_) return;
  release_uploaded(uploaded_);
  release_uploaded(spare_);
  if (lut_texture_) glDeleteTextures(1, &lut_texture_);
  lut_texture_ = 0;
  program_.reset();
}

void GlMeshRenderer::upload_mesh(GpuMesh& gpu, const RenderData& data) {
  glGenVertexArrays(1, &gpu.vao);
  glBindVertexArray(gpu.vao);
  auto attribute = [this](unsigned& buffer, const std::vector<float>& values, unsigned location) {
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(values.size() * sizeof(float)), values.data(),
                 GL_STATIC_DRAW);
    glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(location);
  };
  attribute(gpu.positions, data.positions, 0);
  attribute(gpu.normals, data.normals, 1);
  glGenBuffers(1, &gpu.indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.triangles.size() * sizeof(std::uint32_t)),
               data.triangles.data(), GL_STATIC_DRAW);
  gpu.index_count = static_cast<int>(data.triangles.size());
  glBindVertexArray(0);
}

// The buffers of the geometry shown before stay as a spare: flip and blink swap
// two meshes back and forth, and a million triangles take a third of a second
// to upload on a software renderer.
void GlMeshRenderer::set_geometry(const std::shared_ptr<const RenderData>& data) {
  if (!program_ || data == uploaded_.data) return;
  if (data && data == spare_.data) {
    std::swap(uploaded_, spare_);
    return;
  }
  release_uploaded(spare_);
  spare_ = std::move(uploaded_);
  uploaded_ = Uploaded{};
  if (!data) return;
  uploaded_.data = data;
  ++meshes_uploaded_;
  for (const RenderData* level = data.get(); level; level = level->proxy.get()) {
    uploaded_.levels.emplace_back();
    upload_mesh(uploaded_.levels.back(), *level);
  }
}

void GlMeshRenderer::upload_scalars_to(GpuMesh& gpu, const std::vector<float>& values) {
  glBindVertexArray(gpu.vao);
  if (!gpu.scalars) glGenBuffers(1, &gpu.scalars);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.scalars);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(values.size() * sizeof(float)), values.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(2);
  gpu.has_scalars = true;
  glBindVertexArray(0);
}

// A proxy vertex takes the value of the full-mesh vertex it stands for.
void GlMeshRenderer::set_values(const std::shared_ptr<const ScalarField>& field) {
  if (!program_) return;
  for (GpuMesh& gpu : uploaded_.levels) {
    glBindVertexArray(gpu.vao);
    glDisableVertexAttribArray(2);
    gpu.has_scalars = false;
  }
  glBindVertexArray(0);
  const RenderData* data = uploaded_.data.get();
  if (!field || !data || field->gpu_values.size() != data->vertex_count()) return;
  upload_scalars_to(uploaded_.levels.front(), field->gpu_values);
  std::vector<float> gathered;
  std::size_t index = 1;
  for (const RenderData* level = data->proxy.get(); level && index < uploaded_.levels.size();
       level = level->proxy.get()) {
    gathered.clear();
    gathered.reserve(level->source_vertex.size());
    for (std::uint32_t v : level->source_vertex) gathered.push_back(field->gpu_values[v]);
    upload_scalars_to(uploaded_.levels[index++], gathered);
  }
}

void GlMeshRenderer::upload_lut(ColormapId colormap) {
  const std::vector<std::uint8_t> lut = colormap_rgba8(colormap);
  glBindTexture(GL_TEXTURE_2D, lut_texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kColormapSize, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, lut.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  lut_loaded_ = colormap;
  lut_valid_ = true;
}

// The vertical gradient as scissored clears, one per band of a few pixels: a clear
// is a memory fill, several times cheaper for llvmpipe than shading every pixel.
void GlMeshRenderer::draw_background(const QSize& pixels) {
  const QColor top(237, 240, 245), bottom(153, 163, 181);
  const int w = pixels.width(), h = pixels.height();
  constexpr int kBands = 48;
  glEnable(GL_SCISSOR_TEST);
  for (int b = 0; b < kBands; ++b) {
    const int y0 = h * b / kBands, y1 = h * (b + 1) / kBands;
    const float t = (b + 0.5f) / kBands;  // 0 at the bottom
    glScissor(0, y0, w, y1 - y0);
    glClearColor(static_cast<float>(bottom.redF() + t * (top.redF() - bottom.redF())),
                 static_cast<float>(bottom.greenF() + t * (top.greenF() - bottom.greenF())),
                 static_cast<float>(bottom.blueF() + t * (top.blueF() - bottom.blueF())), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
}

void GlMeshRenderer::draw_mesh(const GpuMesh& gpu, const Frame& frame) {
  const ViewStyle& style = frame.style;
  QOpenGLShaderProgram& p = *program_;
  p.bind();
  p.setUniformValue("u_mvp", frame.mvp);
  p.setUniformValue("u_modelview", frame.modelview);
  p.setUniformValue("u_flat", style.shading == Shading::Flat);
  p.setUniformValue("u_use_scalar", gpu.has_scalars);
  p.setUniformValue("u_lighting", style.lighting);
  p.setUniformValue("u_reversed", style.reversed);
  p.setUniformValue("u_log", frame.scale.log);
  p.setUniformValue("u_range",
                    QVector2D(static_cast<float>(frame.scale.range.lo), static_cast<float>(frame.scale.range.hi)));
  p.setUniformValue("u_material", QVector3D(frame.material.redF(), frame.material.greenF(), frame.material.blueF()));
  p.setUniformValue("u_lut", 0);
  p.setUniformValue("u_wire_pass", false);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, lut_texture_);
  glBindVertexArray(gpu.vao);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const bool wire = style.shading == Shading::Wireframe;
  if (wire) {
    // Push the surface back a little so the lines drawn over it win the depth test.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
  }
  glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
  if (wire) {
    glDisable(GL_POLYGON_OFFSET_FILL);
    p.setUniformValue("u_wire_pass", true);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  p.release();
}

void GlMeshRenderer::draw(const Frame& frame) {
  if (!functions_) return;
  glViewport(0, 0, frame.pixels.width(), frame.pixels.height());
  // The legend's QPainter leaves its own state behind.
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(0.8f, 0.82f, 0.86f, 1.0f);
  glClear(program_ ? GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!program_) return;
  if (!lut_valid_ || lut_loaded_ != frame.style.colormap) upload_lut(frame.style.colormap);
  draw_background(frame.pixels);
  const auto level = static_cast<std::size_t>(frame.level);
  if (level < uploaded_.levels.size()) draw_mesh(uploaded_.levels[level], frame);
}

}  // namespace

std::unique_ptr<MeshRenderer> make_gl_renderer() { return std::make_unique<GlMeshRenderer>(); }

}  // namespace meshqa::viewer
