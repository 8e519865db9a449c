// The Boxes workspace's controller (boxes_controller.h).
#include "workbench/app/boxes_controller.h"

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QListWidget>
#include <QMainWindow>
#include <QMenu>
#include <QSignalBlocker>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "algorithms/boxes/box_strokes.h"
#include "algorithms/core/error.h"
#include "algorithms/core/sketch.h"
#include "algorithms/core/timer.h"
#include "datasets/muscles.h"
#include "workbench/app/commands.h"
#include "workbench/app/document.h"
#include "workbench/app/interaction_mode.h"
#include "workbench/app/sketch_pane.h"
#include "workbench/app/vtk_view_widget.h"
#include "workbench/app/workspaces.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/vtk_camera.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb::app {

namespace {
constexpr char kBoxClickOrder[] = {'F', 'G', 'E', 'B', 'H', 'C', 'A'};
const char* boxCornerHint(char c) {
  switch (c) {
  case 'F': return "F, the origin corner";
  case 'G': return "G, the end of the x edge";
  case 'E': return "E, the end of the y edge";
  case 'B': return "B, the end of the z edge";
  case 'H': return "H (x+y)";
  case 'C': return "C (x+z)";
  default: return "A (y+z)";
  }
}

// The workbench's muscles: MakeHuman's when the data sets hold it (datasets/muscles.h).
const std::vector<sb::MuscleEntry>& muscleDb() { return sb::defaultMuscleDatabase(); }

} // namespace

// Draw box by corners: clicks in the sketch pane are the box's corners.
class BoxesController::CornerMode : public InteractionMode {
public:
  explicit CornerMode(BoxesController* c) : c_(c) {}
  QString name() const override { return QObject::tr("draw box by corners"); }
  SketchInput sketchInput() const override { return SketchInput::Clicks; }
  void enter() override {
    c_->boxCorners_.clear();
    c_->host_.refreshSketchOverlay();
    c_->log(QObject::tr("box: click corner %1").arg(boxCornerHint('F')));
  }
  void leave() override {
    c_->boxCorners_.clear();
    c_->host_.refreshSketchOverlay();
  }
  void sketchClick(const Eigen::Vector2d& canvasPx) override { c_->addBoxCorner(canvasPx); }
  // Backspace takes the last corner back.
  bool key(const QKeyEvent& e) override {
    if (e.key() != Qt::Key_Backspace || c_->boxCorners_.empty()) return false;
    const char last = kBoxClickOrder[c_->boxCorners_.size() - 1];
    c_->boxCorners_.erase(last);
    c_->host_.refreshSketchOverlay();
    c_->log(QObject::tr("box: corner %1 taken back; click corner %2").arg(last).arg(boxCornerHint(last)));
    return true;
  }

private:
  BoxesController* c_;
};

// Draw box as strokes: strokes in the sketch pane are the box's edges.
class BoxesController::StrokeBoxMode : public InteractionMode {
public:
  explicit StrokeBoxMode(BoxesController* c) : c_(c) {}
  QString name() const override { return QObject::tr("draw box as strokes"); }
  SketchInput sketchInput() const override { return SketchInput::Strokes; }
  void enter() override {
    c_->boxStrokes_.clear();
    c_->host_.refreshSketchOverlay();
    c_->log(QObject::tr("box: draw its edges as strokes (the nine you see, in any order; over-sketching is fine), then Boxes > Finish box (Return)"));
  }
  void leave() override {
    c_->boxStrokes_.clear();
    c_->host_.refreshSketchOverlay();
  }
  bool stroke(const sb::Stroke& s) override {
    c_->addBoxStroke(sb::strokePolyline(s));
    return true;
  }
  // Backspace takes the last edge stroke back.
  bool key(const QKeyEvent& e) override {
    if (e.key() != Qt::Key_Backspace || c_->boxStrokes_.empty()) return false;
    c_->boxStrokes_.pop_back();
    c_->host_.refreshSketchOverlay();
    c_->log(QObject::tr("box: last stroke taken back (%1 left)").arg(c_->boxStrokes_.size()));
    return true;
  }

private:
  BoxesController* c_;
};

// A Sculpt tool: each stroke sculpts the selected part (or the one under the
// stroke); a two-stroke cut waits for its second stroke.
class BoxesController::SculptMode : public InteractionMode {
public:
  SculptMode(BoxesController* c, sb::SculptOp op, bool twoStrokes) : c_(c), op_(op), two_(twoStrokes) {}
  QString name() const override { return QString::fromLatin1(sb::sculptOpName(op_)); }
  sb::SculptOp op() const { return op_; }
  bool twoStrokes() const { return two_; }
  SketchInput sketchInput() const override { return SketchInput::Strokes; }
  void enter() override {
    pending_.reset();
    c_->log(QObject::tr("sculpt tool: %1%2; strokes in the sketch pane now sculpt the selected box (or the one under the stroke)")
                .arg(sb::sculptOpName(op_))
                .arg(two_ ? QObject::tr(" with two strokes") : QString()));
  }
  void leave() override { pending_.reset(); }
  bool stroke(const sb::Stroke& s) override {
    const sb::Polyline2 poly = sb::strokePolyline(s);
    if (op_ == sb::SculptOp::Cut && two_) {
      if (!pending_) {
        pending_ = poly;
        c_->log(QObject::tr("cut: now draw the second stroke"));
        return true;
      }
      const sb::Polyline2 first = *pending_;
      pending_.reset();
      c_->sculptWithStroke(sb::SculptOp::Cut, first, &poly);
      return true;
    }
    c_->sculptWithStroke(op_, poly);
    return true;
  }

private:
  BoxesController* c_;
  sb::SculptOp op_;
  bool two_;
  std::optional<sb::Polyline2> pending_;
};

BoxesController::BoxesController(ControllerHost host) : QObject(host.window), host_(std::move(host)) {
  cornerMode_ = std::make_unique<CornerMode>(this);
  strokeBoxMode_ = std::make_unique<StrokeBoxMode>(this);
  buildMenu();
  connect(host_.doc, &Document::boxesChanged, this, [this] { refreshBoxes(); });
}

BoxesController::~BoxesController() = default; // the window turns every mode off before its controllers go

void BoxesController::buildMenu() {
  // The parts of the boxy character, multi-selectable.
  partList_ = new QListWidget;
  partList_->setObjectName("partList");
  partList_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  dock_ = new QDockWidget(tr("Boxes"), host_.window);
  dock_->setObjectName("boxesDock");
  connect(partList_, &QListWidget::itemSelectionChanged, this, [this] { refreshBoxMeshes(); });

  QMenu* boxes = menu_ = new QMenu(tr("&Boxes"), host_.window);
  QMenu* viewMenu = boxes->addMenu(tr("Sketch view"));
  viewActions_ = new QActionGroup(this);
  for (sb::BoxView v : {sb::BoxView::Front, sb::BoxView::Side, sb::BoxView::Top}) {
    QAction* a = viewMenu->addAction(QString::fromLatin1(sb::boxViewName(v)));
    a->setCheckable(true);
    a->setChecked(v == sb::BoxView::Front);
    a->setData(static_cast<int>(v));
    viewActions_->addAction(a);
    connect(a, &QAction::triggered, this, [this, v] { setBoxView(v); });
  }
  QAction* corners = boxes->addAction(tr("Draw box by corners"));
  corners->setObjectName("boxMode");
  corners->setToolTip(tr("Click the corners F, G, E, B, H, C, A of a box in the sketch pane (thesis Fig. 69)"));
  host_.modes->bind(corners, cornerMode_.get());
  QAction* strokes = boxes->addAction(tr("Draw box as strokes"));
  strokes->setObjectName("boxStrokeMode");
  strokes->setToolTip(tr("Draw a box's edges as strokes in the sketch pane, in any order, then Finish box (Return) (thesis Fig. 67)"));
  host_.modes->bind(strokes, strokeBoxMode_.get());
  QAction* finish = boxes->addAction(tr("Finish box"), this, [this] { finishBox(); });
  finish->setShortcut(Qt::Key_Return);
  finish->setShortcutContext(Qt::WidgetWithChildrenShortcut); // Return in the sketch pane, not in the property editors
  host_.sketch->addAction(finish);
  boxes->addAction(tr("Connect boxes automatically"), this, [this] {
    guarded(tr("Connect boxes"), [&] {
      std::vector<sb::BoxPart> parts = host_.doc->boxes();
      const int n = sb::connectParts(parts, boxView_);
      host_.undo->push(new SetBoxesCommand(host_.doc, parts, tr("Connect boxes")));
      log(tr("%1 connections between %2 boxes").arg(n).arg(parts.size()));
    });
  });
  boxes->addAction(tr("Pose boxes along the last stroke"), this, [this] { poseBoxesAlongLastStroke(); });
  boxes->addAction(tr("Align selected boxes to the last stroke (spline)"), this, [this] { alignSelectedToLastStroke(); });
  boxes->addSeparator();
  boxes->addAction(tr("Retrieve muscle for the selected boxes"), this, [this] { retrieveMuscles(); });
  QMenu* sculpt = boxes->addMenu(tr("Sculpt tool"));
  const std::pair<QString, std::pair<sb::SculptOp, bool>> tools[] = {
      {tr("Cut (one stroke)"), {sb::SculptOp::Cut, false}}, {tr("Cut (two strokes)"), {sb::SculptOp::Cut, true}},
      {tr("Break"), {sb::SculptOp::Break, false}},         {tr("Stretch face"), {sb::SculptOp::Stretch, false}},
      {tr("Bend"), {sb::SculptOp::Bend, false}},           {tr("Extrude face"), {sb::SculptOp::Extrude, false}}};
  for (const auto& [label, tool] : tools) {
    sculptModes_.push_back(std::make_unique<SculptMode>(this, tool.first, tool.second));
    host_.modes->bind(sculpt->addAction(label), sculptModes_.back().get());
  }
  boxes->addAction(tr("Join the two selected parts"), this, [this] { joinSelectedParts(); });
  boxes->addSeparator();
  QAction* copy = boxes->addAction(tr("Copy selected"), this, [this] { copySelectedParts(); });
  copy->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
  boxes->addAction(tr("Mirror selected"), this, [this] { mirrorSelectedParts(); });
  QAction* del = boxes->addAction(tr("Delete selected"), this, [this] { deleteSelectedParts(); });
  del->setShortcut(QKeySequence::Delete);
  del->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  partList_->addAction(del);
  boxes->addAction(tr("Delete last box"), this, [this] {
    if (host_.doc->boxes().empty()) return;
    host_.undo->push(new SetBoxesCommand(host_.doc, sb::removeParts(host_.doc->boxes(), {static_cast<int>(host_.doc->boxes().size()) - 1}),
                                    tr("Delete box")));
  });
  boxes->addAction(tr("Clear boxes"), this, [this] {
    if (!host_.doc->boxes().empty()) host_.undo->push(new SetBoxesCommand(host_.doc, {}, tr("Clear boxes")));
  });
  boxes->addSeparator();
  boxes->addAction(tr("Export boxy character..."), this, [this] {
    const QString path = QFileDialog::getSaveFileName(host_.window, tr("Export boxy character"), QString(), tr("Meshes (*.obj *.ply *.stl *.off *.vtp)"));
    if (!path.isEmpty()) exportBoxyCharacter(path);
  });

  // The Boxes workspace's dock: the parts over the Boxes menu's tools.
  auto* panel = new QWidget;
  panel->setObjectName("boxesPanel");
  auto* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(0, 0, 0, 0);
  partList_->setMinimumHeight(90);
  layout->addWidget(new QLabel(tr("Parts")));
  layout->addWidget(partList_, 1);
  QWidget* buttons = actionButtons(boxes);
  buttons->setObjectName("boxesTools");
  layout->addWidget(buttons);
  dock_->setWidget(scrollable(panel));
}

void BoxesController::setBoxMode(bool on) {
  if (on) host_.modes->set(cornerMode_.get());
  else host_.modes->release(cornerMode_.get());
}

void BoxesController::setBoxStrokeMode(bool on) {
  if (on) host_.modes->set(strokeBoxMode_.get());
  else host_.modes->release(strokeBoxMode_.get());
}

bool BoxesController::addBoxStroke(const sb::Polyline2& strokePx) {
  if (strokePx.points.size() < 2) return false;
  boxStrokes_.push_back(strokePx);
  host_.refreshSketchOverlay();
  // Read as it grows (a few ms): say when the drawing already makes a whole box.
  QString state;
  try {
    const sb::BoxFromStrokes r = sb::boxFromStrokes(boxStrokes_);
    if (r.messages.empty()) state = tr(": reads as a box (%1 edges); Boxes > Finish box (Return) adds it").arg(r.edges.size());
  } catch (const sb::Error&) {
    // not a box yet: more edges to come
  }
  log(boxStrokes_.size() == 1 ? tr("box: 1 stroke; Boxes > Finish box (Return) reads the box once its edges are drawn%1").arg(state)
                              : tr("box: %1 strokes%2").arg(boxStrokes_.size()).arg(state));
  return true;
}

bool BoxesController::finishBoxFromStrokes() {
  return guarded(tr("Infer box from strokes"), [&] {
    if (boxStrokes_.empty()) throw sb::Error(sb::ErrorCode::InvalidSketch, "draw the box's edges as strokes first");
    sb::Timer t;
    const sb::BoxFromStrokes r = sb::boxFromStrokes(boxStrokes_); // refused: the strokes stay, to be completed
    const sb::BoxSolution& s = r.box;
    std::vector<sb::BoxPart> all = host_.doc->boxes();
    sb::BoxPart part;
    part.box = sb::boxToWorld(s, boxView_);
    all.push_back(part);
    const int parent = sb::connectPart(all, static_cast<int>(all.size()) - 1, boxView_);
    boxStrokes_.clear();
    host_.undo->push(new SetBoxesCommand(host_.doc, all, tr("Add box (drawn)")));
    QString notes;
    for (const auto& m : r.messages) notes += "; " + QString::fromStdString(m);
    log(tr("box %1 from %2 edges: %3 x %4 x %5 px, turned %6 deg, strokes %7 px off its edges%8%9%10 (%11 ms)")
            .arg(all.size())
            .arg(r.edges.size())
            .arg(s.lengths.x(), 0, 'f', 1)
            .arg(s.lengths.y(), 0, 'f', 1)
            .arg(s.lengths.z(), 0, 'f', 1)
            .arg(s.angleDeg, 0, 'f', 1)
            .arg(r.lineResidualPx, 0, 'f', 2)
            .arg(r.neckerAmbiguous ? tr(", all twelve edges drawn: read with its near corner lower on screen (Necker)") : QString())
            .arg(parent >= 0 ? tr(", joined to box %1").arg(parent + 1) : QString())
            .arg(notes)
            .arg(t.milliseconds(), 0, 'f', 1));
  });
}

void BoxesController::setBoxView(sb::BoxView view) {
  boxView_ = view;
  for (QAction* a : viewActions_->actions()) a->setChecked(a->data().toInt() == static_cast<int>(view));
  boxCorners_.clear();
  host_.refreshSketchOverlay();
  log(tr("sketch view: %1 (boxes, strokes and sculpting act in this orthographic view)").arg(sb::boxViewName(view)));
}

Eigen::Vector2d BoxesController::snapBoxCorner(const Eigen::Vector2d& px) const {
  constexpr double kSnapPx = 8.0;
  Eigen::Vector2d best = px;
  double bestDist = kSnapPx;
  const auto consider = [&](const Eigen::Vector2d& q) {
    const double d = (q - px).norm();
    if (d <= bestDist) {
      bestDist = d;
      best = q;
    }
  };
  for (const auto& part : host_.doc->boxes()) {
    const sb::BoxSolution b = sb::boxToView(part.box, boxView_);
    for (const auto& [label, q] : sb::projectBox(b.originPx, b.rotation, b.lengths)) consider(q);
  }
  for (const auto& [label, q] : boxCorners_) consider(q);
  return best;
}

bool BoxesController::addBoxCorner(const Eigen::Vector2d& clicked) {
  const char label = kBoxClickOrder[boxCorners_.size()];
  const Eigen::Vector2d px = snapBoxCorner(clicked);
  boxCorners_[label] = px;
  host_.refreshSketchOverlay();
  if (boxCorners_.size() == 7) return finishBox();
  log(tr("box: corner %1 placed; click corner %2%3")
          .arg(label)
          .arg(boxCornerHint(kBoxClickOrder[boxCorners_.size()]))
          .arg(boxCorners_.size() >= 4 ? tr(" or Boxes > Finish box (Return)") : QString()));
  return true;
}

bool BoxesController::finishBox() {
  if (host_.modes->isOn(strokeBoxMode_.get())) return finishBoxFromStrokes();
  const std::map<char, Eigen::Vector2d> corners = boxCorners_;
  boxCorners_.clear();
  host_.refreshSketchOverlay();
  return guarded(tr("Infer box"), [&] {
    if (corners.size() < 4) throw sb::Error(sb::ErrorCode::InvalidSketch, "a box needs at least its corners F, G, E and B");
    sb::Timer t;
    const sb::BoxInference b = sb::inferBox(corners);
    const sb::BoxSolution s = corners.size() >= 6 ? sb::fitBoxFromCorners(corners) : b.answer;
    std::vector<sb::BoxPart> all = host_.doc->boxes();
    sb::BoxPart part;
    part.box = sb::boxToWorld(s, boxView_);
    all.push_back(part);
    const int parent = sb::connectPart(all, static_cast<int>(all.size()) - 1, boxView_);
    host_.undo->push(new SetBoxesCommand(host_.doc, all, tr("Add box")));
    log(tr("box %1: %2 x %3 x %4 px, turned %5 deg, residual %6 px%7%8 (%9 ms)")
            .arg(all.size())
            .arg(s.lengths.x(), 0, 'f', 1)
            .arg(s.lengths.y(), 0, 'f', 1)
            .arg(s.lengths.z(), 0, 'f', 1)
            .arg(s.angleDeg, 0, 'f', 1)
            .arg(s.residualPx, 0, 'f', 2)
            .arg(b.status == sb::BoxStatus::Underdetermined ? tr(", underdetermined (an edge parallel to the view)") : QString())
            .arg(parent >= 0 ? tr(", joined to box %1").arg(parent + 1) : QString())
            .arg(t.milliseconds(), 0, 'f', 2));
  });
}

bool BoxesController::poseBoxesAlongLastStroke() {
  return guarded(tr("Pose boxes"), [&] {
    if (host_.doc->boxes().empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "draw the boxes of a chain first (Boxes > Draw box by corners)");
    if (host_.doc->sketch().strokes.empty()) throw sb::Error(sb::ErrorCode::InvalidSketch, "draw the line of action as a stroke first");
    sb::Timer t;
    const sb::PoseOutcome o = sb::poseParts(host_.doc->boxes(), sb::strokePolyline(host_.doc->sketch().strokes.back()), boxView_);
    host_.undo->push(new SetBoxesCommand(host_.doc, o.parts, tr("Pose boxes along the line of action")));
    log(tr("posed a chain of %1 boxes (%2 following) along the line of action: fit %3 px, %4 iterations, %5 ms")
            .arg(o.chain.size())
            .arg(o.followers)
            .arg(o.fit.fitErrorPx, 0, 'f', 2)
            .arg(o.fit.iterations)
            .arg(t.milliseconds(), 0, 'f', 1));
  });
}

bool BoxesController::alignSelectedToLastStroke() {
  return guarded(tr("Align boxes"), [&] {
    std::vector<int> chain = selectedParts();
    if (chain.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "select the boxes to align in the Boxes list first");
    if (host_.doc->sketch().strokes.empty()) throw sb::Error(sb::ErrorCode::InvalidSketch, "draw the spline as a stroke first");
    sb::Timer t;
    const sb::PoseOutcome o =
        sb::alignPartsToSpline(host_.doc->boxes(), chain, sb::strokePolyline(host_.doc->sketch().strokes.back()), boxView_);
    host_.undo->push(new SetBoxesCommand(host_.doc, o.parts, tr("Align boxes to a spline")));
    log(tr("aligned %1 boxes to the spline in the %2 view: fit %3 px (%4 ms)")
            .arg(chain.size())
            .arg(sb::boxViewName(boxView_))
            .arg(o.fit.fitErrorPx, 0, 'f', 2)
            .arg(t.milliseconds(), 0, 'f', 1));
  });
}

std::vector<int> BoxesController::selectedParts() const {
  std::vector<int> sel;
  for (int i = 0; i < partList_->count(); ++i)
    if (partList_->item(i)->isSelected()) sel.push_back(i);
  return sel;
}

void BoxesController::selectParts(const std::vector<int>& parts) {
  const QSignalBlocker block(partList_);
  partList_->clearSelection();
  for (int i : parts)
    if (i >= 0 && i < partList_->count()) partList_->item(i)->setSelected(true);
  refreshBoxMeshes();
}

bool BoxesController::retrieveMuscles(bool askUser) {
  return guarded(tr("Retrieve muscle"), [&] {
    if (host_.doc->boxes().empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "draw a box first (Boxes > Draw box by corners)");
    std::vector<int> targets = selectedParts();
    if (targets.empty())
      for (int i = 0; i < static_cast<int>(host_.doc->boxes().size()); ++i) targets.push_back(i);
    std::vector<sb::BoxPart> parts = host_.doc->boxes();
    const auto& db = muscleDb();
    sb::Timer t;
    QStringList done;
    for (int i : targets) {
      sb::BoxPart& p = parts[static_cast<std::size_t>(i)];
      const auto matches = sb::retrieveMuscles(db, p.box.lengths, "", 5);
      int pick = matches.front().entry;
      if (*host_.interactive && askUser && matches.size() > 1) { // the users asked for an easier retrieval (Table 5): a ranked choice
        QStringList names;
        for (const auto& m : matches)
          names << tr("%1  (distance %2)").arg(QString::fromStdString(db[static_cast<std::size_t>(m.entry)].name)).arg(m.distance, 0, 'f', 3);
        bool ok = false;
        const QString chosen = QInputDialog::getItem(host_.window, tr("Retrieve muscle"), tr("Muscle for box %1:").arg(i + 1), names, 0, false, &ok);
        if (!ok) continue;
        pick = matches[static_cast<std::size_t>(names.indexOf(chosen))].entry;
      }
      const sb::MuscleEntry& e = db[static_cast<std::size_t>(pick)];
      p.shape = sb::fitMuscleIntoBox(e, p.box);
      p.muscle = e.name;
      done << QString::fromStdString(e.name);
    }
    if (done.isEmpty()) return;
    host_.undo->push(new SetBoxesCommand(host_.doc, parts, tr("Retrieve muscle")));
    log(tr("muscles fitted by cage deformation: %1 (database: %2; %3 ms)")
            .arg(done.join(", "))
            .arg(QString::fromStdString(db.front().source.rfind("makehuman", 0) == 0 ? "fitted to MakeHuman" : "procedural"))
            .arg(t.milliseconds(), 0, 'f', 1));
  });
}

bool BoxesController::deleteSelectedParts() {
  return guarded(tr("Delete boxes"), [&] {
    const std::vector<int> sel = selectedParts();
    if (sel.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "select the boxes to delete in the Boxes list first");
    host_.undo->push(new SetBoxesCommand(host_.doc, sb::removeParts(host_.doc->boxes(), sel), tr("Delete %n box(es)", nullptr, int(sel.size()))));
  });
}

bool BoxesController::copySelectedParts() {
  return guarded(tr("Copy boxes"), [&] {
    const std::vector<int> sel = selectedParts();
    if (sel.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "select the boxes to copy in the Boxes list first");
    std::vector<sb::BoxPart> parts = host_.doc->boxes();
    const std::vector<int> added = sb::copyParts(parts, sel, Eigen::Vector3d(20, -20, 0));
    host_.undo->push(new SetBoxesCommand(host_.doc, parts, tr("Copy %n box(es)", nullptr, int(sel.size()))));
    selectParts(added);
  });
}

bool BoxesController::mirrorSelectedParts() {
  return guarded(tr("Mirror boxes"), [&] {
    const std::vector<int> sel = selectedParts();
    if (sel.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "select the boxes to mirror in the Boxes list first");
    std::vector<sb::BoxPart> parts = host_.doc->boxes();
    // The symmetry plane: the vertical plane through the centre of the root of the first selected box.
    int root = sel.front();
    for (std::size_t guard = 0; parts[static_cast<std::size_t>(root)].parent >= 0 && guard < parts.size(); ++guard)
      root = parts[static_cast<std::size_t>(root)].parent;
    const sb::BoxSolution& rb = parts[static_cast<std::size_t>(root)].box;
    const double planeX = rb.originPx.x() + (rb.rotation * (0.5 * rb.lengths)).x();
    const std::vector<int> added = sb::copyParts(parts, sel, Eigen::Vector3d::Zero());
    for (int i : added) parts[static_cast<std::size_t>(i)] = sb::mirrorPart(parts[static_cast<std::size_t>(i)], planeX);
    host_.undo->push(new SetBoxesCommand(host_.doc, parts, tr("Mirror %n box(es)", nullptr, int(sel.size()))));
    selectParts(added);
    log(tr("mirrored %1 boxes across x = %2 (the centre of box %3)").arg(sel.size()).arg(planeX, 0, 'f', 1).arg(root + 1));
  });
}

bool BoxesController::joinSelectedParts() {
  return guarded(tr("Join"), [&] {
    const std::vector<int> sel = selectedParts();
    if (sel.size() != 2) throw sb::Error(sb::ErrorCode::InvalidArgument, "select exactly two parts to join in the Boxes list");
    sb::SculptRequest rq;
    rq.op = sb::SculptOp::Join;
    rq.target = sel[0];
    rq.other = sel[1];
    sb::Timer t;
    const sb::SculptOutcome o = sb::sculptParts(host_.doc->boxes(), rq);
    host_.undo->push(new SetBoxesCommand(host_.doc, o.parts, tr("Sculpt: join")));
    log(tr("%1 (%2 ms)").arg(QString::fromStdString(o.summary)).arg(t.milliseconds(), 0, 'f', 1));
  });
}

int BoxesController::sculptTarget(const sb::Polyline2& strokePx) const {
  const std::vector<int> sel = selectedParts();
  if (sel.size() == 1) return sel.front();
  return sb::partNearest(host_.doc->boxes(), strokePx.points.front(), boxView_);
}

bool BoxesController::sculptWithStroke(sb::SculptOp op, const sb::Polyline2& strokePx, const sb::Polyline2* second) {
  return guarded(tr("Sculpt (%1)").arg(sb::sculptOpName(op)), [&] {
    if (host_.doc->boxes().empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "there is no box to sculpt: draw one first");
    if (strokePx.points.size() < 2) throw sb::Error(sb::ErrorCode::InvalidSketch, "the sculpt stroke needs two points or more");
    sb::SculptRequest rq;
    rq.op = op;
    rq.target = sculptTarget(strokePx);
    rq.stroke = strokePx;
    if (second) rq.second = *second;
    rq.view = boxView_;
    sb::Timer t;
    const sb::SculptOutcome o = sb::sculptParts(host_.doc->boxes(), rq);
    host_.undo->push(new SetBoxesCommand(host_.doc, o.parts, tr("Sculpt: %1").arg(sb::sculptOpName(op))));
    log(tr("box %1: %2 (%3 ms)").arg(rq.target + 1).arg(QString::fromStdString(o.summary)).arg(t.milliseconds(), 0, 'f', 1));
  });
}

void BoxesController::setSculptTool(std::optional<sb::SculptOp> op, bool twoStrokes) {
  if (!op) {
    for (const auto& m : sculptModes_) host_.modes->release(m.get());
    return;
  }
  for (const auto& m : sculptModes_)
    if (m->op() == *op && m->twoStrokes() == (twoStrokes && *op == sb::SculptOp::Cut)) return host_.modes->set(m.get());
  log(tr("no sculpt tool %1%2").arg(sb::sculptOpName(*op)).arg(twoStrokes ? tr(" with two strokes") : QString()), true);
}

bool BoxesController::exportBoxyCharacter(const QString& path) {
  return guarded(tr("Export boxy character"), [&] {
    if (host_.doc->boxes().empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "there are no boxes to export");
    std::vector<sb::TriMesh> meshes;
    for (const auto& p : host_.doc->boxes()) meshes.push_back(sb::partMesh(p));
    const sb::TriMesh all = sb::concatenateMeshes(meshes);
    sb::writeMesh(all, path.toStdString());
    log(tr("exported %1 parts (%2 triangles) to %3").arg(meshes.size()).arg(all.faceCount()).arg(path));
  });
}

void BoxesController::appendOverlay(std::vector<sb::Polyline2>& lines) const {
  static const std::pair<char, char> edges[] = {{'F', 'G'}, {'F', 'E'}, {'F', 'B'}, {'G', 'H'}, {'G', 'C'}, {'E', 'H'},
                                                {'E', 'A'}, {'B', 'C'}, {'B', 'A'}, {'H', 'D'}, {'C', 'D'}, {'A', 'D'}};
  const auto& parts = host_.doc->boxes();
  std::vector<Eigen::Vector2d> centres;
  for (const auto& part : parts) {
    const sb::BoxSolution b = sb::boxToView(part.box, boxView_);
    const auto px = sb::projectBox(b.originPx, b.rotation, b.lengths);
    for (const auto& [u, v] : edges) {
      sb::Polyline2 l;
      l.points = {px.at(u), px.at(v)};
      lines.push_back(l);
    }
    centres.push_back(0.5 * (px.at('F') + px.at('D')));
  }
  for (std::size_t i = 0; i < parts.size(); ++i) // the connections (joints), centre to centre
    if (parts[i].parent >= 0 && parts[i].parent < static_cast<int>(parts.size())) {
      sb::Polyline2 l;
      l.points = {centres[static_cast<std::size_t>(parts[i].parent)], centres[i]};
      lines.push_back(l);
    }
  for (const auto& [c, p] : boxCorners_) { // the corners clicked so far, and their edges to F
    sb::Polyline2 l;
    l.points = {p};
    lines.push_back(l);
    if (c != 'F' && boxCorners_.count('F') && (c == 'G' || c == 'E' || c == 'B')) {
      sb::Polyline2 e;
      e.points = {boxCorners_.at('F'), p};
      lines.push_back(e);
    }
  }
  for (const auto& s : boxStrokes_) lines.push_back(s); // the box being drawn
}

void BoxesController::refreshPartList() {
  const std::vector<int> keep = selectedParts();
  const QSignalBlocker block(partList_);
  const auto& parts = host_.doc->boxes();
  const bool sameCount = partList_->count() == static_cast<int>(parts.size());
  partList_->clear();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& p = parts[i];
    QString text = tr("%1  %2  %3 x %4 x %5")
                       .arg(i + 1)
                       .arg(p.muscle.empty() ? (p.shape.faceCount() > 0 ? tr("sculpted box") : tr("box")) : QString::fromStdString(p.muscle))
                       .arg(p.box.lengths.x(), 0, 'f', 0)
                       .arg(p.box.lengths.y(), 0, 'f', 0)
                       .arg(p.box.lengths.z(), 0, 'f', 0);
    if (p.parent >= 0) text += tr("  (joined to %1)").arg(p.parent + 1);
    partList_->addItem(text);
  }
  if (sameCount)
    for (int i : keep) partList_->item(i)->setSelected(true);
}

void BoxesController::refreshBoxMeshes() {
  if (!boxActor_) boxActor_ = host_.addSceneActor(0.55, 0.75, 0.95);
  if (!selectedBoxActor_) selectedBoxActor_ = host_.addSceneActor(0.98, 0.62, 0.25); // the selection, orange as in Fig. 72
  // World (front view frame pixels) -> scene, through the sketch camera (else the 3D view's at the canvas size), at the focal depth.
  const sb::Sketch& sk = host_.doc->sketch();
  host_.view->renderer()->ResetCameraClippingRange();
  const sb::Camera cam = sk.camera ? *sk.camera
                                   : sb::cameraFromVtk(host_.view->renderer()->GetActiveCamera(), sk.canvasWidth, sk.canvasHeight);
  const double focal = (cam.focalPoint - cam.position).norm();
  const double pixel = cam.orthographic ? 2.0 * cam.parallelScale / cam.height
                                        : 2.0 * focal * std::tan(cam.viewAngleDeg * M_PI / 360.0) / cam.height;
  std::vector<sb::TriMesh> plain, selected;
  const std::vector<int> sel = selectedParts();
  for (std::size_t i = 0; i < host_.doc->boxes().size(); ++i) {
    sb::TriMesh m = sb::partMesh(host_.doc->boxes()[i]);
    for (int v = 0; v < m.vertexCount(); ++v)
      m.V.row(v) = cam.unproject(Eigen::Vector2d(m.V(v, 0), -m.V(v, 1)), focal - m.V(v, 2) * pixel).transpose();
    (std::find(sel.begin(), sel.end(), static_cast<int>(i)) != sel.end() ? selected : plain).push_back(std::move(m));
  }
  vtkPolyDataMapper::SafeDownCast(boxActor_->GetMapper())->SetInputData(sb::toPolyData(sb::concatenateMeshes(plain)));
  vtkPolyDataMapper::SafeDownCast(selectedBoxActor_->GetMapper())->SetInputData(sb::toPolyData(sb::concatenateMeshes(selected)));
  boxActor_->SetVisibility(!plain.empty());
  selectedBoxActor_->SetVisibility(!selected.empty());
  host_.view->update();
}

void BoxesController::refreshBoxes() {
  refreshPartList();
  host_.refreshSketchOverlay();
  refreshBoxMeshes();
}

} // namespace sb::app
