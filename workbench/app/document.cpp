#include "workbench/app/document.h"

#include <QFileInfo>

#include <opencv2/imgproc.hpp>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include "algorithms/core/error.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/vtkSbMeshClean.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb::app {

namespace {
QImage toQImage(const cv::Mat& bgr) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888).copy();
}
} // namespace

Document::Document(QObject* parent) : QObject(parent) {
  source_ = vtkSmartPointer<vtkTrivialProducer>::New();
  source_->SetOutput(vtkSmartPointer<vtkPolyData>::New());
  auto clean = vtkSmartPointer<vtkSbMeshClean>::New();
  stages_.push_back({clean, clean.Get(), "vtkSbMeshClean", true});
  rebuildPipeline();
}

Document::~Document() = default;

void Document::rebuildPipeline() {
  vtkAlgorithm* upstream = source_;
  for (auto& s : stages_) {
    if (!s.enabled) continue;
    s.algorithm->SetInputConnection(upstream->GetOutputPort());
    upstream = s.algorithm;
  }
}

vtkPolyData* Document::displayedMesh() {
  vtkAlgorithm* last = source_;
  for (auto& s : stages_)
    if (s.enabled) last = s.algorithm;
  last->Update();
  return vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));
}

sb::TriMesh Document::displayedTriMesh() {
  vtkPolyData* pd = displayedMesh();
  if (!pd || pd->GetNumberOfPoints() == 0) return {};
  return sb::fromPolyData(pd);
}

void Document::setStageEnabled(int stage, bool enabled) {
  stages_.at(static_cast<std::size_t>(stage)).enabled = enabled;
  rebuildPipeline();
  emit meshChanged(false);
}

void Document::pipelineChanged() { emit meshChanged(false); }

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
  emit sketchChanged();
}

void Document::insertStroke(int index, const sb::Stroke& stroke) {
  auto& s = project_.sketch.strokes;
  index = std::clamp(index, 0, static_cast<int>(s.size()));
  s.insert(s.begin() + index, stroke);
  emit sketchChanged();
}

sb::Stroke Document::removeStroke(int index) {
  auto& s = project_.sketch.strokes;
  if (index < 0 || index >= static_cast<int>(s.size()))
    throw sb::Error(sb::ErrorCode::InvalidArgument, "no stroke " + std::to_string(index));
  sb::Stroke removed = s[static_cast<std::size_t>(index)];
  s.erase(s.begin() + index);
  emit sketchChanged();
  return removed;
}

void Document::setSketch(const sb::Sketch& sketch) {
  project_.sketch = sketch;
  emit sketchChanged();
}

void Document::setPrimitives(std::vector<sb::ProjectPrimitive> primitives) {
  project_.primitives = std::move(primitives);
  emit primitivesChanged();
}

void Document::setBoxes(std::vector<sb::BoxPart> boxes) {
  boxes_ = std::move(boxes);
  emit boxesChanged();
}

void Document::setGuidedCurves(std::vector<sb::SessionCurve> curves) {
  guidedCurves_ = std::move(curves);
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

void Document::applyProjectFilters(const sb::Project& p) {
  for (const auto& pf : p.filters)
    for (auto& stage : stages_)
      if (stage.type == pf.type) {
        stage.enabled = pf.enabled;
        for (const auto& [k, v] : pf.properties) stage.provider->properties().setFromString(k, v);
      }
  rebuildPipeline();
}

sb::Project Document::snapshotProject() const {
  sb::Project p = project_;
  p.autosaveOf.clear(); // only an autosave says where it came from (MainWindow::writeAutosave)
  p.meshes.clear();
  if (!meshPath_.isEmpty()) p.meshes.push_back({meshName_.toStdString(), meshPath_.toStdString()});
  p.filters.clear();
  for (const auto& s : stages_) {
    sb::ProjectFilter f;
    f.type = s.type;
    f.enabled = s.enabled;
    for (const auto& spec : s.provider->properties().specs())
      f.properties.emplace_back(spec.name, sb::toString(s.provider->properties().get(spec.name)));
    p.filters.push_back(f);
  }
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
  // Check the filter settings on a scratch filter before touching ours.
  for (const auto& pf : p.filters) {
    if (pf.type != "vtkSbMeshClean") throw sb::Error(sb::ErrorCode::FileFormat, path.toStdString() + ": unknown filter " + pf.type);
    auto scratch = vtkSmartPointer<vtkSbMeshClean>::New();
    for (const auto& [k, v] : pf.properties) scratch->properties().setFromString(k, v);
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
  applyProjectFilters(p);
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
  for (auto& s : stages_) {
    s.enabled = true;
    s.provider->properties().resetToDefaults();
  }
  rebuildPipeline();
  setMesh({}, {}, {});
  emit sketchChanged();
  emit referenceImageChanged();
  emit projectLoaded();
}

} // namespace sb::app
