#pragma once
// The pipeline browser and the Filters menu: the workbench's view of the
// document's pipeline graph (Document::pipeline), as in ParaView. Any
// registered filter whose inputs the graph can give is added from the Filters
// menu (by category, or by name in the searchable Add filter dialog), below
// the selected stage; a stage with several inputs, or a repeatable one, gets
// an input chooser. Every edit is an undo command: add, remove, reconnect,
// bypass, show or hide, and "Model with this output" (the stage whose output
// the modelling workflows take as the mesh). The stages shown, other than
// that one, get their own actors in the 3D view.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <QObject>
#include <QString>
#include <vtkSmartPointer.h>

#include "workbench/project/pipeline_graph.h"

class QAction;
class QDialog;
class QDockWidget;
class QMainWindow;
class QMenu;
class QTreeWidget;
class QTreeWidgetItem;
class QUndoStack;
class vtkActor;
class vtkRenderer;

namespace sb::app {

class Document;
class PropertyPanel;

class PipelineController : public QObject {
  Q_OBJECT
public:
  using Guard = std::function<bool(const QString& what, const std::function<void()>& fn)>;
  PipelineController(QMainWindow* window, Document* doc, QUndoStack* undo, PropertyPanel* properties, vtkRenderer* renderer,
                     Guard guarded);
  ~PipelineController() override;

  QDockWidget* dock() const { return dock_; }
  QMenu* menu() const { return menu_; }
  QTreeWidget* browser() const { return browser_; }
  int selectedStage() const { return selected_; } // -1: the mesh or nothing

  // Why `type` cannot be added now ("" = it can): an input no stage of the graph gives.
  std::string unavailableReason(const std::string& type) const;
  // The inputs a new `type` stage gets without asking: each port reads the
  // selected stage's (or the modelling mesh's) output of its type, else the
  // first of that type; a repeatable port gets that one link.
  std::vector<std::vector<sb::PipelineLink>> defaultInputs(const std::string& type) const;
  // Adds the filter (undoable) and selects it; false (reported) when refused.
  bool addFilter(const std::string& type, const std::vector<std::vector<sb::PipelineLink>>& inputs);
  // The Add filter dialog (Filters > Add filter..., Ctrl+Space): a search
  // field over every filter's name, class and description, grouped by
  // category; Enter or a double click adds the chosen one.
  QDialog* makeAddFilterDialog();
  // The input chooser for `type` (one combo box per port, a checkable list for
  // a repeatable one), starting at `start`.
  QDialog* makeInputDialog(const std::string& type, const std::vector<std::vector<sb::PipelineLink>>& start);
  static std::vector<std::vector<sb::PipelineLink>> chosenInputs(QDialog* inputDialog);

  void refresh(); // the browser, the stage actors and the menu's state
  int stageActorCount() const { return static_cast<int>(actors_.size()); }

private:
  void buildMenu();
  void refreshBrowser();
  void refreshActors();
  void refreshActions();
  void select(int stage);
  void askAndAdd(const std::string& type);
  void changeInputs();
  void removeSelected();

  QMainWindow* window_;
  Document* doc_;
  QUndoStack* undo_;
  PropertyPanel* properties_;
  vtkSmartPointer<vtkRenderer> renderer_; // kept: the view widget may go first
  Guard guarded_;
  QDockWidget* dock_ = nullptr;
  QTreeWidget* browser_ = nullptr;
  QMenu* menu_ = nullptr;
  QAction *removeAction_ = nullptr, *inputsAction_ = nullptr, *resultAction_ = nullptr;
  int selected_ = -1;
  std::map<std::string, vtkSmartPointer<vtkActor>> actors_; // by stage id and port
};

} // namespace sb::app
