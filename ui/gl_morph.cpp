#include "ui/gl_morph.h"

#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <algorithm>
#include <cmath>
#include <cstring>

namespace spheremorph::ui {

namespace {

QOpenGLExtraFunctions& gl() { return *QOpenGLContext::currentContext()->extraFunctions(); }

// Attribute layout of one interleaved vertex: (location, components) in order.
constexpr int kComponents[10] = {3, 3, 3, 3, 2, 2, 4, 4, 3, 3};
constexpr int kStride = 30;  // floats per vertex
constexpr GLuint kKeyLocation = 10;  // the key frames' four attributes follow

void copyRows(std::vector<float>& out, std::size_t v, int offset, const std::vector<float>& src, int comps) {
  for (int k = 0; k < comps; ++k) {
    const std::size_t i = v * static_cast<std::size_t>(comps) + static_cast<std::size_t>(k);
    out[v * kStride + static_cast<std::size_t>(offset + k)] = i < src.size() ? src[i] : 0.0f;
  }
}

} // namespace

GpuMorph::GpuMorph(const MorphData& data) {
  transform_ = data.transform;
  vertexCount_ = data.vertexCount();
  const auto n = static_cast<std::size_t>(vertexCount_);
  std::vector<float> interleaved(kStride * n, 0.0f);
  const std::vector<float>* sources[10] = {&data.positionsA, &data.positionsB, &data.normalsA, &data.normalsB, &data.uvA,
                                           &data.uvB,        &data.tangentsA,  &data.tangentsB, &data.sphereA, &data.sphereB};
  for (std::size_t v = 0; v < n; ++v) {
    int offset = 0;
    for (int a = 0; a < 10; ++a) {
      copyRows(interleaved, v, offset, *sources[a], kComponents[a]);
      offset += kComponents[a];
    }
  }
  vao_.create();
  vao_.bind();
  vertices_.create();
  vertices_.bind();
  vertices_.setUsagePattern(QOpenGLBuffer::StaticDraw);
  vertices_.allocate(interleaved.data(), static_cast<int>(interleaved.size() * sizeof(float)));
  auto& f = gl();
  int offset = 0;
  for (GLuint a = 0; a < 10; ++a) {
    f.glEnableVertexAttribArray(a);
    f.glVertexAttribPointer(a, kComponents[a], GL_FLOAT, GL_FALSE, kStride * sizeof(float),
                            reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset) * sizeof(float)));
    offset += kComponents[a];
  }
  indices_.create();
  indices_.bind();
  indices_.setUsagePattern(QOpenGLBuffer::StaticDraw);
  indices_.allocate(data.indices.data(), static_cast<int>(data.indices.size() * sizeof(quint32)));
  indexCount_ = static_cast<int>(data.indices.size());
  if (data.keyIntervals() > 0) {
    keyPositions_ = data.keyPositions;
    keyNormals_ = data.keyNormals;
    keys_.create();
    keys_.bind();
    keys_.setUsagePattern(QOpenGLBuffer::DynamicDraw);
    keys_.allocate(static_cast<int>(12 * n * sizeof(float)));
    for (GLuint a = 0; a < 4; ++a) {
      f.glEnableVertexAttribArray(kKeyLocation + a);
      f.glVertexAttribPointer(kKeyLocation + a, 3, GL_FLOAT, GL_FALSE, 0,
                              reinterpret_cast<const void*>(static_cast<std::uintptr_t>(a) * 3 * n * sizeof(float)));
    }
  }
  vao_.release();

  textures_[0] = makeTexture(data.diffuseA);
  textures_[1] = makeTexture(data.diffuseB);
  textures_[2] = makeTexture(data.normalMapA);
  textures_[3] = makeTexture(data.normalMapB);
  colorA_ = QVector3D(static_cast<float>(data.colorA.redF()), static_cast<float>(data.colorA.greenF()), static_cast<float>(data.colorA.blueF()));
  colorB_ = QVector3D(static_cast<float>(data.colorB.redF()), static_cast<float>(data.colorB.greenF()), static_cast<float>(data.colorB.blueF()));
}

GpuMorph::~GpuMorph() = default;

void GpuMorph::selectKeys(QOpenGLShaderProgram& program, float t) {
  const int K = keyIntervals();
  program.setUniformValue("uPath", K > 0);
  if (K == 0) return;
  const int k = std::clamp(static_cast<int>(std::floor(t * static_cast<float>(K))), 0, K - 1);
  program.setUniformValue("uKeyT", std::clamp(t * static_cast<float>(K) - static_cast<float>(k), 0.0f, 1.0f));
  if (k == uploadedInterval_) return;
  const std::size_t bytes = keyPositions_[0].size() * sizeof(float);
  keys_.bind();
  const std::vector<float>* parts[4] = {&keyPositions_[k], &keyPositions_[k + 1], &keyNormals_[k], &keyNormals_[k + 1]};
  for (int a = 0; a < 4; ++a) keys_.write(static_cast<int>(a * bytes), parts[a]->data(), static_cast<int>(bytes));
  keys_.release();
  uploadedInterval_ = k;
}

void GpuMorph::draw(QOpenGLShaderProgram& program, const DrawContext& ctx) {
  const QMatrix4x4 modelView = ctx.view * transform_;
  program.setUniformValue("uModelView", modelView);
  program.setUniformValue("uProjection", ctx.projection);
  program.setUniformValue("uNormalMatrix", modelView.normalMatrix());
  program.setUniformValue("uColorA", colorA_);
  program.setUniformValue("uColorB", colorB_);
  selectKeys(program, ctx.morphT);
  const char* samplers[4] = {"uDiffuseA", "uDiffuseB", "uNormalMapA", "uNormalMapB"};
  const char* flags[4] = {"uHasDiffuseA", "uHasDiffuseB", "uHasNormalMapA", "uHasNormalMapB"};
  for (int i = 0; i < 4; ++i) {
    program.setUniformValue(samplers[i], i);
    program.setUniformValue(flags[i], textures_[i] != nullptr);
    if (textures_[i]) textures_[i]->bind(static_cast<uint>(i));
  }
  vao_.bind();
  gl().glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
  vao_.release();
  for (int i = 0; i < 4; ++i)
    if (textures_[i]) textures_[i]->release(static_cast<uint>(i));
  gl().glActiveTexture(GL_TEXTURE0);
}

std::vector<float> GpuMorph::capturePositions(QOpenGLShaderProgram& capture, float t) {
  auto& f = gl();
  const auto bytes = static_cast<GLsizeiptr>(3 * sizeof(float) * static_cast<std::size_t>(vertexCount_));
  GLuint feedback = 0;
  f.glGenBuffers(1, &feedback);
  f.glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback);
  f.glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, bytes, nullptr, GL_STATIC_READ);
  capture.bind();
  capture.setUniformValue("uT", t);
  capture.setUniformValue("uModelView", QMatrix4x4());
  capture.setUniformValue("uProjection", QMatrix4x4());
  capture.setUniformValue("uNormalMatrix", QMatrix3x3());
  selectKeys(capture, t);
  f.glEnable(GL_RASTERIZER_DISCARD);
  f.glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback);
  vao_.bind();
  f.glBeginTransformFeedback(GL_POINTS);
  f.glDrawArrays(GL_POINTS, 0, vertexCount_);
  f.glEndTransformFeedback();
  vao_.release();
  f.glDisable(GL_RASTERIZER_DISCARD);
  std::vector<float> out(3 * static_cast<std::size_t>(vertexCount_));
  if (const void* mapped = f.glMapBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, bytes, GL_MAP_READ_BIT)) {
    std::memcpy(out.data(), mapped, static_cast<std::size_t>(bytes));
    f.glUnmapBuffer(GL_TRANSFORM_FEEDBACK_BUFFER);
  } else {
    out.clear();
  }
  f.glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  f.glDeleteBuffers(1, &feedback);
  capture.release();
  return out;
}

} // namespace spheremorph::ui
