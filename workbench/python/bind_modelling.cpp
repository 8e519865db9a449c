// Shape from shading (thesis 4.3.2.1), box inference and the line of action
// (thesis ch. 5) for Python.
#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/box_strokes.h"
#include "algorithms/boxes/line_of_action.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "workbench/python/bind_common.h"

namespace sbpy {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::map<char, Eigen::Vector2d> cornersArg(const py::dict& corners) {
  std::map<char, Eigen::Vector2d> out;
  for (const auto& item : corners) {
    const std::string label = py::str(item.first);
    if (label.size() != 1 || std::string("ABCDEFGH").find(label[0]) == std::string::npos)
      invalid("corner labels are the letters A-H of thesis Fig. 66, got '" + label + "'");
    const auto xy = item.second.cast<std::vector<double>>();
    if (xy.size() != 2) invalid("corner " + label + " must be (x, y) pixels");
    out[label[0]] = Eigen::Vector2d(xy[0], xy[1]);
  }
  return out;
}

py::dict solutionDict(const sb::BoxSolution& s) {
  py::dict d;
  d["lengths"] = py::cast(Eigen::Vector3d(s.lengths));
  d["rotation"] = py::cast(Eigen::Matrix3d(s.rotation));
  d["axis"] = py::cast(Eigen::Vector3d(s.axis));
  d["angle_deg"] = s.angleDeg;
  d["origin_px"] = py::cast(Eigen::Vector2d(s.originPx));
  d["depth"] = s.depth;
  d["residual_px"] = s.residualPx;
  return d;
}

sb::BoxSolution solutionArg(const Eigen::Vector3d& lengths, const Eigen::Matrix3d& rotation, const Eigen::Vector2d& origin, double depth) {
  sb::BoxSolution s;
  s.lengths = lengths;
  s.rotation = rotation;
  s.originPx = origin;
  s.depth = depth;
  return s;
}

} // namespace

void bindModelling(py::module_& m) {
  // ---- shape from shading ---------------------------------------------------
  const std::vector<const sb::ParamSchema<sb::ShapeFromShadingOptions>*> sfs = {&sb::shapeFromShadingSchema()};
  m.def(
      "shape_from_shading",
      [](const py::array& image, const py::array& mask, const py::object& progress, const py::kwargs& kwargs) {
        sb::ShapeFromShadingOptions o;
        applyKwargs(kwargs, {&sb::shapeFromShadingSchema()}, o, "shape_from_shading");
        const cv::Mat img = imageFromArray(image, "image"), msk = maskFromArray(mask, "mask");
        if (img.size() != msk.size()) invalid("image and mask must have the same shape");
        const Progress prog(progress);
        sb::SfsResult r = prog.run([&] { return sb::shapeFromShading(img, msk, o, prog.fn()); });
        py::dict d;
        d["height"] = toArray(r.height);
        d["energy"] = r.energy;
        d["ms"] = r.ms;
        return nameSpace(d);
      },
      py::arg("image"), py::arg("mask"), py::arg("progress") = py::none(),
      ("A height map from a shaded image (thesis 4.3.2.1): height (0 outside the mask), energy per iteration, ms. "
       "image: intensities in [0, 1]; mask: nonzero inside. progress(fraction, message) may return False to cancel.\n" +
       schemaDoc(sfs))
          .c_str());
  m.def(
      "render_shading",
      [](const py::array& height, const Eigen::Vector3d& light, double omega, double exponent) {
        const sb::Reflectance R = sb::Reflectance::fromLight(light, omega, exponent);
        return toArray(sb::renderShading(imageFromArray(height, "height"), R));
      },
      py::arg("height"), py::arg("light") = sb::ShapeFromShadingOptions{}.light, py::arg("omega") = sb::ShapeFromShadingOptions{}.omega,
      py::arg("exponent") = sb::ShapeFromShadingOptions{}.exponent,
      "The image of a height map under the hybrid reflectance (eq 4.6): Lambertian with a specular share omega.");
  m.def(
      "sphere_height",
      [](int size, double radiusPx) {
        cv::Mat h, mask;
        sb::sphereHeight(size, radiusPx, h, mask);
        return py::make_tuple(toArray(h), toArray(mask));
      },
      py::arg("size"), py::arg("radius_px"), "A hemisphere's height map and mask (size x size): a ground truth.");
  m.def(
      "vase_height",
      [](int size) {
        cv::Mat h, mask;
        sb::vaseHeight(size, h, mask);
        return py::make_tuple(toArray(h), toArray(mask));
      },
      py::arg("size"), "The vase of Zhang et al. 1999 as a height map and mask: a ground truth.");
  m.def(
      "mesh_height",
      [](const Vertices& V, const Faces& F, int size) {
        cv::Mat h, mask;
        sb::meshHeight(meshFromArrays(V, F), size, h, mask);
        return py::make_tuple(toArray(h), toArray(mask));
      },
      py::arg("V"), py::arg("F"), py::arg("size"), "A mesh's front depth as a height map and mask (seen along -Z).");
  m.def(
      "sfs_errors",
      [](const py::array& height, const py::array& truth, const py::array& mask) {
        const sb::SfsErrors e = sb::sfsErrors(imageFromArray(height, "height"), imageFromArray(truth, "truth"), maskFromArray(mask, "mask"));
        py::dict d;
        d["depth_mean"] = e.depthMean;
        d["depth_std"] = e.depthStd;
        d["grad_mean"] = e.gradMean;
        d["normal_deg_mean"] = e.normalDegMean;
        d["scale"] = e.scale;
        d["offset"] = e.offset;
        d["free_scale"] = e.freeScale;
        d["normal_deg_free"] = e.normalDegFree;
        d["pixels"] = e.pixels;
        return nameSpace(d);
      },
      py::arg("height"), py::arg("truth"), py::arg("mask"),
      "Errors of a height map against a ground truth after the least-squares scale (constrained >= 0: an answer is never "
      "flipped) and offset, the report's sfs measures; free_scale and normal_deg_free: the unconstrained alignment.");
  m.def(
      "relief_mesh",
      [](const py::array& height, const py::array& mask, double heightScale) {
        sb::TriMesh r = sb::reliefMesh(imageFromArray(height, "height"), maskFromArray(mask, "mask"), heightScale);
        return py::make_tuple(py::cast(std::move(r.V)), py::cast(std::move(r.F)));
      },
      py::arg("height"), py::arg("mask"), py::arg("height_scale") = sb::ReliefMeshParams{}.heightScale,
      "The height map's grid inside the mask as a triangle mesh (V, F).");

  // ---- Sketch-to-Box (thesis 5.3.1) -----------------------------------------------
  m.def(
      "infer_box",
      [](const py::dict& corners, const py::kwargs& kwargs) {
        sb::BoxInferenceParams p;
        applyKwargs(kwargs, {&sb::boxInferenceSchema()}, p, "infer_box");
        sb::BoxStatus status = sb::BoxStatus::Ok;
        const sb::BoxSolution s = sb::inferBoxSolution(cornersArg(corners), p, &status); // as vtkSbBoxInference
        if (status != sb::BoxStatus::Ok)
          throw sb::Error(sb::ErrorCode::InvalidSketch, "the corners do not determine a box (give F, G, E, B and at least one more)");
        return nameSpace(solutionDict(s));
      },
      py::arg("corners"),
      ("A 3D box from its sketched corners {'F': (x, y), 'G': ..., ...} in view pixels (thesis 5.3.1, Fig. 66): "
       "lengths, rotation (columns: the edge directions), axis, angle_deg, origin_px, depth, residual_px.\n" +
       schemaDoc<sb::BoxInferenceParams>({&sb::boxInferenceSchema()}))
          .c_str());
  m.def(
      "box_from_strokes",
      [](const std::vector<Array>& strokes, const py::kwargs& kwargs) {
        sb::BoxStrokeParams p;
        applyKwargs(kwargs, {&sb::boxStrokeSchema()}, p, "box_from_strokes");
        std::vector<sb::Polyline2> lines;
        for (std::size_t i = 0; i < strokes.size(); ++i) lines.push_back(polyline2FromArray(strokes[i], "stroke " + std::to_string(i)));
        const sb::BoxFromStrokes r = sb::boxFromStrokes(lines, p);
        py::dict d = solutionDict(r.box);
        py::dict corners;
        for (const auto& [label, q] : r.corners) corners[py::str(std::string(1, label))] = py::cast(Eigen::Vector2d(q));
        d["corners"] = corners;
        d["edges"] = r.edges.size();
        d["hidden"] = r.hidden ? std::string(1, r.hidden) : std::string();
        d["necker_ambiguous"] = r.neckerAmbiguous;
        d["line_residual_px"] = r.lineResidualPx;
        d["messages"] = r.messages;
        d["alternative"] = nameSpace(solutionDict(r.alternative));
        return nameSpace(d);
      },
      py::arg("strokes"),
      ("A 3D box from its edges drawn as strokes (a list of (n, 2) arrays, view pixels; thesis Fig. 67): the box as "
       "infer_box gives it, plus corners (by label), edges, hidden, necker_ambiguous, line_residual_px, messages and the "
       "Necker alternative.\n" +
       schemaDoc<sb::BoxStrokeParams>({&sb::boxStrokeSchema()}))
          .c_str());
  m.def(
      "project_box",
      [](const Eigen::Vector3d& lengths, const Eigen::Matrix3d& rotation, const Eigen::Vector2d& origin) {
        py::dict d;
        for (const auto& [label, p] : sb::projectBox(origin, rotation, lengths)) d[py::str(std::string(1, label))] = py::cast(Eigen::Vector2d(p));
        return d;
      },
      py::arg("lengths"), py::arg("rotation"), py::arg("origin_px"), "The box's eight corners in the view, by label.");
  m.def(
      "box_mesh",
      [](const Eigen::Vector3d& lengths, const Eigen::Matrix3d& rotation, const Eigen::Vector2d& origin, double depth) {
        sb::TriMesh b = sb::boxMesh(solutionArg(lengths, rotation, origin, depth));
        return py::make_tuple(py::cast(std::move(b.V)), py::cast(std::move(b.F)));
      },
      py::arg("lengths"), py::arg("rotation"), py::arg("origin_px"), py::arg("depth") = 0.0, "The box as a closed triangle mesh (V, F).");

  // ---- the line of action (thesis 5.3.2) ------------------------------------------
  m.def(
      "fit_line_of_action",
      [](const Eigen::Vector2d& root, const std::vector<double>& lengths, const std::vector<double>& angles, const Array& stroke,
         const py::kwargs& kwargs) {
        sb::LineOfActionParams p;
        applyKwargs(kwargs, {&sb::lineOfActionSchema()}, p, "fit_line_of_action");
        if (lengths.empty() || lengths.size() != angles.size()) invalid("lengths and angles must have one entry per bone");
        sb::BoneChain2D chain;
        chain.root = root;
        chain.lengths = lengths;
        chain.angles = angles;
        const sb::LineOfActionResult r = sb::fitLineOfAction(chain, polyline2FromArray(stroke, "stroke"), p);
        const auto joints = sb::chainJoints(r.chain);
        Eigen::MatrixX2d J(joints.size(), 2);
        for (std::size_t i = 0; i < joints.size(); ++i) J.row(i) = joints[i].transpose();
        py::dict d;
        d["root"] = py::cast(Eigen::Vector2d(r.chain.root));
        d["lengths"] = r.chain.lengths;
        d["angles"] = r.chain.angles;
        d["joints"] = py::cast(std::move(J));
        d["stroke_params"] = r.strokeParams;
        d["fit_error_px"] = r.fitErrorPx;
        d["iterations"] = r.iterations;
        return nameSpace(d);
      },
      py::arg("root"), py::arg("lengths"), py::arg("angles"), py::arg("stroke"),
      ("Poses a 2D bone chain (root, bone lengths, absolute angles in radians, y up) along a line-of-action stroke (k, 2) "
       "(thesis 5.3.2, Guay et al. 2013): root, angles, joints, stroke_params, fit_error_px, iterations.\n" +
       schemaDoc<sb::LineOfActionParams>({&sb::lineOfActionSchema()}))
          .c_str());
}

} // namespace sbpy
