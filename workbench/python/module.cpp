// The compiled part of the sketchbench Python package (docs/python.md):
// error classes, the shared conversions of bind_common.h, and the module.
#include <cctype>
#include <cstring>

#include <nlohmann/json.hpp>

#include "workbench/python/bind_common.h"

namespace sbpy {

std::string snakeCase(const std::string& camel) {
  std::string out;
  for (std::size_t i = 0; i < camel.size(); ++i) {
    const char c = camel[i];
    if (std::isupper(static_cast<unsigned char>(c)) && i > 0) {
      const char prev = camel[i - 1];
      const bool nextLower = i + 1 < camel.size() && std::islower(static_cast<unsigned char>(camel[i + 1]));
      if (std::islower(static_cast<unsigned char>(prev)) || std::isdigit(static_cast<unsigned char>(prev)) ||
          (std::isupper(static_cast<unsigned char>(prev)) && nextLower))
        out += '_';
    }
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

void invalid(const std::string& what) { throw sb::Error(sb::ErrorCode::InvalidArgument, what); }

namespace {
std::string shapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}
} // namespace

sb::TriMesh meshFromArrays(const Vertices& V, const Faces& F) {
  if (V.ndim() != 2 || V.shape(1) != 3) invalid("V must be an (n, 3) array of vertex positions, got shape " + shapeText(V));
  if (F.ndim() != 2 || F.shape(1) != 3) invalid("F must be an (m, 3) array of triangles, got shape " + shapeText(F));
  sb::TriMesh mesh;
  const auto n = V.shape(0), m = F.shape(0);
  mesh.V.resize(n, 3);
  mesh.F.resize(m, 3);
  const auto v = V.unchecked<2>();
  const auto f = F.unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) mesh.V(i, k) = v(i, k);
  for (py::ssize_t i = 0; i < m; ++i)
    for (int k = 0; k < 3; ++k) {
      const int idx = f(i, k);
      if (idx < 0 || idx >= n)
        throw sb::Error(sb::ErrorCode::InvalidMesh, "F[" + std::to_string(i) + "] names vertex " + std::to_string(idx) +
                                                        " of a mesh with " + std::to_string(n) + " vertices");
      mesh.F(i, k) = idx;
    }
  return mesh;
}

Eigen::MatrixXd matrixFromArray(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, int cols,
                                const std::string& what) {
  if (a.ndim() != 2 || (cols > 0 && a.shape(1) != cols))
    invalid(what + " must be an (n, " + (cols > 0 ? std::to_string(cols) : std::string("k")) + ") array, got shape " + shapeText(a));
  Eigen::MatrixXd out(a.shape(0), a.shape(1));
  const auto v = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t k = 0; k < a.shape(1); ++k) out(i, k) = v(i, k);
  return out;
}

Eigen::MatrixX3d pointsFromArray(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, const std::string& what) {
  return matrixFromArray(a, 3, what);
}

std::vector<int> indicesFromArray(const py::array_t<int, py::array::c_style | py::array::forcecast>& a, const std::string& what) {
  if (a.ndim() != 1) invalid(what + " must be a 1D array of indices, got shape " + shapeText(a));
  return std::vector<int>(a.data(), a.data() + a.size());
}

sb::Polyline2 polyline2FromArray(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, const std::string& what) {
  const Eigen::MatrixXd m = matrixFromArray(a, 2, what);
  sb::Polyline2 line;
  for (int i = 0; i < m.rows(); ++i) line.points.emplace_back(m(i, 0), m(i, 1));
  return line;
}

template <int D> static py::array_t<double> polylineArray(const sb::Polyline<D>& line) {
  py::array_t<double> out({static_cast<py::ssize_t>(line.size()), static_cast<py::ssize_t>(D)});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < line.size(); ++i)
    for (int k = 0; k < D; ++k) o(i, k) = line.points[i][k];
  return out;
}
py::array_t<double> toArray(const sb::Polyline2& line) { return polylineArray(line); }
py::array_t<double> toArray(const sb::Polyline3& line) { return polylineArray(line); }

cv::Mat imageView(const py::array& a, int cvType, const std::string& what) {
  if (a.ndim() != 2) invalid(what + " must be a 2D array (rows, columns), got shape " + shapeText(a));
  if (!(a.flags() & py::array::c_style)) invalid(what + " must be C-contiguous (numpy.ascontiguousarray)");
  return cv::Mat(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), cvType, const_cast<void*>(a.data()),
                 static_cast<std::size_t>(a.strides(0)));
}

cv::Mat maskFromArray(const py::array& a, const std::string& what) {
  const auto u8 = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!u8) invalid(what + " must be a 2D array with a numeric dtype");
  const cv::Mat view = imageView(u8, CV_8U, what);
  cv::Mat out;
  cv::compare(view, 0, out, cv::CMP_NE); // 0 / 255, a new buffer the caller owns
  return out;
}

cv::Mat imageFromArray(const py::array& a, const std::string& what) {
  const auto f64 = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!f64) invalid(what + " must be a 2D array with a numeric dtype");
  return imageView(f64, CV_64F, what).clone();
}

py::array toArray(const cv::Mat& m) {
  if (m.empty()) return py::array_t<double>(std::vector<py::ssize_t>{0, 0});
  if (m.channels() != 1) invalid("internal: only single-channel images cross to NumPy");
  py::dtype dt;
  switch (m.depth()) {
  case CV_8U: dt = py::dtype::of<std::uint8_t>(); break;
  case CV_32F: dt = py::dtype::of<float>(); break;
  case CV_64F: dt = py::dtype::of<double>(); break;
  case CV_32S: dt = py::dtype::of<int>(); break;
  case CV_16U: dt = py::dtype::of<std::uint16_t>(); break;
  default: invalid("internal: image depth " + std::to_string(m.depth()) + " has no NumPy dtype");
  }
  auto* keep = new cv::Mat(m); // shares the buffer; freed with the array
  py::capsule owner(keep, [](void* p) { delete static_cast<cv::Mat*>(p); });
  return py::array(dt, {static_cast<py::ssize_t>(m.rows), static_cast<py::ssize_t>(m.cols)},
                   {static_cast<py::ssize_t>(m.step[0]), static_cast<py::ssize_t>(m.elemSize())}, keep->data, owner);
}

sb::ParamValue paramValueFromPython(const sb::ParamSpec& spec, const py::handle& value) {
  const std::string name = snakeCase(spec.name);
  sb::ParamValue v;
  switch (spec.type) {
  case sb::ParamType::Bool:
    if (!py::isinstance<py::bool_>(value)) invalid(name + " takes True or False, got " + std::string(py::repr(value)));
    v = value.cast<bool>();
    break;
  case sb::ParamType::Int:
    if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value))
      invalid(name + " takes an int, got " + std::string(py::repr(value)));
    v = value.cast<long long>();
    break;
  case sb::ParamType::Double:
    if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)))
      invalid(name + " takes a number, got " + std::string(py::repr(value)));
    v = value.cast<double>();
    break;
  case sb::ParamType::Enum:
  case sb::ParamType::String:
    if (!py::isinstance<py::str>(value)) invalid(name + " takes a str, got " + std::string(py::repr(value)));
    v = value.cast<std::string>();
    break;
  }
  try {
    return sb::checkedParamValue(spec, v);
  } catch (const sb::Error& e) {
    throw sb::Error(e.code(), name + ": " + e.what()); // the keyword the Python caller typed, then the schema's sentence
  }
}

py::object paramValueToPython(const sb::ParamValue& value) {
  return std::visit([](const auto& v) -> py::object { return py::cast(v); }, value);
}

std::string specDoc(const sb::ParamSpec& spec) {
  std::string range;
  switch (spec.type) {
  case sb::ParamType::Bool: range = "bool"; break;
  case sb::ParamType::Int: range = "int, " + sb::toString(sb::ParamValue(static_cast<long long>(spec.min))) + ".." +
                                   sb::toString(sb::ParamValue(static_cast<long long>(spec.max)));
    break;
  case sb::ParamType::Double: range = "float, " + sb::toString(sb::ParamValue(spec.min)) + ".." + sb::toString(sb::ParamValue(spec.max));
    break;
  case sb::ParamType::Enum: {
    range = "one of";
    for (const auto& c : spec.choices) range += " '" + c + "'";
    break;
  }
  case sb::ParamType::String: range = "str"; break;
  }
  std::string s = snakeCase(spec.name) + " (" + range + (spec.unit.empty() ? "" : ", " + spec.unit) +
                  ", default " + sb::toString(spec.defaultValue) + "): " + spec.doc;
  if (!spec.reference.empty()) s += " [" + spec.reference + "]";
  return s;
}

sb::ProgressFn Progress::fn() const {
  if (callback_.is_none()) return {};
  auto callback = callback_;
  auto error = error_;
  return [callback, error](double fraction, const std::string& message) -> bool {
    py::gil_scoped_acquire gil;
    if (*error) return false;
    try {
      const py::object r = callback(fraction, message);
      return r.is_none() || r.cast<bool>();
    } catch (py::error_already_set&) {
      *error = std::current_exception();
      return false;
    }
  };
}

py::object nameSpace(const py::dict& fields) {
  return py::module_::import("types").attr("SimpleNamespace")(**fields);
}

namespace {

// sketchbench.Error and one subclass per sb::ErrorCode, each with the class
// attribute `code` (the error class's name). Some are also the builtin that a
// Python user catches for such a failure (ValueError, FileNotFoundError, OSError).
struct ErrorClass {
  sb::ErrorCode code;
  const char* name;
  PyObject* builtin; // a second base, or null
  PyObject* type = nullptr;
};

std::vector<ErrorClass>& errorClasses() {
  static std::vector<ErrorClass> classes = {
      {sb::ErrorCode::InvalidArgument, "InvalidArgumentError", PyExc_ValueError},
      {sb::ErrorCode::FileNotFound, "FileNotFoundError", PyExc_FileNotFoundError},
      {sb::ErrorCode::FileFormat, "FileFormatError", PyExc_ValueError},
      {sb::ErrorCode::InvalidMesh, "InvalidMeshError", PyExc_ValueError},
      {sb::ErrorCode::InvalidSketch, "InvalidSketchError", PyExc_ValueError},
      {sb::ErrorCode::NumericalFailure, "NumericalFailureError", nullptr},
      {sb::ErrorCode::NoDisplay, "NoDisplayError", nullptr},
      {sb::ErrorCode::Cancelled, "CancelledError", nullptr},
      {sb::ErrorCode::IoError, "IoError", PyExc_OSError},
      {sb::ErrorCode::Internal, "InternalError", nullptr},
  };
  return classes;
}

PyObject* baseError = nullptr;

void addErrorClasses(py::module_& m) {
  baseError = PyErr_NewExceptionWithDoc("sketchbench.Error",
                                        "Every SketchBench failure: `code` names its class (e.g. 'InvalidMesh'), "
                                        "str(e) is the one sentence that names the problem.",
                                        PyExc_RuntimeError, nullptr);
  m.add_object("Error", py::handle(baseError));
  for (auto& c : errorClasses()) {
    py::tuple bases = c.builtin ? py::make_tuple(py::handle(baseError), py::handle(c.builtin)) : py::make_tuple(py::handle(baseError));
    py::dict dict;
    dict["code"] = sb::errorCodeName(c.code);
    const std::string qualified = std::string("sketchbench.") + c.name;
    c.type = PyErr_NewException(qualified.c_str(), bases.ptr(), dict.ptr());
    if (!c.type) throw py::error_already_set();
    m.add_object(c.name, py::handle(c.type));
  }
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sb::Error& e) {
      for (const auto& c : errorClasses())
        if (c.code == e.code()) {
          PyErr_SetString(c.type, e.what());
          return;
        }
      PyErr_SetString(baseError, e.what());
    }
  });
}

} // namespace

sb::Camera cameraArg(const py::object& camera) {
  if (py::isinstance<sb::Camera>(camera)) return camera.cast<sb::Camera>();
  if (py::isinstance<py::str>(camera)) return sb::cameraFromJson(nlohmann::json::parse(camera.cast<std::string>()));
  if (py::isinstance<py::dict>(camera)) {
    const std::string text = py::module_::import("json").attr("dumps")(camera).cast<std::string>();
    return sb::cameraFromJson(nlohmann::json::parse(text));
  }
  invalid("camera must be a sketchbench.Camera, its JSON text or dict, got " + std::string(py::repr(camera)));
}

} // namespace sbpy

PYBIND11_MODULE(_sketchbench, m) {
  m.doc() = "SketchBench's methods and filters (the compiled part of the sketchbench package; see docs/python.md)";
  sbpy::addErrorClasses(m);
  sbpy::bindGeometry(m);
  sbpy::bindDescriptors(m);
  sbpy::bindModelling(m);
  sbpy::bindFilters(m);
  m.def("snake_case", &sbpy::snakeCase, "The Python keyword of a schema parameter name ('BandThreshold' -> 'band_threshold').");
}
