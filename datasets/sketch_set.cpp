#include "datasets/sketch_set.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/contours/silhouette.h"
#include "algorithms/correspondence/outline_matching.h"
#include "algorithms/deformation/linear_blend_skinning.h"
#include "algorithms/deformation/model_from_sketch.h"
#include "algorithms/deformation/template_deformation.h"
#include "algorithms/skeleton/limb_pairing.h"
#include "algorithms/skeleton/skin_weights.h"
#include "datasets/dataset_paths.h"
#include "datasets/model_collection.h"
#include "datasets/rig_cache.h"
#include "datasets/template_meshes.h"

namespace fs = std::filesystem;

namespace sb {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

nlohmann::json toJson(const SketchRecipe& r) {
  return {{"name", r.name},         {"source", r.source},         {"template", r.templateSpec},
          {"arm_deg", r.armDeg},     {"leg_deg", r.legDeg},         {"limb_length", r.limbLength},
          {"thickness", r.thickness}, {"height_share", r.heightShare}, {"centre", {r.centre.x(), r.centre.y()}},
          {"strokes", r.strokes},    {"gap_px", r.gapPx},           {"wobble_px", r.wobblePx},
          {"over_sketch", r.overSketch}, {"interior_line", r.interiorLine}, {"seed", r.seed}};
}

SketchRecipe sketchRecipeFromJson(const nlohmann::json& j) {
  SketchRecipe r;
  try {
    r.name = j.at("name").get<std::string>();
    r.source = j.at("source").get<std::string>();
    r.templateSpec = j.at("template").get<std::string>();
    r.armDeg = j.value("arm_deg", 0.0);
    r.legDeg = j.value("leg_deg", 0.0);
    r.limbLength = j.value("limb_length", 1.0);
    r.thickness = j.value("thickness", 1.0);
    r.heightShare = j.value("height_share", 0.8);
    if (j.contains("centre")) r.centre = Eigen::Vector2d(j["centre"].at(0).get<double>(), j["centre"].at(1).get<double>());
    r.strokes = j.value("strokes", 4);
    r.gapPx = j.value("gap_px", 8.0);
    r.wobblePx = j.value("wobble_px", 1.5);
    r.overSketch = j.value("over_sketch", true);
    r.interiorLine = j.value("interior_line", false);
    r.seed = j.value("seed", std::uint64_t{1});
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorCode::FileFormat, std::string("sketch recipe: a missing or mistyped field: ") + e.what());
  }
  if (r.strokes < 1 || r.strokes > 20 || !(r.heightShare > 0.1 && r.heightShare <= 1.0) || !(r.thickness > 0.2 && r.thickness < 5) ||
      !(r.limbLength > 0.2 && r.limbLength < 5))
    throw Error(ErrorCode::FileFormat, "sketch recipe " + r.name + ": a value out of range");
  return r;
}

std::vector<SketchRecipe> defaultSketchRecipes(bool makehuman) {
  std::vector<SketchRecipe> out;
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto place = [&](SketchRecipe& r, int k) {
    r.heightShare = 0.55 + 0.35 * u(rng);
    r.centre = Eigen::Vector2d(512 + (u(rng) - 0.5) * (1024 * (1 - 0.45 * r.heightShare) - 400), 512 + (u(rng) - 0.5) * 1024 * (1 - r.heightShare) * 0.9);
    r.strokes = 3 + static_cast<int>(u(rng) * 4);
    r.gapPx = 2 + 10 * u(rng);
    r.wobblePx = 0.5 + 1.5 * u(rng);
    r.overSketch = u(rng) < 0.6;
    r.interiorLine = k % 4 == 1;
    r.seed = 1000 + static_cast<std::uint64_t>(k);
  };
  int k = 0;
  // Poses and proportions that differ from the templates'.
  const double poses[][4] = {{0, 0, 1, 1},    {25, 0, 1, 1},   {0, 12, 1, 1},   {35, 10, 1, 1},  {0, 0, 1.12, 1},
                             {0, 0, 1, 1.25}, {20, 8, 1, 1.2}, {50, 0, 1, 1},   {15, 15, 1.1, 1}, {0, 6, 1, 0.85}};
  if (makehuman) {
    const char* sources[] = {"female-maxmuscle-minweight-rest", "male-minmuscle-maxweight-rest", "male-maxmuscle-averageweight-rest",
                             "female-averagemuscle-maxweight-rest", "male-minmuscle-minweight-A", "female-minmuscle-averageweight-A",
                             "male-averagemuscle-maxweight-rest", "female-maxmuscle-averageweight-rest", "male-maxmuscle-minweight-A",
                             "female-minmuscle-minweight-rest"};
    for (int i = 0; i < 20; ++i) {
      SketchRecipe r;
      const std::string src = sources[i % 10];
      r.source = "makehuman:" + src + "@12000";
      r.templateSpec = std::string("makehuman:") + (src[0] == 'f' ? "female" : "male") + "-averagemuscle-averageweight-rest@12000";
      const double* p = poses[(i * 3 + i / 10) % 10];
      r.armDeg = p[0], r.legDeg = p[1], r.limbLength = p[2], r.thickness = p[3];
      r.name = "mh" + std::to_string(i + 1) + "-" + src;
      place(r, k++);
      out.push_back(r);
    }
  }
  const char* cgal[] = {"homer.off", "armadillo.off"}; // closed characters (the mannequin-devil is open: no curve skeleton)
  for (int i = 0; i < 12; ++i) {
    SketchRecipe r;
    r.source = std::string("cgal:") + cgal[i % 2];
    r.templateSpec = "cgal:man.off";
    const double* p = poses[(i * 7) % 10];
    r.armDeg = p[0], r.legDeg = p[1], r.limbLength = p[2], r.thickness = p[3];
    r.name = "cgal" + std::to_string(i + 1) + "-" + std::string(cgal[i % 2]).substr(0, std::string(cgal[i % 2]).size() - 4);
    place(r, k++);
    out.push_back(r);
  }
  return out;
}

namespace {

// The front camera of a source in its upright frame.
Camera frontCamera(const std::string& source, const TriMesh& mesh) {
  ModelFrame frame;
  if (source.rfind("cgal:", 0) == 0) frame = modelFrameOfFile(templateMeshPath(source));
  const BoundingBox box = boundingBox(mesh);
  return cameraForView(ViewSpec{0, 0}, box.center(), 0.5 * box.diagonal(), 1024, frame);
}

} // namespace

TriMesh posedTruth(const SketchRecipe& recipe, Camera* cameraOut) {
  std::optional<Rig> rig;
  const TriMesh mesh = loadTemplateMesh(recipe.source, &rig);
  if (!rig) rig = cachedCurveSkeletonRig(mesh);
  const Camera front = frontCamera(recipe.source, mesh);
  const std::vector<Limb> limbs = rigLimbs(rig->bones, front);
  double lo = HUGE_VAL, hi = -HUGE_VAL, cx = 0;
  int n = 0;
  for (const auto& l : limbs)
    for (const auto& p : l.path) lo = std::min(lo, p.y()), hi = std::max(hi, p.y()), cx += p.x(), ++n;
  cx /= std::max(1, n);
  const double height = std::max(hi - lo, 1e-9);
  const int nb = static_cast<int>(rig->bones.size());
  std::vector<std::vector<int>> kids(static_cast<std::size_t>(nb));
  for (int b = 0; b < nb; ++b)
    if (rig->bones[static_cast<std::size_t>(b)].parent >= 0) kids[static_cast<std::size_t>(rig->bones[static_cast<std::size_t>(b)].parent)].push_back(b);
  std::vector<Eigen::Affine3d> T(static_cast<std::size_t>(nb), Eigen::Affine3d::Identity());
  for (int b = 0; b < nb; ++b) T[static_cast<std::size_t>(b)] = boneThickening(rig->bones[static_cast<std::size_t>(b)], recipe.thickness);
  const Eigen::Vector3d axis = front.viewDirection();
  for (const auto& l : limbs) {
    const Eigen::Vector2d base = l.path.front(), end = l.path.back();
    const bool leg = end.y() > base.y() + 0.25 * height;
    const bool arm = !leg && std::abs(end.x() - base.x()) > 0.1 * height && end.y() > base.y() - 0.1 * height;
    if (!leg && !arm) continue; // the head
    const double deg = leg ? recipe.legDeg : recipe.armDeg;
    const Eigen::Vector3d pivot = rig->bones[static_cast<std::size_t>(l.bones.front())].head;
    // Outwards: the sign that takes the end away from the body's centre line.
    Eigen::Affine3d R = Eigen::Affine3d::Identity();
    for (double sign : {1.0, -1.0}) {
      Eigen::Affine3d t = Eigen::Translation3d(pivot) * Eigen::AngleAxisd(sign * deg * kPi / 180.0, axis) * Eigen::Scaling(recipe.limbLength) *
                          Eigen::Translation3d(-pivot);
      const Eigen::Vector3d e3 = rig->bones[static_cast<std::size_t>(l.bones.back())].tail;
      if (std::abs(front.project(t * e3).x() - cx) >= std::abs(end.x() - cx) - 1e-6) {
        R = t;
        break;
      }
    }
    // The limb's bones and everything below them.
    std::vector<int> stack{l.bones.front()};
    while (!stack.empty()) {
      const int b = stack.back();
      stack.pop_back();
      T[static_cast<std::size_t>(b)] = R * T[static_cast<std::size_t>(b)];
      for (int c : kids[static_cast<std::size_t>(b)]) stack.push_back(c);
    }
  }
  TriMesh out = mesh;
  out.V = linearBlendSkinning(mesh.V, rig->weights, T);
  out.N.resize(0, 3);
  if (cameraOut) {
    // The canvas camera: the front view scaled and shifted to the recipe's box.
    cv::Mat box = cv::Mat::zeros(1024, 1024, CV_8U);
    const double h = recipe.heightShare * 1024;
    const int y0 = static_cast<int>(std::lround(recipe.centre.y() - 0.5 * h)), y1 = static_cast<int>(std::lround(recipe.centre.y() + 0.5 * h));
    const int x0 = static_cast<int>(std::lround(recipe.centre.x() - 2)), x1 = static_cast<int>(std::lround(recipe.centre.x() + 2));
    box(cv::Rect(cv::Point(std::clamp(x0, 0, 1023), std::clamp(y0, 0, 1023)), cv::Point(std::clamp(x1, 1, 1024), std::clamp(y1, 1, 1024)))).setTo(255);
    *cameraOut = fitCameraToRegion(out, frontCamera(recipe.source, out), box);
  }
  return out;
}

Sketch drawSketchOfTruth(const TriMesh& truth, const Camera& camera, const SketchRecipe& recipe) {
  std::mt19937_64 rng(recipe.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> jitter(0.0, 0.3);
  OutlineParams op;
  op.spacingPx = 4.0;
  std::vector<OutlineLoop> loops = projectedOutline(truth, camera, op);
  std::sort(loops.begin(), loops.end(), [](const OutlineLoop& a, const OutlineLoop& b) { return a.pixels.size() > b.pixels.size(); });
  Sketch sk;
  sk.canvasWidth = camera.width;
  sk.canvasHeight = camera.height;
  double t = 0;
  auto emit = [&](const std::vector<Eigen::Vector2d>& pts, double offset) {
    if (pts.size() < 2) return;
    const double phase1 = 2 * kPi * u(rng), phase2 = 2 * kPi * u(rng), f1 = 1.0 / (60 + 80 * u(rng)), f2 = 1.0 / (15 + 20 * u(rng));
    Stroke s;
    double arc = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (i) arc += (pts[i] - pts[i - 1]).norm();
      const Eigen::Vector2d d = (pts[std::min(i + 1, pts.size() - 1)] - pts[i == 0 ? 0 : i - 1]).normalized();
      const Eigen::Vector2d nrm(-d.y(), d.x());
      const double w = recipe.wobblePx * (0.7 * std::sin(2 * kPi * f1 * arc + phase1) + 0.3 * std::sin(2 * kPi * f2 * arc + phase2)) + offset;
      StrokePoint p;
      const Eigen::Vector2d q = pts[i] + w * nrm + Eigen::Vector2d(jitter(rng), jitter(rng));
      p.position = Eigen::Vector2d(std::round(q.x() * 100) / 100, std::round(q.y() * 100) / 100); // a tablet's resolution
      p.time = std::round(t * 1e4) / 1e4;
      p.pressure = std::round(1000 * (0.5 + 0.4 * std::sin(kPi * static_cast<double>(i) / static_cast<double>(pts.size() - 1)))) / 1000;
      t += 4.0 / 900.0;
      s.points.push_back(p);
    }
    sk.strokes.push_back(std::move(s));
  };
  // The outer outline and the larger holes, each cut into strokes with gaps.
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& px = loops[l].pixels;
    const int n = static_cast<int>(px.size());
    if (l > 0 && n * op.spacingPx < 120) continue;
    const int k = l == 0 ? recipe.strokes : 1;
    const int start = static_cast<int>(u(rng) * n);
    std::vector<int> cuts;
    // The first cut is the loop's start itself: the last stroke ends there (a jittered first cut left a gap of up to 0.15 n / k).
    for (int c = 0; c < k; ++c) cuts.push_back(start + c * n / k + (c == 0 ? 0 : static_cast<int>((u(rng) - 0.5) * 0.3 * n / k)));
    cuts.push_back(start + n);
    for (int c = 0; c < k; ++c) {
      const int gap = static_cast<int>(std::lround(u(rng) * recipe.gapPx / op.spacingPx));
      std::vector<Eigen::Vector2d> pts;
      for (int i = cuts[static_cast<std::size_t>(c)] + gap; i <= cuts[static_cast<std::size_t>(c) + 1]; ++i) pts.push_back(px[static_cast<std::size_t>(((i % n) + n) % n)]);
      emit(pts, 0.0);
      if (recipe.overSketch && l == 0 && c == 0 && pts.size() > 10) {
        const std::size_t a = pts.size() / 6, b = pts.size() - pts.size() / 6;
        emit(std::vector<Eigen::Vector2d>(pts.begin() + static_cast<std::ptrdiff_t>(a), pts.begin() + static_cast<std::ptrdiff_t>(b)), 1.5);
      }
    }
  }
  if (recipe.interiorLine && !loops.empty()) {
    // A belt: across the figure at 55% of its height, inside the outline.
    double top = HUGE_VAL, bottom = -HUGE_VAL, cx = 0;
    for (const auto& p : loops[0].pixels) top = std::min(top, p.y()), bottom = std::max(bottom, p.y()), cx += p.x();
    cx /= static_cast<double>(loops[0].pixels.size());
    const double y = top + 0.5 * (bottom - top);
    double left = cx, right = cx;
    for (const auto& p : loops[0].pixels)
      if (std::abs(p.y() - y) < 3) {
        if (p.x() < cx) left = std::min(left, p.x());
        else right = std::max(right, p.x());
      }
    // Only the torso's width (arms beside it are outside the body's middle third).
    const double half = std::min(cx - left, right - cx) * 0.5;
    std::vector<Eigen::Vector2d> pts;
    for (double x = cx - half; x <= cx + half; x += 4) pts.emplace_back(x, y + 4 * std::sin((x - cx) / 40));
    emit(pts, 0.0);
  }
  return sk;
}

std::vector<SketchSetEntry> writeSketchSet(const std::string& dir, const std::vector<SketchRecipe>& recipes) {
  fs::create_directories(dir);
  std::vector<SketchSetEntry> out;
  nlohmann::json manifest = {{"format", "sketchbench-sketch-set"}, {"version", 1},
                             {"about", "Full-body sketches drawn by datasets/sketch_set.cpp (sketchbench sketchset) from characters posed and "
                                       "proportioned unlike the templates; the ground truth of each is rebuilt from its recipe."},
                             {"sketches", nlohmann::json::array()}};
  for (const auto& r : recipes) {
    SketchSetEntry e;
    e.recipe = r;
    const TriMesh truth = posedTruth(r, &e.truthCamera);
    const Sketch sk = drawSketchOfTruth(truth, e.truthCamera, r);
    // A sketch of the set encloses its character: its region covers most of the truth's projection.
    const cv::Mat region = sketchRegion(sk);
    const cv::Mat mask = depthBuffer(truth, e.truthCamera) < std::numeric_limits<float>::infinity();
    const double cover = static_cast<double>(cv::countNonZero(region & mask)) / std::max(1, cv::countNonZero(mask));
    if (cover < 0.9)
      throw Error(ErrorCode::Internal, "sketch set: the sketch of " + r.name + " encloses only " + std::to_string(cover) + " of its character");
    e.sketchFile = r.name + ".json";
    atomicWriteFile((fs::path(dir) / e.sketchFile).string(), toJson(sk).dump() + "\n");
    manifest["sketches"].push_back({{"recipe", toJson(r)}, {"sketch", e.sketchFile}, {"truth_camera", toJson(e.truthCamera)}});
    out.push_back(e);
  }
  atomicWriteFile((fs::path(dir) / "manifest.json").string(), manifest.dump(1) + "\n");
  return out;
}

std::vector<SketchSetEntry> readSketchSet(const std::string& dir) {
  const std::string path = (fs::path(dir) / "manifest.json").string();
  const nlohmann::json j = nlohmann::json::parse(readFile(path), nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", std::string()) != "sketchbench-sketch-set")
    throw Error(ErrorCode::FileFormat, path + ": not a SketchBench sketch set manifest");
  std::vector<SketchSetEntry> out;
  for (const auto& s : j.at("sketches")) {
    SketchSetEntry e;
    e.recipe = sketchRecipeFromJson(s.at("recipe"));
    e.sketchFile = s.at("sketch").get<std::string>();
    e.truthCamera = cameraFromJson(s.at("truth_camera"));
    out.push_back(e);
  }
  return out;
}

std::string shippedSketchSetDir() { return (fs::path(SB_SOURCE_DIR) / "datasets" / "sketch_set").string(); }

} // namespace sb
