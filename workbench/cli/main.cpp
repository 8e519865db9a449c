// sketchbench: the command line of SketchBench. Each subcommand assembles the
// same pipeline the GUI uses; results are JSON on stdout or in --out; errors
// are one line on stderr and a non-zero exit status.
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>
#include <opencv2/imgproc.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPolyData.h>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/contours/suggestive_contours.h"
#include "algorithms/core/camera.h"
#include "algorithms/core/session.h"
#include "algorithms/deformation/template_deformation.h"
#include "algorithms/skeleton/sketch_skeleton.h"
#include "algorithms/core/project.h"
#include "datasets/dataset_paths.h"
#include "datasets/makehuman.h"
#include "datasets/muscles.h"
#include "datasets/rig_cache.h"
#include "datasets/synthetic_session.h"
#include "evaluation/deformation_gallery.h"
#include "evaluation/deformation_metrics.h"
#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/boxes/box_io.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/detail/detail_transfer.h"
#include "datasets/template_meshes.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "algorithms/boxes/box_parts.h"
#include "algorithms/boxes/line_of_action.h"
#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/timer.h"
#include "evaluation/report.h"
#include "workbench/app/gui_main.h"
#include "workbench/cli/model_commands.h"
#include "workbench/cli/retrieval_commands.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/offscreen_renderer.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/template_pipeline.h"
#include "workbench/filters/vtk_conversions.h"

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

ojson vec(const Eigen::Vector3d& v) { return ojson::array({v.x(), v.y(), v.z()}); }

// Progress on stderr: a bar on a terminal, a line per step otherwise.
sb::ProgressFn stderrProgress() {
  const bool tty = ::isatty(STDERR_FILENO);
  return [tty, last = std::string()](double f, const std::string& msg) mutable {
    if (tty) {
      std::fprintf(stderr, "\r[%3d%%] %-60.60s", static_cast<int>(100 * f), msg.c_str());
      if (f >= 1.0) std::fputc('\n', stderr);
    } else if (msg != last) {
      std::fprintf(stderr, "[%3d%%] %s\n", static_cast<int>(100 * f), msg.c_str());
    }
    last = msg;
    return true;
  };
}

void emit(const ojson& j, const std::string& out) {
  const std::string text = j.dump(2) + "\n";
  if (out.empty()) std::cout << text;
  else sb::atomicWriteFile(out, text);
}

ojson meshInfo(const std::string& path) {
  sb::MeshReadInfo info;
  const sb::TriMesh mesh = sb::readMesh(path, &info);
  const sb::MeshReport r = sb::validateMesh(mesh);
  const sb::BoundingBox box = sb::boundingBox(mesh);
  ojson problems = ojson::array();
  for (const auto& p : r.problems()) problems.push_back(p);
  return {{"file", path},
          {"format", info.format},
          {"bytes", info.bytes},
          {"vertices", r.vertices},
          {"triangles", r.faces},
          {"polygons_triangulated", info.polygonsTriangulated},
          {"bounding_box", {{"min", vec(box.min)}, {"max", vec(box.max)}, {"diagonal", box.diagonal()}}},
          {"surface_area", sb::surfaceArea(mesh)},
          {"manifold", r.manifold()},
          {"closed", r.closed()},
          {"boundary_edges", r.boundaryEdges},
          {"boundary_loops", r.boundaryLoops},
          {"degenerate_faces", r.degenerateFaces},
          {"duplicate_faces", r.duplicateFaces},
          {"non_manifold_edges", r.nonManifoldEdges},
          {"non_manifold_vertices", r.nonManifoldVertices},
          {"isolated_vertices", r.isolatedVertices},
          {"components", r.components},
          {"problems", problems}};
}

std::string meshPath(const std::string& spec) { return sb::templateMeshPath(spec); }
sb::TriMesh loadTemplate(const std::string& spec, std::optional<sb::Rig>* rig) { return sb::loadTemplateMesh(spec, rig); }

// A stroke file: a sketch JSON (all its strokes) or {"points": [[x, y], ...]} (one stroke), view pixels.
std::vector<sb::Polyline2> readStrokesFile(const std::string& path) {
  const nlohmann::json sj = nlohmann::json::parse(sb::readFile(path), nullptr, false);
  if (sj.is_discarded()) throw sb::Error(sb::ErrorCode::FileFormat, path + ": not valid JSON");
  sb::Polyline2 stroke;
  if (sj.is_object() && sj.value("format", std::string()) == "sketchbench-sketch") {
    const sb::Sketch sk = sb::sketchFromJson(sj);
    if (sk.strokes.empty()) throw sb::Error(sb::ErrorCode::InvalidSketch, path + ": the sketch has no strokes");
    std::vector<sb::Polyline2> all;
    for (const auto& st : sk.strokes) all.push_back(sb::strokePolyline(st));
    return all;
  }
  if (!sj.is_object() || !sj.contains("points") || !sj["points"].is_array())
    throw sb::Error(sb::ErrorCode::FileFormat, path + ": expected a sketch or {\"points\": [[x, y], ...]}");
  for (const auto& q : sj["points"]) {
    if (!q.is_array() || q.size() < 2 || !q[0].is_number() || !q[1].is_number())
      throw sb::Error(sb::ErrorCode::FileFormat, path + ": a point is not [x, y]");
    stroke.points.emplace_back(q[0].get<double>(), q[1].get<double>());
  }
  return {stroke};
}

// The last stroke of a stroke file.
sb::Polyline2 readStrokeFile(const std::string& path) { return readStrokesFile(path).back(); }

ojson jointPairsJson(const std::vector<sb::JointPair>& pairs) {
  ojson out = ojson::array();
  for (const auto& p : pairs) out.push_back({{"template", p.templateJoint}, {"sketch", p.sketchJoint}});
  return out;
}

ojson polylineJson(const std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>>& pts) {
  ojson a = ojson::array();
  for (const auto& p : pts) a.push_back(vec(p));
  return a;
}

ojson sectionTablesJson(const sb::SectionResult& r) {
  ojson tables = ojson::object();
  for (const auto& t : r.tables) tables[t.name] = ojson::parse(t.toJsonText());
  return tables;
}

std::string commandLine(int argc, char** argv) {
  std::string s = "sketchbench";
  for (int i = 1; i < argc; ++i) s += std::string(" ") + argv[i];
  return s;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"SketchBench: sketch-based 3D character modelling workbench and benchmarks"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sketchbench 0.1.0");

  // gui
  sb::app::GuiOptions gui;
  auto* cGui = app.add_subcommand("gui", "open the workbench (needs an X display)");
  cGui->add_option("--project", gui.project, "project file to open (default: the embedded default project)");
  cGui->add_option("--screenshot", gui.screenshot, "save a PNG of the whole window after loading, then quit");
  cGui->add_option("--quit-after", gui.quitAfterMs, "quit after MS milliseconds (with --screenshot: when to take it)");
  cGui->add_flag("--no-recover", gui.noRecover, "ignore an autosave left by a crashed session");
  cGui->add_flag("--recover", gui.recover, "open the autosave left by a crashed session without asking")->excludes("--no-recover");

  // info
  std::string infoMesh, infoOut;
  auto* cInfo = app.add_subcommand("info", "validate a mesh and print its statistics as JSON");
  cInfo->add_option("MESH", infoMesh, "mesh file (obj, ply, stl, off, vtp) or cgal:NAME")->required();
  cInfo->add_option("--out", infoOut, "write the JSON here instead of stdout");

  // convert
  std::string convIn, convOut;
  bool convClean = false;
  double convTol = 0.0;
  auto* cConv = app.add_subcommand("convert", "convert a mesh between formats (optionally cleaning it)");
  cConv->add_option("IN", convIn, "input mesh (obj, ply, stl, off, vtp)")->required();
  cConv->add_option("OUT", convOut, "output mesh (obj, ply, stl, off, vtp, gltf)")->required();
  cConv->add_flag("--clean", convClean, "validate and clean (merge duplicates, drop degenerate faces, fix non-manifold)");
  cConv->add_option("--merge-tolerance", convTol, "with --clean: merge distance as a fraction of the bbox diagonal")
      ->check(CLI::Range(0.0, 0.1));
  int convLoop = 0;
  cConv->add_option("--loop", convLoop, "Loop-subdivide N times after cleaning (4^N x the triangles; needs a manifold mesh)")
      ->check(CLI::Range(0, 6));

  // render
  std::string renMesh, renView = "0,0", renOut, renStyle = "surface";
  int renSize = 512;
  auto* cRen = app.add_subcommand("render", "render a mesh offscreen to a PNG (needs an X display)");
  cRen->add_option("MESH", renMesh, "mesh file or cgal:NAME")->required();
  cRen->add_option("--view", renView, "AZIMUTH,ELEVATION in degrees (0,0 looks along -Z)");
  cRen->add_option("--size", renSize, "image width and height in pixels")->check(CLI::Range(16, 8192));
  cRen->add_option("--style", renStyle, "surface, silhouette or lines")
      ->check(CLI::IsMember({"surface", "silhouette", "lines"}));
  cRen->add_option("--out", renOut, "PNG file")->required();

  // contours
  std::string conMesh, conView = "0,0", conOut;
  int conSize = 1024;
  double conBand = 0.3;
  auto* cCon = app.add_subcommand("contours", "occluding contours of a mesh in a view (thesis 3.3.3) as JSON or PNG");
  cCon->add_option("MESH", conMesh, "mesh file or cgal:NAME")->required();
  cCon->add_option("--view", conView, "AZIMUTH,ELEVATION in degrees");
  cCon->add_option("--size", conSize, "image size of the view in pixels")->check(CLI::Range(16, 8192));
  cCon->add_option("--band", conBand, "|n.v| threshold of the band of eq 3.6")->check(CLI::Range(0.0, 1.0));
  cCon->add_option("--out", conOut, "contours.json (curves in 3D and pixels) or contours.png (drawn)")->required();
  bool conSuggestive = false;
  cCon->add_flag("--suggestive", conSuggestive, "also the suggestive contours (DeCarlo 2003), drawn in blue");

  // session
  auto* cSes = app.add_subcommand("session", "template-modelling sessions (sketch, camera, guided contours, anchors)");
  cSes->require_subcommand(1);
  std::string synTemplate, synView = "0,0", synOut;
  sb::SyntheticSessionParams synParams;
  std::string synNear;
  auto* cSyn = cSes->add_subcommand("synth", "make a synthetic session from a template's own occluding contour");
  cSyn->add_option("--template", synTemplate, "mesh file, cgal:NAME or makehuman:VARIANT[@TRIANGLES]")->required();
  cSyn->add_option("--view", synView, "AZIMUTH,ELEVATION of the session camera");
  cSyn->add_option("--amplitude", synParams.amplitudePx, "largest sideways push of the sketch, px");
  cSyn->add_option("--fraction", synParams.fraction, "share of the longest contour used")->check(CLI::Range(0.05, 1.0));
  cSyn->add_option("--centre", synParams.centre, "where along the contour (0..1)")->check(CLI::Range(0.0, 1.0));
  cSyn->add_option("--seed", synParams.seed, "seed of the hand jitter");
  cSyn->add_option("--near", synNear, "X,Y: use the outline passing nearest this image point (fractions 0..1, y down)");
  cSyn->add_option("--max-length", synParams.maxLengthPx, "longest guided contour, px of the session image");
  cSyn->add_flag("--longest-chain", synParams.longestChain,
                 "use the zero set's longest chain, hidden folds included (a whole-body loop; not what a person draws)");
  cSyn->add_option("--out", synOut, "session JSON")->required();

  // deform
  std::string defTemplate, defSession, defMethod = "lme", defOut, defMetrics;
  auto* cDef = app.add_subcommand("deform", "deform a template to a session's sketch (thesis 3.3.4-3.3.5)");
  cDef->add_option("--template", defTemplate,
                   "mesh file, cgal:NAME or makehuman:VARIANT[@TRIANGLES] (with its rig; default: the session's template)");
  cDef->add_option("--session", defSession, "session JSON")->required();
  cDef->add_option("--method", defMethod, "mvc, lme or arap")->check(CLI::IsMember({"mvc", "lme", "arap"}));
  cDef->add_option("--out", defOut, "deformed mesh (obj, ply, stl, off, vtp, gltf)")->required();
  cDef->add_option("--metrics", defMetrics, "write timings and quality figures here as JSON (default: stdout)");
  std::string defGallery;
  cDef->add_option("--gallery", defGallery,
                   "PNG: the template with the sketch and the result, from the session's view, close up and from the side (needs X)");
  std::string defCorr = "anchors";
  cDef->add_option("--correspondence", defCorr, "anchors (thesis 3.3.4) or kraevoy-hmm (the baseline)")
      ->check(CLI::IsMember({"anchors", "kraevoy-hmm"}));
  std::string defJoints = "session";
  cDef->add_option("--joints", defJoints,
                   "session (the session's joint pairs) or auto (pairs proposed from the sketch's skeleton); templates "
                   "without a rig get a curve skeleton (CGAL mean-curvature flow)")
      ->check(CLI::IsMember({"session", "auto"}));

  // skeleton
  std::string skIn, skOut;
  auto* cSk = app.add_subcommand("skeleton", "2D skeleton of a sketch's enclosed region (thesis 3.3.5.1) as JSON or PNG");
  cSk->add_option("SKETCH", skIn, "sketch JSON, session JSON or project file")->required();
  cSk->add_option("--out", skOut, "skeleton.json (joints, radii, bones) or skeleton.png (drawn over the strokes)")->required();

  // templates
  std::string tplDataset = "makehuman", tplOut;
  bool tplQuick = false;
  auto* cTpl = app.add_subcommand("templates", "generate MakeHuman template variants (thesis 3.3.2.1) as OBJ files");
  cTpl->add_option("--dataset", tplDataset, "makehuman or makehuman:DIR (a MakeHuman hm08 folder)");
  cTpl->add_option("--out", tplOut, "folder for the OBJ files and templates.json")->required();
  cTpl->add_flag("--quick", tplQuick, "two variants only");

  // report
  // sfs
  std::string sfsImage, sfsMethod = "yang-han", sfsOut, sfsPreview, sfsMesh, sfsMask;
  std::vector<double> sfsLight = {0, 0, 1};
  double sfsMu = 0.02, sfsOmega = 0, sfsK = 20, sfsReliefScale = 1.0;
  int sfsIterations = -1;
  auto* cSfs = app.add_subcommand("sfs", "shape from shading of an image (thesis 4.3.2.1): a height map, a preview, a relief mesh");
  cSfs->add_option("IMAGE", sfsImage, "the shaded image (PNG, TIFF, PGM, ...; grey levels / 255 are the intensities)")->required();
  cSfs->add_option("--method", sfsMethod, "yang-han (gradient descent, eq 4.5-4.7) or tsai-shah (the linear baseline, Kalman form)")
      ->check(CLI::IsMember({"yang-han", "tsai-shah"}));
  cSfs->add_option("--mu", sfsMu, "step (thesis: 0.02; 0.5 distorts, Fig. 56)")->check(CLI::PositiveNumber);
  cSfs->add_option("--iterations", sfsIterations, "iterations (default: yang-han 10 as in the thesis, tsai-shah 2)")->check(CLI::Range(0, 100000));
  cSfs->add_option("--omega", sfsOmega, "specular share w of the hybrid reflectance (eq 4.6)")->check(CLI::Range(0.0, 1.0));
  cSfs->add_option("--exponent", sfsK, "specular exponent K")->check(CLI::Range(1.0, 1000.0));
  cSfs->add_option("--light", sfsLight, "light direction X,Y,Z (x along columns, y down the rows, z towards the viewer)")
      ->delimiter(',')
      ->expected(3);
  cSfs->add_option("--mask", sfsMask, "the object's mask (non-zero inside); default: the pixels brighter than 0");
  cSfs->add_option("--out", sfsOut, "the height map, 32-bit float TIFF (pixels)")->required();
  cSfs->add_option("--preview", sfsPreview, "the height map scaled to 8 bits (PNG)");
  cSfs->add_option("--mesh", sfsMesh, "the relief mesh (obj, ply, stl, off, vtp)");
  cSfs->add_option("--relief-scale", sfsReliefScale, "height scale of the relief mesh")->check(CLI::PositiveNumber);
  int sfsMeshTriangles = 0;
  cSfs->add_option("--mesh-triangles", sfsMeshTriangles, "decimate the relief mesh to about this many triangles (quadric error; 0: the full grid)")
      ->check(CLI::NonNegativeNumber);

  // detail
  std::string detTarget, detRelief, detOut;
  sb::DetailParams detParams;
  std::vector<double> detTangent;
  auto* cDet = app.add_subcommand("detail", "detail transfer (thesis 4.3.2.2): a relief laid onto a target region through the discrete exponential map");
  cDet->add_option("--target", detTarget, "the target mesh (or cgal:NAME)")->required();
  cDet->add_option("--relief", detRelief, "the relief mesh facing +z (sketchbench sfs --mesh)")->required();
  cDet->add_option("--seed", detParams.seed, "target vertex at the relief's centre")->required()->check(CLI::NonNegativeNumber);
  cDet->add_option("--radius", detParams.radius, "geodesic radius of the region (target units)")->required()->check(CLI::PositiveNumber);
  cDet->add_option("--out", detOut, "the detailed mesh (obj, ply, stl, off, vtp)")->required();
  cDet->add_option("--scale", detParams.scale, "height multiplier (1: the relief's own proportions)");
  cDet->add_option("--rotation", detParams.rotationDeg, "turn of the relief about the seed normal, degrees");
  cDet->add_option("--tangent", detTangent, "direction X,Y,Z of the relief's x axis at the seed")->delimiter(',')->expected(3);
  cDet->add_flag("--tile", detParams.tile, "repeat the relief (Fig. 49) instead of one copy over the disk");
  cDet->add_option("--tile-size", detParams.tileSize, "target units per relief tile (default: the radius)")->check(CLI::NonNegativeNumber);
  cDet->add_option("--feather", detParams.feather, "share of the radius over which the detail fades at the rim")->check(CLI::Range(0.0, 1.0));
  cDet->add_option("--edge-length", detParams.edgeLength, "refinement target (0: one relief sample; negative: no refinement)");

  // primitives
  std::string primProject, primOut;
  auto* cPrim = app.add_subcommand("primitives", "the hybrid modeller's base mesh (thesis 4.3.1): the union of a project's primitives");
  cPrim->add_option("--project", primProject, "project file with \"primitives\" (cylinder, ellipsoid, box)")->required();
  cPrim->add_option("--out", primOut, "the watertight base mesh (obj, ply, stl, off, vtp)")->required();

  sb::ReportOptions rep;
  auto* cRep = app.add_subcommand("report", "run the benchmarks and write the report (needs an X display for charts)");
  cRep->add_option("--out", rep.outDir, "report folder");
  cRep->add_flag("--quick", rep.quick, "fewer meshes and repeats (CI-sized)");
  cRep->add_option("--section", rep.only, "only these sections (repeatable): environment, mesh_io, deformation, boxes, sfs, retrieval, sketch_retrieval, modelling, reliability");

  // boxes
  auto* cBoxes = app.add_subcommand("boxes", "Sketch-to-Box (thesis chapter 5)");
  std::string boxCorners, boxOut;
  bool boxFit = false;
  auto* cBoxInfer = cBoxes->add_subcommand("infer", "the 3D box of a sketched 2D box (orthographic, thesis 5.3.1)");
  cBoxInfer->add_option("--corners", boxCorners, "{\"corners\": {\"A\": [x, y], ...}} in view pixels (Fig. 69 labels)")->required();
  cBoxInfer->add_flag("--fit", boxFit, "also fit a cuboid to all corners by least squares (noisy sketches)");
  cBoxInfer->add_option("--out", boxOut, "write the JSON here instead of stdout");
  std::string posePro, poseStroke, poseOut;
  auto* cBoxPose = cBoxes->add_subcommand("pose", "pose a project's boxes along a line of action (thesis 5.3.1.8): the chain of connected boxes between the stroke's ends (all, in order, when none is connected)");
  cBoxPose->add_option("--project", posePro, "project file with boxes")->required();
  cBoxPose->add_option("--stroke", poseStroke, "the stroke: a sketch JSON (its last stroke) or {\"points\": [[x, y], ...]}, view pixels")->required();
  cBoxPose->add_option("--out", poseOut, "the posed project (atomic)")->required();
  std::string poseView = "front";
  cBoxPose->add_option("--view", poseView, "the view the stroke is drawn in")->check(CLI::IsMember({"front", "side", "top"}));
  std::string musCorners, musGroup, musOut;
  int musTop = 5;
  auto* cBoxMuscle = cBoxes->add_subcommand("muscle", "retrieve a muscle for a sketched box and fit it in by cage deformation (thesis 5.3.2.1)");
  std::string musProject, musProjectOut;
  int musTarget = -1;
  auto* musCornersOpt = cBoxMuscle->add_option("--corners", musCorners, "the box's corners, as for boxes infer");
  auto* musProjectOpt = cBoxMuscle->add_option("--project", musProject, "or a project: fit the best muscle into its box --target");
  musCornersOpt->excludes(musProjectOpt);
  cBoxMuscle->add_option("--target", musTarget, "with --project: the box (index from 0)");
  cBoxMuscle->add_option("--project-out", musProjectOut, "with --project: the project with the muscle fitted (atomic)");
  std::string musMakeHuman;
  cBoxMuscle->add_option("--makehuman", musMakeHuman,
                         "a MakeHuman hm08 folder: the database's muscles fitted to its body regions (default: procedural)");
  cBoxMuscle->add_option("--group", musGroup, "only this muscle group (deltoid, biceps, ...)");
  cBoxMuscle->add_option("--top", musTop, "how many matches to list")->check(CLI::Range(1, 39));
  cBoxMuscle->add_option("--out", musOut, "write the best match, fitted into the box, here (obj, ply, stl, off, vtp)");
  std::string scMesh, scOp, scStroke, scOut, scProject, scView = "front";
  double scFactor = 0;
  std::string scWith;
  int scTarget = -1;
  auto* cBoxSculpt = cBoxes->add_subcommand("sculpt", "sculpt a box of a project, or a closed mesh in the view frame (thesis 5.3.2.2)");
  auto* scMeshOpt = cBoxSculpt->add_option("--mesh", scMesh, "closed mesh, view-frame pixel units (e.g. from boxes muscle)");
  auto* scProjectOpt = cBoxSculpt->add_option("--project", scProject, "project file: sculpt its box --target (written back with --out)");
  scMeshOpt->excludes(scProjectOpt);
  cBoxSculpt->add_option("--target", scTarget, "with --project: the box to sculpt (its index in the project's boxes, from 0)");
  cBoxSculpt->add_option("--op", scOp, "cut | break | join | stretch | bend | extrude")
      ->required()
      ->check(CLI::IsMember({"cut", "break", "join", "stretch", "bend", "extrude"}));
  cBoxSculpt->add_option("--stroke", scStroke,
                         "the stroke (view pixels): a sketch JSON (its last stroke; cut/break with two strokes: the plane through "
                         "both) or {\"points\": [[x, y], ...]}; stretch: from the face to drag along the stretch");
  cBoxSculpt->add_option("--with", scWith, "join: the other piece (a mesh file, or with --project a box index)");
  cBoxSculpt->add_option("--factor", scFactor, "stretch factor (< 1 contracts); with --project 0 = from the stroke");
  cBoxSculpt->add_option("--view", scView, "with --project: the sketch view of the strokes (front, side, top)")
      ->check(CLI::IsMember({"front", "side", "top"}));
  cBoxSculpt->add_option("--out", scOut, "the result (a project with --project); break on a mesh writes OUT and OUT-2")->required();
  std::string cnProject, cnOut, cnView = "front";
  double cnTol = 6.0;
  auto* cBoxConnect = cBoxes->add_subcommand("connect", "join a project's adjacent boxes into chains (thesis 5.3.1.8)");
  cBoxConnect->add_option("--project", cnProject, "project file with boxes")->required();
  cBoxConnect->add_option("--tolerance", cnTol, "outlines within this many pixels are adjacent")->check(CLI::NonNegativeNumber);
  cBoxConnect->add_option("--view", cnView, "the view the outlines are compared in")->check(CLI::IsMember({"front", "side", "top"}));
  cBoxConnect->add_option("--out", cnOut, "the connected project (atomic)")->required();
  std::string alProject, alStroke, alOut, alView = "side";
  std::vector<int> alParts;
  auto* cBoxAlign = cBoxes->add_subcommand("align", "align boxes to a spline drawn in an orthographic view (thesis 5.3.1.7)");
  cBoxAlign->add_option("--project", alProject, "project file with boxes")->required();
  cBoxAlign->add_option("--parts", alParts, "the boxes to align, a chain in order (indices from 0)")->required()->delimiter(',');
  cBoxAlign->add_option("--stroke", alStroke, "the spline's stroke, view pixels (as for boxes pose)")->required();
  cBoxAlign->add_option("--view", alView, "the view the stroke is drawn in")->check(CLI::IsMember({"front", "side", "top"}));
  cBoxAlign->add_option("--out", alOut, "the aligned project (atomic)")->required();
  cBoxes->require_subcommand(1);

  // bench
  auto* cBench = app.add_subcommand("bench", "run one benchmark and print its tables as JSON");
  cBench->require_subcommand(1);
  std::string benchOut;
  bool benchQuick = false;
  auto* cBenchIo = cBench->add_subcommand("io", "mesh read/write throughput on the CGAL demo meshes");
  cBenchIo->add_option("--out", benchOut, "write the JSON here instead of stdout");
  cBenchIo->add_flag("--quick", benchQuick, "two meshes only");
  std::string benchDataset, benchDefOut;
  bool benchDefQuick = false;
  bool benchModelQuick = false;
  std::string benchModelOut, benchModelSet;
  auto* cBenchModel = cBench->add_subcommand("modelling", "the whole online phase from full-body sketches (issue 19) on the sketch set, MVC / LME / ARAP");
  cBenchModel->add_flag("--quick", benchModelQuick, "two CGAL sketches");
  cBenchModel->add_option("--out", benchModelOut, "write a report folder (tables, CSV, charts, gallery) instead of JSON on stdout");
  cBenchModel->add_option("--set", benchModelSet, "a sketch-set folder (sketchbench sketchset; default: datasets/sketch_set)");
  auto* cBenchDef = cBench->add_subcommand("deformation", "MVC vs LME vs ARAP timings and quality (needs X for --out charts)");
  cBenchDef->add_flag("--quick", benchDefQuick, "one template size, 3 repeats");
  cBenchDef->add_option("--out", benchDefOut, "write a report folder (tables, CSV, charts) instead of JSON on stdout");
  std::string benchBoxOut;
  bool benchBoxQuick = false;
  auto* cBenchBox = cBench->add_subcommand("boxes", "box inference accuracy and speed against corner noise");
  cBenchBox->add_flag("--quick", benchBoxQuick, "fewer boxes");
  cBenchBox->add_option("--out", benchBoxOut, "write a report folder (tables, CSV, charts) instead of JSON on stdout");
  std::string benchSfsOut;
  bool benchSfsQuick = false;
  auto* cBenchSfs = cBench->add_subcommand("sfs", "shape from shading errors, parameter sweeps and hybrid-modeller speed (thesis ch. 4)");
  cBenchSfs->add_flag("--quick", benchSfsQuick, "64 px surfaces, 3 repeats");
  cBenchSfs->add_option("--out", benchSfsOut, "write a report folder (tables, CSV, charts, previews) instead of JSON on stdout");
  std::string benchRetDataset, benchRetOut;
  std::vector<std::string> benchRetDescriptors;
  bool benchRetQuick = false, benchRetNoCache = false;
  auto* cBenchRet = cBench->add_subcommand("retrieval", "shape descriptors on a data set: PSB measures, bull's-eye / Kimia ranks, PR curve, GALIF speed");
  cBenchRet->add_option("--dataset", benchRetDataset, "mpeg7:DIR, kimia99:DIR, tari:DIR (silhouettes), psb:DIR, cgal (meshes) or a short name (default mpeg7)");
  cBenchRet->add_option("--descriptor", benchRetDescriptors,
                        "comma-separated: fd, zernike, art, sc, css, sift-bof (silhouettes; sc variants: sc+mirror, sc+ordered, sc+ordered+mirror, sc+absolute); d2, shd, lfd, spectrum, esf, vfh, galif (meshes). "
                        "Default: every one for the data set (sc on MPEG-7: about a million matchings, 11 min on 2 cores, then cached)")->delimiter(',');
  cBenchRet->add_flag("--no-cache", benchRetNoCache, "recompute distance matrices instead of reusing cached ones (datasets/cache/retrieval)");
  cBenchRet->add_flag("--quick", benchRetQuick, "the first 10 classes only");
  cBenchRet->add_option("--out", benchRetOut, "write a report folder (tables, CSV, PR chart) instead of JSON on stdout");
  std::string benchDefDataset;
  cBenchDef->add_option("--dataset", benchDefDataset, "base template mesh (default: the CGAL man)");
  cBenchIo->add_option("--dataset", benchDataset, "meshes from a data set: NAME:DIR or a short name (psb, ...); default cgal");
  cRep->add_option("--dataset", rep.dataset, "data set for the sections that read meshes (default: cgal)");

  sb::cli::RetrievalCommands retrievalCommands(app);
  sb::cli::ModelCommands modelCommands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  // VTK's own messages go to stderr as lines, never to a popup window.
  vtkOutputWindow::GetInstance()->SetDisplayModeToAlwaysStdErr();

  try {
    if (*cGui) {
      if (!sb::hasDisplay()) {
        std::fprintf(stderr, "sketchbench: error: the workbench needs an X display; run 'xvfb-run -a sketchbench gui' "
                             "or use 'sketchbench report' for headless work\n");
        return 1;
      }
      return sb::app::runGui(gui, argc, argv);
    }
    if (*cInfo) {
      emit(meshInfo(meshPath(infoMesh)), infoOut);
      return 0;
    }
    if (*cConv) {
      sb::Timer t;
      sb::MeshReadInfo info;
      sb::TriMesh mesh = sb::readMesh(meshPath(convIn), &info);
      ojson changes = ojson::array();
      if (convClean) {
        sb::CleanParams p;
        p.mergeTolerance = convTol;
        sb::CleanResult r = sb::cleanMesh(mesh, p);
        for (const auto& c : r.report.changes()) changes.push_back(c);
        mesh = std::move(r.mesh);
      }
      for (int k = 0; k < convLoop; ++k) mesh = sb::loopSubdivide(mesh);
      sb::writeMesh(mesh, convOut);
      emit({{"input", convIn},
            {"output", convOut},
            {"vertices", mesh.vertexCount()},
            {"triangles", mesh.faceCount()},
            {"polygons_triangulated", info.polygonsTriangulated},
            {"cleaned", convClean},
            {"loop_steps", convLoop},
            {"changes", changes},
            {"ms", t.milliseconds()}},
           "");
      return 0;
    }
    if (*cRen) {
      sb::requireDisplay("sketchbench render");
      const sb::TriMesh mesh = sb::readMesh(meshPath(renMesh));
      const sb::Camera cam = sb::cameraForView(sb::parseViewSpec(renView), mesh, renSize);
      sb::RenderOptions opt;
      opt.style = renStyle == "silhouette" ? sb::RenderStyle::Silhouette
                  : renStyle == "lines"    ? sb::RenderStyle::Lines
                                           : sb::RenderStyle::Surface;
      sb::OffscreenRenderer renderer;
      const cv::Mat img = renderer.render(sb::toPolyData(mesh), cam, opt);
      sb::writeImage(renOut, img);
      emit({{"mesh", renMesh}, {"view", renView}, {"style", renStyle}, {"size", renSize}, {"out", renOut},
            {"camera", {{"position", vec(cam.position)}, {"focal_point", vec(cam.focalPoint)}, {"up", vec(cam.up)},
                        {"parallel_scale", cam.parallelScale}}}},
           "");
      return 0;
    }
    if (*cCon) {
      const sb::TriMesh mesh = sb::readMesh(meshPath(conMesh));
      const sb::Camera cam = sb::cameraForView(sb::parseViewSpec(conView), mesh, conSize);
      sb::OccludingContourParams p;
      p.bandThreshold = conBand;
      sb::Timer t;
      const sb::OccludingContours oc = sb::occludingContours(mesh, cam, p);
      const double ms = t.milliseconds();
      const auto px = sb::projectCurves(oc.curves, cam);
      std::vector<sb::Polyline2> spx;
      std::vector<sb::Polyline3> s3;
      if (conSuggestive) {
        s3 = sb::suggestiveContours(mesh, cam).curves;
        spx = sb::projectCurves(s3, cam);
      }
      const std::string ext = sb::fileExtension(conOut);
      if (ext == "png") {
        cv::Mat img(conSize, conSize, CV_8UC3, cv::Scalar(255, 255, 255));
        for (const auto& c : px) {
          std::vector<cv::Point> pts;
          for (const auto& q : c.points) pts.emplace_back(cvRound(q.x()), cvRound(q.y()));
          cv::polylines(img, pts, c.closed, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
        }
        for (const auto& c : spx) {
          std::vector<cv::Point> pts;
          for (const auto& q : c.points) pts.emplace_back(cvRound(q.x()), cvRound(q.y()));
          cv::polylines(img, pts, c.closed, cv::Scalar(178, 114, 0), 1, cv::LINE_AA);
        }
        sb::writeImage(conOut, img);
      } else if (ext == "json") {
        ojson curves = ojson::array();
        for (std::size_t i = 0; i < oc.curves.size(); ++i) {
          ojson p2 = ojson::array();
          for (const auto& q : px[i].points) p2.push_back({q.x(), q.y()});
          curves.push_back({{"closed", oc.curves[i].closed}, {"points", polylineJson(oc.curves[i].points)}, {"pixels", p2}});
        }
        ojson sug = ojson::array();
        for (std::size_t i = 0; i < s3.size(); ++i) sug.push_back({{"closed", s3[i].closed}, {"points", polylineJson(s3[i].points)}});
        emit({{"mesh", conMesh}, {"view", conView}, {"camera", nlohmann::ordered_json::parse(sb::toJson(cam).dump())},
              {"curves", curves}, {"suggestive", sug}, {"band_vertices", oc.bandVertices.size()}, {"band_threshold", conBand}, {"ms", ms}},
             conOut);
      } else {
        throw sb::Error(sb::ErrorCode::InvalidArgument, "--out must end in .json or .png");
      }
      std::cout << ojson({{"out", conOut}, {"curves", oc.curves.size()}, {"band_vertices", oc.bandVertices.size()}, {"ms", ms}}).dump(2) << "\n";
      return 0;
    }
    if (*cSyn) {
      const sb::TriMesh mesh = loadTemplate(synTemplate, nullptr);
      synParams.view = sb::parseViewSpec(synView);
      if (!synNear.empty()) {
        double x = 0, y = 0;
        char comma = 0;
        std::istringstream in(synNear);
        if (!(in >> x >> comma >> y) || comma != ',' || x < 0 || x > 1 || y < 0 || y > 1)
          throw sb::Error(sb::ErrorCode::InvalidArgument, "--near must be X,Y with both in [0, 1], not '" + synNear + "'");
        synParams.hasNear = true;
        synParams.near = Eigen::Vector2d(x, y);
      }
      sb::Session s = sb::syntheticSession(mesh, synParams);
      s.templateMesh = synTemplate;
      sb::saveSession(s, synOut);
      emit({{"out", synOut}, {"template", synTemplate}, {"sketch_points", s.sketch.strokes[0].points.size()},
            {"contour_points", s.curves[0].guidedContour.size()}, {"anchors", s.curves[0].anchors.size()}},
           "");
      return 0;
    }
    if (*cDef) {
      const sb::Session session = sb::loadSession(defSession);
      std::string tpl = defTemplate.empty() ? session.templateMesh : defTemplate;
      if (tpl.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "no template: pass --template or set \"template\" in the session");
      std::optional<sb::Rig> rig;
      sb::TriMesh mesh = loadTemplate(tpl, &rig);
      // The same pipeline the workbench runs: skeleton step -> correspondence -> deformation.
      sb::TemplatePipelineOptions po;
      po.method = defMethod;
      po.correspondence = defCorr;
      po.automaticJoints = defJoints == "auto";
      // A template without a rig: its curve skeleton from the rig cache, so a session made on it replays (rig_cache.h).
      const bool ownRig = rig.has_value();
      if (!rig && (!session.jointPairs.empty() || !session.boneScales.empty() || po.automaticJoints)) rig = sb::cachedCurveSkeletonRig(mesh);
      po.rig = rig ? &*rig : nullptr;
      po.what = defSession;
      const sb::TemplatePipelineRun r = sb::runTemplatePipeline(mesh, session, po);
      mesh = r.start; // the template the final deformation started from
      sb::writeMesh(r.mesh, defOut);
      const sb::DeformationQuality q = sb::deformationQuality(mesh, r.mesh, session, r.handles.vertices);
      if (!defGallery.empty()) {
        sb::requireDisplay("sketchbench deform --gallery");
        sb::OffscreenRenderer renderer;
        sb::writeImage(defGallery, sb::deformationGallery({{"template + sketch", mesh}, {defMethod, r.mesh}}, session, 400, renderer));
      }
      // How far the sketch asks the handles to move, in the session's pixels.
      double shiftMean = 0, shiftMax = 0;
      for (std::size_t h = 0; h < r.handles.vertices.size(); ++h) {
        const double d = (session.camera.project(r.handles.targets.row(static_cast<Eigen::Index>(h)).transpose()) -
                          session.camera.project(mesh.V.row(r.handles.vertices[h]).transpose())).norm();
        shiftMean += d / r.handles.vertices.size();
        shiftMax = std::max(shiftMax, d);
      }
      emit({{"template", tpl}, {"correspondence", defCorr}, {"handle_shift_mean_px", shiftMean}, {"handle_shift_max_px", shiftMax},
            {"region_vertices", r.regionVertices}, {"session", defSession}, {"method", defMethod}, {"out", defOut},
            {"triangles", mesh.faceCount()}, {"handles", r.handles.vertices.size()}, {"merged_points", r.handles.mergedPoints},
            {"correspondence_ms", r.correspondenceMs}, {"skeleton_ms", r.skeletonMs},
            {"skeleton", r.skeletonApplied ? "applied (" + std::to_string(r.jointPairs.size()) + " joint pairs, " +
                                                 std::to_string(r.rigBones) + (ownRig ? " rig bones)" : " curve-skeleton bones)")
                                           : std::string("not applied (no joint pairs)")},
            {"joint_pairs", jointPairsJson(r.jointPairs)}, {"setup_ms", r.setupMs},
            {"solve_ms", r.solveMs}, {"total_ms", r.totalMs}, {"fit_mean_px", q.fitMeanPx}, {"fit_max_px", q.fitMaxPx},
            {"detail_change", q.detailChange}, {"region_detail_change", q.regionDetailChange},
            {"flipped_faces", q.flippedFaces}, {"collapsed_share", q.collapsedShare}, {"min_angle_deg", q.minAngleDeg},
            {"max_edge_stretch", q.maxEdgeStretch}, {"max_edge_compression", q.maxEdgeCompression},
            {"far_vertices", q.farVertices}, {"far_moved", q.farMoved}, {"far_move_max", q.farMoveMax},
            {"plausible", q.plausible}},
           defMetrics);
      return 0;
    }
    // sketchbench bench SECTION: the section's tables as JSON on stdout, or with --out a report folder of it (charts need X).
    const auto runBench = [&](const std::string& id, const std::function<sb::SectionResult(const sb::ReportContext&)>& section,
                              const std::string& out, bool quick, const std::string& dataset,
                              const std::vector<std::string>& descriptors) -> int {
      if (!out.empty()) {
        sb::requireDisplay("sketchbench bench " + id + " --out (its charts)");
        sb::ReportOptions o;
        o.outDir = out;
        o.quick = quick;
        o.only = {id};
        o.dataset = dataset;
        o.descriptors = descriptors;
        o.cache = !benchRetNoCache;
        o.command = commandLine(argc, argv);
        const sb::ReportOutcome r = sb::writeReport(o, stderrProgress());
        for (const auto& f : r.failedSections) std::fprintf(stderr, "sketchbench: error: section %s\n", f.c_str());
        emit({{"out", fs::absolute(out).string()}, {"files", r.files}}, "");
        return r.failedSections.empty() ? 0 : 1;
      }
      sb::ReportContext ctx;
      ctx.quick = quick;
      ctx.dataset = dataset;
      ctx.descriptors = descriptors;
      ctx.cache = !benchRetNoCache;
      ctx.command = commandLine(argc, argv);
      ctx.progress = stderrProgress();
      emit({{"section", id}, {"tables", sectionTablesJson(section(ctx))}}, "");
      return 0;
    };
    if (*cBenchDef) return runBench("deformation", sb::deformationSection, benchDefOut, benchDefQuick, benchDefDataset, {});
    if (*cBenchModel) return runBench("modelling", sb::modellingSection, benchModelOut, benchModelQuick, benchModelSet, {});
    if (*cSk) {
      const nlohmann::json j = nlohmann::json::parse(sb::readFile(skIn), nullptr, false);
      if (j.is_discarded()) throw sb::Error(sb::ErrorCode::FileFormat, skIn + ": not valid JSON");
      const std::string format = j.value("format", std::string());
      const sb::Sketch sketch = format == "sketchbench-session" ? sb::sessionFromJson(j).sketch
                                : format == "sketchbench-project" ? sb::loadProject(skIn).sketch
                                                                  : sb::sketchFromJson(j);
      sb::Timer t;
      const sb::SketchSkeleton s = sb::sketchSkeleton(sketch);
      const double ms = t.milliseconds();
      if (sb::fileExtension(skOut) == "png") {
        cv::Mat img(sketch.canvasHeight, sketch.canvasWidth, CV_8UC3, cv::Scalar(255, 255, 255));
        for (const auto& st : sketch.strokes) {
          std::vector<cv::Point> pts;
          for (const auto& q : st.points) pts.emplace_back(cvRound(q.position.x()), cvRound(q.position.y()));
          cv::polylines(img, pts, false, cv::Scalar(40, 40, 40), 2, cv::LINE_AA);
        }
        for (const auto& b : s.branches)
          for (std::size_t i = 1; i < b.size(); ++i)
            cv::line(img, cv::Point(cvRound(b[i - 1].x()), cvRound(b[i - 1].y())), cv::Point(cvRound(b[i].x()), cvRound(b[i].y())),
                     cv::Scalar(0, 94, 213), 2, cv::LINE_AA);
        for (const auto& q : s.joints) cv::circle(img, cv::Point(cvRound(q.x()), cvRound(q.y())), 5, cv::Scalar(178, 114, 0), -1);
        sb::writeImage(skOut, img);
      } else {
        ojson joints = ojson::array(), bones = ojson::array();
        for (std::size_t i = 0; i < s.joints.size(); ++i)
          joints.push_back({{"position", {s.joints[i].x(), s.joints[i].y()}}, {"radius", s.jointRadius[i]}, {"degree", s.jointDegree[i]}});
        for (const auto& [a, b] : s.bones) bones.push_back({a, b});
        emit({{"sketch", skIn}, {"joints", joints}, {"bones", bones}, {"ms", ms}}, skOut);
      }
      emit({{"out", skOut}, {"joints", s.joints.size()}, {"bones", s.bones.size()}, {"ms", ms}}, "");
      return 0;
    }
    if (*cTpl) {
      const sb::DatasetLocation loc = sb::resolveDataset(tplDataset);
      const sb::MakeHumanData data = sb::loadMakeHuman(loc.path);
      fs::create_directories(tplOut);
      ojson list = ojson::array();
      std::vector<sb::HumanVariant> variants;
      for (double g : {0.0, 1.0})
        for (double m : {0.5, 1.0})
          for (double w : {0.0, 0.5, 1.0})
            for (sb::HumanPose p : {sb::HumanPose::A, sb::HumanPose::T}) variants.push_back({g, m, w, p});
      if (tplQuick) variants = {{0.0, 0.5, 0.5, sb::HumanPose::A}, {1.0, 1.0, 0.5, sb::HumanPose::T}};
      for (std::size_t i = 0; i < variants.size(); ++i) {
        sb::Timer t;
        const sb::HumanTemplate h = sb::makeHumanTemplate(data, variants[i]);
        const std::string file = (fs::path(tplOut) / (variants[i].name() + ".obj")).string();
        sb::writeMesh(h.mesh, file);
        list.push_back({{"name", variants[i].name()}, {"file", file}, {"vertices", h.mesh.vertexCount()},
                        {"triangles", h.mesh.faceCount()}, {"bones", h.bones.size()}, {"ms", t.milliseconds()}});
        stderrProgress()(static_cast<double>(i + 1) / variants.size(), variants[i].name());
      }
      emit({{"dataset", loc.path}, {"templates", list}}, (fs::path(tplOut) / "templates.json").string());
      emit({{"out", tplOut}, {"templates", list.size()}}, "");
      return 0;
    }
    if (*cRep) {
      sb::requireDisplay("sketchbench report (its charts)");
      rep.command = commandLine(argc, argv);
      const sb::ReportOutcome r = sb::writeReport(rep, stderrProgress());
      ojson failed = ojson::array();
      for (const auto& f : r.failedSections) failed.push_back(f);
      emit({{"out", fs::absolute(rep.outDir).string()}, {"files", r.files}, {"failed_sections", failed}}, "");
      for (const auto& f : r.failedSections) std::fprintf(stderr, "sketchbench: error: section %s\n", f.c_str());
      return r.failedSections.empty() ? 0 : 1;
    }
    if (*cSfs) {
      const cv::Mat raw = sb::readImage(sfsImage, sb::ImageReadMode::Gray8);
      cv::Mat image;
      raw.convertTo(image, CV_64F, 1.0 / 255.0);
      cv::Mat mask;
      if (sfsMask.empty()) {
        mask = raw > 0;
      } else {
        mask = sb::readImage(sfsMask, sb::ImageReadMode::Gray8) > 0;
        if (mask.size() != image.size()) throw sb::Error(sb::ErrorCode::InvalidArgument, sfsMask + ": the mask's size differs from the image's");
      }
      const sb::Reflectance R = sb::Reflectance::fromLight(Eigen::Vector3d(sfsLight[0], sfsLight[1], sfsLight[2]), sfsOmega, sfsK);
      sb::SfsResult r;
      int iterations = sfsIterations;
      if (sfsMethod == "tsai-shah") {
        sb::TsaiShahParams p;
        if (iterations >= 0) p.iterations = iterations;
        iterations = p.iterations;
        r = sb::tsaiShah(image, mask, R, p);
      } else {
        sb::SfsParams p;
        p.mu = sfsMu;
        if (iterations >= 0) p.iterations = iterations;
        iterations = p.iterations;
        r = sb::yangHan(image, mask, R, p);
      }
      cv::Mat h32;
      r.height.convertTo(h32, CV_32F);
      sb::writeImage(sfsOut, h32);
      ojson out = {{"method", sfsMethod}, {"iterations", iterations}, {"mu", sfsMethod == "yang-han" ? ojson(sfsMu) : ojson()}, {"omega", sfsOmega},
                   {"pixels", cv::countNonZero(mask)}, {"energy_first", r.energy.front()}, {"energy_last", r.energy.back()},
                   {"ms", r.ms}, {"out", sfsOut}};
      if (!sfsPreview.empty()) {
        sb::writeImage(sfsPreview, sb::heightPreview(r.height, mask));
        out["preview"] = sfsPreview;
      }
      if (!sfsMesh.empty()) {
        const sb::TriMesh relief = sb::decimateTo(sb::reliefMesh(r.height, mask, sfsReliefScale), sfsMeshTriangles);
        sb::writeMesh(relief, sfsMesh);
        out["mesh"] = sfsMesh;
        out["mesh_triangles"] = relief.faceCount();
      }
      emit(out, "");
      return 0;
    }
    if (*cDet) {
      const sb::TriMesh target = sb::readMesh(meshPath(detTarget));
      const sb::TriMesh relief = sb::readMesh(detRelief);
      if (!detTangent.empty()) detParams.tangent = Eigen::Vector3d(detTangent[0], detTangent[1], detTangent[2]);
      const sb::DetailResult r = sb::transferDetail(target, relief, detParams);
      sb::writeMesh(r.mesh, detOut);
      emit({{"out", detOut}, {"vertices", r.mesh.vertexCount()}, {"triangles", r.mesh.faceCount()}, {"added_vertices", r.addedVertices},
            {"refine_passes", r.refinePasses}, {"displaced", r.displaced}, {"max_displacement", r.maxDisplacement},
            {"rescaled", r.rescaled}, {"ms_refine", r.msRefine}, {"ms_map", r.msMap}, {"ms_displace", r.msDisplace}},
           "");
      return 0;
    }
    if (*cPrim) {
      const sb::Project p = sb::loadProject(primProject);
      const sb::BaseMeshResult b = sb::baseMesh(p.primitives);
      sb::writeMesh(b.mesh, primOut);
      const sb::MeshReport r = sb::validateMesh(b.mesh);
      emit({{"out", primOut}, {"primitives", p.primitives.size()}, {"triangles_per_primitive", b.trianglesPerPrimitive},
            {"triangles", b.mesh.faceCount()}, {"closed", r.closed() && r.manifold()}, {"perturbed_unions", b.perturbed}, {"volume", sb::meshVolume(b.mesh)}, {"ms", b.ms}},
           "");
      return 0;
    }
    if (*cBoxInfer) {
      const auto corners = sb::loadBoxCorners(boxCorners);
      sb::Timer t;
      const sb::BoxInference b = sb::inferBox(corners);
      nlohmann::json j = sb::toJson(b);
      j["us"] = t.milliseconds() * 1e3;
      if (boxFit) j["fit"] = sb::toJson(sb::fitBox(corners, b.answer));
      emit(ojson::parse(j.dump()), boxOut);
      return 0;
    }
    if (*cBoxMuscle && !musProject.empty()) {
      if (musProjectOut.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "boxes muscle --project needs --project-out");
      sb::Project p = sb::loadProject(musProject);
      std::vector<sb::BoxPart> parts = sb::partsFromProject(p.boxes);
      if (musTarget < 0 || musTarget >= static_cast<int>(parts.size()))
        throw sb::Error(sb::ErrorCode::InvalidArgument, "--target " + std::to_string(musTarget) + " is not a box of " + musProject + " (" +
                                                            std::to_string(parts.size()) + " boxes)");
      sb::BoxPart& part = parts[static_cast<std::size_t>(musTarget)];
      const std::vector<sb::MuscleEntry> db = musMakeHuman.empty() ? sb::muscleDatabase() : sb::muscleDatabase(sb::loadMakeHuman(musMakeHuman));
      sb::Timer t;
      const auto matches = sb::retrieveMuscles(db, part.box.lengths, musGroup, musTop);
      if (matches.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "no muscle matches");
      const sb::MuscleEntry& e = db[static_cast<std::size_t>(matches.front().entry)];
      part.shape = sb::fitMuscleIntoBox(e, part.box);
      part.muscle = e.name;
      const double ms = t.milliseconds();
      p.boxes = sb::partsToProject(parts);
      sb::saveProject(p, musProjectOut);
      emit({{"out", musProjectOut}, {"target", musTarget}, {"muscle", e.name}, {"distance", matches.front().distance},
            {"triangles", part.shape.faceCount()}, {"ms", ms}},
           "");
      return 0;
    }
    if (*cBoxMuscle) {
      if (musCorners.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "boxes muscle needs --corners or --project");
      const auto corners = sb::loadBoxCorners(musCorners);
      const sb::BoxSolution box = corners.size() >= 6 ? sb::fitBoxFromCorners(corners) : sb::inferBox(corners).answer;
      sb::Timer t;
      const std::vector<sb::MuscleEntry> db = musMakeHuman.empty() ? sb::muscleDatabase() : sb::muscleDatabase(sb::loadMakeHuman(musMakeHuman));
      const double dbMs = t.milliseconds();
      t.restart();
      const auto matches = sb::retrieveMuscles(db, box.lengths, musGroup, musTop);
      const double retrieveMs = t.milliseconds();
      if (matches.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "no muscle matches");
      ojson list = ojson::array();
      for (const auto& m : matches)
        list.push_back({{"name", db[static_cast<std::size_t>(m.entry)].name}, {"group", db[static_cast<std::size_t>(m.entry)].group},
                        {"distance", m.distance}});
      ojson out = {{"box_lengths", {box.lengths.x(), box.lengths.y(), box.lengths.z()}}, {"matches", list}, {"database", db.front().source},
                   {"database_ms", dbMs}, {"retrieve_ms", retrieveMs}};
      if (!musOut.empty()) {
        t.restart();
        const sb::TriMesh fitted = sb::fitMuscleIntoBox(db[static_cast<std::size_t>(matches.front().entry)], box);
        out["fit_ms"] = t.milliseconds();
        sb::writeMesh(fitted, musOut);
        out["out"] = musOut;
        out["triangles"] = fitted.faceCount();
      }
      emit(out, "");
      return 0;
    }
    if (*cBoxSculpt && !scProject.empty()) {
      sb::Project p = sb::loadProject(scProject);
      sb::SculptRequest rq;
      rq.op = sb::sculptOpFromName(scOp);
      rq.target = scTarget;
      rq.view = sb::boxViewFromName(scView);
      rq.factor = scFactor;
      if (rq.op == sb::SculptOp::Join) {
        if (scWith.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "--op join needs --with (the other box's index)");
        try {
          rq.other = std::stoi(scWith);
        } catch (const std::exception&) {
          throw sb::Error(sb::ErrorCode::InvalidArgument, "--with " + scWith + ": with --project, a box index");
        }
      } else {
        if (scStroke.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "--op " + scOp + " needs --stroke");
        const std::vector<sb::Polyline2> strokes = readStrokesFile(scStroke);
        rq.stroke = strokes.back();
        if ((rq.op == sb::SculptOp::Cut || rq.op == sb::SculptOp::Break) && strokes.size() >= 2) {
          rq.stroke = strokes[strokes.size() - 2];
          rq.second = strokes.back();
        }
      }
      sb::Timer t;
      const sb::SculptOutcome o = sb::sculptParts(sb::partsFromProject(p.boxes), rq);
      const double ms = t.milliseconds();
      p.boxes = sb::partsToProject(o.parts);
      sb::saveProject(p, scOut);
      emit({{"op", scOp}, {"target", scTarget}, {"boxes", o.parts.size()}, {"volume_before", o.volumeBefore},
            {"volume_after", o.volumeAfter}, {"summary", o.summary}, {"ms", ms}, {"out", scOut}},
           "");
      return 0;
    }
    if (*cBoxSculpt) {
      if (scMesh.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "boxes sculpt needs --mesh or --project");
      const sb::TriMesh mesh = sb::readMesh(meshPath(scMesh));
      if (scOp != "join" && scStroke.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "--op " + scOp + " needs --stroke");
      const std::vector<sb::Polyline2> strokes = scStroke.empty() ? std::vector<sb::Polyline2>{} : readStrokesFile(scStroke);
      const sb::Polyline2 stroke = strokes.empty() ? sb::Polyline2{} : strokes.back();
      sb::Timer t;
      ojson out = {{"op", scOp}, {"in_triangles", mesh.faceCount()}, {"in_volume", sb::meshVolume(mesh)}};
      if (scOp == "join") {
        if (scWith.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "--op join needs --with (the other piece)");
        const sb::TriMesh r = sb::joinMeshes(mesh, sb::readMesh(meshPath(scWith)));
        sb::writeMesh(r, scOut);
        out["volume"] = sb::meshVolume(r);
      } else if (scOp == "bend" || scOp == "extrude") {
        sb::TriMesh r;
        if (scOp == "bend") {
          const sb::BendResult b = sb::bendMesh(mesh, stroke);
          r = b.mesh;
          out["pieces"] = b.pieces;
          out["joint_angles_deg"] = b.jointAnglesDeg;
        } else {
          const sb::ExtrudeResult e = sb::extrudeFace(mesh, stroke);
          r = e.mesh;
          out["face_area"] = e.faceArea;
          out["displacement"] = {e.displacement.x(), e.displacement.y(), e.displacement.z()};
        }
        sb::writeMesh(r, scOut);
        out["volume"] = sb::meshVolume(r);
      } else if (scOp == "stretch") {
        if (stroke.size() < 2) throw sb::Error(sb::ErrorCode::InvalidSketch, scStroke + ": the stroke needs two points");
        const Eigen::Vector2d d = stroke.points.back() - stroke.points.front();
        const sb::TriMesh r = sb::stretchMesh(mesh, Eigen::Vector3d(d.x(), -d.y(), 0.0), scFactor > 0 ? scFactor : 1.25);
        sb::writeMesh(r, scOut);
        out["volume"] = sb::meshVolume(r);
      } else {
        const sb::CutPlane plane = strokes.size() >= 2 ? sb::cutPlaneFromTwoStrokes(mesh, strokes[strokes.size() - 2], stroke)
                                                       : sb::cutPlaneFromStroke(mesh, stroke);
        if (scOp == "cut") {
          const sb::TriMesh r = sb::cutMesh(mesh, plane);
          sb::writeMesh(r, scOut);
          out["volume"] = sb::meshVolume(r);
        } else {
          const auto [a, b] = sb::breakMesh(mesh, plane);
          const fs::path o(scOut);
          const std::string second = (o.parent_path() / (o.stem().string() + "-2" + o.extension().string())).string();
          sb::writeMesh(a, scOut);
          sb::writeMesh(b, second);
          out["volume"] = sb::meshVolume(a);
          out["volume_2"] = sb::meshVolume(b);
          out["out_2"] = second;
        }
        out["plane"] = {{"point", {plane.point.x(), plane.point.y(), plane.point.z()}},
                        {"normal", {plane.normal.x(), plane.normal.y(), plane.normal.z()}}};
      }
      out["ms"] = t.milliseconds();
      out["out"] = scOut;
      emit(out, "");
      return 0;
    }
    if (*cBoxPose || *cBoxAlign) {
      const bool pose = cBoxPose->parsed();
      const std::string projectPath = pose ? posePro : alProject;
      sb::Project p = sb::loadProject(projectPath);
      if (p.boxes.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, projectPath + ": the project has no boxes to pose");
      const sb::Polyline2 stroke = readStrokeFile(pose ? poseStroke : alStroke);
      const sb::BoxView view = sb::boxViewFromName(pose ? poseView : alView);
      sb::Timer t;
      const sb::PoseOutcome o = pose ? sb::poseParts(sb::partsFromProject(p.boxes), stroke, view)
                                     : sb::alignPartsToSpline(sb::partsFromProject(p.boxes), alParts, stroke, view);
      const double ms = t.milliseconds();
      p.boxes = sb::partsToProject(o.parts);
      sb::saveProject(p, pose ? poseOut : alOut);
      emit({{"out", pose ? poseOut : alOut}, {"boxes", o.parts.size()}, {"chain", o.chain}, {"followers", o.followers},
            {"fit_err_px", o.fit.fitErrorPx}, {"iterations", o.fit.iterations}, {"ms", ms}},
           "");
      return 0;
    }
    if (*cBoxConnect) {
      sb::Project p = sb::loadProject(cnProject);
      std::vector<sb::BoxPart> parts = sb::partsFromProject(p.boxes);
      sb::ConnectParams cp;
      cp.tolerancePx = cnTol;
      const int n = sb::connectParts(parts, sb::boxViewFromName(cnView), cp);
      ojson parents = ojson::array();
      for (const auto& part : parts) parents.push_back(part.parent);
      p.boxes = sb::partsToProject(parts);
      sb::saveProject(p, cnOut);
      emit({{"out", cnOut}, {"boxes", parts.size()}, {"connections", n}, {"parents", parents}}, "");
      return 0;
    }
    if (int status = 0; retrievalCommands.run(status, commandLine(argc, argv))) return status;
    if (int status = 0; modelCommands.run(status)) return status;
    if (*cBenchBox) return runBench("boxes", sb::boxesSection, benchBoxOut, benchBoxQuick, "", {});
    if (*cBenchRet) return runBench("retrieval", sb::retrievalSection, benchRetOut, benchRetQuick, benchRetDataset, benchRetDescriptors);
    if (*cBenchSfs) return runBench("sfs", sb::sfsSection, benchSfsOut, benchSfsQuick, "", {});
    if (*cBenchIo) {
      sb::ReportContext ctx;
      ctx.quick = benchQuick;
      ctx.dataset = benchDataset;
      ctx.command = commandLine(argc, argv);
      ctx.progress = stderrProgress();
      emit({{"section", "mesh_io"}, {"tables", sectionTablesJson(sb::meshIoSection(ctx))}}, benchOut);
      return 0;
    }
  } catch (const sb::Error& e) {
    std::fprintf(stderr, "sketchbench: error: %s\n", e.what());
    return e.code() == sb::ErrorCode::InvalidArgument ? 2 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sketchbench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
