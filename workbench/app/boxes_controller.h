#pragma once
// The Boxes workspace's controller (thesis chapter 5, the two-pane workflow
// of Fig. 65): the Boxes dock and menu and three kinds of interaction mode.
// Boxes are sketched in an orthographic sketch view (front, side or top) over
// the reference image, by their corners (Draw box by corners: clicks in the
// order F, G, E, B, H, C, A of Fig. 69) or as strokes along their edges (Draw
// box as strokes, Fig. 67); a new box joins the box it touches (5.3.1.8).
// They are posed along a line of action or aligned to a spline, refined into
// muscles retrieved from the database (5.3.2) and sculpted with strokes
// (a Sculpt tool: cut, break, stretch, bend, extrude). Every change is one
// SetBoxesCommand, so undo and redo cover all of it.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>
#include <Eigen/Core>
#include <vtkSmartPointer.h>

#include "algorithms/boxes/box_parts.h"
#include "algorithms/core/polyline.h"
#include "workbench/app/controller_host.h"

class QAction;
class QActionGroup;
class QDockWidget;
class QListWidget;
class QMenu;

namespace sb::app {

class BoxesController : public QObject {
  Q_OBJECT
public:
  explicit BoxesController(ControllerHost host);
  ~BoxesController() override;

  QDockWidget* dock() const { return dock_; }
  QMenu* menu() const { return menu_; }
  // The boxes' edges and joints in the sketch view, and the box being drawn, over the sketch.
  void appendOverlay(std::vector<sb::Polyline2>& lines) const;

  // Draw box by corners: clicks in the sketch pane give the corners in the
  // order F, G, E, B, H, C, A (Fig. 69: F the origin, G/E/B the ends of the
  // x/y/z edges); after the seventh (or Finish box, from four on) the 3D box
  // is inferred and added, undoably.
  void setBoxMode(bool on);
  bool addBoxCorner(const Eigen::Vector2d& canvasPx);
  // A clicked corner snaps to a corner of an existing box (in the sketch view)
  // or to a corner already placed, within 8 canvas pixels: boxes that share a
  // corner join exactly. Returns the snapped point (the input when nothing is near).
  Eigen::Vector2d snapBoxCorner(const Eigen::Vector2d& canvasPx) const;
  bool finishBox(); // Boxes > Finish box (Return): the corners or strokes drawn so far
  int pendingBoxCorners() const { return static_cast<int>(boxCorners_.size()); }
  // Draw box as strokes (Fig. 67): strokes in the sketch pane are a box's
  // edges, in any number and order; Finish box reads the box from them
  // (box_strokes.h), undoably. A drawing that is not one box is refused with
  // the reason and its strokes stay, to be completed.
  void setBoxStrokeMode(bool on);
  bool addBoxStroke(const sb::Polyline2& strokePx);
  int pendingBoxStrokes() const { return static_cast<int>(boxStrokes_.size()); }
  // The orthographic view the sketch pane shows the boxes in (Boxes > Sketch view).
  void setBoxView(sb::BoxView view);
  sb::BoxView boxView() const { return boxView_; }
  // Boxes > Pose boxes along the last stroke: the chain of connected boxes
  // between the stroke's ends (all boxes in order when none is connected)
  // posed along the sketch's last stroke (line of action, 5.3.1.8-5.3.1.9);
  // the boxes hanging off the chain follow. Undoable.
  bool poseBoxesAlongLastStroke();
  // Boxes > Align selected boxes to the last stroke: the spline alignment of 5.3.1.7 in the current sketch view.
  bool alignSelectedToLastStroke();
  // The dock's selection (part indices, ascending).
  std::vector<int> selectedParts() const;
  void selectParts(const std::vector<int>& parts);
  QListWidget* partList() const { return partList_; }
  // Muscle sculptor (5.3.2): for each selected box (every box when none is
  // selected) the best-matching muscle of the database (a choice of the top
  // five when interactive), fitted in by cage deformation.
  bool retrieveMuscles(bool askUser = true); // askUser false: the best match without the ranked choice
  bool deleteSelectedParts();
  bool copySelectedParts();   // copies beside the originals
  bool mirrorSelectedParts(); // mirrored copies across the symmetry plane of the root box
  bool joinSelectedParts();   // two selected parts into one solid
  // A sculpt operation with a stroke in sketch-pane pixels (cut with `second`:
  // the plane through both) on the selected part, or the one under the
  // stroke's start. With a Sculpt tool on, strokes in the sketch pane go here.
  bool sculptWithStroke(sb::SculptOp op, const sb::Polyline2& strokePx, const sb::Polyline2* second = nullptr);
  void setSculptTool(std::optional<sb::SculptOp> op, bool twoStrokes = false); // nullopt: no sculpt tool
  bool exportBoxyCharacter(const QString& path); // all parts' surfaces in one mesh file

private:
  ControllerHost host_;
  bool guarded(const QString& what, const std::function<void()>& fn) const { return host_.guarded(what, fn); }
  void log(const QString& text, bool error = false) const { host_.log(text, error); }
  class CornerMode;
  class StrokeBoxMode;
  class SculptMode;
  std::unique_ptr<CornerMode> cornerMode_;
  std::unique_ptr<StrokeBoxMode> strokeBoxMode_;
  std::vector<std::unique_ptr<SculptMode>> sculptModes_; // one per Sculpt tool entry

  void buildMenu();
  bool finishBoxFromStrokes();
  int sculptTarget(const sb::Polyline2& strokePx) const;
  void refreshBoxes();
  void refreshPartList();
  void refreshBoxMeshes();

  QDockWidget* dock_ = nullptr;
  QMenu* menu_ = nullptr;
  QListWidget* partList_ = nullptr;
  QActionGroup* viewActions_ = nullptr;
  std::map<char, Eigen::Vector2d> boxCorners_; // the box being clicked
  std::vector<sb::Polyline2> boxStrokes_;      // the box being drawn as strokes
  vtkSmartPointer<vtkActor> boxActor_, selectedBoxActor_;
  sb::BoxView boxView_ = sb::BoxView::Front;
};

} // namespace sb::app
