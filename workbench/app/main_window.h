#pragma once
// The workbench window: sketch pane and 3D view side by side, dockable
// pipeline browser, generated property panel, evaluation charts, undo
// history and log. Owns no algorithm code: it assembles pipelines and turns
// user actions into undo commands.
#include <memory>

#include <QMainWindow>
#include <QTimer>
#include <Eigen/Core>
#include <vtkSmartPointer.h>

#include "algorithms/core/camera.h"
#include "workbench/app/status_progress.h"

namespace sb {
struct Stroke;
}

class QUndoStack;
class QTreeWidget;
class QPlainTextEdit;
class QTableWidget;
class QTabWidget;
class QDockWidget;
class QMenu;
class vtkActor;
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
class TemplateController;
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

  // Looks at the mesh from `camera`'s direction and up (the project's view camera; the scenario player).
  void lookFrom(const sb::Camera& camera);

  // The workflows' controllers, each owning its dock, menu, scene actors and
  // interaction modes: template modelling (template_controller.h),
  // Sketch-to-Box (boxes_controller.h), the hybrid modeller
  // (hybrid_controller.h) and retrieval (retrieval_controller.h).
  TemplateController* templateController() const { return templates_; }
  BoxesController* boxesController() const { return boxes_; }
  HybridController* hybridController() const { return hybrid_; }
  RetrievalController* retrievalController() const { return retrieval_; }
  // The interaction mode that is on (interaction_mode.h); View > End tool (Esc) turns it off.
  ModeSwitch* modes() const { return modes_; }
  // File > Scenario: the scenario player (scenario_player.h).
  ScenarioPlayer* scenarioPlayer() const { return scenario_; }
  StatusProgress* statusProgress() const { return progress_; }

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
  void buildWorkspaces();
  void endInteractionModes();
  void showEvaluationPanel(QWidget* inside); // brings the evaluation tab holding this widget to the front
  Workspaces* workspaces_ = nullptr;
  QDockWidget *pipelineDock_ = nullptr, *propertiesDock_ = nullptr, *historyDock_ = nullptr, *evaluationDock_ = nullptr,
              *logDock_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  bool shownOnce_ = false;
  void refreshMeshView(bool resetCamera);
  void refreshEvaluation();
  void refreshSketchChart();
  void refreshTitle();
  void storeViewCamera();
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
  QTimer autosave_;
  bool interactive_ = true;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;

  RetrievalController* retrieval_ = nullptr;
  BoxesController* boxes_ = nullptr;
  HybridController* hybrid_ = nullptr;
  TemplateController* templates_ = nullptr;
  ModeSwitch* modes_ = nullptr;
  void strokeFinished(const sb::Stroke& stroke);
  void refreshSketchOverlay(); // the controllers' lines over the sketch
  // A surface actor in the 3D view (its own mapper, the given colour), for overlays such as boxes and primitives.
  vtkSmartPointer<vtkActor> addSceneActor(double r, double g, double b);
  ScenarioPlayer* scenario_ = nullptr;
  // Long work: a modal progress dialog with Cancel (none when not interactive,
  // e.g. under the GUI tests) and the ProgressFn that drives it.
  StatusProgress* progress_ = nullptr; // long work's progress and Cancel, in the status bar
  void lockForTask(bool busy);           // everything but the status bar, while a task shows progress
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
