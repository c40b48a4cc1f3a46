#pragma once
// The GPU morph layer: one static interleaved buffer with A's and B's attributes and up to four
// textures; drawing at another t only changes a uniform. Along a rigid path a second buffer holds
// the two key frames around t, uploaded again only when t crosses into another key interval.
#include "ui/gl_layers.h"
#include "ui/morph_data.h"

#include <QOpenGLTexture>

namespace spheremorph::ui {

// Morph geometry and textures in GPU memory.
class GpuMorph : public GpuLayer {
public:
  explicit GpuMorph(const MorphData& data);
  ~GpuMorph() override;
  // Draws with the morph program at ctx.morphT; uT and uChecker must already be set on it.
  void draw(QOpenGLShaderProgram& program, const DrawContext& ctx) override;
  // Runs the vertex stage at `t` with `capture` (a program whose vPositionModel is a transform
  // feedback varying) and returns the #V*3 interpolated model-space positions.
  std::vector<float> capturePositions(QOpenGLShaderProgram& capture, float t);
  // Number of key intervals of the path (0: linear).
  [[nodiscard]] int keyIntervals() const { return static_cast<int>(keyPositions_.size()) - (keyPositions_.empty() ? 0 : 1); }

private:
  // Binds the key frames around t (uploading them when the interval changed) and sets uPath and
  // uKeyT on `program`.
  void selectKeys(QOpenGLShaderProgram& program, float t);

  QOpenGLVertexArrayObject vao_;
  QOpenGLBuffer vertices_{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer indices_{QOpenGLBuffer::IndexBuffer};
  QOpenGLBuffer keys_{QOpenGLBuffer::VertexBuffer};  // p_k, p_k+1, n_k, n_k+1 per vertex
  std::vector<std::vector<float>> keyPositions_, keyNormals_;
  int uploadedInterval_ = -1;
  std::unique_ptr<QOpenGLTexture> textures_[4];  // diffuse A, diffuse B, normal A, normal B
  QVector3D colorA_, colorB_;
  int vertexCount_ = 0;
  int indexCount_ = 0;
};

} // namespace spheremorph::ui
