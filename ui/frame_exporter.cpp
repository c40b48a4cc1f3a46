#include "ui/frame_exporter.h"

#include "ui/mesh_viewer.h"

#include <QBuffer>
#include <QDir>
#include <QSaveFile>

namespace spheremorph::ui {

QString pngFrameName(int index) { return QStringLiteral("frame_%1.png").arg(index, 4, 10, QLatin1Char('0')); }

FrameExporter::FrameExporter(MeshViewer* viewer, QString folder, int frames, QSize size, QObject* parent)
    : QObject(parent), viewer_(viewer), folder_(std::move(folder)), frames_(frames), size_(size) {
  turn_.setSingleShot(true);
  turn_.setInterval(0);
  connect(&turn_, &QTimer::timeout, this, &FrameExporter::next);
}

void FrameExporter::start() {
  savedT_ = viewer_->morphT();
  if (frames_ < 2 || size_.isEmpty()) {
    emit finished(false, tr("Choose at least 2 frames and a size."));
    return;
  }
  if (!QDir().mkpath(folder_)) {
    emit finished(false, tr("Could not create the folder %1.").arg(folder_));
    return;
  }
  turn_.start();
}

void FrameExporter::next() {
  if (cancelled_) {
    viewer_->setMorphT(savedT_);
    emit finished(false, tr("Export cancelled after %n frame(s); those are complete.", nullptr, index_));
    return;
  }
  viewer_->setMorphT(static_cast<float>(index_) / static_cast<float>(frames_ - 1));
  const QImage image = viewer_->renderImage(size_);
  const QString path = QDir(folder_).filePath(pngFrameName(index_));
  QSaveFile file(path);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  const bool ok = !image.isNull() && buffer.open(QIODevice::WriteOnly) && image.save(&buffer, "PNG") &&
                  file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() && file.commit();
  if (!ok) {
    viewer_->setMorphT(savedT_);
    emit finished(false, image.isNull() ? tr("Could not render frame %1 (no OpenGL).").arg(index_)
                                        : tr("Could not write %1: %2").arg(path, file.errorString()));
    return;
  }
  files_ << path;
  ++index_;
  emit progress(index_, frames_);
  if (index_ == frames_) {
    viewer_->setMorphT(savedT_);
    emit finished(true, tr("Wrote %1 frames to %2.").arg(frames_).arg(folder_));
    return;
  }
  turn_.start();
}

} // namespace spheremorph::ui
