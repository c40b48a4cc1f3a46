#pragma once
// GPU copies of the viewer's layers: each owns its vertex array and buffers and draws itself.
// They are created, drawn and destroyed only while the viewer's GL context is current.
#include "ui/render_data.h"

#include <QOpenGLBuffer>
#include <QOpenGLShaderProgram>
#include <QOpenGLTexture>
#include <QOpenGLVertexArrayObject>
#include <memory>

namespace spheremorph::ui {

// What every drawable layer needs from the viewer when it draws.
struct DrawContext {
  QMatrix4x4 view;
  QMatrix4x4 projection;
  QSize viewportPixels;
  float morphT = 0;  // the morph's t (the morph layer picks its key frames by it)
};

// One vertex array with its buffers, drawn with a shader program owned by the viewer.
class GpuLayer {
public:
  virtual ~GpuLayer() = default;
  // Draws the layer with `program` (already linked).
  virtual void draw(QOpenGLShaderProgram& program, const DrawContext& ctx) = 0;
  // Display placement of this layer.
  [[nodiscard]] const QMatrix4x4& transform() const { return transform_; }

protected:
  QMatrix4x4 transform_;
};

// A triangle surface (SurfaceData) in GPU buffers, placed by `transform` (not data.transform).
class GpuSurface : public GpuLayer {
public:
  GpuSurface(const SurfaceData& data, const QMatrix4x4& transform);
  void draw(QOpenGLShaderProgram& program, const DrawContext& ctx) override;

private:
  QOpenGLVertexArrayObject vao_;
  QOpenGLBuffer vertices_{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer indices_{QOpenGLBuffer::IndexBuffer};
  int indexCount_ = 0;
  bool flat_ = false;
  bool present_[4] = {};  // position, normal, colour, UV arrays in the buffer (else a constant)
  std::unique_ptr<QOpenGLTexture> texture_;  // the diffuse texture, or null
};

// A texture of `image` for sampling with GL's bottom-up v (null for a null image).
std::unique_ptr<QOpenGLTexture> makeTexture(const QImage& image);

// Line segments or points (position + colour per vertex) in GPU buffers.
class GpuPrimitives : public GpuLayer {
public:
  // Lines when `lines`, otherwise points; `size` is the width or diameter in pixels.
  GpuPrimitives(const std::vector<float>& positions, const std::vector<float>& colors, bool lines,
                float size, bool onTop, const QMatrix4x4& transform);
  void draw(QOpenGLShaderProgram& program, const DrawContext& ctx) override;
  [[nodiscard]] bool onTop() const { return onTop_; }

private:
  QOpenGLVertexArrayObject vao_;
  QOpenGLBuffer vertices_{QOpenGLBuffer::VertexBuffer};
  int vertexCount_ = 0;
  bool lines_ = true;
  float size_ = 2.0f;
  bool onTop_ = false;
};

// Loads a program from the resource files ":/shaders/<name>.vert|.geom|.frag" (geom optional);
// returns nullptr and sets `error` when compiling or linking fails.
std::unique_ptr<QOpenGLShaderProgram> loadProgram(const QString& name, bool withGeometry, QString& error);

} // namespace spheremorph::ui
