#pragma once
// Runs a pipeline graph (workbench/project/pipeline_graph.h) as a VTK pipeline:
// a vtkTrivialProducer per file node (data_io.h reads it), a registered filter
// per filter node with its properties set through its property table and its
// session given when it reads one, connected port to port. Everything is
// built and checked in the constructor (unknown filters and properties,
// values out of range, input counts, a link to an output port that does not
// exist, unreadable files) before any filter runs; run() then updates the
// nodes in order, each once (VTK keeps what is up to date). The headless
// `sketchbench pipeline run` and the report use it.
#include <map>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "workbench/project/pipeline_graph.h"
#include "algorithms/core/progress.h"

class vtkAlgorithm;
class vtkDataObject;

namespace sb {

struct Project;

class PipelineRunner {
public:
  // With a project, a filter that reads a template session and names no
  // session file reads the project's: its sketch and camera, guided contours
  // (those not drawn found along the template's silhouette in the node's
  // input mesh, as the workbench does) and joint pairs, made when it runs.
  explicit PipelineRunner(PipelineGraph graph, const Project* project = nullptr);

  // Updates every node in order. Reports before each node and, inside a
  // filter that reports progress (filterProgress), each of its updates, as the
  // fraction of the whole graph; when `progress` asks to stop, the running
  // filter is aborted (SetAbortExecute) or, if it does not listen, the run
  // stops after it: ErrorCode::Cancelled either way. A filter's failure is its
  // own sb::Error class, prefixed with the node's id.
  void run(const ProgressFn& progress = {});

  const PipelineGraph& graph() const { return graph_; }
  vtkAlgorithm* algorithm(const std::string& id) const;
  int outputPorts(const std::string& id) const;
  vtkDataObject* output(const std::string& id, int port = 0) const;
  double milliseconds(const std::string& id) const; // of the last run(); 0 for file nodes

private:
  PipelineGraph graph_;
  std::vector<int> order_;
  std::map<std::string, vtkSmartPointer<vtkAlgorithm>> algorithms_;
  std::map<std::string, double> ms_;
  const Project* project_ = nullptr;
  std::vector<std::string> projectSession_; // the nodes that read the project's session
};

// A project's pipeline as a graph: its first mesh (node "mesh") and its
// enabled filters under their ids, a disabled filter bypassed (what reads it
// reads its input 0). Throws sb::Error (InvalidArgument) when a filter reads
// the mesh and the project has none.
PipelineGraph pipelineOfProject(const Project& project);

// Gives `filter` (a SessionConsumer) the project's template session made on
// the mesh its input 0 gives now (sessionForTemplate). Throws sb::Error: no
// sketch camera, no stroke along the silhouette, an empty mesh.
void setProjectSession(vtkAlgorithm* filter, const Project& project);

// A digest of a data object's points and cells (FNV-1a over coordinates and
// connectivity) as 16 hex digits: two runs gave the same geometry when their
// hashes agree.
std::string geometryHash(vtkDataObject* data);

} // namespace sb
