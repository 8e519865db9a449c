#include "workbench/filters/pipeline_runner.h"

#include <cstdint>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>

#include <vtkAlgorithm.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "workbench/project/project.h"
#include "algorithms/core/session.h"
#include "algorithms/core/timer.h"
#include "workbench/filters/data_io.h"
#include "workbench/filters/filter_registry.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"
#include "algorithms/correspondence/guided_contour.h"

namespace sb {

namespace {

Error inNode(const std::string& id, const Error& e) { return Error(e.code(), "node '" + id + "': " + e.what()); }

} // namespace

PipelineRunner::PipelineRunner(PipelineGraph graph, const Project* project) : graph_(std::move(graph)), project_(project) {
  order_ = graph_.order();
  for (int i : order_) {
    const PipelineNode& n = graph_.nodes[static_cast<std::size_t>(i)];
    try {
      if (n.isSource()) {
        vtkNew<vtkTrivialProducer> source;
        source->SetOutput(readDataFile(n.file, dataTypeOfFile(n.file)));
        algorithms_[n.id] = source.Get();
        continue;
      }
      const FilterInfo& info = findFilter(n.filter);
      const FilterDescription d = describeFilter(info);
      vtkSmartPointer<vtkAlgorithm> f = info.create();
      PropertyTable& table = propertiesOf(f).properties();
      for (const auto& [k, v] : n.properties) table.setFromString(k, v);
      if (n.inputs.size() > d.inputs.size())
        throw Error(ErrorCode::InvalidArgument, n.filter + " has " + std::to_string(d.inputs.size()) + " input port(s), " +
                                                    std::to_string(n.inputs.size()) + " are connected");
      for (std::size_t p = 0; p < d.inputs.size(); ++p) {
        const bool given = p < n.inputs.size() && !n.inputs[p].empty();
        if (!given && !d.inputs[p].optional)
          throw Error(ErrorCode::InvalidArgument, n.filter + ": input port " + std::to_string(p) + " (" + d.inputs[p].dataType + ") is not connected");
        if (!given) continue;
        if (n.inputs[p].size() > 1 && !d.inputs[p].repeatable)
          throw Error(ErrorCode::InvalidArgument, n.filter + ": input port " + std::to_string(p) + " takes one connection, " +
                                                      std::to_string(n.inputs[p].size()) + " are given");
        for (const PipelineLink& l : n.inputs[p]) {
          vtkAlgorithm* up = algorithms_.at(l.node); // order_ put it first
          if (l.port < 0 || l.port >= up->GetNumberOfOutputPorts())
            throw Error(ErrorCode::InvalidArgument, "'" + l.node + "' has no output port " + std::to_string(l.port));
          if (d.inputs[p].repeatable) f->AddInputConnection(static_cast<int>(p), up->GetOutputPort(l.port));
          else f->SetInputConnection(static_cast<int>(p), up->GetOutputPort(l.port));
        }
      }
      auto* consumer = dynamic_cast<SessionConsumer*>(f.Get());
      if (consumer && n.session.empty() && !project_)
        throw Error(ErrorCode::InvalidArgument, n.filter + " reads a template session: give the node a \"session\" file");
      if (!consumer && !n.session.empty()) throw Error(ErrorCode::InvalidArgument, n.filter + " reads no session");
      if (consumer && !n.session.empty()) consumer->SetSession(loadSession(n.session));
      if (consumer && n.session.empty()) {
        if (d.inputs.empty() || d.inputs[0].dataType != "vtkPolyData")
          throw Error(ErrorCode::InvalidArgument, n.filter + " reads the project's session but has no mesh input to find its contours on");
        projectSession_.push_back(n.id);
      }
      algorithms_[n.id] = f;
    } catch (const Error& e) {
      throw inNode(n.id, e);
    }
  }
}

namespace {
// Forwards a running filter's ProgressEvent to the run's ProgressFn, as a
// fraction of the whole graph; a "stop" aborts the filter. VTK calls this
// from inside the filter, so nothing may throw through it.
struct NodeProgress {
  const ProgressFn* progress = nullptr;
  vtkAlgorithm* filter = nullptr;
  std::string id;
  double start = 0, share = 0;
  bool cancelled = false;

  static void onProgress(vtkObject*, unsigned long, void* self, void* callData) {
    auto* p = static_cast<NodeProgress*>(self);
    const double f = callData ? *static_cast<double*>(callData) : 0.0;
    // The executive's own 0 and 1 around RequestData are the node's start and
    // end, which run() reports itself: only the filter's steps go on.
    if (f <= 0.0 || f >= 1.0) return;
    const char* text = p->filter->GetProgressText();
    bool go = true;
    try {
      go = (*p->progress)(p->start + p->share * f, p->id + ": " + (text ? text : "running"));
    } catch (...) {
      go = false;
    }
    if (!go) {
      p->cancelled = true;
      p->filter->SetAbortExecute(1);
    }
  }
};
} // namespace

void PipelineRunner::run(const ProgressFn& progress) {
  ms_.clear();
  int done = 0;
  const double count = static_cast<double>(order_.size());
  for (int i : order_) {
    const PipelineNode& n = graph_.nodes[static_cast<std::size_t>(i)];
    reportProgress(progress, done / count, n.isSource() ? "read " + n.id : "run " + n.id + " (" + n.filter + ")");
    if (!n.isSource()) {
      vtkAlgorithm* f = algorithms_.at(n.id);
      NodeProgress watch{&progress, f, n.id, done / count, 1.0 / count};
      vtkNew<vtkCallbackCommand> cb;
      cb->SetClientData(&watch);
      cb->SetCallback(&NodeProgress::onProgress);
      f->SetProgressText(nullptr); // no message left from an earlier run
      if (std::find(projectSession_.begin(), projectSession_.end(), n.id) != projectSession_.end()) {
        try {
          setProjectSession(f, *project_);
        } catch (const Error& e) {
          throw inNode(n.id, e);
        }
      }
      const unsigned long tag = progress ? f->AddObserver(vtkCommand::ProgressEvent, cb) : 0;
      Timer t;
      try {
        updateOrThrow(f, n.filter);
      } catch (const Error& e) {
        if (tag) f->RemoveObserver(tag);
        f->SetAbortExecute(0);
        if (watch.cancelled) throw Error(ErrorCode::Cancelled, "cancelled by the user during '" + n.id + "' (" + n.filter + ")");
        throw inNode(n.id, e);
      }
      if (tag) f->RemoveObserver(tag);
      ms_[n.id] = t.milliseconds();
      if (watch.cancelled) {
        f->Modified(); // what it made was asked not to be: the next run makes it again
        throw Error(ErrorCode::Cancelled, "cancelled by the user after '" + n.id + "' (" + n.filter + ")");
      }
    }
    ++done;
  }
  reportProgress(progress, 1.0, "done");
}

vtkAlgorithm* PipelineRunner::algorithm(const std::string& id) const {
  graph_.node(id); // names the known ids
  return algorithms_.at(id);
}

int PipelineRunner::outputPorts(const std::string& id) const { return algorithm(id)->GetNumberOfOutputPorts(); }

vtkDataObject* PipelineRunner::output(const std::string& id, int port) const {
  vtkAlgorithm* a = algorithm(id);
  if (port < 0 || port >= a->GetNumberOfOutputPorts()) throw Error(ErrorCode::InvalidArgument, "'" + id + "' has no output port " + std::to_string(port));
  return a->GetOutputDataObject(port);
}

double PipelineRunner::milliseconds(const std::string& id) const {
  const auto it = ms_.find(id);
  return it == ms_.end() ? 0.0 : it->second;
}

void setProjectSession(vtkAlgorithm* filter, const Project& project) {
  auto* consumer = dynamic_cast<SessionConsumer*>(filter);
  if (!consumer) throw Error(ErrorCode::InvalidArgument, std::string(filter->GetClassName()) + " reads no session");
  vtkAlgorithmOutput* in = filter->GetNumberOfInputConnections(0) > 0 ? filter->GetInputConnection(0, 0) : nullptr;
  if (!in) throw Error(ErrorCode::InvalidArgument, std::string(filter->GetClassName()) + ": its mesh input is not connected");
  vtkAlgorithm* producer = in->GetProducer();
  updateOrThrow(producer, producer->GetClassName());
  auto* pd = vtkPolyData::SafeDownCast(producer->GetOutputDataObject(in->GetIndex()));
  if (!pd || pd->GetNumberOfPoints() == 0) throw Error(ErrorCode::InvalidMesh, "the template mesh is empty");
  consumer->SetSession(sessionForTemplate(fromPolyData(pd), project.sketch, project.guidedCurves, project.jointPairs));
}

PipelineGraph pipelineOfProject(const Project& project) {
  // A disabled filter is bypassed: whatever reads it reads its input 0 instead.
  std::map<std::string, const ProjectFilter*> byId;
  for (const ProjectFilter& pf : project.filters) byId[pf.id] = &pf;
  const std::function<PipelineLink(PipelineLink)> through = [&](PipelineLink l) {
    for (int hops = 0; l.node != "mesh"; ++hops) {
      const ProjectFilter* f = byId.at(l.node);
      if (f->enabled) break;
      if (f->inputs.empty() || f->inputs[0].empty() || hops > static_cast<int>(byId.size()))
        throw Error(ErrorCode::InvalidArgument, "filter '" + f->id + "' is disabled and has no input to pass on");
      l = f->inputs[0][0];
    }
    return l;
  };
  PipelineGraph g;
  bool readsMesh = false;
  for (const ProjectFilter& pf : project.filters) {
    if (!pf.enabled) continue;
    PipelineNode n;
    n.id = pf.id;
    n.filter = pf.type;
    n.properties = pf.properties;
    for (const auto& port : pf.inputs) {
      std::vector<PipelineLink> links;
      for (const PipelineLink& l : port) {
        links.push_back(through(l));
        readsMesh = readsMesh || links.back().node == "mesh";
      }
      n.inputs.push_back(links);
    }
    g.nodes.push_back(n);
  }
  if (readsMesh || g.nodes.empty()) {
    if (project.meshes.empty()) throw Error(ErrorCode::InvalidArgument, "the project has no mesh, so its pipeline has no input");
    PipelineNode mesh;
    mesh.id = "mesh";
    mesh.file = project.meshes.front().path;
    g.nodes.insert(g.nodes.begin(), mesh);
  }
  return g;
}

std::string geometryHash(vtkDataObject* data) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  if (auto* pd = vtkPolyData::SafeDownCast(data)) {
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i) {
      double p[3];
      pd->GetPoint(i, p);
      mix(p, sizeof(p));
    }
    for (vtkCellArray* cells : {pd->GetVerts(), pd->GetLines(), pd->GetPolys(), pd->GetStrips()}) {
      if (!cells) continue;
      const vtkIdType count = cells->GetNumberOfCells();
      mix(&count, sizeof(count));
      for (vtkIdType c = 0; c < count; ++c) {
        vtkIdType npts = 0;
        const vtkIdType* ids = nullptr;
        cells->GetCellAtId(c, npts, ids);
        mix(&npts, sizeof(npts));
        mix(ids, sizeof(vtkIdType) * static_cast<std::size_t>(npts));
      }
    }
  } else if (auto* im = vtkImageData::SafeDownCast(data)) {
    int dims[3];
    im->GetDimensions(dims);
    mix(dims, sizeof(dims));
    if (vtkDataArray* s = im->GetPointData()->GetScalars())
      for (vtkIdType t = 0; t < s->GetNumberOfTuples(); ++t)
        for (int c = 0; c < s->GetNumberOfComponents(); ++c) {
          const double v = s->GetComponent(t, c);
          mix(&v, sizeof(v));
        }
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

} // namespace sb
