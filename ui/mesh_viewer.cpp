#include "ui/mesh_viewer.h"
#include "ui/resources.h"

#include "ui/gl_layers.h"
#include "ui/gl_morph.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QPainter>
#include <QtConcurrent/QtConcurrentRun>
#include <QWheelEvent>
#include <algorithm>
#include <limits>

namespace spheremorph::ui {

MeshViewer::MeshViewer(QWidget* parent) : QOpenGLWidget(parent) {
  initResources();
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(200, 150);
}

MeshViewer::~MeshViewer() {
  QObject::disconnect(contextConnection_);
  if (context()) {
    makeCurrent();
    releaseGpu();
    doneCurrent();
  }
}

void MeshViewer::releaseGpu() {
  for (auto& [name, layer] : layers_) {
    layer.gpu.reset();
    layer.dirty = true;
  }
  trash_.clear();
  surfaceProgram_.reset();
  linesProgram_.reset();
  pointsProgram_.reset();
  morphProgram_.reset();
}

void MeshViewer::setLayer(const QString& name, Kind kind, decltype(Layer::source) data, const std::vector<float>& positions,
                          const QMatrix4x4& transform) {
  Layer& layer = layers_[name];
  if (layer.gpu) trash_.push_back(std::move(layer.gpu));
  layer.kind = kind;
  layer.source = std::move(data);
  layer.transform = transform;
  layer.dirty = true;
  layer.picker = {};
  layer.pickerStarted = false;
  const float inf = std::numeric_limits<float>::infinity();
  layer.lo = QVector3D(inf, inf, inf);
  layer.hi = -layer.lo;
  for (std::size_t i = 0; i + 2 < positions.size(); i += 3) {
    const QVector3D p = transform.map(QVector3D(positions[i], positions[i + 1], positions[i + 2]));
    for (int k = 0; k < 3; ++k) {
      layer.lo[k] = std::min(layer.lo[k], p[k]);
      layer.hi[k] = std::max(layer.hi[k], p[k]);
    }
  }
  if (!cameraSet_ && kind != Kind::Lines && kind != Kind::Points) {
    cameraSet_ = true;
    resetView();
  }
  update();
}

void MeshViewer::setSurface(const QString& name, SurfaceData data) {
  const QMatrix4x4 transform = data.transform;
  setSurface(name, std::make_shared<const SurfaceData>(std::move(data)), transform);
}

void MeshViewer::setSurface(const QString& name, std::shared_ptr<const SurfaceData> data, const QMatrix4x4& transform) {
  const std::vector<float>& positions = data->positions;  // (kept alive by the layer's copy of `data`)
  setLayer(name, Kind::Surface, data, positions, transform);
}

void MeshViewer::setLines(const QString& name, LineData data) {
  const auto positions = data.positions;
  const auto transform = data.transform;
  setLayer(name, Kind::Lines, std::move(data), positions, transform);
}

void MeshViewer::setPoints(const QString& name, PointData data) {
  const auto positions = data.positions;
  const auto transform = data.transform;
  setLayer(name, Kind::Points, std::move(data), positions, transform);
}

void MeshViewer::setMorph(const QString& name, std::shared_ptr<const MorphData> data) {
  std::vector<float> bounds = data->positionsA;
  bounds.insert(bounds.end(), data->positionsB.begin(), data->positionsB.end());
  const auto transform = data->transform;
  setLayer(name, Kind::Morph, std::move(data), bounds, transform);
}

void MeshViewer::removeLayer(const QString& name) {
  auto it = layers_.find(name);
  if (it == layers_.end()) return;
  if (it->second.gpu) trash_.push_back(std::move(it->second.gpu));
  layers_.erase(it);
  update();
}

void MeshViewer::clearLayers() {
  for (auto& [name, layer] : layers_)
    if (layer.gpu) trash_.push_back(std::move(layer.gpu));
  layers_.clear();
  legend_.reset();
  update();
}

void MeshViewer::setLayerVisible(const QString& name, bool visible) {
  auto it = layers_.find(name);
  if (it == layers_.end()) return;
  it->second.visible = visible;
  update();
}

bool MeshViewer::hasLayer(const QString& name) const { return layers_.count(name) > 0; }

QStringList MeshViewer::layerNames() const {
  QStringList names;
  for (const auto& [name, layer] : layers_) names << name;
  return names;
}

void MeshViewer::setMorphT(float t) {
  morphT_ = std::clamp(t, 0.0f, 1.0f);
  update();
}

void MeshViewer::setMorphChecker(bool on) {
  morphChecker_ = on;
  update();
}

void MeshViewer::setLegend(const LegendData& legend) {
  if (legend.title.isEmpty())
    legend_.reset();
  else
    legend_ = legend;
  update();
}

bool MeshViewer::sceneBox(QVector3D& lo, QVector3D& hi) const {
  QVector3D c;
  float r = 0;
  if (!sceneBounds(c, r)) return false;
  const float inf = std::numeric_limits<float>::infinity();
  lo = QVector3D(inf, inf, inf);
  hi = -lo;
  for (const auto& [name, layer] : layers_) {
    if (!layer.visible || layer.lo.x() > layer.hi.x()) continue;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], layer.lo[k]);
      hi[k] = std::max(hi[k], layer.hi[k]);
    }
  }
  return true;
}

bool MeshViewer::sceneBounds(QVector3D& center, float& radius) const {
  const float inf = std::numeric_limits<float>::infinity();
  QVector3D lo(inf, inf, inf), hi(-inf, -inf, -inf);
  bool any = false;
  for (const auto& [name, layer] : layers_) {
    if (!layer.visible || layer.lo.x() > layer.hi.x()) continue;
    any = true;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], layer.lo[k]);
      hi[k] = std::max(hi[k], layer.hi[k]);
    }
  }
  if (!any) return false;
  center = 0.5f * (lo + hi);
  radius = std::max(0.5f * (hi - lo).length(), 1e-6f);
  return true;
}

void MeshViewer::fitView() {
  userMovedCamera_ = false;
  QVector3D lo, hi;
  if (sceneBox(lo, hi)) camera_.fitBox(lo, hi, static_cast<float>(width()) / static_cast<float>(std::max(1, height())));
  update();
}

void MeshViewer::resetView() {
  camera_.setState(camera_.target(), camera_.distance(), QQuaternion());
  fitView();
}

void MeshViewer::initializeGL() {
  initializeOpenGLFunctions();
  glVersion_ = QString::fromLatin1(reinterpret_cast<const char*>(glGetString(GL_VERSION)));
  QObject::disconnect(contextConnection_);
  contextConnection_ = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
    makeCurrent();
    releaseGpu();
    doneCurrent();
  });
  QString error;
  const QSurfaceFormat fmt = context()->format();
  if (fmt.version() < qMakePair(3, 3)) {
    glError_ = tr("OpenGL 3.3 is required; this context provides %1.%2").arg(fmt.majorVersion()).arg(fmt.minorVersion());
    return;
  }
  surfaceProgram_ = loadProgram(QStringLiteral("surface"), false, error);
  if (surfaceProgram_) linesProgram_ = loadProgram(QStringLiteral("lines"), true, error);
  if (linesProgram_) pointsProgram_ = loadProgram(QStringLiteral("points"), false, error);
  if (pointsProgram_) morphProgram_ = loadProgram(QStringLiteral("morph"), false, error);
  if (!morphProgram_) glError_ = tr("A shader failed to build: %1").arg(error);
}

void MeshViewer::resizeGL(int, int) {
  // Until the user moves the camera, keep the scene framed as the widget changes size.
  if (!userMovedCamera_) fitView();
}

void MeshViewer::uploadPending() {
  trash_.clear();
  for (auto& [name, layer] : layers_) {
    if (!layer.dirty) continue;
    layer.dirty = false;
    if (auto* s = std::get_if<std::shared_ptr<const SurfaceData>>(&layer.source))
      layer.gpu = std::make_unique<GpuSurface>(**s, layer.transform);
    if (auto* l = std::get_if<LineData>(&layer.source))
      layer.gpu = std::make_unique<GpuPrimitives>(l->positions, l->colors, true, l->width, l->onTop, l->transform);
    if (auto* p = std::get_if<PointData>(&layer.source))
      layer.gpu = std::make_unique<GpuPrimitives>(p->positions, p->colors, false, p->size, p->onTop, p->transform);
    if (auto* m = std::get_if<std::shared_ptr<const MorphData>>(&layer.source)) layer.gpu = std::make_unique<GpuMorph>(**m);
    ++uploadCount_;
  }
}

void MeshViewer::paintGL() {
  if (!glError_.isEmpty() || !surfaceProgram_) {
    glClearColor(0.15f, 0.16f, 0.19f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    QPainter painter(this);
    painter.setPen(Qt::white);
    painter.drawText(rect().adjusted(20, 20, -20, -20), Qt::AlignCenter | Qt::TextWordWrap, glError_);
    emit frameRendered();
    return;
  }
  uploadPending();
  const qreal dpr = devicePixelRatioF();
  drawLayers(QSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr)),
             static_cast<float>(width()) / static_cast<float>(std::max(1, height())));
  if (legend_) {
    QPainter painter(this);
    drawLegend(painter, size());
  }
  emit frameRendered();
}

void MeshViewer::drawLayers(const QSize& pixels, float aspect) {
  DrawContext ctx;
  ctx.view = camera_.viewMatrix();
  ctx.projection = camera_.projectionMatrix(aspect);
  ctx.viewportPixels = pixels;
  ctx.morphT = morphT_;
  glViewport(0, 0, pixels.width(), pixels.height());
  const QColor bg = backgroundColor();
  glClearColor(static_cast<float>(bg.redF()), static_cast<float>(bg.greenF()), static_cast<float>(bg.blueF()), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glEnable(GL_PROGRAM_POINT_SIZE);
  // Lines and points over a surface sit slightly in front of it.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  const QVector3D back(static_cast<float>(backFaceColor().redF()), static_cast<float>(backFaceColor().greenF()),
                       static_cast<float>(backFaceColor().blueF()));
  const Kind order[4] = {Kind::Surface, Kind::Morph, Kind::Lines, Kind::Points};
  for (Kind kind : order) {
    QOpenGLShaderProgram* program = kind == Kind::Surface ? surfaceProgram_.get()
                                    : kind == Kind::Morph ? morphProgram_.get()
                                    : kind == Kind::Lines ? linesProgram_.get()
                                                          : pointsProgram_.get();
    program->bind();
    if (kind == Kind::Surface || kind == Kind::Morph) program->setUniformValue("uBackColor", back);
    if (kind == Kind::Morph) {
      program->setUniformValue("uT", morphT_);
      program->setUniformValue("uChecker", morphChecker_);
    }
    for (auto& [name, layer] : layers_)
      if (layer.kind == kind && layer.visible && layer.gpu) layer.gpu->draw(*program, ctx);
    program->release();
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
}

QImage MeshViewer::renderImage(const QSize& size) {
  if (!context() || !glError_.isEmpty() || !surfaceProgram_ || size.isEmpty()) return {};
  makeCurrent();
  uploadPending();
  QOpenGLFramebufferObjectFormat format;
  format.setAttachment(QOpenGLFramebufferObject::Depth);
  format.setSamples(4);
  QOpenGLFramebufferObject fbo(size, format);
  QImage image;
  if (fbo.isValid() && fbo.bind()) {
    drawLayers(size, static_cast<float>(size.width()) / static_cast<float>(std::max(1, size.height())));
    fbo.release();
    image = fbo.toImage(false).convertToFormat(QImage::Format_RGB32);
  }
  doneCurrent();
  if (!image.isNull() && legend_) {
    QPainter painter(&image);
    drawLegend(painter, image.size());
  }
  return image;
}

QPointF MeshViewer::projectToWidget(const QVector3D& world) const {
  const float aspect = static_cast<float>(width()) / static_cast<float>(std::max(1, height()));
  const QVector3D ndc = (camera_.projectionMatrix(aspect) * camera_.viewMatrix()).map(world);
  return {(ndc.x() + 1.0) * 0.5 * width(), (1.0 - ndc.y()) * 0.5 * height()};
}

std::optional<QVector3D> MeshViewer::surfaceVertex(const QString& layer, int vertex) const {
  auto it = layers_.find(layer);
  if (it == layers_.end()) return std::nullopt;
  const auto* shared = std::get_if<std::shared_ptr<const SurfaceData>>(&it->second.source);
  if (!shared) return std::nullopt;
  const SurfaceData& s = **shared;
  if (vertex < 0 || 3 * static_cast<std::size_t>(vertex) + 2 >= s.positions.size()) return std::nullopt;
  const std::size_t i = 3 * static_cast<std::size_t>(vertex);
  return it->second.transform.map(QVector3D(s.positions[i], s.positions[i + 1], s.positions[i + 2]));
}

std::optional<SurfaceHit> MeshViewer::pickSurface(const QString& layer, QPointF pos) const {
  auto it = layers_.find(layer);
  if (it == layers_.end() || !it->second.visible) return std::nullopt;
  const auto* shared = std::get_if<std::shared_ptr<const SurfaceData>>(&it->second.source);
  if (!shared) return std::nullopt;
  const std::shared_ptr<const SurfaceData>& s = *shared;
  // The cursor's ray in world space: unproject its pixel at the near and far planes.
  const float aspect = static_cast<float>(width()) / static_cast<float>(std::max(1, height()));
  const QMatrix4x4 inverse = (camera_.projectionMatrix(aspect) * camera_.viewMatrix()).inverted();
  const float x = static_cast<float>(2.0 * pos.x() / std::max(1, width()) - 1.0);
  const float y = static_cast<float>(1.0 - 2.0 * pos.y() / std::max(1, height()));
  const QVector3D from = inverse.map(QVector3D(x, y, -1.0f));
  const QVector3D dir = (inverse.map(QVector3D(x, y, 1.0f)) - from).normalized();
  const Layer& l = it->second;
  if (!l.pickerStarted) {
    l.pickerStarted = true;
    l.picker = QtConcurrent::run([s] { return std::make_shared<const core::RayPicker>(s->positions, s->indices); });
  }
  return pickSurfaceData(*s, l.transform, l.picker.isFinished() ? l.picker.result().get() : nullptr, from, dir);
}

bool MeshViewer::pickerReady(const QString& layer) const {
  const auto it = layers_.find(layer);
  return it != layers_.end() && it->second.pickerStarted && it->second.picker.isFinished();
}

void MeshViewer::drawLegend(QPainter& painter, const QSize& size) const {
  const int width = size.width(), height = size.height();
  painter.setRenderHint(QPainter::Antialiasing);
  const QRect bar(width - 60, 40, 22, std::max(60, height - 120));
  QLinearGradient gradient(bar.bottomLeft(), bar.topLeft());
  const auto& stops = legend_->stops;
  for (std::size_t i = 0; i < stops.size(); ++i)
    gradient.setColorAt(stops.size() > 1 ? static_cast<double>(i) / static_cast<double>(stops.size() - 1) : 0.0, stops[i]);
  painter.fillRect(bar, gradient);
  painter.setPen(QColor(230, 230, 230));
  painter.drawRect(bar);
  QFont font = painter.font();
  font.setPointSizeF(9);
  painter.setFont(font);
  const int labelRight = bar.left() - 6;
  painter.drawText(QRect(labelRight - 120, bar.top() - 8, 120, 16), Qt::AlignRight | Qt::AlignVCenter, QStringLiteral("≥ ") + QString::number(legend_->maxValue, 'g', 3));
  painter.drawText(QRect(labelRight - 120, bar.bottom() - 8, 120, 16), Qt::AlignRight | Qt::AlignVCenter, QString::number(legend_->minValue, 'g', 3));
  painter.drawText(QRect(10, 8, width - 20, 24), Qt::AlignRight | Qt::AlignVCenter, legend_->title);
}

std::vector<float> MeshViewer::captureMorphPositions(const QString& name, float t) {
  auto it = layers_.find(name);
  if (it == layers_.end() || it->second.kind != Kind::Morph) return {};
  makeCurrent();
  uploadPending();
  std::vector<float> out;
  auto* morph = dynamic_cast<GpuMorph*>(it->second.gpu.get());
  if (morph) {
    QOpenGLShaderProgram capture;
    capture.addShaderFromSourceFile(QOpenGLShader::Vertex, QStringLiteral(":/shaders/morph.vert"));
    const char* varyings[] = {"vPositionModel"};
    glTransformFeedbackVaryings(capture.programId(), 1, varyings, GL_INTERLEAVED_ATTRIBS);
    if (capture.link()) out = morph->capturePositions(capture, t);
  }
  doneCurrent();
  return out;
}

void MeshViewer::mousePressEvent(QMouseEvent* event) {
  if (tool_ && tool_->mousePress(event)) return;
  const bool pan = event->button() == Qt::RightButton || event->button() == Qt::MiddleButton ||
                   (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ControlModifier));
  if (pan) {
    drag_ = Drag::Pan;
    camera_.beginPan(event->position());
  } else if (event->button() == Qt::LeftButton) {
    drag_ = Drag::Rotate;
    camera_.beginRotate(event->position(), size());
  }
}

void MeshViewer::mouseMoveEvent(QMouseEvent* event) {
  if (drag_ == Drag::None && tool_ && tool_->mouseMove(event)) return;
  if (drag_ == Drag::Rotate) camera_.rotateTo(event->position(), size());
  if (drag_ == Drag::Pan) camera_.panTo(event->position(), size());
  if (drag_ != Drag::None) {
    userMovedCamera_ = true;
    update();
  }
}

void MeshViewer::mouseReleaseEvent(QMouseEvent* event) {
  if (drag_ == Drag::None && tool_) tool_->mouseRelease(event);
  drag_ = Drag::None;
}

void MeshViewer::wheelEvent(QWheelEvent* event) {
  camera_.zoom(static_cast<float>(event->angleDelta().y()) / 120.0f);
  userMovedCamera_ = true;
  update();
}

void MeshViewer::keyPressEvent(QKeyEvent* event) {
  switch (event->key()) {
  case Qt::Key_F: fitView(); break;
  case Qt::Key_R: resetView(); break;
  default: QOpenGLWidget::keyPressEvent(event);
  }
}

} // namespace spheremorph::ui
