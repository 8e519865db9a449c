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

#include "algorithms/core/camera.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/progress.h"
#include "algorithms/core/tri_mesh.h"
#include "workbench/app/status_progress.h"

namespace sb {
struct RetrievalHit;
struct Stroke;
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
class QMouseEvent;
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
class BoxesController;
class HybridController;
class ModeSwitch;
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

  // The workflows' controllers, each owning its dock, menu, scene actors and
  // interaction modes: Sketch-to-Box (boxes_controller.h), the hybrid
  // modeller (hybrid_controller.h) and retrieval (retrieval_controller.h).
  BoxesController* boxes() const { return boxes_; }
  HybridController* hybrid() const { return hybrid_; }
  RetrievalController* retrievalController() const { return retrieval_; }
  // The interaction mode that is on (interaction_mode.h); View > End tool (Esc) turns it off.
  ModeSwitch* modes() const { return modes_; }
  // File > Scenario: the scenario player (scenario_player.h).
  ScenarioPlayer* scenarioPlayer() const { return scenario_; }
  StatusProgress* statusProgress() const { return progress_; }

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
  QDockWidget *pipelineDock_ = nullptr, *propertiesDock_ = nullptr, *historyDock_ = nullptr, *evaluationDock_ = nullptr,
              *logDock_ = nullptr;
  QMenu *templateMenu_ = nullptr, *viewMenu_ = nullptr;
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
  QAction* autoJoints_ = nullptr;
  ModelRunSummary lastModelRun_;
  std::shared_ptr<const sb::Rig> curveRig_; // the curve skeleton of the shown mesh, built on demand
  const sb::Rig& templateRig();             // the document's rig, or the curve skeleton
  void refreshJointMarkers();
  vtkSmartPointer<vtkActor> jointActor_;
  RetrievalController* retrieval_ = nullptr;
  BoxesController* boxes_ = nullptr;
  HybridController* hybrid_ = nullptr;
  ModeSwitch* modes_ = nullptr;
  void strokeFinished(const sb::Stroke& stroke);
  void refreshSketchOverlay(); // the controllers' lines over the sketch
  // A surface actor in the 3D view (its own mapper, the given colour), for overlays such as boxes and primitives.
  vtkSmartPointer<vtkActor> addSceneActor(double r, double g, double b);
  // The Template workflow's interaction modes (main_window.cpp).
  class GuidedContourMode;
  class PairingMode;
  class HandleDragMode;
  std::unique_ptr<GuidedContourMode> guidedContourMode_;
  std::unique_ptr<PairingMode> anchorPairMode_, jointPairMode_;
  std::unique_ptr<HandleDragMode> handleDragMode_;
  bool handleDragEvent(const QMouseEvent& e, const Eigen::Vector2d& viewPx); // HandleDragMode's

  ScenarioPlayer* scenario_ = nullptr;
  // Long work: a modal progress dialog with Cancel (none when not interactive,
  // e.g. under the GUI tests) and the ProgressFn that drives it.
  StatusProgress* progress_ = nullptr; // long work's progress and Cancel, in the status bar
  void lockForTask(bool busy);           // everything but the status bar, while a task shows progress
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
