#pragma once
// The workbench window: sketch pane and 3D view side by side, dockable
// pipeline browser, generated property panel, evaluation charts, undo
// history and log. Owns no algorithm code: it assembles pipelines and turns
// user actions into undo commands.
#include <map>
#include <memory>
#include <optional>

#include <QMainWindow>
#include <QTimer>
#include <Eigen/Core>
#include <vtkSmartPointer.h>

#include <opencv2/core.hpp>

#include "algorithms/boxes/box_parts.h"
#include "algorithms/primitives/primitive_editing.h"
#include "algorithms/core/camera.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/progress.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "workbench/app/status_progress.h"
#include "workbench/filters/property_table.h"

namespace sb {
struct RetrievalHit;
}

class QUndoStack;
class QTreeWidget;
class QTreeWidgetItem;
class QPlainTextEdit;
class QTableWidget;
class QTabWidget;
class QActionGroup;
class QListWidget;
class QCheckBox;
class QDialog;
class QDockWidget;
class QMenu;
class QLabel;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
namespace sb {
struct IndexParams;
struct Rig;
struct Session;
struct TemplatePipelineOptions;
struct GalleryColumn;
class OffscreenRenderer;
}
class vtkActor;
class vtkPolyData;
class vtkSbHandleDeform;
class vtkPolyDataMapper;

namespace sb::app {

class Document;
class SketchPane;
class VtkViewWidget;
class PropertyPanel;
class PipelineController;
class RetrievalController;
class ScenarioPlayer;
class ChartView;
class Workspaces;
enum class Workspace;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // false: errors go to the log only (tests, --screenshot runs); no modal dialogs.
  void setInteractive(bool interactive) { interactive_ = interactive; }

  // Workspaces (workspaces.h): Template, Hybrid, Boxes, Retrieval, each with
  // its docks and tools. Switching ends the interaction mode of the one left.
  Workspaces* workspaces() const { return workspaces_; }
  void setWorkspace(Workspace ws);
  Workspace workspace() const;
  // Keeps the window's arrangement per user (QSettings; a settings file for
  // tests) and restores the last one now. Off by default: tests and scripted
  // runs start from the default layout.
  void enableLayoutPersistence(const QString& settingsFile = {});
  // Sizes and places the window inside its screen's available area (frame included).
  void fitToScreen();

  // Each returns false (and reports why) when it failed; nothing is lost then.
  bool openProject(const QString& path);
  bool saveProjectAs(const QString& path);
  bool openMesh(const QString& path);
  bool openReferenceImage(const QString& path);
  bool exportMesh(const QString& path);

  void log(const QString& text, bool error = false);
  QString logText() const; // the log panel's text

  // Template modelling (thesis 3.3): the sketch camera is the 3D view's camera;
  // strokes drawn along the silhouette shown under the sketch deform the mesh.
  bool useViewAsSketchCamera();
  // Looks at the mesh from `camera`'s direction and up (the project's view camera; the scenario player).
  void lookFrom(const sb::Camera& camera);
  bool deformToSketch(const QString& method); // "mvc", "lme" or "arap"; undoable
  // The whole online phase from the sketch (model_from_sketch.h):
  // the shown template placed under the sketch from the 3D view's direction,
  // the skeleton step, automatic guided contours and the final deformation;
  // one undo step restores sketch, curves, joint pairs and mesh.
  bool modelFromSketch(const QString& method);
  struct ModelRunSummary {
    double iou = 0, fitMeanPx = 0, totalMs = 0;
    int curves = 0, jointPairs = 0, flippedFaces = 0;
  };
  const ModelRunSummary& lastModelRun() const { return lastModelRun_; }
  bool compareDeformations();                 // all three, side by side, timings in the Deformation tab
  // The sketch, its guided contours and anchors as a session file, repeatable with `sketchbench deform --session`.
  bool exportSession(const QString& path);
  ChartView* deformationChart() const { return deformChart_; }

  // The thesis's guided contour (3.3.3) and anchor pairs (3.3.4), drawn by
  // the user: with Template > Draw guided contour on, a left drag in the 3D
  // view draws over the mesh; the stroke is picked onto the surface, fitted
  // with a cubic B-spline and given to the nearest sketch stroke. With
  // Template > Add anchor pairs on, a click on a sketch stroke then a click
  // near its guided contour in the 3D view adds a pair. Both undoable; the
  // deformations use them (strokes without a drawn contour get the automatic one).
  bool addGuidedContour(const sb::Polyline2& viewPixels);                      // 3D-view pixels, y down
  bool addAnchorPair(const Eigen::Vector2d& sketchPx, const Eigen::Vector2d& viewPx); // sketch canvas, 3D-view pixels
  void setGuidedContourMode(bool on);
  void setAnchorMode(bool on);
  void setAutomaticJoints(bool on); // Template > Automatic joint pairs: the skeleton step with pairs from the sketch skeleton
  // Template > Pair joints (thesis 3.3.5.1, "the user pairs joints"): a click in
  // the sketch pane places a sketch joint, a click near a template joint in the
  // 3D view (the rig's, or the curve skeleton's for meshes without one) pairs
  // them. Undoable; deformations then start with the skeleton step.
  void setJointMode(bool on);
  bool addJointPair(const Eigen::Vector2d& sketchPx, const Eigen::Vector2d& viewPx);
  const sb::Rig* pairingRig() const; // the rig joints are paired with (null before the joint mode first ran)
  // Template > Open MakeHuman template: "VARIANT[@TRIANGLES]" generated from the
  // MakeHuman data (SKETCHBENCH_DATASETS or ../shared/datasets) with its rig.
  bool openMakeHumanTemplate(const QString& spec);

  // Sketch-to-Box (thesis 5.3.1): with Boxes > Draw box by corners on, clicks
  // in the sketch pane give the corners in the order F, G, E, B, H, C, A
  // (Fig. 69: F the origin, G/E/B the ends of the x/y/z edges); after the
  // seventh (or Boxes > Finish box, from four on) the 3D box is inferred and
  // added, undoably, and shown in the 3D view.
  void setBoxMode(bool on);
  bool addBoxCorner(const Eigen::Vector2d& canvasPx);
  // A clicked corner snaps to a corner of an existing box (in the sketch view)
  // or to a corner already placed, within 8 canvas pixels: boxes that share a
  // corner join exactly. Returns the snapped point (the input when nothing is near).
  Eigen::Vector2d snapBoxCorner(const Eigen::Vector2d& canvasPx) const;
  bool finishBox();
  // A new box is joined automatically to the earlier box it touches in the
  // sketch view (5.3.1.8), its centre moved to that box's depth.
  // Boxes > Pose boxes along the last stroke: the chain of connected boxes
  // between the stroke's ends (all boxes in order when none is connected)
  // posed along the sketch's last stroke (line of action, 5.3.1.8-5.3.1.9);
  // the boxes hanging off the chain follow. Undoable.
  bool poseBoxesAlongLastStroke();
  // Boxes > Align selected boxes to the last stroke: the spline alignment of 5.3.1.7 in the current sketch view.
  bool alignSelectedToLastStroke();
  int pendingBoxCorners() const { return static_cast<int>(boxCorners_.size()); }
  // Boxes > Draw box as strokes (Fig. 67): strokes in the sketch pane are a
  // box's edges, in any number and order; Finish box (Return) reads the box
  // from them (box_strokes.h), undoably. A drawing that is not one box is
  // refused with the reason and its strokes stay, to be completed.
  void setBoxStrokeMode(bool on);
  bool addBoxStroke(const sb::Polyline2& strokePx);
  int pendingBoxStrokes() const { return static_cast<int>(boxStrokes_.size()); }
  // The orthographic view the sketch pane shows the boxes in (Boxes > Sketch view).
  void setBoxView(sb::BoxView view);
  sb::BoxView boxView() const { return boxView_; }
  // The Boxes dock's selection (part indices, ascending).
  std::vector<int> selectedParts() const;
  void selectParts(const std::vector<int>& parts);
  QListWidget* partList() const { return partList_; }
  // Muscle sculptor (5.3.2): Boxes > Retrieve muscle: for each selected box
  // (every box when none is selected) the best-matching muscle of the database
  // (a choice of the top five when interactive), fitted in by cage deformation.
  bool retrieveMuscles(bool askUser = true); // askUser false: the best match without the ranked choice
  bool deleteSelectedParts();
  bool copySelectedParts();   // copies beside the originals
  bool mirrorSelectedParts(); // mirrored copies across the symmetry plane of the root box
  bool joinSelectedParts();   // two selected parts into one solid
  // A sculpt operation with a stroke in sketch-pane pixels (cut with `second`:
  // the plane through both) on the selected part, or the one under the
  // stroke's start. With a tool chosen in Boxes > Sculpt tool, strokes drawn
  // in the sketch pane go here instead of into the sketch.
  bool sculptWithStroke(sb::SculptOp op, const sb::Polyline2& strokePx, const sb::Polyline2* second = nullptr);
  void setSculptTool(std::optional<sb::SculptOp> op, bool twoStrokes = false);
  bool exportBoxyCharacter(const QString& path); // all parts' surfaces in one mesh file

  // Hybrid modeller (thesis chapter 4, the workflow of Figs. 51-55). With a
  // tool chosen in Hybrid > Primitive tool, a stroke in the sketch pane adds a
  // generalized cylinder along it (radius from the Hybrid dock), or the
  // ellipsoid / box of its bounding box; a cylinder whose end touches another
  // primitive is connected to it. All undoable (SetPrimitivesCommand) and
  // saved in the project; Build base mesh shows their watertight union.
  void setPrimitiveTool(const QString& type); // "", "cylinder", "ellipsoid" or "box"
  QString primitiveTool() const { return primitiveTool_; }
  bool addPrimitiveFromStroke(const QString& type, const sb::Polyline2& strokePx);
  std::vector<int> selectedPrimitives() const;
  void selectPrimitives(const std::vector<int>& primitives);
  QListWidget* primitiveList() const { return primitiveList_; }
  bool mirrorSelectedPrimitives(); // across the symmetry plane (x of the centre) of the first unselected primitive
  bool deleteSelectedPrimitives();
  bool transformSelectedPrimitives(const Eigen::Vector3d& translation, double scale = 1.0, double angleDeg = 0.0);
  bool setPrimitiveSection(int primitive, int control, const Eigen::Vector3d& suSvTheta); // control -1: every section
  bool setPrimitiveSubdivisions(int primitive, int level);
  bool buildBaseMesh();
  // Vertex manipulation (4.3.1.4): with Hybrid > Edit vertices on, a click on
  // the shown mesh picks the vertex; the edits move its neighbourhood within
  // the dock's falloff radius. Each edit is one undo step.
  void setVertexEditMode(bool on);
  bool pickEditVertex(const Eigen::Vector3d& world);
  int editVertex() const { return editVertex_; }
  bool editVertices(const sb::FalloffTransform& transform);
  // Detail (4.3.2): a photo's relief by shape from shading (the dock's method
  // and parameters), previewed; painted regions of the shown mesh (clicks
  // with Hybrid > Paint detail region on: geodesic disks of the dock's radius,
  // the first click the relief's centre) receive it by detail transfer.
  bool openReliefPhoto(const QString& path);
  bool setReliefPhoto(const cv::Mat& gray8, const QString& label); // a photo already read (8-bit grey, black the background)
  // The dock's tool settings, as a user sets them before a stroke or a click.
  void setPrimitiveToolSettings(double radiusPx, int level);
  void setPaintRadius(double radius);
  void setReliefHeightScale(double scale);
  void setSfsOptions(const sb::ShapeFromShadingOptions& options); // the dock's shape-from-shading panel
  const sb::ShapeFromShadingOptions& sfsOptions() const { return sfsOptions_; }
  bool computeRelief();
  const sb::TriMesh& reliefMesh() const { return relief_; }
  QLabel* reliefPreview() const { return reliefPreview_; }
  StatusProgress* statusProgress() const { return progress_; }
  sb::PropertyTable& sfsProperties() { return sfsTable_; }
  void setPaintMode(bool on);

  // The Retrieval workspace's controller (retrieval_controller.h): index, live retrieval, precision-recall panel.
  RetrievalController* retrievalController() const { return retrieval_; }
  // File > Scenario: the scenario player (scenario_player.h).
  ScenarioPlayer* scenarioPlayer() const { return scenario_; }
  bool paintDetailAt(const Eigen::Vector3d& world);
  void clearPaint();
  int paintedVertexCount() const;
  bool transferDetail(double radius = 0); // radius <= 0: the painted region's (paintedRegionRadius)
  // The SFS parameter sweeps panel (Evaluation tab): "mu", "iterations", "omega" or "light".
  bool runSfsSweep(const QString& sweep);
  ChartView* sweepChart() const { return sweepChart_; }

  // After an LME deformation its handles stay editable: Ctrl+drag in the 3D
  // view (or dragHandle) moves one handle's target and re-solves from the
  // stored factorisation; each drag is one undo step.
  int handleCount() const;
  Eigen::Vector3d handleTarget(int handle) const;
  bool dragHandle(int handle, const Eigen::Vector3d& target); // solve + one undo step
  int handleFactorisations() const;                           // set-ups of the interactive editor
  VtkViewWidget* comparisonView() const { return compareView_; }
  QTableWidget* deformationTable() const { return deformTable_; }
  // The comparison window (template + sketch, MVC, LME, ARAP from the session's view, close up and from the side).
  QDialog* comparisonWindow() const { return compareWindow_; }
  QLabel* comparisonGallery() const { return compareGallery_; }

  Document* document() const { return doc_; }
  QUndoStack* undoStack() const { return undo_; }
  SketchPane* sketchPane() const { return sketch_; }
  VtkViewWidget* modelView() const { return view_; }
  PropertyPanel* propertyPanel() const { return properties_; }
  QTreeWidget* pipelineBrowser() const;
  PipelineController* pipelineController() const { return pipeline_; }
  ChartView* qualityChart() const { return qualityChart_; }
  QString autosavePath() const;
  bool writeAutosave(); // public for tests: what the timer does
  // Opens the autosave a crashed session left: the document belongs to the
  // project the autosave was taken from (untitled if none) and is unsaved, so
  // closing asks to save it and the autosave stays until then.
  bool recoverAutosave();

protected:
  void closeEvent(QCloseEvent* e) override;
  void showEvent(QShowEvent* e) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void buildActions();
  void buildDocks();
  void buildTemplateDock();
  void buildWorkspaces();
  void endInteractionModes();
  void showEvaluationPanel(QWidget* inside); // brings the evaluation tab holding this widget to the front
  Workspaces* workspaces_ = nullptr;
  QDockWidget* templateDock_ = nullptr;
  QDockWidget *boxesDock_ = nullptr, *hybridDock_ = nullptr;
  QDockWidget *pipelineDock_ = nullptr, *propertiesDock_ = nullptr, *historyDock_ = nullptr, *evaluationDock_ = nullptr,
              *logDock_ = nullptr;
  QMenu *templateMenu_ = nullptr, *viewMenu_ = nullptr;
  QAction* boxFinish_ = nullptr;
  bool shownOnce_ = false;
  void refreshMeshView(bool resetCamera);
  void refreshEvaluation();
  void refreshSketchChart();
  void refreshTitle();
  void storeViewCamera();
  void refreshGuides();
  sb::Session sessionFromSketch(const sb::TriMesh& mesh);
  void reportError(const QString& what, const std::exception& e);
  template <class Fn> bool guarded(const QString& what, Fn&& fn);

  Document* doc_;
  QUndoStack* undo_;
  SketchPane* sketch_;
  VtkViewWidget* view_;
  PropertyPanel* properties_;
  PipelineController* pipeline_ = nullptr; // the pipeline browser and the Filters menu
  QPlainTextEdit* log_;
  QTabWidget* evaluation_;
  ChartView* qualityChart_;
  QTableWidget* qualityTable_;
  ChartView* sketchChart_;
  ChartView* deformChart_;
  QTableWidget* deformTable_;
  VtkViewWidget* compareView_;
  QDialog* compareWindow_ = nullptr;
  std::unique_ptr<sb::OffscreenRenderer> galleryRenderer_;
  void showComparisonWindow(const std::vector<sb::GalleryColumn>& columns, const sb::Session& session);
  QLabel* compareGallery_ = nullptr;
  QTimer autosave_;
  bool interactive_ = true;
  void setUpHandleEditor(const sb::TriMesh& rest, vtkPolyData* handles);
  void moveHandle(int handle, const Eigen::Vector3d& target); // solve only, shows the result
  vtkSmartPointer<vtkSbHandleDeform> handleEditor_;
  vtkSmartPointer<vtkPolyData> editHandles_;
  vtkSmartPointer<vtkActor> handleActor_;
  int draggedHandle_ = -1;
  int lastUndoIndex_ = 0;
  void dropHandleEditor();
  sb::TriMesh dragStart_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;

  sb::Camera viewCamera() const; // the 3D view's camera, in its device pixels
  sb::TemplatePipelineOptions pipelineOptions(const std::string& method) const;
  void refreshGuidedCurves();
  void guidedModeToggled(bool on);
  void anchorModeToggled(bool on);
  QAction* guidedMode_ = nullptr;
  QAction* anchorMode_ = nullptr;
  QAction* autoJoints_ = nullptr;
  QAction* jointMode_ = nullptr;
  ModelRunSummary lastModelRun_;
  std::shared_ptr<const sb::Rig> curveRig_; // the curve skeleton of the shown mesh, built on demand
  const sb::Rig& templateRig();             // the document's rig, or the curve skeleton
  void jointModeToggled(bool on);
  void refreshJointMarkers();
  vtkSmartPointer<vtkActor> jointActor_;
  QAction* boxMode_ = nullptr;
  std::map<char, Eigen::Vector2d> boxCorners_; // the box being clicked
  QAction* boxStrokeMode_ = nullptr;
  std::vector<sb::Polyline2> boxStrokes_;      // the box being drawn as strokes
  bool finishBoxFromStrokes();
  vtkSmartPointer<vtkActor> boxActor_, selectedBoxActor_;
  void boxModeToggled(bool on);
  void refreshBoxes();
  void refreshBoxOverlay();
  void refreshBoxMeshes();
  void refreshPartList();
  void buildBoxMenu();
  void strokeFinished(const sb::Stroke& stroke);
  int sculptTarget(const sb::Polyline2& strokePx) const;
  sb::BoxView boxView_ = sb::BoxView::Front;
  QListWidget* partList_ = nullptr;
  QActionGroup* viewActions_ = nullptr;
  QActionGroup* sculptActions_ = nullptr;
  std::optional<sb::SculptOp> sculptTool_;
  bool sculptTwoStrokes_ = false;
  std::optional<sb::Polyline2> pendingCutStroke_;
  void applyModeTool();
  // Hybrid modeller state (main_window_hybrid.cpp).
  void buildHybridMenu();
  RetrievalController* retrieval_ = nullptr;
  ScenarioPlayer* scenario_ = nullptr;
  // Long work: a modal progress dialog with Cancel (none when not interactive,
  // e.g. under the GUI tests) and the ProgressFn that drives it.
  StatusProgress* progress_ = nullptr; // long work's progress and Cancel, in the status bar
  void lockForTask(bool busy);           // everything but the status bar, while a task shows progress
  // A surface actor in the 3D view (its own mapper, the given colour), for overlays such as boxes and primitives.
  vtkSmartPointer<vtkActor> addSceneActor(double r, double g, double b);
  void refreshPrimitives();
  void refreshPrimitiveList();
  void refreshPrimitiveMeshes();
  void refreshHybridMarkers();
  int nearestShownVertex(const Eigen::Vector3d& world) const;
  void appendPrimitiveOverlay(std::vector<sb::Polyline2>& lines) const;
  QString primitiveTool_;
  QListWidget* primitiveList_ = nullptr;
  QDoubleSpinBox *primRadius_ = nullptr, *falloffRadius_ = nullptr, *paintRadius_ = nullptr, *reliefScale_ = nullptr;
  QSpinBox* primLevel_ = nullptr;
  QComboBox* sweepChoice_ = nullptr;
  // Shape from shading's parameters, edited in a panel generated from its schema.
  sb::ShapeFromShadingOptions sfsOptions_;
  sb::PropertyTable sfsTable_;
  PropertyPanel* sfsPanel_ = nullptr;
  QLabel* reliefPreview_ = nullptr;
  QAction *vertexEditMode_ = nullptr, *paintMode_ = nullptr;
  QActionGroup* primitiveActions_ = nullptr;
  vtkSmartPointer<vtkActor> primitiveActor_, selectedPrimitiveActor_, markerActor_;
  cv::Mat photo_;
  sb::TriMesh relief_;
  int editVertex_ = -1, paintSeed_ = -1;
  bool primitivesFramed_ = false;
  std::vector<char> painted_;
  ChartView* sweepChart_ = nullptr;
  QTableWidget* sweepTable_ = nullptr;
  bool drawingGuide_ = false;
  sb::Polyline2 guideStroke_;
  std::optional<Eigen::Vector2d> pendingAnchor_; // sketch point of an anchor pair waiting for its 3D click
  vtkSmartPointer<vtkActor> guidedActor_;
  vtkSmartPointer<vtkActor> contourActor_; // the sketch camera's occluding contours on the mesh
};

// Runs fn; an exception is reported (log, and a dialog when interactive) and gives false.
template <class Fn> inline bool MainWindow::guarded(const QString& what, Fn&& fn) {
  try {
    fn();
    return true;
  } catch (const std::exception& e) {
    reportError(what, e);
    return false;
  }
}

} // namespace sb::app
