#include "workbench/app/commands.h"

#include <algorithm>

#include <vtkAlgorithm.h>

#include "workbench/app/document.h"

namespace sb::app {

AddStrokeCommand::AddStrokeCommand(Document* doc, sb::Stroke stroke)
    : QUndoCommand(QObject::tr("Draw stroke")), doc_(doc), stroke_(std::move(stroke)) {}
void AddStrokeCommand::redo() {
  index_ = static_cast<int>(doc_->sketch().strokes.size());
  doc_->addStroke(stroke_);
}
void AddStrokeCommand::undo() { doc_->removeStroke(index_); }

EraseStrokesCommand::EraseStrokesCommand(Document* doc, std::vector<int> indices)
    : QUndoCommand(QObject::tr("Erase %n stroke(s)", nullptr, static_cast<int>(indices.size()))), doc_(doc),
      indices_(std::move(indices)) {
  std::sort(indices_.rbegin(), indices_.rend());
  indices_.erase(std::unique(indices_.begin(), indices_.end()), indices_.end());
}
void EraseStrokesCommand::redo() {
  removed_.clear();
  for (int i : indices_) removed_.push_back(doc_->removeStroke(i));
}
void EraseStrokesCommand::undo() {
  for (std::size_t k = removed_.size(); k-- > 0;) doc_->insertStroke(indices_[k], removed_[k]);
}

SetSketchCommand::SetSketchCommand(Document* doc, sb::Sketch after, const QString& text)
    : QUndoCommand(text), doc_(doc), before_(doc->sketch()), after_(std::move(after)) {}
void SetSketchCommand::redo() { doc_->setSketch(after_); }
void SetSketchCommand::undo() { doc_->setSketch(before_); }

SetGuidedCurvesCommand::SetGuidedCurvesCommand(Document* doc, std::vector<sb::SessionCurve> after, const QString& text)
    : QUndoCommand(text), doc_(doc), before_(doc->guidedCurves()), after_(std::move(after)) {}
void SetGuidedCurvesCommand::redo() { doc_->setGuidedCurves(after_); }
void SetGuidedCurvesCommand::undo() { doc_->setGuidedCurves(before_); }

SetBoxesCommand::SetBoxesCommand(Document* doc, std::vector<sb::BoxPart> after, const QString& text)
    : QUndoCommand(text), doc_(doc), before_(doc->boxes()), after_(std::move(after)) {}
void SetBoxesCommand::redo() { doc_->setBoxes(after_); }
void SetBoxesCommand::undo() { doc_->setBoxes(before_); }

SetPrimitivesCommand::SetPrimitivesCommand(Document* doc, std::vector<sb::PrimitiveSpec> after, const QString& text)
    : QUndoCommand(text), doc_(doc), before_(doc->primitives()), after_(std::move(after)) {}
void SetPrimitivesCommand::redo() { doc_->setPrimitives(after_); }
void SetPrimitivesCommand::undo() { doc_->setPrimitives(before_); }

SetReferenceImageCommand::SetReferenceImageCommand(Document* doc, QString path)
    : QUndoCommand(QObject::tr("Set reference image")), doc_(doc),
      before_(QString::fromStdString(doc->sketch().referenceImage)), after_(std::move(path)) {}
void SetReferenceImageCommand::redo() { doc_->setReferenceImage(after_); }
void SetReferenceImageCommand::undo() { doc_->setReferenceImage(before_); }

ReplaceMeshCommand::ReplaceMeshCommand(Document* doc, sb::TriMesh mesh, QString name, QString path, bool resetCamera,
                                       const QString& text, std::optional<std::shared_ptr<const sb::Rig>> rig)
    : QUndoCommand(text.isEmpty() ? QObject::tr("Open mesh %1").arg(name) : text), doc_(doc), before_(doc->sourceMesh()),
      after_(std::move(mesh)), beforeRig_(doc->rig()), beforeName_(doc->meshName()), afterName_(std::move(name)),
      beforePath_(doc->meshPath()), afterPath_(std::move(path)), resetCamera_(resetCamera) {
  if (rig) afterRig_ = *rig;
  else if (beforeRig_ && beforeRig_->weights.rows() == after_.vertexCount()) afterRig_ = beforeRig_;
}
void ReplaceMeshCommand::redo() { doc_->setMesh(after_, afterName_, afterPath_, resetCamera_, afterRig_); }
void ReplaceMeshCommand::undo() { doc_->setMesh(before_, beforeName_, beforePath_, resetCamera_, beforeRig_); }

SetJointPairsCommand::SetJointPairsCommand(Document* doc, sb::Sketch sketch, std::vector<sb::JointPair> pairs, const QString& text)
    : QUndoCommand(text), doc_(doc), beforeSketch_(doc->sketch()), afterSketch_(std::move(sketch)),
      beforePairs_(doc->jointPairs()), afterPairs_(std::move(pairs)) {}
void SetJointPairsCommand::redo() {
  doc_->setJointPairs(afterPairs_);
  doc_->setSketch(afterSketch_);
}
void SetJointPairsCommand::undo() {
  doc_->setJointPairs(beforePairs_);
  doc_->setSketch(beforeSketch_);
}

SetPropertyCommand::SetPropertyCommand(Document* doc, int stage, std::string name, sb::PropertyValue value)
    : QUndoCommand(QObject::tr("Set %1").arg(QString::fromStdString(name))), doc_(doc), stage_(stage),
      name_(std::move(name)), before_(doc->pipeline().at(static_cast<std::size_t>(stage)).provider->properties().get(name_)),
      after_(std::move(value)) {}
void SetPropertyCommand::redo() {
  doc_->pipeline().at(static_cast<std::size_t>(stage_)).provider->properties().set(name_, after_);
  doc_->pipelineChanged();
}
void SetPropertyCommand::undo() {
  doc_->pipeline().at(static_cast<std::size_t>(stage_)).provider->properties().set(name_, before_);
  doc_->pipelineChanged();
}
bool SetPropertyCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const SetPropertyCommand*>(other);
  if (!o || o->stage_ != stage_ || o->name_ != name_) return false;
  after_ = o->after_;
  return true;
}

SetStageEnabledCommand::SetStageEnabledCommand(Document* doc, int stage, bool enabled)
    : QUndoCommand(enabled ? QObject::tr("Enable filter") : QObject::tr("Disable filter")), doc_(doc), stage_(stage),
      enabled_(enabled) {}
void SetStageEnabledCommand::redo() { doc_->setStageEnabled(stage_, enabled_); }
void SetStageEnabledCommand::undo() { doc_->setStageEnabled(stage_, !enabled_); }

AddStageCommand::AddStageCommand(Document* doc, PipelineStage stage, bool makeResult)
    : QUndoCommand(QObject::tr("Add %1").arg(QString::fromStdString(stage.provider->displayName()))), doc_(doc),
      stage_(std::move(stage)), makeResult_(makeResult), resultBefore_(doc->resultStageId()) {}
void AddStageCommand::redo() {
  doc_->insertStage(static_cast<int>(doc_->pipeline().size()), stage_);
  // As in ParaView, a new filter's output is shown in place of its mesh
  // inputs; the modelling mesh stays shown.
  hidden_.clear();
  if (stage_.visible && !stage_.outPorts.empty() && stage_.outPorts[0].dataType == "vtkPolyData" && stage_.bypassable())
    for (const auto& port : stage_.inputs)
      for (const auto& l : port)
        if (const int i = doc_->stageIndex(l.node);
            i >= 0 && i != doc_->resultStage() && doc_->pipeline()[static_cast<std::size_t>(i)].visible) {
          hidden_.push_back({i, true});
          doc_->setStageVisible(i, false);
        }
  if (makeResult_) doc_->setResultStage(stage_.id);
}
void AddStageCommand::undo() {
  if (makeResult_) doc_->setResultStage(resultBefore_);
  for (const auto& [i, visible] : hidden_) doc_->setStageVisible(i, visible);
  stage_ = doc_->removeStage(static_cast<int>(doc_->pipeline().size()) - 1);
}

RemoveStageCommand::RemoveStageCommand(Document* doc, int stage)
    : QUndoCommand(QObject::tr("Remove %1").arg(QString::fromStdString(doc->pipeline().at(static_cast<std::size_t>(stage)).provider->displayName()))),
      doc_(doc), index_(stage), resultBefore_(doc->resultStageId()) {}
void RemoveStageCommand::redo() { stage_ = doc_->removeStage(index_); }
void RemoveStageCommand::undo() {
  doc_->insertStage(index_, stage_);
  if (resultBefore_ == stage_.id) doc_->setResultStage(resultBefore_);
}

SetStageInputsCommand::SetStageInputsCommand(Document* doc, int stage, std::vector<std::vector<sb::PipelineLink>> inputs)
    : QUndoCommand(QObject::tr("Change the inputs of %1").arg(QString::fromStdString(doc->pipeline().at(static_cast<std::size_t>(stage)).provider->displayName()))),
      doc_(doc), stage_(stage), before_(doc->pipeline().at(static_cast<std::size_t>(stage)).inputs), after_(std::move(inputs)) {}
void SetStageInputsCommand::redo() { doc_->setStageInputs(stage_, after_); }
void SetStageInputsCommand::undo() { doc_->setStageInputs(stage_, before_); }

SetStageVisibleCommand::SetStageVisibleCommand(Document* doc, int stage, bool visible)
    : QUndoCommand(visible ? QObject::tr("Show filter output") : QObject::tr("Hide filter output")), doc_(doc), stage_(stage),
      visible_(visible) {}
void SetStageVisibleCommand::redo() { doc_->setStageVisible(stage_, visible_); }
void SetStageVisibleCommand::undo() { doc_->setStageVisible(stage_, !visible_); }

SetResultStageCommand::SetResultStageCommand(Document* doc, std::string id)
    : QUndoCommand(QObject::tr("Model with this output")), doc_(doc), before_(doc->resultStageId()), after_(std::move(id)) {}
void SetResultStageCommand::redo() { doc_->setResultStage(after_); }
void SetResultStageCommand::undo() { doc_->setResultStage(before_); }

} // namespace sb::app
