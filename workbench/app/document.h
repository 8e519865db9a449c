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
#include "workbench/project/pipeline_graph.h"
#include "workbench/project/project.h"
#include "algorithms/core/session.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/skeleton/skeleton.h"
#include "workbench/filters/filter_registry.h"

class vtkPolyData;
class vtkAlgorithm;
class vtkAlgorithmOutput;
class vtkDataObject;
class vtkTrivialProducer;
class vtkSbMeshClean;

namespace sb {
class PropertyProvider;
}

namespace sb::app {

// One filter node of the pipeline graph, as the pipeline browser lists it.
// Its inputs name "mesh" (the loaded mesh) or another stage's id, one entry
// per input port (a repeatable port takes several links).
struct PipelineStage {
  std::string id;   // unique; stored in project files
  std::string type; // registered class name, e.g. "vtkSbMeshClean"
  vtkSmartPointer<vtkAlgorithm> algorithm;
  sb::PropertyProvider* provider = nullptr;
  std::vector<sb::FilterPort> inPorts, outPorts; // from the filter registry
  std::vector<std::vector<sb::PipelineLink>> inputs;
  bool enabled = true; // false: bypassed (only for filters whose output is their input's type)
  bool visible = true; // shown in the 3D view
  bool readsSession = false; // a SessionConsumer: given the document's template session
  std::string problem; // why it gives nothing now ("" = it runs), e.g. a session that cannot be made
  bool bypassable() const;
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
  const std::vector<sb::PrimitiveSpec>& primitives() const { return project_.primitives; }
  void setPrimitives(std::vector<sb::PrimitiveSpec> primitives);
  // The joint pairs of the skeleton step ("BONE:tail" <-> a name of sketch().joints).
  const std::vector<sb::JointPair>& jointPairs() const { return jointPairs_; }
  void setJointPairs(std::vector<sb::JointPair> pairs) {
    jointPairs_ = std::move(pairs);
    sessionInputsChanged();
  }
  static sb::TriMesh readMesh(const QString& path); // validating reader
  // The pipeline's output (what the 3D view shows and "export" writes).
  vtkPolyData* displayedMesh();
  sb::TriMesh displayedTriMesh();

  // --- pipeline graph (every change throws sb::Error and changes nothing when it is refused)
  std::vector<PipelineStage>& pipeline() { return stages_; }
  const std::vector<PipelineStage>& pipeline() const { return stages_; }
  int stageIndex(const std::string& id) const; // -1: none
  // A new stage of a registered filter with a free id (its inputs still empty).
  // A filter that reads a template session (correspondence, skeleton step,
  // model from sketch) gets the document's: the sketch and its camera, the
  // guided contours (drawn, or found along the silhouette of the mesh the
  // stage reads) and the joint pairs, made again whenever they change.
  PipelineStage makeStage(const std::string& type) const;
  // Why `inputs` cannot feed `stage` ("" = they can): port counts and data
  // types, links to nodes that exist, and no cycle.
  std::string inputProblem(const PipelineStage& stage, const std::vector<std::vector<sb::PipelineLink>>& inputs) const;
  void insertStage(int index, PipelineStage stage);
  PipelineStage removeStage(int index); // refused while another stage reads it
  std::string removalProblem(int index) const; // why removeStage would refuse ("" = it would not)
  void setStageInputs(int stage, std::vector<std::vector<sb::PipelineLink>> inputs);
  void setStageEnabled(int stage, bool enabled);
  void setStageVisible(int stage, bool visible);
  // The outputs a port of `type` can read: the mesh and every stage's output
  // port of that type (link, "Name" or "Name:port").
  std::vector<std::pair<sb::PipelineLink, std::string>> outputsOfType(const std::string& type) const;
  // The stage whose output the modelling workflows and File > Export take as
  // "the mesh" (-1: the loaded mesh itself).
  int resultStage() const;
  void setResultStage(const std::string& id); // "" = the loaded mesh
  const std::string& resultStageId() const { return resultId_; }
  vtkDataObject* stageOutput(int stage, int port = 0); // updated; null when it has none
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
  void pipelineStructureChanged(); // stages added, removed, reconnected, shown or hidden

private:
  void rebuildPipeline();
  vtkAlgorithmOutput* portOf(const sb::PipelineLink& link) const; // through bypassed stages
  std::vector<PipelineStage> stagesOfProject(const sb::Project& project) const; // checked, for loadProject
  static std::string inputProblemIn(const std::vector<PipelineStage>& stages, const PipelineStage& stage,
                                    const std::vector<std::vector<sb::PipelineLink>>& inputs);
  std::string defaultResult() const; // the last enabled mesh stage reading the mesh
  void sessionInputsChanged(); // the sketch, guided contours, joint pairs or mesh: sessions are made again
  void prepareSessions();      // gives each session stage its session (when stale), upstream first
  bool readsSession() const;   // some stage reads the document's session
  unsigned sessionGeneration_ = 1, preparedGeneration_ = 0;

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
  std::string resultId_;
};

} // namespace sb::app
