#pragma once
// The 2D sketch pane (thesis 3.3.1): draw strokes with the mouse or a pen
// (pressure from QTabletEvent) over an optional reference image; select and
// erase strokes. Coordinates are the sketch canvas's pixels (origin top-left),
// fitted into the widget; the pane never changes the document itself: it
// emits requests that the main window turns into undo commands.
#include <QElapsedTimer>
#include <QWidget>

#include "algorithms/core/polyline.h"
#include "algorithms/core/sketch.h"

namespace sb::app {

class Document;

class SketchPane : public QWidget {
  Q_OBJECT
public:
  enum class Tool { Draw, Select, Erase, Pick }; // Pick: a click reports its canvas point (anchor pairs)

  explicit SketchPane(Document* doc, QWidget* parent = nullptr);
  void setTool(Tool tool);
  Tool tool() const { return tool_; }
  const std::vector<int>& selection() const { return selection_; }
  void clearSelection();

  // Widget <-> canvas coordinates.
  QPointF toCanvas(const QPointF& widgetPos) const;
  QPointF toWidget(const Eigen::Vector2d& canvasPos) const;
  // The stroke nearest a canvas point within `radius` canvas pixels, or -1.
  int strokeAt(const QPointF& canvasPos, double radius) const;

  QSize sizeHint() const override { return {640, 640}; }

  // Faint guide lines under the strokes (the template's occluding contours in
  // the sketch camera, thesis Fig. 35), in canvas pixels.
  void setGuides(std::vector<Polyline2> guides);
  const std::vector<Polyline2>& guides() const { return guides_; }
  // Construction lines over the strokes (Sketch-to-Box: the inferred boxes' edges and the corners being clicked).
  void setOverlay(std::vector<Polyline2> lines);
  const std::vector<Polyline2>& overlay() const { return overlay_; }

signals:
  void strokeDrawn(const sb::Stroke& stroke);
  void eraseRequested(const std::vector<int>& strokeIndices);
  void selectionChanged();
  void canvasClicked(const QPointF& canvasPos); // Tool::Pick

protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void tabletEvent(QTabletEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

private:
  void begin(const QPointF& pos, double pressure);
  void extend(const QPointF& pos, double pressure);
  void finish();
  QRectF canvasRect() const;

  Document* doc_;
  Tool tool_ = Tool::Draw;
  bool drawing_ = false;
  sb::Stroke current_;
  QElapsedTimer clock_;
  std::vector<int> selection_;
  std::vector<Polyline2> guides_;
  std::vector<Polyline2> overlay_;
};

} // namespace sb::app
