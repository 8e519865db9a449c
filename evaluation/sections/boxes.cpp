// Report section "boxes": box inference (thesis 5.3.1) on seeded random boxes
// against corner noise (EVALUATION.md, Box inference): the closed form
// (four corners) and the least-squares cuboid fit (all seven visible
// corners), plus the axis-angle by LM against the closed-form log map.
#include <algorithm>
#include <functional>
#include <random>

#include <Eigen/Geometry>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/box_strokes.h"
#include "algorithms/boxes/line_of_action.h"
#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/mesh_validation.h"
#include "datasets/box_drawings.h"
#include "datasets/muscles.h"
#include "datasets/template_meshes.h"
#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "evaluation/benchmark.h"
#include "evaluation/report.h"

namespace sb {

namespace {
struct RandomBox {
  Eigen::Matrix3d R;
  Eigen::Vector3d L;
  std::map<char, Eigen::Vector2d> visible; // the farthest corner hidden
  BoxSolution solution() const {
    BoxSolution s;
    s.rotation = R;
    s.lengths = L;
    const Eigen::Vector3d c = R * (0.5 * L);
    s.originPx = Eigen::Vector2d(256 - c.x(), 256 + c.y());
    return s;
  }
  bool drawable() const { return boxIsDrawable(solution()); }
};

std::vector<RandomBox> randomBoxes(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> len(20, 120);
  std::vector<RandomBox> out;
  while (static_cast<int>(out.size()) < count) {
    RandomBox b;
    b.R = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    b.L = Eigen::Vector3d(len(rng), len(rng), len(rng));
    // Centred in a 512 px view.
    const Eigen::Vector3d c = b.R * (0.5 * b.L);
    auto corners = projectBox(Eigen::Vector2d(256 - c.x(), 256 + c.y()), b.R, b.L);
    char hidden = 'F';
    double depth = HUGE_VAL;
    for (const auto& [label, p] : corners) {
      const double z = (b.R * b.L.cwiseProduct(boxCornerOffset(label).cast<double>())).z();
      if (z < depth) depth = z, hidden = label;
    }
    corners.erase(hidden);
    b.visible = corners;
    out.push_back(b);
  }
  return out;
}

double rotationErrorDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(Eigen::Matrix3d(a.transpose() * b)).angle() * 180.0 / M_PI;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, q * (v.size() - 1) + 0.5))];
}
} // namespace

SectionResult boxesSection(const ReportContext& ctx) {
  const int count = ctx.quick ? 200 : 1000;
  const std::vector<double> noises = {0, 0.5, 1, 2, 4};
  const double successDeg = 10.0;
  ResultsTable t;
  t.name = "inference";
  constexpr std::uint64_t kBoxSeed = 2026, kNoiseSeed = 99, kPoseSeed = 5; // the seeds of the boxes, the corner noise and the line-of-action poses
  t.title = "Box inference on " + std::to_string(count) + " random boxes per noise level (seeds " + std::to_string(kBoxSeed) + " boxes, " +
            std::to_string(kNoiseSeed) + " corner noise; edges 20-120 px; 512 px view)";
  t.source = ctx.command.empty() ? "sketchbench bench boxes" : ctx.command;
  t.addColumn("noise_px", "px").addColumn("boxes").addColumn("success_rate").addColumn("rot_err_deg_median", "deg")
      .addColumn("rot_err_deg_p95", "deg").addColumn("len_err_pct_median", "%").addColumn("us_per_box", "us").addColumn("method")
      .addColumn("drawable_success_rate").addColumn("limit_success_rate");
  const std::vector<RandomBox> boxes = randomBoxes(count, kBoxSeed);
  std::vector<char> drawable;
  for (const auto& b : boxes) drawable.push_back(b.drawable());
  std::mt19937_64 rng(kNoiseSeed);
  std::normal_distribution<double> gauss;
  ChartSpec chart;
  chart.type = ChartType::Line;
  chart.title = "Median rotation error against corner noise";
  chart.xLabel = "corner noise (px, standard deviation per coordinate)";
  chart.yLabel = "rotation error (deg)";
  ChartSeries closedSeries{"closed form (4 corners)", {}, {}, {}}, fitSeries{"least squares (7 corners)", {}, {}, {}};
  int step = 0;
  for (double noise : noises) {
    reportProgress(ctx.progress, step++ / static_cast<double>(noises.size()), "boxes: noise " + std::to_string(noise) + " px");
    std::vector<std::map<char, Eigen::Vector2d>> noisy;
    for (const auto& b : boxes) {
      auto c = b.visible;
      for (auto& [label, p] : c) p += noise * Eigen::Vector2d(gauss(rng), gauss(rng));
      noisy.push_back(c);
    }
    for (const std::string method : {"closed-form", "least-squares"}) {
      std::vector<double> rot, len;
      int ok = 0, okDrawable = 0, okLimit = 0;
      std::vector<BoxSolution> sol(boxes.size());
      std::vector<char> inferred(boxes.size(), 0);
      Timer timer;
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        try {
          sol[i] = method == "closed-form" ? inferBox(noisy[i]).answer : fitBoxFromCorners(noisy[i]);
          inferred[i] = 1;
        } catch (const Error&) {
          // refused (not a box / degenerate under noise): counted as a failure
        }
      }
      const double us = timer.milliseconds() * 1e3 / boxes.size();
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (!inferred[i]) continue;
        const double e = rotationErrorDeg(sol[i].rotation, boxes[i].R);
        rot.push_back(e);
        len.push_back(100.0 * ((sol[i].lengths - boxes[i].L).cwiseAbs().cwiseQuotient(boxes[i].L)).mean());
        ok += e < successDeg;
        okDrawable += drawable[i] && e < successDeg;
      }
      // The noise's own limit: the fit started at the true box (the least-squares estimate nearest the truth).
      if (method == "least-squares")
        for (std::size_t i = 0; i < boxes.size(); ++i) try {
            okLimit += rotationErrorDeg(fitBox(noisy[i], boxes[i].solution()).rotation, boxes[i].R) < successDeg;
          } catch (const Error&) {
          }
      const auto drawableCount = static_cast<double>(std::count(drawable.begin(), drawable.end(), 1));
      std::map<std::string, Cell> row = {{"noise_px", noise},
                                         {"boxes", static_cast<long long>(boxes.size())},
                                         {"success_rate", static_cast<double>(ok) / boxes.size()},
                                         {"rot_err_deg_median", percentile(rot, 0.5)},
                                         {"rot_err_deg_p95", percentile(rot, 0.95)},
                                         {"len_err_pct_median", percentile(len, 0.5)},
                                         {"us_per_box", us},
                                         {"method", method},
                                         {"drawable_success_rate", okDrawable / std::max(1.0, drawableCount)}};
      if (method == "least-squares") row["limit_success_rate"] = static_cast<double>(okLimit) / boxes.size();
      t.addRow(row);
      ChartSeries& s = method == "closed-form" ? closedSeries : fitSeries;
      s.x.push_back(noise);
      s.y.push_back(percentile(rot, 0.5));
    }
  }
  chart.series = {closedSeries, fitSeries};

  // Boxes drawn as strokes (Fig. 67): the drawable boxes among the same random
  // boxes, each drawn by the seeded generator, against their corners with noise.
  ResultsTable st;
  st.name = "strokes";
  constexpr std::uint64_t kDrawSeed = 7;
  const double strokeDeg = 5.0, strokeLength = 0.05;
  std::vector<std::size_t> legible;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    if (drawable[i]) legible.push_back(i);
  st.title = "Boxes drawn as strokes: " + std::to_string(legible.size()) + " drawable boxes of the " + std::to_string(boxes.size()) +
             " (seed " + std::to_string(kDrawSeed) + " drawings; success: rotation within 5 degrees and every edge length within 5%)";
  st.source = t.source;
  st.addColumn("input").addColumn("noise_px", "px").addColumn("boxes").addColumn("success_rate").addColumn("refused")
      .addColumn("rot_err_deg_median", "deg").addColumn("rot_err_deg_p95", "deg").addColumn("len_err_pct_median", "%")
      .addColumn("len_err_pct_p95", "%").addColumn("ms_per_box", "ms");
  {
    std::mt19937_64 drawRng(kDrawSeed);
    std::normal_distribution<double> cornerNoise;
    const auto addRows = [&](const std::string& input, double noise, const std::function<BoxSolution(const RandomBox&)>& infer) {
      std::vector<double> rot, len;
      int ok = 0, refused = 0;
      double ms = 0;
      for (std::size_t i : legible) {
        Timer tm;
        try {
          const BoxSolution got = infer(boxes[i]);
          ms += tm.milliseconds();
          const BoxComparison c = compareBoxes(boxes[i].R, boxes[i].L, got);
          rot.push_back(c.rotationDeg);
          len.push_back(100.0 * c.maxLengthError);
          ok += c.rotationDeg < strokeDeg && c.maxLengthError < strokeLength;
        } catch (const Error&) {
          ms += tm.milliseconds();
          ++refused;
        }
      }
      const double n = std::max<double>(1, static_cast<double>(legible.size()));
      st.addRow({{"input", input}, {"noise_px", noise}, {"boxes", static_cast<long long>(legible.size())}, {"success_rate", ok / n},
                 {"refused", static_cast<long long>(refused)}, {"rot_err_deg_median", percentile(rot, 0.5)},
                 {"rot_err_deg_p95", percentile(rot, 0.95)}, {"len_err_pct_median", percentile(len, 0.5)},
                 {"len_err_pct_p95", percentile(len, 0.95)}, {"ms_per_box", ms / n}});
    };
    for (double wobble : {0.0, 1.0, 2.0}) {
      reportProgress(ctx.progress, 0.6, "boxes: drawn as strokes, wobble " + std::to_string(wobble) + " px");
      BoxDrawingStyle style;
      style.wobblePx = wobble;
      addRows("strokes (wobble)", wobble, [&](const RandomBox& b) { return boxFromStrokes(drawBoxStrokes(b.solution(), style, drawRng)).box; });
    }
    for (double noise : {1.0, 2.0})
      addRows("7 corners, least squares (noise)", noise, [&](const RandomBox& b) {
        auto c = b.visible;
        for (auto& [label, p] : c) p += noise * Eigen::Vector2d(cornerNoise(drawRng), cornerNoise(drawRng));
        return fitBoxFromCorners(c);
      });
  }

  // Axis-angle: LM on the nine matrix equations vs the closed-form log map.
  ResultsTable aa;
  aa.name = "axis_angle";
  aa.title = "Axis-angle of the inferred rotation: Levenberg-Marquardt (Ceres) vs the closed-form log map";
  aa.source = t.source;
  aa.addColumn("method").addColumn("rotations").addColumn("us_per_rotation", "us").addColumn("max_diff_deg", "deg");
  const int rotations = std::min(count, 500);
  std::vector<Eigen::Vector3d> logmap(static_cast<std::size_t>(rotations)), lm(static_cast<std::size_t>(rotations));
  Timer tl;
  for (int i = 0; i < rotations; ++i) {
    Eigen::Vector3d axis;
    double angle = 0;
    rotationAxisAngle(boxes[static_cast<std::size_t>(i)].R, axis, angle);
    logmap[static_cast<std::size_t>(i)] = axis * angle;
  }
  const double usLog = tl.milliseconds() * 1e3 / rotations;
  tl.restart();
  for (int i = 0; i < rotations; ++i) lm[static_cast<std::size_t>(i)] = rotationAxisAngleLM(boxes[static_cast<std::size_t>(i)].R);
  const double usLm = tl.milliseconds() * 1e3 / rotations;
  double maxDiff = 0;
  for (int i = 0; i < rotations; ++i) {
    const Eigen::Matrix3d a = Eigen::AngleAxisd(logmap[i].norm(), logmap[i].normalized()).toRotationMatrix();
    const Eigen::Matrix3d b = Eigen::AngleAxisd(lm[i].norm(), lm[i].normalized()).toRotationMatrix();
    maxDiff = std::max(maxDiff, rotationErrorDeg(a, b));
  }
  aa.addRow({{"method", std::string("log map (closed form)")}, {"rotations", static_cast<long long>(rotations)},
             {"us_per_rotation", usLog}, {"max_diff_deg", 0.0}});
  aa.addRow({{"method", std::string("levenberg-marquardt (ceres)")}, {"rotations", static_cast<long long>(rotations)},
             {"us_per_rotation", usLm}, {"max_diff_deg", maxDiff}});

  // Line of action (eq 5.4-5.5): chains of 2-6 boxes posed along a stroke drawn through a random target pose.
  ResultsTable loa;
  loa.name = "line_of_action";
  loa.title = "Line-of-action posing: a straight chain fitted to a stroke through a random pose (medians; seed " + std::to_string(kPoseSeed) + ")";
  loa.source = t.source;
  loa.addColumn("boxes").addColumn("trials").addColumn("fit_err_px", "px").addColumn("joint_err_px", "px")
      .addColumn("iterations").addColumn("ms", "ms");
  std::mt19937_64 lrng(kPoseSeed);
  std::uniform_real_distribution<double> blen(30, 80), turn(-0.6, 0.6);
  const int trials = ctx.quick ? 10 : 50;
  for (int m = 2; m <= 6; ++m) {
    std::vector<double> fit, jerr, its, ms;
    for (int k = 0; k < trials; ++k) {
      BoneChain2D target;
      target.root = Eigen::Vector2d(100, 300);
      double a = turn(lrng);
      for (int i = 0; i < m; ++i) {
        target.lengths.push_back(blen(lrng));
        target.angles.push_back(a);
        a += turn(lrng);
      }
      const auto joints = chainJoints(target);
      Polyline2 stroke;
      for (std::size_t i = 0; i + 1 < joints.size(); ++i)
        for (int q = 0; q < 20; ++q) stroke.points.push_back(joints[i] + (joints[i + 1] - joints[i]) * (q / 20.0));
      stroke.points.push_back(joints.back());
      BoneChain2D start = target;
      start.angles.assign(static_cast<std::size_t>(m), 0.0);
      start.root += Eigen::Vector2d(10, -10);
      Timer tm;
      const LineOfActionResult r = fitLineOfAction(start, stroke);
      ms.push_back(tm.milliseconds());
      fit.push_back(r.fitErrorPx);
      its.push_back(r.iterations);
      const auto got = chainJoints(r.chain);
      double e = 0;
      for (std::size_t i = 0; i < got.size(); ++i) e += (got[i] - joints[i]).norm() / got.size();
      jerr.push_back(e);
    }
    loa.addRow({{"boxes", static_cast<long long>(m)}, {"trials", static_cast<long long>(trials)}, {"fit_err_px", median(fit)},
                {"joint_err_px", median(jerr)}, {"iterations", median(its)}, {"ms", median(ms)}});
  }

  // Sculpting (5.3.2.2) on a muscle of about 5K triangles: each operation's median time and whether its result is closed.
  ResultsTable sc;
  sc.name = "sculpt";
  sc.title = "Sculpt operations on a ~5K-triangle muscle (medians of 5 after a warm-up)";
  sc.source = t.source;
  sc.addColumn("operation").addColumn("triangles_in").addColumn("triangles_out").addColumn("closed").addColumn("volume_ratio")
      .addColumn("ms", "ms");
  {
    reportProgress(ctx.progress, 0.95, "boxes: sculpt operations");
    const auto db = muscleDatabase();
    const auto it = std::find_if(db.begin(), db.end(), [](const MuscleEntry& e) { return e.name == "biceps-1"; });
    if (it == db.end()) throw Error(ErrorCode::Internal, "the muscle database has no biceps-1");
    BoxSolution box;
    box.lengths = Eigen::Vector3d(200, 60, 60);
    box.originPx = Eigen::Vector2d(100, 300); // view x 100..300, y -300..-240 (pixels y 240..300), z 0..60
    const TriMesh muscle = decimateTo(loopSubdivide(loopSubdivide(fitMuscleIntoBox(*it, box))), 5000);
    const double v0 = meshVolume(muscle);
    const auto line = [](Eigen::Vector2d a, Eigen::Vector2d b) {
      Polyline2 p;
      for (int k = 0; k <= 30; ++k) p.points.push_back(a + (b - a) * (k / 30.0));
      return p;
    };
    const Polyline2 cutStroke = line({250, 230}, {250, 310});
    Polyline2 bendStroke;
    bendStroke.points = {Eigen::Vector2d(90, 270), Eigen::Vector2d(200, 270), Eigen::Vector2d(300, 320)};
    const auto larger = [](std::pair<TriMesh, TriMesh> p) { return meshVolume(p.first) >= meshVolume(p.second) ? p.first : p.second; };
    const TriMesh cutPiece = cutMesh(muscle, CutPlane{Eigen::Vector3d(250, 0, 0), Eigen::Vector3d::UnitX()}); // its cap at x = 250: planar, edge-on
    TriMesh shifted = muscle;
    shifted.V.col(0).array() += 60.0;
    shifted.V.col(2).array() += 7.0;
    const std::vector<std::pair<std::string, std::function<TriMesh()>>> ops = {
        {"cut (the larger piece kept)", [&] { return larger(breakMesh(muscle, cutPlaneFromStroke(muscle, cutStroke))); }},
        {"break", [&] { return breakMesh(muscle, cutPlaneFromStroke(muscle, cutStroke)).first; }},
        {"join", [&] { return joinMeshes(muscle, shifted); }},
        {"stretch", [&] { return stretchMesh(muscle, Eigen::Vector3d::UnitX(), 1.3); }},
        {"bend", [&] { return bendMesh(muscle, bendStroke).mesh; }},
        {"extrude (the cut face)", [&] { return extrudeFace(cutPiece, line({249, 270}, {285, 270})).mesh; }},
    };
    for (const auto& [name, op] : ops) {
      TriMesh result;
      std::vector<double> ms;
      try {
        result = op(); // warm-up
        for (int k = 0; k < 5; ++k) {
          Timer tm;
          result = op();
          ms.push_back(tm.milliseconds());
        }
      } catch (const Error& e) {
        sc.addRow({{"operation", name + " (failed: " + e.what() + ")"}, {"triangles_in", static_cast<long long>(muscle.faceCount())}});
        continue;
      }
      const MeshReport r = validateMesh(result);
      sc.addRow({{"operation", name},
                 {"triangles_in", static_cast<long long>(name.rfind("extrude", 0) == 0 ? cutPiece.faceCount() : muscle.faceCount())},
                 {"triangles_out", static_cast<long long>(result.faceCount())},
                 {"closed", std::string(r.closed() && r.manifold() ? "yes" : "no")},
                 {"volume_ratio", meshVolume(result) / v0},
                 {"ms", median(ms)}});
    }
  }

  SectionResult out;
  out.summary = "Random boxes (seeded): uniform random rotations, edges 20-120 px, centred in a 512 px orthographic view, the "
                "corner farthest from the viewer hidden (7 visible), Gaussian noise of the given standard deviation added to "
                "each corner coordinate. 'closed-form' roots the closed form of thesis 5.3.1 at a visible corner with its "
                "three neighbours (4 corners used); 'least-squares' fits an orthographic cuboid to all 7 corners with Ceres, "
                "started from the closed form rooted at each of the 4 possible corners, keeping the smallest residual. Success: the box is inferred (not refused as degenerate or not a box) with a "
                "rotation error under 10 degrees. Times include the closed-form start for the fit. drawable_success_rate: the same over the "
                "drawable boxes (every visible edge at least 20 px in the image, the three edge directions pairwise at least 20 degrees "
                "apart; about half of uniform random rotations are not: an edge points almost at the viewer or a face is seen almost "
                "edge-on). limit_success_rate: the fit started at the true box, i.e. the least-squares estimate nearest the truth: what "
                "the noise itself allows, whatever the start. Strokes: each drawable box drawn by the seeded generator "
                "(datasets/box_drawings.h): its nine visible edges, 2-4 px of overshoot at a stroke's end (a quarter of the ends stop up "
                "to 3 px short instead), smooth wobble of the given largest size plus 0.3 px jitter, a third of the edges drawn twice, "
                "the outline in one or two strokes turning at the corners in 30% of the drawings, strokes in random order and direction; "
                "read by boxFromStrokes (edges, corners, labels, then the cuboid fitted to every stroke point). The corner rows put the "
                "same boxes' 7 corners through the least-squares fit at the given noise, under the same 5-degree / 5% criterion. Line of action: a chain "
                "of 2-6 boxes (bones 30-80 px, relative turns up to 0.6 rad) starts straight and is posed along a stroke drawn "
                "through the target pose's joints (eq 5.4 with lambdaT = 0.1, alternating with eq 5.5); fit error: joints to "
                "their stroke points; joint error: to the target's joints (the tangent term keeps a few px there, by design). "
                "Sculpt: the database's biceps-1 fitted by cage deformation into a 200 x 60 x 60 px box and brought to about 5K "
                "triangles (Loop subdivision + quadric decimation); cut and break by a vertical stroke at x = 250 px, join with a "
                "copy moved 60 px along the axis, stretch by 1.3 along it, bend along a stroke with one 27-degree corner, and "
                "extrude the planar cap of the piece x < 250 (cut by the plane x = 250) by 36 px; volume ratio: result / input (join: the union).";
  out.tables.push_back(t);
  out.tables.push_back(st);
  out.tables.push_back(aa);
  out.tables.push_back(loa);
  out.tables.push_back(sc);
  out.charts.push_back({chart, "boxes_rotation_error.png"});
  return out;
}

} // namespace sb
