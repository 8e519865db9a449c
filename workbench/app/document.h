#pragma once
// The workbench's model: the project (sketch, meshes, camera), the loaded mesh
// and the VTK pipeline that displays it. Views observe it through signals;
// every change a user makes goes through an undo command (commands.h).
#include <memory>

#include <QImage>
#include <QObject>
#include <QString>
#include <vtkSmartPointer.h>

#include "algorithms/boxes/box_parts.h"
#include "algorithms/core/project.h"
#include "algorithms/core/session.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/skeleton/skeleton.h"

class vtkPolyData;
class vtkAlgorithm;
class vtkTrivialProducer;
class vtkSbMeshClean;

namespace sb {
class PropertyProvider;
}

namespace sb::app {

// One filter stage of the mesh pipeline, as the pipeline browser lists it.
struct PipelineStage {
  vtkSmartPointer<vtkAlgorithm> algorithm;
  sb::PropertyProvider* provider = nullptr;
  std::string type; // class name, stored in project files
  bool enabled = true;
};

class Document : public QObject {
  Q_OBJECT
public:
  explicit Document(QObject* parent = nullptr);
  ~Document() override;

  // --- project (throws sb::Error and leaves the document unchanged on failure)
  void loadProject(const QString& path);
  void saveProject(const QString& path); // atomic
  void newProject();
  sb::Project snapshotProject() const; // the project as it would be saved now
  const QString& projectPath() const { return projectPath_; }
  void setProjectPath(const QString& path) { projectPath_ = path; }
  // Of a loaded autosave: the project file it was taken from ("" = untitled).
  QString autosaveOf() const { return QString::fromStdString(project_.autosaveOf); }
  // The 3D view's camera, stored in the project (not an undoable change).
  const std::optional<sb::Camera>& viewCamera() const { return project_.camera; }
  void setViewCamera(const sb::Camera& camera) { project_.camera = camera; }

  // --- sketch
  const sb::Sketch& sketch() const { return project_.sketch; }
  void addStroke(const sb::Stroke& stroke);
  void insertStroke(int index, const sb::Stroke& stroke);
  sb::Stroke removeStroke(int index);
  void setSketch(const sb::Sketch& sketch);
  // Guided occluding contours drawn on the template (thesis 3.3.3), one per
  // sketch stroke they belong to, with their anchor pairs (3.3.4).
  const std::vector<sb::SessionCurve>& guidedCurves() const { return guidedCurves_; }
  void setGuidedCurves(std::vector<sb::SessionCurve> curves);
  const QImage& referenceImage() const { return reference_; }
  // Loads (throws sb::Error naming the file) and sets the reference image; "" clears it.
  void setReferenceImage(const QString& path);

  // --- mesh
  bool hasMesh() const { return !mesh_.empty(); }
  const sb::TriMesh& sourceMesh() const { return mesh_; }
  const QString& meshName() const { return meshName_; }
  const QString& meshPath() const { return meshPath_; }
  // resetCamera: frame the new mesh (opening one) or keep the view (a deformation of it).
  void setMesh(const sb::TriMesh& mesh, const QString& name, const QString& path, bool resetCamera = true,
               std::shared_ptr<const sb::Rig> rig = nullptr);
  // The template's rig (MakeHuman templates have one; null for plain meshes).
  const std::shared_ptr<const sb::Rig>& rig() const { return rig_; }
  // Sketch-to-Box (thesis chapter 5): the boxy character's parts (boxes
  // inferred from sketched 2D boxes, connected, with their muscles; world = front view frame, pixel units).
  const std::vector<sb::BoxPart>& boxes() const { return boxes_; }
  void setBoxes(std::vector<sb::BoxPart> boxes);
  // The hybrid modeller's primitives (thesis 4.3.1; stored in the project).
  const std::vector<sb::ProjectPrimitive>& primitives() const { return project_.primitives; }
  void setPrimitives(std::vector<sb::ProjectPrimitive> primitives);
  // The joint pairs of the skeleton step ("BONE:tail" <-> a name of sketch().joints).
  const std::vector<sb::JointPair>& jointPairs() const { return jointPairs_; }
  void setJointPairs(std::vector<sb::JointPair> pairs) { jointPairs_ = std::move(pairs); }
  static sb::TriMesh readMesh(const QString& path); // validating reader
  // The pipeline's output (what the 3D view shows and "export" writes).
  vtkPolyData* displayedMesh();
  sb::TriMesh displayedTriMesh();

  // --- pipeline
  std::vector<PipelineStage>& pipeline() { return stages_; }
  void setStageEnabled(int stage, bool enabled);
  void pipelineChanged(); // after a property change: re-run and notify

signals:
  void sketchChanged();
  void guidedCurvesChanged();
  void boxesChanged();
  void primitivesChanged();
  void referenceImageChanged();
  void meshChanged(bool resetCamera);
  void projectLoaded();
  void message(const QString& text);

private:
  void rebuildPipeline();
  void applyProjectFilters(const sb::Project& project);

  sb::Project project_;
  std::vector<sb::SessionCurve> guidedCurves_;
  std::vector<sb::JointPair> jointPairs_;
  std::vector<sb::BoxPart> boxes_;
  std::shared_ptr<const sb::Rig> rig_;
  QString projectPath_;
  QImage reference_;
  sb::TriMesh mesh_;
  QString meshName_, meshPath_;
  vtkSmartPointer<vtkTrivialProducer> source_;
  std::vector<PipelineStage> stages_;
};

} // namespace sb::app
