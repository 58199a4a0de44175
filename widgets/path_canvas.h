// The square canvas of the washing path in canonical space: shows the chosen path, the planned motion
// around sensitive areas, and lets the carer draw their own path or add sensitive areas.
#pragma once

#include "widgets/routine_document.h"

#include <QElapsedTimer>
#include <QWidget>

namespace bath {

class PathCanvas : public QWidget {
  Q_OBJECT
 public:
  enum class Mode { View = 0, Draw, AddArea };

  explicit PathCanvas(QWidget* parent = nullptr);

  void setMode(Mode mode);
  // What to do in a mode, in plain words (shown under the canvas, never over the path); empty in View.
  static QString hint(Mode mode);
  Mode mode() const { return mode_; }
  // The path as chosen (library or learned from a drawing), canonical points.
  void setPath(const QVector<QPointF>& points);
  // The motion the controller will actually make (goes around sensitive areas); may be empty.
  void setPlanned(const QVector<QPointF>& points);
  void setSensitiveAreas(const QVector<SensitiveArea>& areas);
  const QVector<QPointF>& path() const { return path_; }

  QSize sizeHint() const override { return {230, 230}; }
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int w) const override { return w; }

  // Canvas pixel <-> canonical point (y grows downwards, as in the image).
  QPointF toCanonical(const QPointF& pixel) const;
  QPointF toPixel(const QPointF& canonical) const;

 signals:
  void drawingFinished(const QVector<QPointF>& points, const QVector<double>& times_s);
  void areaAdded(const SensitiveArea& area);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  QRectF square() const;

  Mode mode_ = Mode::View;
  QVector<QPointF> path_;
  QVector<QPointF> planned_;
  QVector<SensitiveArea> areas_;
  QVector<QPointF> stroke_;
  QVector<double> stroke_times_s_;
  QElapsedTimer stroke_clock_;
  bool dragging_ = false;
  SensitiveArea pending_area_;
};

// A small picture of a path for the gallery.
QPixmap pathThumbnail(const QVector<QPointF>& points, const QSize& size);

}  // namespace bath
