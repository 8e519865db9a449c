#pragma once
// What every binding file of the sketchbench Python module shares
// (docs/python.md): array conversions in the style of libigl's bindings
// (V: (n, 3) float64, F: (m, 3) int), OpenCV images as views of NumPy
// buffers, parameters by keyword generated from the methods' schemas,
// progress callbacks that can cancel, and results as attribute namespaces.
//
// Copies: a NumPy input of the right dtype and layout (float64 / int32,
// C-contiguous) crosses without conversion and is then copied once into the
// method's own types (sb::TriMesh's column-major matrices, an OpenCV image
// of the method's depth); results are never copied: Eigen results are moved
// into NumPy (pybind11 keeps the matrix alive) and OpenCV results shared
// (the Mat's reference count keeps the buffer).
#include <exception>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <opencv2/core.hpp>

#include "algorithms/core/camera.h"
#include "algorithms/core/error.h"
#include "algorithms/core/param_schema.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/progress.h"
#include "algorithms/core/tri_mesh.h"

namespace sbpy {

namespace py = pybind11;

using Vertices = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Faces = py::array_t<int, py::array::c_style | py::array::forcecast>;

// "BandThreshold" -> "band_threshold", "SFSMethod" -> "sfs_method".
std::string snakeCase(const std::string& camel);

// sb::Error with InvalidArgument naming `what`.
[[noreturn]] void invalid(const std::string& what);

// An (n, 3) float array of vertex positions and an (m, 3) int array of
// counter-clockwise triangles as a TriMesh; InvalidArgument for wrong shapes,
// InvalidMesh for an index out of range.
sb::TriMesh meshFromArrays(const Vertices& V, const Faces& F);
// (n, k) arrays as Eigen matrices (copies; k checked when > 0).
Eigen::MatrixXd matrixFromArray(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, int cols,
                                const std::string& what);
Eigen::MatrixX3d pointsFromArray(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, const std::string& what);
std::vector<int> indicesFromArray(const py::array_t<int, py::array::c_style | py::array::forcecast>& a, const std::string& what);

// A (k, 2) or (k, 3) array as a polyline and back.
sb::Polyline2 polyline2FromArray(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, const std::string& what);
py::array_t<double> toArray(const sb::Polyline2& line);
py::array_t<double> toArray(const sb::Polyline3& line);

// A 2D NumPy array as a cv::Mat header over the same memory (no copy). The
// array must stay alive while the Mat is used.
cv::Mat imageView(const py::array& a, int cvType, const std::string& what);
// A mask: any 2D array, nonzero = inside, as CV_8U 0/255 (a copy only when not uint8 0/255 already).
cv::Mat maskFromArray(const py::array& a, const std::string& what);
// A float64 image (copied when given as another dtype).
cv::Mat imageFromArray(const py::array& a, const std::string& what);
// A cv::Mat as a NumPy array that shares its buffer (the Mat's reference count keeps it).
py::array toArray(const cv::Mat& m);

// Keyword arguments -> a method's Params through its schema. A keyword names
// a parameter in snake_case ("band_threshold") or as in the schema
// ("BandThreshold"); values are checked against the spec (type and range:
// sb::Error InvalidArgument names the parameter and what it accepts).
// Returns false when the schema has no such parameter.
template <class P> bool setParam(const sb::ParamSchema<P>& schema, P& params, const std::string& key, const py::handle& value);
sb::ParamValue paramValueFromPython(const sb::ParamSpec& spec, const py::handle& value);
py::object paramValueToPython(const sb::ParamValue& value);

// Applies every keyword to the first schema that has it; InvalidArgument for
// a keyword none has, naming `what` and the parameters that exist.
template <class P>
void applyKwargs(const py::kwargs& kwargs, const std::vector<const sb::ParamSchema<P>*>& schemas, P& params, const std::string& what);

// The parameter list of schemas for a docstring ("name (type, range, default): doc [reference]").
template <class P> std::string schemaDoc(const std::vector<const sb::ParamSchema<P>*>& schemas);
std::string specDoc(const sb::ParamSpec& spec);

// A Python callable progress(fraction, message) as an sb::ProgressFn: it runs
// with the GIL held; returning False cancels (the work raises
// sketchbench.CancelledError); an exception raised inside the callback
// cancels the work and is raised again from the call (run()).
class Progress {
public:
  explicit Progress(py::object callback) : callback_(std::move(callback)), error_(std::make_shared<std::exception_ptr>()) {}
  sb::ProgressFn fn() const;
  // Runs `work` without the GIL; rethrows the callback's own exception in place of the Cancelled it caused.
  template <class Fn> auto run(Fn&& work) const {
    try {
      py::gil_scoped_release release;
      return work();
    } catch (const sb::Error&) {
      if (*error_) std::rethrow_exception(*error_);
      throw;
    }
  }

private:
  py::object callback_;
  std::shared_ptr<std::exception_ptr> error_;
};

// A types.SimpleNamespace of the dict (results read as attributes: r.height, r.ms).
py::object nameSpace(const py::dict& fields);

// Camera conversions for the binding files.
sb::Camera cameraArg(const py::object& camera);

// The binding files' registrations (module.cpp calls them in this order).
void bindGeometry(py::module_& m);
void bindDescriptors(py::module_& m);
void bindModelling(py::module_& m);
void bindFilters(py::module_& m);

// ---- templates ----------------------------------------------------------

template <class P> bool setParam(const sb::ParamSchema<P>& schema, P& params, const std::string& key, const py::handle& value) {
  for (const auto& f : schema.fields())
    if (f.spec.name == key || snakeCase(f.spec.name) == key) {
      schema.set(params, f.spec.name, paramValueFromPython(f.spec, value));
      return true;
    }
  return false;
}

template <class P>
void applyKwargs(const py::kwargs& kwargs, const std::vector<const sb::ParamSchema<P>*>& schemas, P& params, const std::string& what) {
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    bool found = false;
    for (const auto* s : schemas)
      if (setParam(*s, params, key, item.second)) {
        found = true;
        break;
      }
    if (!found) {
      std::string known;
      for (const auto* s : schemas)
        for (const auto& f : s->fields()) known += (known.empty() ? "" : ", ") + snakeCase(f.spec.name);
      invalid(what + ": no parameter '" + key + "' (parameters: " + known + ")");
    }
  }
}

template <class P> std::string schemaDoc(const std::vector<const sb::ParamSchema<P>*>& schemas) {
  std::string out;
  for (const auto* s : schemas) {
    out += "\nParameters of " + s->method() + " (" + s->reference() + "), by keyword:\n";
    for (const auto& f : s->fields()) out += "    " + specDoc(f.spec) + "\n";
  }
  return out;
}

} // namespace sbpy
