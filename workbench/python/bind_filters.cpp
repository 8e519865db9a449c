// The SketchBench VTK filters for Python: the registry, filters created as
// VTK objects of VTK's own Python wrapping (vtkPythonUtil, so they connect to
// any `vtk` object), their property tables, updates with progress, cancel and
// SketchBench's error classes, and pipelines and projects as the workbench
// saves them. sketchbench/__init__.py builds a Python class per filter on this.
#include <filesystem>

#include <PyVTKObject.h>
#include <vtkAlgorithm.h>
#include <vtkDataObject.h>
#include <vtkPythonUtil.h>

#include "workbench/project/project.h"
#include "algorithms/core/session.h"
#include "workbench/filters/filter_registry.h"
#include "workbench/filters/pipeline_runner.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/python/bind_common.h"

namespace sbpy {

namespace {

// The C++ algorithm of a VTK Python object (or of an object with __vtk__(),
// as the generated filter classes have).
vtkAlgorithm* algorithmArg(const py::handle& obj) {
  vtkObjectBase* p = vtkPythonUtil::GetPointerFromObject(obj.ptr(), "vtkAlgorithm");
  if (!p) {
    PyErr_Clear();
    invalid("expected a VTK algorithm, got " + std::string(py::repr(obj)));
  }
  return static_cast<vtkAlgorithm*>(p);
}

py::object vtkObject(vtkObjectBase* p) {
  if (!p) return py::none();
  PyObject* o = vtkPythonUtil::GetObjectFromPointer(p);
  if (!o) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(o);
}

py::dict specDict(const sb::ParamSpec& s) {
  py::dict d;
  d["name"] = s.name;
  d["keyword"] = snakeCase(s.name);
  d["label"] = s.label;
  d["type"] = sb::paramTypeName(s.type);
  d["default"] = paramValueToPython(s.defaultValue);
  if (s.type == sb::ParamType::Int || s.type == sb::ParamType::Double) {
    d["min"] = s.type == sb::ParamType::Int ? py::object(py::int_(static_cast<long long>(s.min))) : py::object(py::float_(s.min));
    d["max"] = s.type == sb::ParamType::Int ? py::object(py::int_(static_cast<long long>(s.max))) : py::object(py::float_(s.max));
  }
  d["choices"] = s.choices;
  d["unit"] = s.unit;
  d["doc"] = s.doc;
  d["reference"] = s.reference;
  d["docstring"] = specDoc(s);
  return d;
}

py::list portList(const std::vector<sb::FilterPort>& ports) {
  py::list out;
  for (const auto& p : ports) {
    py::dict d;
    d["data_type"] = p.dataType;
    d["optional"] = p.optional;
    d["repeatable"] = p.repeatable;
    out.append(d);
  }
  return out;
}

// The pipeline graph's JSON (pipeline_graph.h), as a string, with paths against `dir`.
sb::PipelineGraph graphArg(const std::string& text, const std::string& dir) { return sb::pipelineFromString(text, dir, "pipeline"); }

// What a run gives Python: outputs (node -> its VTK data objects, per port) and ms (node -> milliseconds).
py::object runResult(const sb::PipelineRunner& runner) {
  py::dict outputs, ms;
  for (const auto& n : runner.graph().nodes) {
    py::list ports;
    for (int p = 0; p < runner.outputPorts(n.id); ++p) ports.append(vtkObject(runner.output(n.id, p)));
    outputs[py::str(n.id)] = ports;
    ms[py::str(n.id)] = runner.milliseconds(n.id);
  }
  py::dict d;
  d["outputs"] = outputs;
  d["ms"] = ms;
  return nameSpace(d);
}

} // namespace

void bindFilters(py::module_& m) {
  m.def(
      "filter_names",
      [] {
        std::vector<std::string> names;
        for (const auto& f : sb::filterRegistry()) names.push_back(f.name);
        return names;
      },
      "The registered SketchBench filters (`sketchbench filters`).");
  m.def(
      "describe_filter",
      [](const std::string& name) {
        const sb::FilterDescription d = sb::describeFilter(sb::findFilter(name));
        py::dict out;
        out["name"] = d.info->name;
        out["category"] = d.info->category;
        out["doc"] = d.info->doc;
        out["display_name"] = d.displayName;
        out["inputs"] = portList(d.inputs);
        out["outputs"] = portList(d.outputs);
        py::list props;
        for (const auto& s : d.properties) props.append(specDict(s));
        out["properties"] = props;
        return out;
      },
      py::arg("name"), "A filter's category, one-line doc, ports and parameters (each with its schema entry).");
  m.def(
      "new_filter", [](const std::string& name) { return vtkObject(sb::findFilter(name).create()); }, py::arg("name"),
      "A new instance of a registered filter as a VTK object (its nearest wrapped VTK class, e.g. vtkPolyDataAlgorithm).");
  m.def(
      "wrap_filter",
      [](const py::type& cls, const std::string& name) {
        // An instance of `cls`, a Python subclass of the filter's nearest wrapped VTK class
        // (sketchbench/__init__.py), around a new C++ filter: VTK keeps the pairing in its
        // object map, so the same Python object comes back wherever VTK returns the filter.
        vtkSmartPointer<vtkAlgorithm> f = sb::findFilter(name).create();
        PyObject* o = PyVTKObject_FromPointer(reinterpret_cast<PyTypeObject*>(cls.ptr()), nullptr, f);
        if (!o) throw py::error_already_set();
        return py::reinterpret_steal<py::object>(o);
      },
      py::arg("cls"), py::arg("name"));
  m.def(
      "get_property",
      [](const py::object& filter, const std::string& name) { return paramValueToPython(sb::propertiesOf(algorithmArg(filter)).properties().get(name)); },
      py::arg("filter"), py::arg("name"));
  m.def(
      "set_property",
      [](const py::object& filter, const std::string& name, const py::handle& value) {
        vtkAlgorithm* alg = algorithmArg(filter);
        sb::PropertyTable& table = sb::propertiesOf(alg).properties();
        const sb::ParamValue v = paramValueFromPython(table.spec(name), value);
        if (table.changedBy([&] { table.set(name, v); })) alg->Modified();
      },
      py::arg("filter"), py::arg("name"), py::arg("value"), "Sets a property (type and range checked: sketchbench.InvalidArgumentError).");
  m.def(
      "reset_properties",
      [](const py::object& filter) {
        vtkAlgorithm* alg = algorithmArg(filter);
        sb::PropertyTable& table = sb::propertiesOf(alg).properties();
        if (table.changedBy([&] { table.resetToDefaults(); })) alg->Modified();
      },
      py::arg("filter"));
  m.def(
      "update",
      [](const py::object& filter, const py::object& progress, const std::string& what) {
        vtkAlgorithm* alg = algorithmArg(filter);
        const Progress prog(progress);
        prog.run([&] {
          sb::updateWithProgress(alg, prog.fn(), what.empty() ? std::string(alg->GetClassName()) : what);
          return 0;
        });
      },
      py::arg("filter"), py::arg("progress") = py::none(), py::arg("what") = "",
      "Updates the filter and everything upstream; a filter's failure is raised as its sketchbench error class, "
      "progress(fraction, message) is called with the filter's own steps and may return False to cancel.");
  m.def(
      "set_session",
      [](const py::object& filter, const py::object& session) {
        vtkAlgorithm* alg = algorithmArg(filter);
        auto* consumer = dynamic_cast<sb::SessionConsumer*>(alg);
        if (!consumer) invalid(std::string(alg->GetClassName()) + " reads no session");
        consumer->SetSession(py::isinstance<py::str>(session) ? sb::loadSession(session.cast<std::string>()) : session.cast<sb::Session>());
        alg->Modified();
      },
      py::arg("filter"), py::arg("session"), "Gives a session-reading filter a session (a sketchbench.Session or a session file).");
  m.def(
      "reads_session", [](const py::object& filter) { return dynamic_cast<sb::SessionConsumer*>(algorithmArg(filter)) != nullptr; },
      py::arg("filter"));

  // ---- pipelines and projects ------------------------------------------------
  m.def(
      "check_pipeline",
      [](const std::string& text, const std::string& dir) {
        const sb::PipelineGraph g = graphArg(text, dir);
        g.order();
        for (const auto& n : g.nodes) {
          if (n.isSource()) continue;
          vtkSmartPointer<vtkAlgorithm> f = sb::findFilter(n.filter).create();
          for (const auto& [name, value] : n.properties) sb::propertiesOf(f).properties().setFromString(name, value);
        }
        return sb::pipelineToString(g, dir);
      },
      py::arg("text"), py::arg("dir"),
      "Checks a pipeline's JSON (ids, links, no cycle, known filters and property values); returns it normalised.");
  m.def(
      "save_pipeline", [](const std::string& text, const std::string& path) {
        const std::string dir = std::filesystem::absolute(path).parent_path().string();
        sb::savePipeline(graphArg(text, dir), path);
      },
      py::arg("text"), py::arg("path"), "Saves a pipeline file (atomic), as `sketchbench pipeline run` reads it.");
  m.def(
      "run_pipeline",
      [](const std::string& text, const std::string& dir, const py::object& progress) {
        auto runner = std::make_shared<sb::PipelineRunner>(graphArg(text, dir));
        const Progress prog(progress);
        prog.run([&] {
          runner->run(prog.fn());
          return 0;
        });
        return runResult(*runner);
      },
      py::arg("text"), py::arg("dir"), py::arg("progress") = py::none(),
      "Runs a pipeline (its JSON, paths against dir) as `sketchbench pipeline run` does: outputs (node -> list of VTK "
      "data objects per port) and ms (node -> milliseconds).");
  m.def(
      "save_project",
      [](const std::string& text, const std::string& dir, const std::string& path, const std::string& title, const std::string& result) {
        const sb::PipelineGraph g = graphArg(text, dir);
        g.order();
        sb::Project project;
        project.title = title;
        project.result = result;
        std::string meshId;
        for (const auto& n : g.nodes) {
          if (!n.isSource()) continue;
          if (!meshId.empty())
            invalid("a project has one template mesh; the pipeline reads two files ('" + meshId + "' and '" + n.id + "')");
          meshId = n.id;
          project.meshes.push_back({std::filesystem::path(n.file).filename().string(), n.file});
        }
        for (const auto& n : g.nodes) {
          if (n.isSource()) continue;
          if (n.id == "mesh") invalid("a filter of a project may not be called 'mesh'");
          vtkSmartPointer<vtkAlgorithm> f = sb::findFilter(n.filter).create();
          for (const auto& [name, value] : n.properties) sb::propertiesOf(f).properties().setFromString(name, value);
          sb::ProjectFilter pf;
          pf.id = n.id;
          pf.type = n.filter;
          pf.properties = n.properties;
          for (const auto& port : n.inputs) {
            std::vector<sb::PipelineLink> links;
            for (sb::PipelineLink l : port) {
              if (l.node == meshId) l.node = "mesh";
              links.push_back(l);
            }
            pf.inputs.push_back(links);
          }
          project.filters.push_back(pf);
        }
        sb::saveProject(project, path);
      },
      py::arg("text"), py::arg("dir"), py::arg("path"), py::arg("title") = "Untitled", py::arg("result") = "",
      "Saves a pipeline as a project file the workbench opens (atomic): its file node becomes the project's mesh, "
      "its filters the pipeline browser's.");
  m.def(
      "load_project",
      [](const std::string& path) {
        const sb::Project p = sb::loadProject(path);
        py::dict d;
        d["title"] = p.title;
        d["result"] = p.result;
        py::list meshes, filters;
        for (const auto& mesh : p.meshes) meshes.append(py::make_tuple(mesh.name, mesh.path));
        for (const auto& f : p.filters) {
          py::dict fd;
          fd["id"] = f.id;
          fd["type"] = f.type;
          fd["enabled"] = f.enabled;
          py::list inputs;
          for (const auto& port : f.inputs) {
            py::list links;
            for (const auto& l : port) links.append(sb::linkText(l));
            inputs.append(links);
          }
          fd["inputs"] = inputs;
          py::dict props;
          for (const auto& [name, value] : f.properties) props[py::str(name)] = value;
          fd["properties"] = props;
          filters.append(fd);
        }
        d["meshes"] = meshes;
        d["filters"] = filters;
        d["strokes"] = p.sketch.strokes.size();
        return nameSpace(d);
      },
      py::arg("path"), "A project file's title, meshes, pipeline filters and sketch size (what the workbench opens).");
  m.def(
      "run_project",
      [](const std::string& path, const py::object& progress) {
        auto project = std::make_shared<sb::Project>(sb::loadProject(path));
        auto runner = std::make_shared<sb::PipelineRunner>(sb::pipelineOfProject(*project), project.get());
        const Progress prog(progress);
        prog.run([&] {
          runner->run(prog.fn());
          return 0;
        });
        return runResult(*runner);
      },
      py::arg("path"), py::arg("progress") = py::none(),
      "Runs a project's pipeline as the workbench does (the project's sketch as the session of filters that read one).");
}

} // namespace sbpy
