#pragma once
// What a workflow controller (hybrid_controller.h, boxes_controller.h) needs
// of the window it lives in. The controller owns its dock, menu, scene actors,
// interaction modes and undo commands, and reaches the rest of the workbench
// only through this.
#include <functional>

#include <QString>
#include <vtkSmartPointer.h>

class QMainWindow;
class QTabWidget;
class QUndoStack;
class QWidget;
class vtkActor;

namespace sb::app {

class Document;
class ModeSwitch;
class SketchPane;
class StatusProgress;
class VtkViewWidget;

struct ControllerHost {
  QMainWindow* window = nullptr; // parent of the dock, menu and dialogs
  Document* doc = nullptr;
  QUndoStack* undo = nullptr;
  SketchPane* sketch = nullptr;
  VtkViewWidget* view = nullptr;      // the 3D view
  vtkActor* meshActor = nullptr;      // the document's mesh in the 3D view
  ModeSwitch* modes = nullptr;        // the interaction mode that is on
  StatusProgress* progress = nullptr; // the status bar's progress and Cancel
  QTabWidget* evaluation = nullptr;   // the Evaluation dock's tabs
  bool* interactive = nullptr;        // false: no modal dialogs (tests, scripted runs)
  std::function<bool(const QString& what, const std::function<void()>& fn)> guarded; // runs fn, reports errors
  std::function<void(const QString& text, bool error)> log;
  std::function<void(QWidget* inside)> showEvaluationPanel; // bring that evaluation tab to the front
  std::function<void()> refreshSketchOverlay;                // the controllers' lines over the sketch changed
  // A surface actor in the 3D view with its own mapper, in the given colour.
  std::function<vtkSmartPointer<vtkActor>(double r, double g, double b)> addSceneActor;
};

} // namespace sb::app
