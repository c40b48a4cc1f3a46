#pragma once
// The GPU morph layer: one static interleaved buffer with A's and B's attributes and up to four
// textures; drawing at another t only changes a uniform.
#include "ui/gl_layers.h"
#include "ui/morph_data.h"

#include <QOpenGLTexture>

namespace spheremorph::ui {

// Morph geometry and textures in GPU memory.
class GpuMorph : public GpuLayer {
public:
  explicit GpuMorph(const MorphData& data);
  ~GpuMorph() override;
  // Draws with the morph program; uT and uChecker must already be set on it.
  void draw(QOpenGLShaderProgram& program, const DrawContext& ctx) override;
  // Runs the vertex stage at `t` with `capture` (a program whose vPositionModel is a transform
  // feedback varying) and returns the #V*3 interpolated model-space positions.
  std::vector<float> capturePositions(QOpenGLShaderProgram& capture, float t);

private:
  QOpenGLVertexArrayObject vao_;
  QOpenGLBuffer vertices_{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer indices_{QOpenGLBuffer::IndexBuffer};
  std::unique_ptr<QOpenGLTexture> textures_[4];  // diffuse A, diffuse B, normal A, normal B
  QVector3D colorA_, colorB_;
  int vertexCount_ = 0;
  int indexCount_ = 0;
};

} // namespace spheremorph::ui
