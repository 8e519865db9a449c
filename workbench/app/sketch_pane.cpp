#include "workbench/app/sketch_pane.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QTabletEvent>
#include <algorithm>
#include <cmath>

#include "workbench/app/document.h"

namespace sb::app {

SketchPane::SketchPane(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(240, 240);
  connect(doc_, &Document::sketchChanged, this, [this] {
    const int n = static_cast<int>(doc_->sketch().strokes.size());
    selection_.erase(std::remove_if(selection_.begin(), selection_.end(), [n](int i) { return i >= n; }), selection_.end());
    update();
  });
  connect(doc_, &Document::referenceImageChanged, this, qOverload<>(&QWidget::update));
}

void SketchPane::setTool(Tool tool) {
  tool_ = tool;
  setCursor(tool == Tool::Draw ? Qt::CrossCursor : tool == Tool::Erase ? Qt::PointingHandCursor : Qt::ArrowCursor);
}

void SketchPane::setOverlay(std::vector<Polyline2> lines) {
  overlay_ = std::move(lines);
  update();
}

void SketchPane::setGuides(std::vector<Polyline2> guides) {
  guides_ = std::move(guides);
  update();
}

void SketchPane::clearSelection() {
  selection_.clear();
  emit selectionChanged();
  update();
}

QRectF SketchPane::canvasRect() const {
  const auto& s = doc_->sketch();
  const double cw = s.canvasWidth, ch = s.canvasHeight;
  const double scale = std::min((width() - 8) / cw, (height() - 8) / ch);
  const double w = cw * scale, h = ch * scale;
  return {(width() - w) / 2.0, (height() - h) / 2.0, w, h};
}

QPointF SketchPane::toCanvas(const QPointF& p) const {
  const QRectF r = canvasRect();
  const double scale = r.width() / doc_->sketch().canvasWidth;
  return {(p.x() - r.left()) / scale, (p.y() - r.top()) / scale};
}

QPointF SketchPane::toWidget(const Eigen::Vector2d& c) const {
  const QRectF r = canvasRect();
  const double scale = r.width() / doc_->sketch().canvasWidth;
  return {r.left() + c.x() * scale, r.top() + c.y() * scale};
}

int SketchPane::strokeAt(const QPointF& c, double radius) const {
  const Eigen::Vector2d q(c.x(), c.y());
  int best = -1;
  double bestDist = radius;
  const auto& strokes = doc_->sketch().strokes;
  for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
    const auto& pts = strokes[static_cast<std::size_t>(i)].points;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      double d;
      if (k + 1 < pts.size()) { // distance to the segment
        const Eigen::Vector2d a = pts[k].position, b = pts[k + 1].position;
        const double len2 = (b - a).squaredNorm();
        const double t = len2 > 0 ? std::clamp((q - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
        d = (a + t * (b - a) - q).norm();
      } else {
        d = (pts[k].position - q).norm();
      }
      if (d <= bestDist) {
        bestDist = d;
        best = i;
      }
    }
  }
  return best;
}

void SketchPane::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(200, 203, 210));
  const QRectF r = canvasRect();
  p.fillRect(r, Qt::white);
  if (!doc_->referenceImage().isNull()) {
    p.setOpacity(0.45); // the thesis traces over a faded reference image
    p.drawImage(r, doc_->referenceImage());
    p.setOpacity(1.0);
  }
  p.setPen(QPen(QColor(150, 150, 160), 1));
  p.drawRect(r);
  if (!guides_.empty()) {
    p.setPen(QPen(QColor(86, 180, 233, 170), 1.5));
    for (const auto& g : guides_) {
      QPolygonF poly;
      for (const auto& q : g.points) poly << toWidget(q);
      if (g.closed && !poly.isEmpty()) poly << poly.front();
      p.drawPolyline(poly);
    }
  }
  if (!overlay_.empty()) {
    p.setPen(QPen(QColor(40, 90, 200), 1.5));
    for (const auto& g : overlay_) {
      QPolygonF poly;
      for (const auto& q : g.points) poly << toWidget(q);
      if (poly.size() == 1) p.drawEllipse(poly.front(), 3, 3);
      else p.drawPolyline(poly);
    }
  }
  const double scale = r.width() / doc_->sketch().canvasWidth;
  auto drawStroke = [&](const sb::Stroke& s, const QColor& color, double widthScale) {
    if (s.points.size() == 1) {
      p.setPen(Qt::NoPen);
      p.setBrush(color);
      p.drawEllipse(toWidget(s.points[0].position), 2.0 * widthScale, 2.0 * widthScale);
      return;
    }
    for (std::size_t k = 1; k < s.points.size(); ++k) {
      // Pen pressure modulates the width between 40% and 100%.
      const double w = (1.0 + 2.5 * (0.4 + 0.6 * s.points[k].pressure)) * widthScale * std::max(0.6, scale);
      p.setPen(QPen(color, w, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
      p.drawLine(toWidget(s.points[k - 1].position), toWidget(s.points[k].position));
    }
  };
  const auto& strokes = doc_->sketch().strokes;
  for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
    const bool selected = std::find(selection_.begin(), selection_.end(), i) != selection_.end();
    if (selected) drawStroke(strokes[static_cast<std::size_t>(i)], QColor(230, 159, 0, 160), 3.0);
    drawStroke(strokes[static_cast<std::size_t>(i)], QColor(20, 20, 30), 1.0);
  }
  if (drawing_) drawStroke(current_, QColor(0, 114, 178), 1.0);
  p.setPen(QColor(60, 60, 70));
  p.drawText(QRectF(r.left() + 6, r.top() + 4, r.width() - 12, 18), Qt::AlignLeft,
             tr("%1 strokes · %2").arg(strokes.size()).arg(tool_ == Tool::Draw ? tr("draw") : tool_ == Tool::Erase ? tr("erase") : tool_ == Tool::Pick ? tr("pick") : tr("select")));
}

void SketchPane::begin(const QPointF& pos, double pressure) {
  const QPointF c = toCanvas(pos);
  if (tool_ == Tool::Draw) {
    drawing_ = true;
    current_ = sb::Stroke();
    clock_.start();
    current_.points.push_back({{c.x(), c.y()}, 0.0, std::clamp(pressure, 0.0, 1.0)});
  } else if (tool_ == Tool::Pick) {
    emit canvasClicked(c);
  } else {
    const int hit = strokeAt(c, 10.0 / (canvasRect().width() / doc_->sketch().canvasWidth));
    if (tool_ == Tool::Erase) {
      if (hit >= 0) emit eraseRequested({hit});
    } else {
      selection_.clear();
      if (hit >= 0) selection_.push_back(hit);
      emit selectionChanged();
    }
  }
  update();
}

void SketchPane::extend(const QPointF& pos, double pressure) {
  if (!drawing_) return;
  const QPointF c = toCanvas(pos);
  const Eigen::Vector2d q(c.x(), c.y());
  if ((q - current_.points.back().position).norm() < 0.5) return; // sub-pixel jitter
  current_.points.push_back({q, clock_.nsecsElapsed() * 1e-9, std::clamp(pressure, 0.0, 1.0)});
  update();
}

void SketchPane::finish() {
  if (!drawing_) return;
  drawing_ = false;
  if (current_.points.size() >= 2) emit strokeDrawn(current_); // a click is not a stroke
  current_ = sb::Stroke();
  update();
}

void SketchPane::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) begin(e->position(), 1.0);
}
void SketchPane::mouseMoveEvent(QMouseEvent* e) {
  if (e->buttons() & Qt::LeftButton) extend(e->position(), 1.0);
}
void SketchPane::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) finish();
}

void SketchPane::tabletEvent(QTabletEvent* e) {
  switch (e->type()) {
  case QEvent::TabletPress: begin(e->position(), e->pressure()); break;
  case QEvent::TabletMove: extend(e->position(), e->pressure()); break;
  case QEvent::TabletRelease: finish(); break;
  default: break;
  }
  e->accept(); // no synthesized mouse events on top
}

void SketchPane::keyPressEvent(QKeyEvent* e) {
  if ((e->key() == Qt::Key_Delete || e->key() == Qt::Key_Backspace) && !selection_.empty()) {
    emit eraseRequested(selection_);
    selection_.clear();
    emit selectionChanged();
    return;
  }
  QWidget::keyPressEvent(e);
}

} // namespace sb::app
