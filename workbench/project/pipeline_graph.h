#pragma once
// A pipeline graph, as saved (ARCHITECTURE.md, Data types): nodes that are
// either a file (a source) or a registered filter with its property values as
// text, connected output port -> input port. Branches are allowed (one node
// feeding several), a repeatable input port takes several connections, cycles
// are refused. What runs it is workbench/filters/pipeline_runner.h; this is
// only the data and its JSON form (no VTK):
//
//   {"format": "sketchbench-pipeline", "version": 1, "nodes": [
//     {"id": "man", "file": "man.off"},
//     {"id": "clean", "filter": "vtkSbMeshClean", "inputs": ["man"]},
//     {"id": "lines", "filter": "vtkSbOccludingContours", "inputs": ["clean"], "properties": {"Azimuth": 90}},
//     {"id": "handles", "filter": "vtkSbContourCorrespondence", "inputs": ["clean"], "session": "s.json"},
//     {"id": "lme", "filter": "vtkSbLaplacianDeform", "inputs": ["clean", "handles"]},
//     {"id": "body", "filter": "vtkSbPrimitiveUnion", "inputs": [["arm", "torso:0"]]}]}
//
// "inputs" has one entry per input port: "NODE" (its output port 0),
// "NODE:PORT", or a list of them for a repeatable port. Paths are relative to
// the pipeline file's folder (absolute in memory).
#include <string>
#include <utility>
#include <vector>

namespace sb {

struct PipelineLink {
  std::string node;
  int port = 0;
  bool operator==(const PipelineLink& o) const { return node == o.node && port == o.port; }
};

// "NODE" for port 0, else "NODE:PORT" (the form of "inputs" entries).
std::string linkText(const PipelineLink& link);
// The reverse; throws sb::Error (FileFormat) naming `where` for a bad port or an empty node.
PipelineLink parseLinkText(const std::string& text, const std::string& where);

struct PipelineNode {
  std::string id;
  std::string file;   // a source node: the file it reads (absolute in memory)
  std::string filter; // a filter node: its registered name, e.g. "vtkSbMeshClean"
  std::vector<std::pair<std::string, std::string>> properties; // name, value as text
  std::vector<std::vector<PipelineLink>> inputs;               // per input port
  std::string session; // a template session file, for the filters that read one
  bool isSource() const { return filter.empty(); }
};

struct PipelineGraph {
  std::vector<PipelineNode> nodes;
  // The node of an id; throws sb::Error (InvalidArgument) naming the known ids.
  const PipelineNode& node(const std::string& id) const;
  // Node indices with every node after the nodes it reads. Throws sb::Error
  // (InvalidArgument) for a link to an unknown node or a cycle (naming it).
  std::vector<int> order() const;
};

constexpr int kPipelineFormatVersion = 1;

std::string pipelineToString(const PipelineGraph& graph, const std::string& dir);
// Parses and checks (ids unique and non-empty, a node is a file or a filter,
// links to known nodes, no cycle); paths resolved against `dir`. Errors are
// sb::Error (FileFormat) naming `what` and the node.
PipelineGraph pipelineFromString(const std::string& text, const std::string& dir, const std::string& what = "pipeline");
PipelineGraph loadPipeline(const std::string& path);
void savePipeline(const PipelineGraph& graph, const std::string& path); // atomic

} // namespace sb
