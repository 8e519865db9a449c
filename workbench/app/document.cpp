#include "workbench/app/document.h"

#include <QFileInfo>

#include <functional>

#include <opencv2/imgproc.hpp>
#include <vtkAlgorithmOutput.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include "algorithms/core/error.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/pipeline_runner.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb::app {

namespace {
QImage toQImage(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888).copy();
}
} // namespace

bool PipelineStage::bypassable() const {
  return !inPorts.empty() && !outPorts.empty() && inPorts[0].dataType == outPorts[0].dataType && !inPorts[0].repeatable;
}

Document::Document(QObject* parent) : QObject(parent) {
  source_ = vtkSmartPointer<vtkTrivialProducer>::New();
  source_->SetOutput(vtkSmartPointer<vtkPolyData>::New());
  PipelineStage clean = makeStage("vtkSbMeshClean");
  clean.inputs = {{{"mesh", 0}}};
  resultId_ = clean.id;
  stages_.push_back(clean);
  rebuildPipeline();
}

Document::~Document() = default;

int Document::stageIndex(const std::string& id) const {
  for (std::size_t i = 0; i < stages_.size(); ++i)
    if (stages_[i].id == id) return static_cast<int>(i);
  return -1;
}

PipelineStage Document::makeStage(const std::string& type) const {
  const sb::FilterInfo& info = sb::findFilter(type);
  const sb::FilterDescription d = sb::describeFilter(info);
  PipelineStage st;
  st.type = type;
  st.algorithm = info.create();
  st.readsSession = dynamic_cast<sb::SessionConsumer*>(st.algorithm.Get()) != nullptr;
  if (st.readsSession && (d.inputs.empty() || d.inputs[0].dataType != "vtkPolyData"))
    throw sb::Error(sb::ErrorCode::InvalidArgument, d.displayName + " reads a session but no mesh to make it on");
  st.provider = &sb::propertiesOf(st.algorithm);
  st.inPorts = d.inputs;
  st.outPorts = d.outputs;
  st.id = type;
  for (int k = 2; stageIndex(st.id) >= 0; ++k) st.id = type + "-" + std::to_string(k);
  return st;
}

std::string Document::inputProblem(const PipelineStage& st, const std::vector<std::vector<sb::PipelineLink>>& inputs) const {
  return inputProblemIn(stages_, st, inputs);
}

namespace {
int indexIn(const std::vector<PipelineStage>& stages, const std::string& id) {
  for (std::size_t i = 0; i < stages.size(); ++i)
    if (stages[i].id == id) return static_cast<int>(i);
  return -1;
}
} // namespace

std::string Document::inputProblemIn(const std::vector<PipelineStage>& stages, const PipelineStage& st,
                                     const std::vector<std::vector<sb::PipelineLink>>& inputs) {
  const auto stageIndex = [&stages](const std::string& id) { return indexIn(stages, id); };
  const std::string name = st.provider ? st.provider->displayName() : st.type;
  if (inputs.size() > st.inPorts.size())
    return name + " has " + std::to_string(st.inPorts.size()) + " input port(s), " + std::to_string(inputs.size()) + " are connected";
  for (std::size_t p = 0; p < st.inPorts.size(); ++p) {
    const sb::FilterPort& port = st.inPorts[p];
    const std::vector<sb::PipelineLink> none;
    const auto& links = p < inputs.size() ? inputs[p] : none;
    if (links.empty() && !port.optional) return name + ": input " + std::to_string(p + 1) + " (" + port.dataType + ") is not connected";
    if (links.size() > 1 && !port.repeatable) return name + ": input " + std::to_string(p + 1) + " takes one connection";
    for (const sb::PipelineLink& l : links) {
      std::string type;
      if (l.node == "mesh") {
        type = l.port == 0 ? "vtkPolyData" : "";
      } else {
        const int up = stageIndex(l.node);
        if (up < 0) return name + ": no stage '" + l.node + "' to read";
        if (l.node == st.id) return name + " cannot read itself";
        const auto& outs = stages[static_cast<std::size_t>(up)].outPorts;
        if (l.port < 0 || l.port >= static_cast<int>(outs.size())) return "'" + l.node + "' has no output " + std::to_string(l.port);
        type = outs[static_cast<std::size_t>(l.port)].dataType;
      }
      if (type != port.dataType)
        return name + ": input " + std::to_string(p + 1) + " reads " + port.dataType + ", '" + sb::linkText(l) + "' gives " +
               (type.empty() ? std::string("nothing") : type);
    }
  }
  // No cycle: nothing upstream of the new inputs is the stage itself.
  std::vector<std::string> todo;
  for (const auto& port : inputs)
    for (const auto& l : port) todo.push_back(l.node);
  for (std::size_t guard = 0; !todo.empty() && guard < 100000; ++guard) {
    const std::string id = todo.back();
    todo.pop_back();
    if (id == st.id) return name + ": this connection would make a cycle";
    const int up = stageIndex(id);
    if (up < 0) continue;
    for (const auto& port : stages[static_cast<std::size_t>(up)].inputs)
      for (const auto& l : port) todo.push_back(l.node);
  }
  return {};
}

void Document::insertStage(int index, PipelineStage stage) {
  if (stageIndex(stage.id) >= 0 || stage.id == "mesh" || stage.id.empty())
    throw sb::Error(sb::ErrorCode::InvalidArgument, "a stage '" + stage.id + "' exists already");
  if (const std::string why = inputProblem(stage, stage.inputs); !why.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, why);
  index = std::clamp(index, 0, static_cast<int>(stages_.size()));
  stages_.insert(stages_.begin() + index, std::move(stage));
  rebuildPipeline();
  emit pipelineStructureChanged();
  emit meshChanged(false);
}

std::string Document::removalProblem(int index) const {
  const PipelineStage& st = stages_.at(static_cast<std::size_t>(index));
  for (const auto& other : stages_)
    for (const auto& port : other.inputs)
      for (const auto& l : port)
        if (l.node == st.id)
          return st.provider->displayName() + " feeds " + other.provider->displayName() + " ('" + other.id + "'): remove that first";
  return {};
}

PipelineStage Document::removeStage(int index) {
  if (const std::string why = removalProblem(index); !why.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, why);
  PipelineStage removed = stages_.at(static_cast<std::size_t>(index));
  stages_.erase(stages_.begin() + index);
  if (resultId_ == removed.id) resultId_.clear();
  removed.algorithm->RemoveAllInputConnections(0);
  for (int p = 1; p < removed.algorithm->GetNumberOfInputPorts(); ++p) removed.algorithm->RemoveAllInputConnections(p);
  rebuildPipeline();
  emit pipelineStructureChanged();
  emit meshChanged(false);
  return removed;
}

void Document::setStageInputs(int index, std::vector<std::vector<sb::PipelineLink>> inputs) {
  PipelineStage& st = stages_.at(static_cast<std::size_t>(index));
  if (const std::string why = inputProblem(st, inputs); !why.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, why);
  st.inputs = std::move(inputs);
  rebuildPipeline();
  emit pipelineStructureChanged();
  emit meshChanged(false);
}

void Document::setStageEnabled(int stage, bool enabled) {
  PipelineStage& st = stages_.at(static_cast<std::size_t>(stage));
  if (!enabled && !st.bypassable())
    throw sb::Error(sb::ErrorCode::InvalidArgument,
                    st.provider->displayName() + " cannot be bypassed: its output is not of its input's type");
  st.enabled = enabled;
  rebuildPipeline();
  emit meshChanged(false);
}

void Document::setStageVisible(int stage, bool visible) {
  stages_.at(static_cast<std::size_t>(stage)).visible = visible;
  emit pipelineStructureChanged();
  emit meshChanged(false);
}

std::vector<std::pair<sb::PipelineLink, std::string>> Document::outputsOfType(const std::string& type) const {
  std::vector<std::pair<sb::PipelineLink, std::string>> out;
  if (type == "vtkPolyData") out.push_back({{"mesh", 0}, (meshName_.isEmpty() ? tr("(no mesh)") : meshName_).toStdString()});
  for (const auto& st : stages_)
    for (std::size_t p = 0; p < st.outPorts.size(); ++p)
      if (st.outPorts[p].dataType == type)
        out.push_back({{st.id, static_cast<int>(p)},
                       st.provider->displayName() + " [" + st.id + "]" + (st.outPorts.size() > 1 ? " output " + std::to_string(p + 1) : "")});
  return out;
}

vtkAlgorithmOutput* Document::portOf(const sb::PipelineLink& link) const {
  sb::PipelineLink l = link;
  for (std::size_t hops = 0; hops <= stages_.size(); ++hops) {
    if (l.node == "mesh") return source_->GetOutputPort();
    const int i = stageIndex(l.node);
    if (i < 0) return nullptr;
    const PipelineStage& st = stages_[static_cast<std::size_t>(i)];
    if (st.enabled) return st.algorithm->GetOutputPort(l.port);
    if (st.inputs.empty() || st.inputs[0].empty()) return nullptr;
    l = st.inputs[0][0]; // bypassed: its input goes on
  }
  return nullptr;
}

void Document::sessionInputsChanged() {
  ++sessionGeneration_;
  // What reads the session shows something else now.
  if (readsSession()) emit meshChanged(false);
}

bool Document::readsSession() const {
  return std::any_of(stages_.begin(), stages_.end(), [](const PipelineStage& st) { return st.readsSession && st.enabled; });
}

void Document::prepareSessions() {
  if (preparedGeneration_ == sessionGeneration_) return;
  preparedGeneration_ = sessionGeneration_;
  // Upstream first: a session stage's input may itself come through one.
  std::vector<int> done(stages_.size(), 0);
  const std::function<void(int, int)> visit = [&](int i, int depth) {
    if (done[static_cast<std::size_t>(i)] || depth > static_cast<int>(stages_.size())) return;
    done[static_cast<std::size_t>(i)] = 1;
    PipelineStage& st = stages_[static_cast<std::size_t>(i)];
    for (const auto& port : st.inputs)
      for (const auto& l : port)
        if (const int up = stageIndex(l.node); up >= 0) visit(up, depth + 1);
    if (!st.readsSession) return;
    st.problem.clear();
    try {
      sb::Project p;
      p.sketch = project_.sketch;
      p.guidedCurves = guidedCurves_;
      p.jointPairs = jointPairs_;
      sb::setProjectSession(st.algorithm, p);
    } catch (const std::exception& e) {
      st.problem = e.what();
      dynamic_cast<sb::SessionConsumer*>(st.algorithm.Get())->SetSession(sb::Session{}); // not the last one's
    }
  };
  for (std::size_t i = 0; i < stages_.size(); ++i) visit(static_cast<int>(i), 0);
}

void Document::rebuildPipeline() {
  ++sessionGeneration_; // the meshes the sessions are made on may differ now
  for (auto& st : stages_)
    for (int p = 0; p < st.algorithm->GetNumberOfInputPorts(); ++p) {
      st.algorithm->RemoveAllInputConnections(p);
      if (p >= static_cast<int>(st.inputs.size())) continue;
      for (const auto& l : st.inputs[static_cast<std::size_t>(p)])
        if (vtkAlgorithmOutput* out = portOf(l)) st.algorithm->AddInputConnection(p, out);
    }
}

std::string Document::defaultResult() const {
  // The last enabled stage that turns the mesh into a mesh (the old chain's end).
  const std::function<bool(const std::string&, int)> readsMesh = [&](const std::string& id, int depth) {
    if (id == "mesh") return true;
    const int i = stageIndex(id);
    if (i < 0 || depth > static_cast<int>(stages_.size())) return false;
    const auto& ins = stages_[static_cast<std::size_t>(i)].inputs;
    return !ins.empty() && !ins[0].empty() && readsMesh(ins[0][0].node, depth + 1);
  };
  for (auto it = stages_.rbegin(); it != stages_.rend(); ++it)
    if (it->enabled && it->bypassable() && it->outPorts[0].dataType == "vtkPolyData" && readsMesh(it->id, 0)) return it->id;
  return {};
}

int Document::resultStage() const { return stageIndex(resultId_); }

void Document::setResultStage(const std::string& id) {
  if (!id.empty()) {
    const int i = stageIndex(id);
    if (i < 0) throw sb::Error(sb::ErrorCode::InvalidArgument, "no stage '" + id + "'");
    const PipelineStage& st = stages_[static_cast<std::size_t>(i)];
    if (st.outPorts.empty() || st.outPorts[0].dataType != "vtkPolyData")
      throw sb::Error(sb::ErrorCode::InvalidArgument, st.provider->displayName() + " gives no mesh to model with");
  }
  resultId_ = id;
  emit pipelineStructureChanged();
  emit meshChanged(false);
}

vtkDataObject* Document::stageOutput(int stage, int port) {
  prepareSessions();
  PipelineStage& st = stages_.at(static_cast<std::size_t>(stage));
  vtkAlgorithmOutput* out = portOf({st.id, port});
  if (!out) return nullptr;
  vtkAlgorithm* producer = out->GetProducer();
  producer->Update(out->GetIndex());
  return producer->GetOutputDataObject(out->GetIndex());
}

vtkPolyData* Document::displayedMesh() {
  const int r = resultStage();
  if (r < 0) {
    source_->Update();
    return vtkPolyData::SafeDownCast(source_->GetOutputDataObject(0));
  }
  return vtkPolyData::SafeDownCast(stageOutput(r));
}

sb::TriMesh Document::displayedTriMesh() {
  vtkPolyData* pd = displayedMesh();
  if (!pd || pd->GetNumberOfPoints() == 0) return {};
  return sb::fromPolyData(pd);
}

void Document::pipelineChanged() {
  ++sessionGeneration_; // a property upstream may change the mesh a session is made on
  emit meshChanged(false);
}

sb::TriMesh Document::readMesh(const QString& path) { return sb::readMesh(path.toStdString()); }

void Document::setMesh(const sb::TriMesh& mesh, const QString& name, const QString& path, bool resetCamera,
                       std::shared_ptr<const sb::Rig> rig) {
  mesh_ = mesh;
  rig_ = rig && rig->weights.rows() == mesh.vertexCount() ? std::move(rig) : nullptr;
  meshName_ = name;
  meshPath_ = path;
  source_->SetOutput(mesh.empty() ? vtkSmartPointer<vtkPolyData>::New() : sb::toPolyData(mesh));
  rebuildPipeline();
  emit meshChanged(resetCamera);
}

void Document::addStroke(const sb::Stroke& stroke) {
  project_.sketch.strokes.push_back(stroke);
  sessionInputsChanged();
  emit sketchChanged();
}

void Document::insertStroke(int index, const sb::Stroke& stroke) {
  auto& s = project_.sketch.strokes;
  index = std::clamp(index, 0, static_cast<int>(s.size()));
  s.insert(s.begin() + index, stroke);
  sessionInputsChanged();
  emit sketchChanged();
}

sb::Stroke Document::removeStroke(int index) {
  auto& s = project_.sketch.strokes;
  if (index < 0 || index >= static_cast<int>(s.size()))
    throw sb::Error(sb::ErrorCode::InvalidArgument, "no stroke " + std::to_string(index));
  sb::Stroke removed = s[static_cast<std::size_t>(index)];
  s.erase(s.begin() + index);
  sessionInputsChanged();
  emit sketchChanged();
  return removed;
}

void Document::setSketch(const sb::Sketch& sketch) {
  project_.sketch = sketch;
  sessionInputsChanged();
  emit sketchChanged();
}

void Document::setPrimitives(std::vector<sb::PrimitiveSpec> primitives) {
  project_.primitives = std::move(primitives);
  emit primitivesChanged();
}

void Document::setBoxes(std::vector<sb::BoxPart> boxes) {
  boxes_ = std::move(boxes);
  emit boxesChanged();
}

void Document::setGuidedCurves(std::vector<sb::SessionCurve> curves) {
  guidedCurves_ = std::move(curves);
  sessionInputsChanged();
  emit guidedCurvesChanged();
}

void Document::setReferenceImage(const QString& path) {
  if (path.isEmpty()) {
    reference_ = QImage();
  } else {
    reference_ = toQImage(sb::readImage(path.toStdString(), sb::ImageReadMode::Color8));
  }
  project_.sketch.referenceImage = path.toStdString();
  emit referenceImageChanged();
}

std::vector<PipelineStage> Document::stagesOfProject(const sb::Project& p) const {
  // Built on a scratch document state: every filter constructed and set, every link checked.
  std::vector<PipelineStage> built;
  try {
    for (const sb::ProjectFilter& pf : p.filters) {
      PipelineStage st = makeStage(pf.type);
      st.id = pf.id;
      st.enabled = pf.enabled;
      st.visible = pf.visible;
      st.inputs = pf.inputs;
      for (const auto& [k, v] : pf.properties) st.provider->properties().setFromString(k, v);
      if (!st.enabled && !st.bypassable()) throw sb::Error(sb::ErrorCode::FileFormat, pf.type + " cannot be disabled");
      built.push_back(st);
    }
    for (const auto& st : built)
      if (const std::string why = inputProblemIn(built, st, st.inputs); !why.empty()) throw sb::Error(sb::ErrorCode::FileFormat, why);
  } catch (const sb::Error& e) {
    throw sb::Error(sb::ErrorCode::FileFormat, std::string("pipeline: ") + e.what());
  }
  return built;
}

sb::Project Document::snapshotProject() const {
  sb::Project p = project_;
  p.autosaveOf.clear(); // only an autosave says where it came from (MainWindow::writeAutosave)
  p.meshes.clear();
  if (!meshPath_.isEmpty()) p.meshes.push_back({meshName_.toStdString(), meshPath_.toStdString()});
  p.filters.clear();
  for (const auto& s : stages_) {
    sb::ProjectFilter f;
    f.id = s.id;
    f.type = s.type;
    f.enabled = s.enabled;
    f.visible = s.visible;
    f.inputs = s.inputs;
    for (const auto& spec : s.provider->properties().specs())
      f.properties.emplace_back(spec.name, sb::toString(s.provider->properties().get(spec.name)));
    p.filters.push_back(f);
  }
  p.result = resultId_;
  p.guidedCurves = guidedCurves_;
  p.jointPairs = jointPairs_;
  p.boxes = sb::partsToProject(boxes_);
  return p;
}

void Document::loadProject(const QString& path) {
  // Everything is read and checked first; the document changes only when all succeeded.
  const sb::Project p = sb::loadProject(path.toStdString());
  sb::TriMesh mesh;
  QString meshName, meshPath;
  if (!p.meshes.empty()) {
    meshPath = QString::fromStdString(p.meshes.front().path);
    meshName = QString::fromStdString(p.meshes.front().name);
    mesh = readMesh(meshPath);
  }
  QImage reference;
  if (!p.sketch.referenceImage.empty())
    reference = toQImage(sb::readImage(p.sketch.referenceImage, sb::ImageReadMode::Color8));
  std::vector<PipelineStage> stages;
  try {
    stages = stagesOfProject(p);
  } catch (const sb::Error& e) {
    throw sb::Error(e.code(), path.toStdString() + ": " + e.what());
  }
  project_ = p;
  guidedCurves_ = p.guidedCurves;
  jointPairs_ = p.jointPairs;
  boxes_ = sb::partsFromProject(p.boxes);
  emit boxesChanged();
  emit primitivesChanged();
  emit guidedCurvesChanged();
  projectPath_ = path;
  reference_ = reference;
  stages_ = std::move(stages);
  resultId_ = p.result.empty() ? defaultResult() : p.result;
  rebuildPipeline();
  emit pipelineStructureChanged();
  setMesh(mesh, meshName, meshPath);
  emit sketchChanged();
  emit referenceImageChanged();
  emit projectLoaded();
}

void Document::saveProject(const QString& path) {
  sb::saveProject(snapshotProject(), path.toStdString());
  projectPath_ = path;
}

void Document::newProject() {
  project_ = sb::Project();
  guidedCurves_.clear();
  jointPairs_.clear();
  boxes_.clear();
  emit boxesChanged();
  emit primitivesChanged();
  emit guidedCurvesChanged();
  projectPath_.clear();
  reference_ = QImage();
  stages_.clear();
  PipelineStage clean = makeStage("vtkSbMeshClean");
  clean.inputs = {{{"mesh", 0}}};
  resultId_ = clean.id;
  stages_.push_back(clean);
  rebuildPipeline();
  emit pipelineStructureChanged();
  setMesh({}, {}, {});
  emit sketchChanged();
  emit referenceImageChanged();
  emit projectLoaded();
}

} // namespace sb::app
