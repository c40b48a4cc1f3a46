#pragma once
// The 3D viewer: a QOpenGLWidget (GL 3.3 core) showing named layers (surfaces, lines, points)
// with a trackball camera. It copies the data it is given into its own GPU buffers and runs no
// geometry algorithm; what to show is decided by the window.
#include "ui/render_data.h"
#include "ui/surface_pick.h"
#include "ui/trackball_camera.h"

#include <QFuture>
#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>
#include <map>
#include <memory>
#include <optional>
#include <variant>

class QOpenGLShaderProgram;

namespace spheremorph::ui {

class GpuLayer;
class GpuMorph;
struct MorphData;

// Mouse handling that goes before the camera's (e.g. dragging feature pairs); each returns true
// when it used the event, so the camera leaves it alone.
class ViewerTool {
public:
  virtual ~ViewerTool() = default;
  virtual bool mousePress(QMouseEvent* event) = 0;
  virtual bool mouseMove(QMouseEvent* event) = 0;
  virtual bool mouseRelease(QMouseEvent* event) = 0;
};

// Where the cursor ray meets a surface layer.

// Renders named layers; everything is drawn on the next paint after it is set.
class MeshViewer : public QOpenGLWidget, protected QOpenGLExtraFunctions {
  Q_OBJECT
public:
  explicit MeshViewer(QWidget* parent = nullptr);
  ~MeshViewer() override;

  // Adds or replaces the surface layer `name`.
  void setSurface(const QString& name, SurfaceData data);
  // ... sharing `data` (not copied), placed by `transform` instead of data->transform.
  void setSurface(const QString& name, std::shared_ptr<const SurfaceData> data, const QMatrix4x4& transform);
  // Adds or replaces the line layer `name`.
  void setLines(const QString& name, LineData data);
  // Adds or replaces the point layer `name`.
  void setPoints(const QString& name, PointData data);
  // Adds or replaces the live-morph layer `name` (one static buffer; t is a uniform).
  void setMorph(const QString& name, std::shared_ptr<const MorphData> data);
  // Removes one layer (no-op when absent).
  void removeLayer(const QString& name);
  // Removes every layer and the legend.
  void clearLayers();
  // Shows or hides a layer without dropping its GPU buffers.
  void setLayerVisible(const QString& name, bool visible);
  [[nodiscard]] bool hasLayer(const QString& name) const;
  [[nodiscard]] QStringList layerNames() const;

  // Sets the morph parameter t in [0, 1] for every morph layer (a uniform: no upload).
  void setMorphT(float t);
  [[nodiscard]] float morphT() const { return morphT_; }
  // Draws the morph with the procedural checker through each model's sphere-map lon/lat.
  void setMorphChecker(bool on);
  [[nodiscard]] bool morphChecker() const { return morphChecker_; }
  // Number of times geometry was uploaded to the GPU (tests check that scrubbing t adds none).
  [[nodiscard]] int uploadCount() const { return uploadCount_; }

  // Shows a colour legend over the view; an empty title hides it.
  void setLegend(const LegendData& legend);

  // Gives mouse events to `tool` first (nullptr: camera only). The viewer does not own it.
  void setTool(ViewerTool* tool) { tool_ = tool; }
  // Where world point `world` appears, in widget pixels (origin top-left).
  [[nodiscard]] QPointF projectToWidget(const QVector3D& world) const;
  // The nearest hit of the ray under widget pixel `pos` on surface layer `layer`, if any.
  [[nodiscard]] std::optional<SurfaceHit> pickSurface(const QString& layer, QPointF pos) const;
  // True once picking on surface layer `layer` goes through its AABB tree (built after the first pick).
  [[nodiscard]] bool pickerReady(const QString& layer) const;
  // Render vertex `vertex` of surface layer `layer` after its display transform, if it exists.
  [[nodiscard]] std::optional<QVector3D> surfaceVertex(const QString& layer, int vertex) const;

  // Renders the present layers off screen at `size` pixels (frame export); null on failure.
  QImage renderImage(const QSize& size);

  // Frames every visible layer keeping the orientation / from the default orientation.
  void fitView();
  void resetView();
  TrackballCamera& camera() { return camera_; }

  // Background colour (tests tell background from mesh pixels by it).
  [[nodiscard]] static QColor backgroundColor() { return QColor(38, 41, 48); }
  // Colour of back faces, i.e. of a surface seen from inside.
  [[nodiscard]] static QColor backFaceColor() { return QColor(190, 40, 150); }
  // Empty when GL initialised; otherwise why it failed (shown in the window).
  [[nodiscard]] QString glError() const { return glError_; }
  // The GL version string of the context, once initialised.
  [[nodiscard]] QString glVersion() const { return glVersion_; }

  // Reads back the morph layer's interpolated positions at `t` through transform feedback
  // (#V*3 floats in model space), for comparison with the CPU reference. Empty without a morph.
  std::vector<float> captureMorphPositions(const QString& name, float t);

signals:
  // Emitted after each paint (tests wait on it).
  void frameRendered();

protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  enum class Kind { Surface, Lines, Points, Morph };
  struct Layer {
    Kind kind = Kind::Surface;
    // The viewer's own copy of the data, kept so a new GL context can upload it again.
    std::variant<std::monostate, std::shared_ptr<const SurfaceData>, LineData, PointData, std::shared_ptr<const MorphData>> source;
    QMatrix4x4 transform;  // display placement of a surface
    bool dirty = true;  // source not yet in GPU buffers
    std::unique_ptr<GpuLayer> gpu;
    bool visible = true;
    QVector3D lo, hi;  // bounds after the display transform
    // Surfaces: the AABB tree for picking, started on the first pick and built on a worker.
    mutable QFuture<std::shared_ptr<const core::RayPicker>> picker;
    mutable bool pickerStarted = false;
  };
  void setLayer(const QString& name, Kind kind, decltype(Layer::source) data, const std::vector<float>& positions, const QMatrix4x4& transform);
  void uploadPending();
  void releaseGpu();
  void drawLayers(const QSize& pixels, float aspect);
  void drawLegend(QPainter& painter, const QSize& size) const;
  bool sceneBounds(QVector3D& center, float& radius) const;
  bool sceneBox(QVector3D& lo, QVector3D& hi) const;

  std::map<QString, Layer> layers_;
  std::vector<std::unique_ptr<GpuLayer>> trash_;
  std::unique_ptr<QOpenGLShaderProgram> surfaceProgram_, linesProgram_, pointsProgram_, morphProgram_;
  TrackballCamera camera_;
  bool cameraSet_ = false;
  bool userMovedCamera_ = false;
  std::optional<LegendData> legend_;
  float morphT_ = 0.0f;
  bool morphChecker_ = false;
  int uploadCount_ = 0;
  QString glError_, glVersion_;
  QMetaObject::Connection contextConnection_;
  enum class Drag { None, Rotate, Pan } drag_ = Drag::None;
  ViewerTool* tool_ = nullptr;
};

} // namespace spheremorph::ui
