#pragma once
// The Template workspace's controller (thesis chapter 3): the Template dock
// and menu, the "Deformation: MVC vs LME vs ARAP" panel of the Evaluation
// dock and the comparison window, the sketch camera's occluding contours as
// guides (under the sketch and on the mesh, Fig. 35), and three interaction
// modes. The sketch camera is the 3D view's camera (Sketch in this view);
// strokes drawn along the silhouette deform the template (Deform to sketch:
// MVC, LME or ARAP through the template pipeline), or the whole online phase
// runs from the sketch (Model from sketch: placement, the skeleton step,
// automatic guided contours, the final deformation; thesis 3.2, Fig. 16).
// The user may guide it: Draw guided contour (a left drag over the mesh,
// 3.3.3), Add anchor pairs (3.3.4) and Pair joints (3.3.5.1: a click in the
// sketch, then near a template joint in the 3D view). After an LME
// deformation its handles stay editable: Ctrl+drag in the 3D view re-solves
// from the stored factorisation. Everything is undoable.
#include <functional>
#include <memory>
#include <vector>

#include <QObject>
#include <QString>
#include <Eigen/Core>
#include <vtkSmartPointer.h>

#include "algorithms/core/camera.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/tri_mesh.h"
#include "workbench/app/controller_host.h"

class QAction;
class QDialog;
class QDockWidget;
class QLabel;
class QMenu;
class QMouseEvent;
class QTableWidget;
class vtkPolyData;
class vtkSbHandleDeform;

namespace sb {
struct GalleryColumn;
struct Rig;
struct Session;
struct TemplatePipelineOptions;
class OffscreenRenderer;
} // namespace sb

namespace sb::app {

class ChartView;
class InteractionMode;

class TemplateController : public QObject {
  Q_OBJECT
public:
  explicit TemplateController(ControllerHost host);
  ~TemplateController() override;

  QDockWidget* dock() const { return dock_; }
  QMenu* menu() const { return menu_; }
  // The 3D view's default mouse handling when no tool takes it: Ctrl+drag of LME handles.
  InteractionMode* viewFallback() const;

  // Template > Sketch in this view: the sketch camera is the 3D view's camera (undoable).
  bool useViewAsSketchCamera();
  bool deformToSketch(const QString& method); // "mvc", "lme" or "arap"; undoable
  // The whole online phase from the sketch (model_from_sketch.h): the shown
  // template placed under the sketch from the 3D view's direction, the
  // skeleton step, automatic guided contours and the final deformation; one
  // undo step restores sketch, curves, joint pairs and mesh.
  bool modelFromSketch(const QString& method);
  struct ModelRunSummary {
    double iou = 0, fitMeanPx = 0, totalMs = 0;
    int curves = 0, jointPairs = 0, flippedFaces = 0;
  };
  const ModelRunSummary& lastModelRun() const { return lastModelRun_; }
  // All three side by side (evaluation/deformation_comparison.h): the table,
  // timing chart and 3D view of the Deformation tab, and the comparison window.
  bool compareDeformations();
  // The sketch, its guided contours and anchors as a session file, repeatable with `sketchbench deform --session`.
  bool exportSession(const QString& path);
  ChartView* deformationChart() const { return deformChart_; }
  QTableWidget* deformationTable() const { return deformTable_; }
  VtkViewWidget* comparisonView() const { return compareView_; }
  // The comparison window (template + sketch, MVC, LME, ARAP from the session's view, close up and from the side).
  QDialog* comparisonWindow() const { return compareWindow_; }
  QLabel* comparisonGallery() const { return compareGallery_; }

  // Guided contours and anchor pairs, drawn by the user; both undoable, and
  // the deformations use them (strokes without a drawn contour get the automatic one).
  bool addGuidedContour(const sb::Polyline2& viewPixels);                      // 3D-view pixels, y down
  bool addAnchorPair(const Eigen::Vector2d& sketchPx, const Eigen::Vector2d& viewPx); // sketch canvas, 3D-view pixels
  void setGuidedContourMode(bool on);
  void setAnchorMode(bool on);
  void setAutomaticJoints(bool on); // Template > Automatic joint pairs: the skeleton step with pairs from the sketch skeleton
  // Pair joints: a click in the sketch pane places a sketch joint, a click
  // near a template joint in the 3D view (the rig's, or the curve skeleton's
  // for meshes without one) pairs them. Undoable; deformations then start
  // with the skeleton step.
  void setJointMode(bool on);
  bool addJointPair(const Eigen::Vector2d& sketchPx, const Eigen::Vector2d& viewPx);
  const sb::Rig* pairingRig() const; // the rig joints are paired with (null before the joint mode first ran)
  // Template > Open MakeHuman template: "VARIANT[@TRIANGLES]" generated from the
  // MakeHuman data (SKETCHBENCH_DATASETS or ../shared/datasets) with its rig.
  bool openMakeHumanTemplate(const QString& spec);

  // The LME handles that stay editable after an LME deformation.
  int handleCount() const;
  Eigen::Vector3d handleTarget(int handle) const;
  bool dragHandle(int handle, const Eigen::Vector3d& target); // solve + one undo step
  int handleFactorisations() const;                           // set-ups of the interactive editor

private:
  ControllerHost host_;
  bool guarded(const QString& what, const std::function<void()>& fn) const { return host_.guarded(what, fn); }
  void log(const QString& text, bool error = false) const { host_.log(text, error); }
  class GuidedContourMode;
  class PairingMode;
  class HandleDragMode;
  std::unique_ptr<GuidedContourMode> guidedContourMode_;
  std::unique_ptr<PairingMode> anchorPairMode_, jointPairMode_;
  std::unique_ptr<HandleDragMode> handleDragMode_;
  bool handleDragEvent(const QMouseEvent& e);

  void buildMenu();
  void buildDeformationPanel();
  sb::Camera viewCamera() const; // the 3D view's camera, in its device pixels
  sb::Session sessionFromSketch(const sb::TriMesh& mesh);
  sb::TemplatePipelineOptions pipelineOptions(const std::string& method) const;
  const sb::Rig& templateRig(); // the document's rig, or the curve skeleton
  void refreshGuides();
  void refreshGuidedCurves();
  void refreshJointMarkers();
  void setUpHandleEditor(const sb::TriMesh& rest, vtkPolyData* handles);
  void moveHandle(int handle, const Eigen::Vector3d& target); // solve only, shows the result
  void dropHandleEditor();
  void showComparisonWindow(const std::vector<sb::GalleryColumn>& columns, const sb::Session& session);

  QDockWidget* dock_ = nullptr;
  QMenu* menu_ = nullptr;
  QAction* autoJoints_ = nullptr;
  ChartView* deformChart_ = nullptr;
  QTableWidget* deformTable_ = nullptr;
  VtkViewWidget* compareView_ = nullptr;
  QDialog* compareWindow_ = nullptr;
  QLabel* compareGallery_ = nullptr;
  std::unique_ptr<sb::OffscreenRenderer> galleryRenderer_;
  ModelRunSummary lastModelRun_;
  std::shared_ptr<const sb::Rig> curveRig_; // the curve skeleton of the shown mesh, built on demand
  vtkSmartPointer<vtkSbHandleDeform> handleEditor_;
  vtkSmartPointer<vtkPolyData> editHandles_;
  vtkSmartPointer<vtkActor> handleActor_, jointActor_, guidedActor_;
  vtkSmartPointer<vtkActor> contourActor_; // the sketch camera's occluding contours on the mesh
  int draggedHandle_ = -1;
  int lastUndoIndex_ = 0;
};

} // namespace sb::app
