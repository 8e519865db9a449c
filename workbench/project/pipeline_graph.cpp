#include "workbench/project/pipeline_graph.h"

#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/json_util.h"

namespace sb {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string resolved(const std::string& path, const std::string& dir) {
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::absolute(fs::path(dir) / p)).lexically_normal().string();
}

std::string stored(const std::string& path, const std::string& dir) {
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(path), fs::absolute(dir), ec);
  return ec || rel.empty() ? fs::absolute(path).lexically_normal().string() : rel.string();
}

PipelineLink parseLink(const json& j, const std::string& where) {
  if (!j.is_string()) throw Error(ErrorCode::FileFormat, where + ": an input must be \"NODE\" or \"NODE:PORT\"");
  return parseLinkText(j.get<std::string>(), where);
}

std::string valueText(const json& v, const std::string& where) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return v.dump();
  throw Error(ErrorCode::FileFormat, where + ": a property value must be a string, a number or a boolean");
}

} // namespace

std::string linkText(const PipelineLink& l) { return l.port == 0 ? l.node : l.node + ":" + std::to_string(l.port); }

PipelineLink parseLinkText(const std::string& s, const std::string& where) {
  PipelineLink l;
  const auto colon = s.rfind(':');
  l.node = s.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string port = s.substr(colon + 1);
    if (port.empty() || port.size() > 3 || port.find_first_not_of("0123456789") != std::string::npos)
      throw Error(ErrorCode::FileFormat, where + ": '" + s + "' has no port number after ':'");
    l.port = std::stoi(port);
  }
  if (l.node.empty()) throw Error(ErrorCode::FileFormat, where + ": an input names no node");
  return l;
}

const PipelineNode& PipelineGraph::node(const std::string& id) const {
  for (const auto& n : nodes)
    if (n.id == id) return n;
  std::string known;
  for (const auto& n : nodes) known += (known.empty() ? "" : ", ") + n.id;
  throw Error(ErrorCode::InvalidArgument, "the pipeline has no node '" + id + "' (nodes: " + known + ")");
}

std::vector<int> PipelineGraph::order() const {
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < nodes.size(); ++i) index[nodes[i].id] = static_cast<int>(i);
  std::vector<int> state(nodes.size(), 0), out; // 0 new, 1 on the path, 2 done
  std::vector<std::string> path;
  std::function<void(int)> visit = [&](int i) {
    if (state[i] == 2) return;
    path.push_back(nodes[i].id);
    if (state[i] == 1) {
      std::string cycle;
      for (const auto& id : path) cycle += (cycle.empty() ? "" : " -> ") + id;
      throw Error(ErrorCode::InvalidArgument, "the pipeline has a cycle: " + cycle);
    }
    state[i] = 1;
    for (const auto& port : nodes[i].inputs)
      for (const auto& l : port) {
        const auto it = index.find(l.node);
        if (it == index.end()) throw Error(ErrorCode::InvalidArgument, "node '" + nodes[i].id + "' reads '" + l.node + "', which is no node of the pipeline");
        visit(it->second);
      }
    state[i] = 2;
    path.pop_back();
    out.push_back(i);
  };
  for (std::size_t i = 0; i < nodes.size(); ++i) visit(static_cast<int>(i));
  return out;
}

std::string pipelineToString(const PipelineGraph& graph, const std::string& dir) {
  json nodes = json::array();
  for (const auto& n : graph.nodes) {
    json j = {{"id", n.id}};
    if (n.isSource()) j["file"] = stored(n.file, dir);
    else j["filter"] = n.filter;
    if (!n.inputs.empty()) {
      json in = json::array();
      for (const auto& port : n.inputs) {
        if (port.size() == 1) in.push_back(linkText(port[0]));
        else {
          json many = json::array();
          for (const auto& l : port) many.push_back(linkText(l));
          in.push_back(many);
        }
      }
      j["inputs"] = in;
    }
    if (!n.properties.empty()) {
      json props = json::object();
      for (const auto& [k, v] : n.properties) props[k] = v;
      j["properties"] = props;
    }
    if (!n.session.empty()) j["session"] = stored(n.session, dir);
    nodes.push_back(j);
  }
  return json({{"format", "sketchbench-pipeline"}, {"version", kPipelineFormatVersion}, {"nodes", nodes}}).dump(2) + "\n";
}

PipelineGraph pipelineFromString(const std::string& text, const std::string& dir, const std::string& what) {
  const json j = parseJson(text, what);
  if (!j.is_object() || j.value("format", "") != "sketchbench-pipeline")
    throw Error(ErrorCode::FileFormat, what + " is not a SketchBench pipeline (no \"format\": \"sketchbench-pipeline\")");
  if (!j.contains("version") || !j["version"].is_number_integer())
    throw Error(ErrorCode::FileFormat, what + " has no version");
  if (j["version"].get<int>() > kPipelineFormatVersion)
    throw Error(ErrorCode::FileFormat, what + " was written by a newer SketchBench (pipeline format " +
                                           std::to_string(j["version"].get<int>()) + "): update SketchBench to open it");
  if (!j.contains("nodes") || !j["nodes"].is_array() || j["nodes"].empty())
    throw Error(ErrorCode::FileFormat, what + " has no nodes");
  PipelineGraph g;
  std::set<std::string> ids;
  for (const json& jn : j["nodes"]) {
    if (!jn.is_object() || !jn.contains("id") || !jn["id"].is_string() || jn["id"].get<std::string>().empty())
      throw Error(ErrorCode::FileFormat, what + ": every node needs a non-empty \"id\"");
    PipelineNode n;
    n.id = jn["id"].get<std::string>();
    const std::string where = what + ", node '" + n.id + "'";
    if (n.id.find_first_of(":/\\ ") != std::string::npos)
      throw Error(ErrorCode::FileFormat, where + ": an id may not hold ':', '/', '\\\\' or spaces");
    if (!ids.insert(n.id).second) throw Error(ErrorCode::FileFormat, where + ": the id is used twice");
    const bool hasFile = jn.contains("file"), hasFilter = jn.contains("filter");
    if (hasFile == hasFilter) throw Error(ErrorCode::FileFormat, where + ": a node is either a \"file\" or a \"filter\"");
    if (hasFile) {
      if (!jn["file"].is_string()) throw Error(ErrorCode::FileFormat, where + ": \"file\" must be a path");
      n.file = resolved(jn["file"].get<std::string>(), dir);
      if (jn.contains("inputs") || jn.contains("properties")) throw Error(ErrorCode::FileFormat, where + ": a file node has no inputs or properties");
    } else {
      if (!jn["filter"].is_string() || jn["filter"].get<std::string>().empty())
        throw Error(ErrorCode::FileFormat, where + ": \"filter\" must name a registered filter");
      n.filter = jn["filter"].get<std::string>();
    }
    if (jn.contains("inputs")) {
      if (!jn["inputs"].is_array()) throw Error(ErrorCode::FileFormat, where + ": \"inputs\" must be a list, one entry per input port");
      for (const json& port : jn["inputs"]) {
        std::vector<PipelineLink> links;
        if (port.is_array())
          for (const json& l : port) links.push_back(parseLink(l, where));
        else links.push_back(parseLink(port, where));
        n.inputs.push_back(links);
      }
    }
    if (jn.contains("properties")) {
      if (!jn["properties"].is_object()) throw Error(ErrorCode::FileFormat, where + ": \"properties\" must be an object");
      for (const auto& [k, v] : jn["properties"].items()) n.properties.emplace_back(k, valueText(v, where + ", property " + k));
    }
    if (jn.contains("session")) {
      if (!jn["session"].is_string()) throw Error(ErrorCode::FileFormat, where + ": \"session\" must be a path");
      n.session = resolved(jn["session"].get<std::string>(), dir);
    }
    g.nodes.push_back(std::move(n));
  }
  try {
    g.order();
  } catch (const Error& e) {
    throw Error(ErrorCode::FileFormat, what + ": " + e.what());
  }
  return g;
}

PipelineGraph loadPipeline(const std::string& path) {
  return pipelineFromString(readFile(path), fs::absolute(path).parent_path().string(), path);
}

void savePipeline(const PipelineGraph& graph, const std::string& path) {
  atomicWriteFile(path, pipelineToString(graph, fs::absolute(path).parent_path().string()));
}

} // namespace sb
