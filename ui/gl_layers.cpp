#include "ui/gl_layers.h"

#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>

namespace spheremorph::ui {

namespace {

QOpenGLExtraFunctions& gl() { return *QOpenGLContext::currentContext()->extraFunctions(); }

} // namespace

std::unique_ptr<QOpenGLTexture> makeTexture(const QImage& image) {
  if (image.isNull()) return nullptr;
  auto tex = std::make_unique<QOpenGLTexture>(image.convertToFormat(QImage::Format_RGBA8888).mirrored());
  tex->setMinificationFilter(QOpenGLTexture::LinearMipMapLinear);
  tex->setMagnificationFilter(QOpenGLTexture::Linear);
  tex->setWrapMode(QOpenGLTexture::Repeat);
  return tex;
}

GpuSurface::GpuSurface(const SurfaceData& data, const QMatrix4x4& transform) {
  transform_ = transform;
  flat_ = data.flat;
  const std::size_t n = data.positions.size() / 3;
  if (data.uvs.size() == 2 * n) texture_ = makeTexture(data.texture);
  // One buffer holding position, normal, colour and UV blocks one after another, written straight
  // from the data's arrays (no interleaved copy: a million-face surface would need 26 MB more on
  // the GUI thread). An attribute the data lacks is a constant instead.
  const std::vector<float>* blocks[4] = {&data.positions, &data.normals, &data.colors, &data.uvs};
  const std::size_t widths[4] = {3, 3, 3, 2};
  std::size_t offsets[4], total = 0;
  for (int a = 0; a < 4; ++a) {
    present_[a] = blocks[a]->size() == widths[a] * n && (a < 3 || texture_);
    offsets[a] = total;
    if (present_[a]) total += blocks[a]->size() * sizeof(float);
  }
  vao_.create();
  vao_.bind();
  vertices_.create();
  vertices_.bind();
  vertices_.setUsagePattern(QOpenGLBuffer::StaticDraw);
  vertices_.allocate(static_cast<int>(total));
  auto& f = gl();
  for (GLuint a = 0; a < 4; ++a) {
    if (!present_[a]) {
      f.glDisableVertexAttribArray(a);
      continue;
    }
    vertices_.write(static_cast<int>(offsets[a]), blocks[a]->data(), static_cast<int>(blocks[a]->size() * sizeof(float)));
    f.glEnableVertexAttribArray(a);
    f.glVertexAttribPointer(a, static_cast<GLint>(widths[a]), GL_FLOAT, GL_FALSE, 0,
                            reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offsets[a])));
  }
  indices_.create();
  indices_.bind();
  indices_.setUsagePattern(QOpenGLBuffer::StaticDraw);
  indices_.allocate(data.indices.data(), static_cast<int>(data.indices.size() * sizeof(quint32)));
  indexCount_ = static_cast<int>(data.indices.size());
  vao_.release();
}

void GpuSurface::draw(QOpenGLShaderProgram& program, const DrawContext& ctx) {
  const QMatrix4x4 modelView = ctx.view * transform_;
  program.setUniformValue("uModelView", modelView);
  program.setUniformValue("uProjection", ctx.projection);
  program.setUniformValue("uNormalMatrix", modelView.normalMatrix());
  program.setUniformValue("uFlat", flat_);
  program.setUniformValue("uTextured", texture_ != nullptr);
  program.setUniformValue("uDiffuse", 0);
  if (texture_) texture_->bind(0);
  // (The constant of an attribute without an array is the context's, not the vertex array's.)
  const float defaults[4][3] = {{0, 0, 0}, {0, 0, 0}, {0.8f, 0.8f, 0.8f}, {0, 0, 0}};
  for (GLuint a = 0; a < 4; ++a)
    if (!present_[a]) gl().glVertexAttrib3fv(a, defaults[a]);
  vao_.bind();
  gl().glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
  vao_.release();
  if (texture_) texture_->release(0);
}

GpuPrimitives::GpuPrimitives(const std::vector<float>& positions, const std::vector<float>& colors, bool lines,
                             float size, bool onTop, const QMatrix4x4& transform)
    : lines_(lines), size_(size), onTop_(onTop) {
  transform_ = transform;
  const std::size_t n = positions.size() / 3;
  std::vector<float> interleaved(6 * n, 0.0f);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      interleaved[6 * i + k] = positions[3 * i + k];
      interleaved[6 * i + 3 + k] = i * 3 + k < colors.size() ? colors[3 * i + k] : 1.0f;
    }
  vao_.create();
  vao_.bind();
  vertices_.create();
  vertices_.bind();
  vertices_.allocate(interleaved.data(), static_cast<int>(interleaved.size() * sizeof(float)));
  auto& f = gl();
  f.glEnableVertexAttribArray(0);
  f.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  f.glEnableVertexAttribArray(1);
  f.glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
  vao_.release();
  vertexCount_ = static_cast<int>(n);
}

void GpuPrimitives::draw(QOpenGLShaderProgram& program, const DrawContext& ctx) {
  program.setUniformValue("uModelViewProjection", ctx.projection * ctx.view * transform_);
  if (lines_) {
    program.setUniformValue("uViewport", QVector2D(static_cast<float>(ctx.viewportPixels.width()), static_cast<float>(ctx.viewportPixels.height())));
    program.setUniformValue("uWidth", size_);
  } else {
    program.setUniformValue("uSize", size_);
  }
  auto& f = gl();
  if (onTop_) f.glDisable(GL_DEPTH_TEST);
  vao_.bind();
  f.glDrawArrays(lines_ ? GL_LINES : GL_POINTS, 0, vertexCount_);
  vao_.release();
  if (onTop_) f.glEnable(GL_DEPTH_TEST);
}

std::unique_ptr<QOpenGLShaderProgram> loadProgram(const QString& name, bool withGeometry, QString& error) {
  auto program = std::make_unique<QOpenGLShaderProgram>();
  const QString base = QStringLiteral(":/shaders/") + name;
  bool ok = program->addShaderFromSourceFile(QOpenGLShader::Vertex, base + QStringLiteral(".vert"));
  if (ok && withGeometry) ok = program->addShaderFromSourceFile(QOpenGLShader::Geometry, base + QStringLiteral(".geom"));
  ok = ok && program->addShaderFromSourceFile(QOpenGLShader::Fragment, base + QStringLiteral(".frag"));
  ok = ok && program->link();
  if (!ok) {
    error = name + QStringLiteral(": ") + program->log();
    return nullptr;
  }
  return program;
}

} // namespace spheremorph::ui
