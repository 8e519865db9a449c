#pragma once
// Undo commands: every action that changes the sketch, the mesh or the
// pipeline is one QUndoCommand, so Edit > Undo always works.
#include <memory>
#include <optional>

#include <QUndoCommand>

#include "algorithms/boxes/box_parts.h"
#include "algorithms/core/session.h"
#include "algorithms/core/sketch.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/skeleton/skeleton.h"
#include "workbench/app/document.h"
#include "workbench/filters/property_table.h"

namespace sb::app {

class Document;

class AddStrokeCommand : public QUndoCommand {
public:
  AddStrokeCommand(Document* doc, sb::Stroke stroke);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  sb::Stroke stroke_;
  int index_ = -1;
};

class EraseStrokesCommand : public QUndoCommand {
public:
  // `indices` in any order; erased together, restored at their places.
  EraseStrokesCommand(Document* doc, std::vector<int> indices);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  std::vector<int> indices_; // descending
  std::vector<sb::Stroke> removed_;
};

class SetSketchCommand : public QUndoCommand {
public:
  SetSketchCommand(Document* doc, sb::Sketch after, const QString& text);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  sb::Sketch before_, after_;
};

class SetGuidedCurvesCommand : public QUndoCommand {
public:
  SetGuidedCurvesCommand(Document* doc, std::vector<sb::SessionCurve> after, const QString& text);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  std::vector<sb::SessionCurve> before_, after_;
};

// Joint pairs of the skeleton step (thesis 3.3.5.1): the sketch (its named
// joints) and the document's pairs change together.
class SetJointPairsCommand : public QUndoCommand {
public:
  SetJointPairsCommand(Document* doc, sb::Sketch sketch, std::vector<sb::JointPair> pairs, const QString& text);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  sb::Sketch beforeSketch_, afterSketch_;
  std::vector<sb::JointPair> beforePairs_, afterPairs_;
};

class SetBoxesCommand : public QUndoCommand {
public:
  SetBoxesCommand(Document* doc, std::vector<sb::BoxPart> after, const QString& text);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  std::vector<sb::BoxPart> before_, after_;
};

class SetPrimitivesCommand : public QUndoCommand {
public:
  SetPrimitivesCommand(Document* doc, std::vector<sb::PrimitiveSpec> after, const QString& text);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  std::vector<sb::PrimitiveSpec> before_, after_;
};

class SetReferenceImageCommand : public QUndoCommand {
public:
  SetReferenceImageCommand(Document* doc, QString path);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  QString before_, after_;
};

class ReplaceMeshCommand : public QUndoCommand {
public:
  // resetCamera false: a deformation of the shown mesh keeps the view.
  // rig: the new mesh's rig; nullopt keeps the document's rig when it fits the
  // new mesh (a deformation keeps the vertices), drops it otherwise.
  ReplaceMeshCommand(Document* doc, sb::TriMesh mesh, QString name, QString path, bool resetCamera = true,
                     const QString& text = QString(), std::optional<std::shared_ptr<const sb::Rig>> rig = std::nullopt);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  sb::TriMesh before_, after_;
  std::shared_ptr<const sb::Rig> beforeRig_, afterRig_;
  QString beforeName_, afterName_, beforePath_, afterPath_;
  bool resetCamera_;
};

class SetPropertyCommand : public QUndoCommand {
public:
  SetPropertyCommand(Document* doc, int stage, std::string name, sb::PropertyValue value);
  void redo() override;
  void undo() override;
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override; // spin-box drags become one step

private:
  Document* doc_;
  int stage_;
  std::string name_;
  sb::PropertyValue before_, after_;
};

class SetStageEnabledCommand : public QUndoCommand {
public:
  SetStageEnabledCommand(Document* doc, int stage, bool enabled);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  int stage_;
  bool enabled_;
};

// The pipeline graph's edits (the pipeline browser and the Filters menu).
// Each keeps the stage object itself, so undoing a removal brings back its
// properties; redo and undo of a checked edit cannot be refused.
class AddStageCommand : public QUndoCommand {
public:
  AddStageCommand(Document* doc, PipelineStage stage, bool makeResult);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  PipelineStage stage_;
  bool makeResult_;
  std::string resultBefore_;
  std::vector<std::pair<int, bool>> hidden_; // the inputs it hid when it was shown
};

class RemoveStageCommand : public QUndoCommand {
public:
  RemoveStageCommand(Document* doc, int stage);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  int index_;
  PipelineStage stage_;
  std::string resultBefore_;
};

class SetStageInputsCommand : public QUndoCommand {
public:
  SetStageInputsCommand(Document* doc, int stage, std::vector<std::vector<sb::PipelineLink>> inputs);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  int stage_;
  std::vector<std::vector<sb::PipelineLink>> before_, after_;
};

class SetStageVisibleCommand : public QUndoCommand {
public:
  SetStageVisibleCommand(Document* doc, int stage, bool visible);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  int stage_;
  bool visible_;
};

class SetResultStageCommand : public QUndoCommand {
public:
  SetResultStageCommand(Document* doc, std::string id);
  void redo() override;
  void undo() override;

private:
  Document* doc_;
  std::string before_, after_;
};

} // namespace sb::app
