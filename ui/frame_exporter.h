#pragma once
// Exporting the morph from the GUI: what to write (ExportRequest), and the rendered PNG frames,
// drawn one per event-loop turn so the window stays responsive and Cancel works.
#include "core/export/morph_export.h"

#include <QObject>
#include <QSize>
#include <QString>
#include <QTimer>

namespace spheremorph::ui {

class MeshViewer;

// What the export dialog asks for.
struct ExportRequest {
  QString folder;                    // created when missing
  int frames = 30;                   // >= 2; frame i is at t = i / (frames - 1)
  bool png = true;                   // rendered images frame_0000.png ...
  QSize size{1280, 720};             // of the PNG frames
  bool meshes = false;               // mesh frames frame_0000.obj / .ply
  core::FrameFormat meshFormat = core::FrameFormat::Obj;
  bool gltf = false;                 // morph.glb: A with B as a morph target
};

// Renders frames of the viewer's morph layer off screen and writes them atomically (QSaveFile).
class FrameExporter : public QObject {
  Q_OBJECT
public:
  FrameExporter(MeshViewer* viewer, QString folder, int frames, QSize size, QObject* parent = nullptr);
  // Starts writing; progress() and finished() follow from the event loop.
  void start();
  // Stops after the frame being written; the frames already written stay whole.
  void cancel() { cancelled_ = true; }
  [[nodiscard]] const QStringList& files() const { return files_; }

signals:
  void progress(int done, int total);
  // ok: every frame written; otherwise `message` says why not (cancelled or an I/O error).
  void finished(bool ok, const QString& message);

private:
  void next();
  MeshViewer* viewer_;
  QString folder_;
  int frames_;
  QSize size_;
  int index_ = 0;
  float savedT_ = 0;
  bool cancelled_ = false;
  QStringList files_;
  QTimer turn_;  // single-shot, 0 ms: runs next() on the next event-loop turn
};

// "frame_0007.png".
QString pngFrameName(int index);

} // namespace spheremorph::ui
