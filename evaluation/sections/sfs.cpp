// Report section "sfs" (EVALUATION.md, Shape from shading): Yang-Han and the
// Tsai-Shah baseline on synthetic ground truth (sphere, vase, a height map of
// CGAL's head.off), errors after scale/offset alignment, sweeps of mu,
// iterations, the specular share and the light, a grid of relief previews
// (Fig. 56: mu = 0.5 against 0.02), and the speed figures of the hybrid
// modeller (SFS at 512 px, a generalized cylinder at level 5, the DEM over
// 50K vertices, a detail transfer).
#include <cmath>
#include <functional>

#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "algorithms/detail/detail_transfer.h"
#include "algorithms/detail/exponential_map.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/sfs/height_from_shading.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "datasets/dataset_paths.h"
#include "evaluation/benchmark.h"
#include "evaluation/report.h"
#include "workbench/filters/mesh_io.h"

namespace sb {

namespace {

struct Surface {
  std::string name;
  cv::Mat z, mask;
};

struct Run {
  std::string method;
  int iterations = 10;
  double mu = 0.02;
};

struct Outcome {
  SfsResult result;
  SfsErrors errors;
};

constexpr std::uint64_t kNoiseSeed = 7; // of the image noise (cv::RNG), the same for every method and level

// `noise`: Gaussian noise of this standard deviation (a fraction of the intensity range) added to the image, seeded.
Outcome solve(const Surface& s, const Reflectance& R, const Run& run, double noise = 0) {
  cv::Mat image = renderShading(s.z, R);
  if (noise > 0) {
    cv::Mat n(image.size(), CV_64F);
    cv::RNG rng(kNoiseSeed);
    rng.fill(n, cv::RNG::NORMAL, 0.0, noise);
    image += n;
    image = cv::max(cv::min(image, 1.0), 0.0); // a sensor clips
  }
  image.setTo(0, s.mask == 0);
  Outcome o;
  if (run.method == "tsai-shah") {
    TsaiShahParams p;
    p.iterations = run.iterations;
    o.result = tsaiShah(image, s.mask, R, p);
  } else if (run.method == "height-lm") {
    o.result = heightFromShading(image, s.mask, R); // its defaults: tuned on the vase at 128 px
  } else {
    SfsParams p;
    p.mu = run.mu;
    p.iterations = run.iterations;
    o.result = yangHan(image, s.mask, R, p);
  }
  o.errors = sfsErrors(o.result.height, s.z, s.mask);
  return o;
}

const Eigen::Vector3d kLight(0.3, 0.2, 1.0); // oblique: Tsai-Shah cannot start under frontal light (its f' = 0)

ResultsTable sweepTable(const std::string& name, const std::string& title, const std::string& param, const std::string& unit,
                        const std::string& source) {
  ResultsTable t;
  t.name = name;
  t.title = title;
  t.source = source;
  t.addColumn("surface").addColumn("method").addColumn(param, unit).addColumn("depth_err_mean", "px").addColumn("grad_err")
      .addColumn("normal_err_deg", "deg").addColumn("energy_ratio").addColumn("ms", "ms");
  return t;
}

void addSweepRow(ResultsTable& t, const Surface& s, const Run& run, const std::string& param, double value, const Outcome& o) {
  t.addRow({{"surface", s.name},
            {"method", run.method},
            {param, value},
            {"depth_err_mean", o.errors.depthMean},
            {"grad_err", o.errors.gradMean},
            {"normal_err_deg", o.errors.normalDegMean},
            {"energy_ratio", o.result.energy.back() / std::max(1e-300, o.result.energy.front())},
            {"ms", o.result.ms}});
}

// One labelled cell of the preview grid: the height map stretched to 8 bits, BGR, with a caption band.
cv::Mat previewCell(const cv::Mat& height, const cv::Mat& mask, const std::string& line1, const std::string& line2, int cell) {
  cv::Mat g = heightPreview(height, mask), big, bgr;
  cv::resize(g, big, cv::Size(cell, cell), 0, 0, cv::INTER_NEAREST);
  cv::cvtColor(big, bgr, cv::COLOR_GRAY2BGR);
  cv::Mat out(cell + 34, cell + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  bgr.copyTo(out(cv::Rect(2, 34, cell, cell)));
  cv::putText(out, line1, cv::Point(3, 13), cv::FONT_HERSHEY_SIMPLEX, 0.36, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  cv::putText(out, line2, cv::Point(3, 28), cv::FONT_HERSHEY_SIMPLEX, 0.36, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  return out;
}

} // namespace

SectionResult sfsSection(const ReportContext& ctx) {
  const int size = ctx.quick ? 64 : 128;
  const std::string source = ctx.command.empty() ? "sketchbench bench sfs" : ctx.command;
  std::vector<Surface> surfaces(2);
  surfaces[0].name = "sphere";
  sphereHeight(size, 0.45 * size, surfaces[0].z, surfaces[0].mask);
  surfaces[1].name = "vase";
  vaseHeight(size, surfaces[1].z, surfaces[1].mask);
  std::string headNote = "";
  try {
    Surface head;
    head.name = "head (CGAL head.off)";
    meshHeight(readMesh(cgalMesh("head.off")), size, head.z, head.mask);
    surfaces.push_back(head);
  } catch (const Error& e) {
    headNote = " The head surface is left out: " + std::string(e.what()) + ".";
  }
  const Reflectance R = Reflectance::fromLight(kLight);

  // Methods on every surface.
  ResultsTable methods;
  methods.name = "methods";
  methods.title = "SFS methods on synthetic ground truth (" + std::to_string(size) + " px, light (0.3, 0.2, 1), Lambertian)";
  methods.source = source;
  methods.addColumn("surface").addColumn("method").addColumn("iterations").addColumn("mu").addColumn("omega")
      .addColumn("depth_err_mean", "px").addColumn("depth_err_std", "px").addColumn("grad_err").addColumn("normal_err_deg", "deg")
      .addColumn("free_scale").addColumn("normal_err_free_deg", "deg").addColumn("ms", "ms");
  const std::vector<Run> runs = {{"yang-han", 10, 0.02}, {"yang-han", 10, 0.5}, {"yang-han", 200, 0.02}, {"tsai-shah", 2, 0},
                                 {"height-lm", 0, 0}};
  const int cell = 128;
  std::vector<cv::Mat> gridRows;
  int step = 0;
  for (const Surface& s : surfaces) {
    reportProgress(ctx.progress, 0.3 * step++ / surfaces.size(), "sfs: methods on " + s.name);
    std::vector<cv::Mat> cells = {previewCell(s.z, s.mask, s.name.substr(0, s.name.find(' ')), "ground truth", cell)};
    for (const Run& run : runs) {
      const Outcome o = solve(s, R, run);
      methods.addRow({{"surface", s.name},
                      {"method", run.method},
                      {"iterations", run.method == "height-lm" ? Cell(std::string("pyramid")) : Cell(static_cast<long long>(run.iterations))},
                      {"mu", run.method != "yang-han" ? Cell(std::string("-")) : Cell(run.mu)},
                      {"omega", 0.0},
                      {"depth_err_mean", o.errors.depthMean},
                      {"depth_err_std", o.errors.depthStd},
                      {"grad_err", o.errors.gradMean},
                      {"normal_err_deg", o.errors.normalDegMean},
                      {"free_scale", o.errors.freeScale},
                      {"normal_err_free_deg", o.errors.normalDegFree},
                      {"ms", o.result.ms}});
      char label[96];
      if (run.method == "height-lm")
        std::snprintf(label, sizeof label, "Szeliski 1991, LM");
      else if (run.method == "tsai-shah")
        std::snprintf(label, sizeof label, "%d iterations", run.iterations);
      else
        std::snprintf(label, sizeof label, "mu %g, %d it", run.mu, run.iterations);
      cells.push_back(previewCell(o.result.height, s.mask, run.method, label, cell));
    }
    cv::Mat row;
    cv::hconcat(cells, row);
    gridRows.push_back(row);
  }
  cv::Mat grid;
  cv::vconcat(gridRows, grid);

  // Sweeps on the sphere (EVALUATION.md: mu 0.005..0.5 in log steps, iterations 1..50, w 0..1, the light).
  const Surface& sphere = surfaces[0];
  const auto series = [](const std::string& name) { return ChartSeries{name, {}, {}, {}}; };
  ResultsTable sMu = sweepTable("sweep_mu", "Sweep of the Yang-Han step mu on the sphere (10 iterations; thesis: 0.02)", "mu", "", source);
  ChartSeries muNormal = series("normal error (deg)"), muEnergy = series("energy after / before x 100");
  for (double mu : {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5}) {
    const Run run{"yang-han", 10, mu};
    const Outcome o = solve(sphere, R, run);
    addSweepRow(sMu, sphere, run, "mu", mu, o);
    muNormal.x.push_back(std::log10(mu));
    muNormal.y.push_back(o.errors.normalDegMean);
    muEnergy.x.push_back(std::log10(mu));
    muEnergy.y.push_back(100 * o.result.energy.back() / o.result.energy.front());
  }
  reportProgress(ctx.progress, 0.45, "sfs: sweeps");
  ResultsTable sIt = sweepTable("sweep_iterations", "Sweep of the iterations on the sphere (Yang-Han mu = 0.02; Tsai-Shah)", "iterations", "", source);
  ChartSeries itYh = series("yang-han mu 0.02"), itTs = series("tsai-shah");
  for (int it : {1, 2, 5, 10, 20, 50}) {
    for (const Run& run : {Run{"yang-han", it, 0.02}, Run{"tsai-shah", it, 0}}) {
      const Outcome o = solve(sphere, R, run);
      addSweepRow(sIt, sphere, run, "iterations", it, o);
      ChartSeries& c = run.method == "tsai-shah" ? itTs : itYh;
      c.x.push_back(it);
      c.y.push_back(o.errors.normalDegMean);
    }
  }
  ResultsTable sOm = sweepTable("sweep_omega", "Sweep of the specular share w (eq 4.6, K = 20) on the sphere, image and solver alike", "omega", "", source);
  ChartSeries omYh = series("yang-han mu 0.02, 10 it"), omTs = series("tsai-shah, 2 it");
  for (double w : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const Reflectance Rw = Reflectance::fromLight(kLight, w, 20);
    for (const Run& run : {Run{"yang-han", 10, 0.02}, Run{"tsai-shah", 2, 0}}) {
      const Outcome o = solve(sphere, Rw, run);
      addSweepRow(sOm, sphere, run, "omega", w, o);
      ChartSeries& c = run.method == "tsai-shah" ? omTs : omYh;
      c.x.push_back(w);
      c.y.push_back(o.errors.normalDegMean);
    }
  }
  reportProgress(ctx.progress, 0.6, "sfs: light sweep");
  ResultsTable sLi = sweepTable("sweep_light", "Sweep of the light's slant on the sphere (tilt 45 deg: down-right)", "slant_deg", "deg", source);
  ChartSeries liYh = series("yang-han mu 0.02, 10 it"), liTs = series("tsai-shah, 2 it"), liLm = series("height-lm");
  const std::vector<Run> allMethods = {Run{"yang-han", 10, 0.02}, Run{"tsai-shah", 2, 0}, Run{"height-lm", 0, 0}};
  const auto seriesOf = [&](const Run& run, ChartSeries& yh, ChartSeries& ts, ChartSeries& lm) -> ChartSeries& {
    return run.method == "tsai-shah" ? ts : run.method == "height-lm" ? lm : yh;
  };
  for (double slant : {0.0, 10.0, 20.0, 30.0, 45.0, 60.0}) {
    const double t = std::tan(slant * M_PI / 180);
    const Reflectance Rl = Reflectance::fromLight(Eigen::Vector3d(t * std::sqrt(0.5), t * std::sqrt(0.5), 1.0));
    for (const Run& run : allMethods) {
      const Outcome o = solve(sphere, Rl, run);
      addSweepRow(sLi, sphere, run, "slant_deg", slant, o);
      ChartSeries& c = seriesOf(run, liYh, liTs, liLm);
      c.x.push_back(slant);
      c.y.push_back(o.errors.normalDegMean);
    }
  }
  // Image noise: Gaussian, 0-5 % of the intensity range, on the sphere and the vase, light (0.3, 0.2, 1).
  ResultsTable sNo = sweepTable("sweep_noise", "Sweep of the image noise (Gaussian, seed " + std::to_string(kNoiseSeed) + "; sigma as % of the intensity range)",
                                "noise_percent", "%", source);
  ChartSeries noYh = series("yang-han mu 0.02, 10 it"), noTs = series("tsai-shah, 2 it"), noLm = series("height-lm");
  for (double noise : {0.0, 1.0, 2.0, 5.0})
    for (const Surface* surface : {&surfaces[0], &surfaces[1]})
      for (const Run& run : allMethods) {
        const Outcome o = solve(*surface, R, run, noise / 100);
        addSweepRow(sNo, *surface, run, "noise_percent", noise, o);
        if (surface != &surfaces[1]) continue; // the chart: the vase
        ChartSeries& c = seriesOf(run, noYh, noTs, noLm);
        c.x.push_back(noise);
        c.y.push_back(o.errors.normalDegMean);
      }

  // Speed (medians) of each method on the sweep photos.
  reportProgress(ctx.progress, 0.7, "sfs: speed");
  const int repeats = ctx.quick ? 3 : 7;
  ResultsTable speed;
  speed.name = "speed";
  speed.title = "Hybrid modeller speed (medians of " + std::to_string(repeats) + " after a warm-up)";
  speed.source = source;
  speed.addColumn("operation").addColumn("size").addColumn("ms_median", "ms").addColumn("ms_min", "ms").addColumn("goal_ms", "ms");
  {
    cv::Mat z, m;
    sphereHeight(512, 230, z, m);
    cv::Mat img = renderShading(z, R);
    const TimingStats yh = measure([&] { (void)yangHan(img, m, R); }, repeats);
    speed.addRow({{"operation", std::string("Yang-Han, 10 iterations")}, {"size", std::string("512 x 512")}, {"ms_median", yh.medianMs},
                  {"ms_min", yh.minMs}, {"goal_ms", 50.0}});
    const TimingStats ts = measure([&] { (void)tsaiShah(img, m, R); }, repeats);
    speed.addRow({{"operation", std::string("Tsai-Shah, 2 iterations")}, {"size", std::string("512 x 512")}, {"ms_median", ts.medianMs},
                  {"ms_min", ts.minMs}, {"goal_ms", 20.0}});
    const TimingStats lm = measure([&] { (void)heightFromShading(img, m, R); }, ctx.quick ? 1 : 3); // over a second a run
    speed.addRow({{"operation", std::string("height-lm (Szeliski 1991, LM coarse to fine)")}, {"size", std::string("512 x 512")},
                  {"ms_median", lm.medianMs}, {"ms_min", lm.minMs}, {"goal_ms", 200.0}});
  }
  {
    std::vector<Eigen::Vector3d> controls;
    std::vector<SectionControl> sections;
    for (int k = 0; k < 6; ++k) {
      controls.emplace_back(40.0 * k, 15.0 * std::sin(k), 0.0);
      sections.push_back({10.0 + k, 8.0, 0.1 * k});
    }
    GeneralizedCylinderParams gp;
    gp.subdivisions = 5;
    int tris = 0;
    const TimingStats gc = measure([&] { tris = generalizedCylinder(controls, sections, gp).mesh.faceCount(); }, repeats);
    speed.addRow({{"operation", std::string("generalized cylinder rebuild, level 5")},
                  {"size", std::to_string(controls.size()) + " controls, " + std::to_string(tris) + " triangles"},
                  {"ms_median", gc.medianMs}, {"ms_min", gc.minMs}, {"goal_ms", 10.0}});
  }
  {
    const TriMesh s = ellipsoidMesh(Eigen::Vector3d(1, 1, 1), 160, 320);
    int mapped = 0;
    const TimingStats dem = measure([&] { mapped = static_cast<int>(discreteExponentialMap(s, s.vertexCount() / 2).order.size()); }, repeats);
    speed.addRow({{"operation", std::string("discrete exponential map (whole sphere)")}, {"size", std::to_string(mapped) + " vertices"},
                  {"ms_median", dem.medianMs}, {"ms_min", dem.minMs}, {"goal_ms", 100.0}});
    cv::Mat z, m;
    sphereHeight(64, 24, z, m);
    m.setTo(255);
    const TriMesh relief = reliefMesh(z, m);
    const TriMesh target = ellipsoidMesh(Eigen::Vector3d(1, 1, 1), 64, 128);
    DetailParams dp;
    dp.seed = target.vertexCount() / 2;
    dp.radius = 0.5;
    int out = 0;
    const TimingStats dt = measure([&] { out = transferDetail(target, relief, dp).mesh.vertexCount(); }, std::max(3, repeats / 2));
    speed.addRow({{"operation", std::string("detail transfer (refine + DEM + displace)")},
                  {"size", std::to_string(target.vertexCount()) + " -> " + std::to_string(out) + " vertices, 64 px relief"},
                  {"ms_median", dt.medianMs}, {"ms_min", dt.minMs}, {"goal_ms", Cell(std::string("-"))}});
  }

  SectionResult r;
  r.summary = "Ground truth per EVALUATION.md: the sphere z = sqrt(r^2 - x^2 - y^2) (r = 0.45 of the grid), the vase z = sqrt(f(y)^2 - x^2) "
              "and a height map of CGAL's head.off seen from +z, each shaded with the solvers' own convention (p = -dz/dx, "
              "q = -dz/dy, light (p0, q0, 1) = (0.3, 0.2, 1) normalised, Lambertian unless w > 0) and solved from a flat start inside "
              "its mask. Errors after the least-squares scale a >= 0 and offset of z (a method's answer is never flipped; free_scale and "
              "normal_err_free_deg give the unconstrained alignment, free_scale < 0 meaning the answer came out upside down): depth "
              "|z - z_gt| in pixels, gradient |(p, q) - (p, q)_gt|, normal angle. Energy ratio: image residual after / before. "
              "height-lm (Szeliski 1991's height formulation by Levenberg-Marquardt, coarse to fine, z = 0 outside the mask and free "
              "where the object runs out of the image, from the inflation of the mask's distance transform, matrix-free CG on the "
              "larger levels) reconstructs; its smoothness was tuned on the vase at 128 px and its solver settings on the sphere "
              "(512 px time, 128 and 512 px error), so the head row is out of every tuning set (its start is exact for a disk's "
              "hemisphere: the sphere row measures whether it keeps the answer). Yang-Han with the thesis's mu = 0.02 and 10 iterations is a "
              "detail generator (it moves the surface by about mu per step, so the relief stays shallow); mu = 0.5 over-steps and "
              "leaves the odd-even pattern of central differences (Fig. 56); long runs fit the image but not the shape. Tsai-Shah "
              "(Kalman form, 2 iterations) takes one linearised step per pixel; its aligned scale can be negative (a local ramp rather "
              "than the dome) and it cannot start under frontal light (slant 0 in the light sweep)." + headNote;
  r.tables = {methods, sMu, sIt, sOm, sLi, sNo, speed};
  const auto chart = [](std::string title, std::string x, std::string y, std::vector<ChartSeries> series) {
    ChartSpec spec;
    spec.title = std::move(title);
    spec.xLabel = std::move(x);
    spec.yLabel = std::move(y);
    spec.series = std::move(series);
    return spec;
  };
  const ChartSpec cMu = chart("Yang-Han on the sphere against mu (10 iterations; thesis 0.02 = -1.7, Fig. 56's 0.5 = -0.3)", "log10 mu",
                              "normal error (deg); energy after / before (%)", {muNormal, muEnergy});
  const ChartSpec cIt = chart("Normal error on the sphere against iterations", "iterations", "normal error (deg)", {itYh, itTs});
  const ChartSpec cOm = chart("Normal error on the sphere against the specular share w", "w", "normal error (deg)", {omYh, omTs});
  const ChartSpec cLi = chart("Normal error on the sphere against the light's slant", "slant (deg)", "normal error (deg)", {liYh, liTs, liLm});
  const ChartSpec cNo = chart("Normal error on the vase against image noise", "noise (% of the range)", "normal error (deg)", {noYh, noTs, noLm});
  r.charts = {{cMu, "sfs_sweep_mu.png"}, {cIt, "sfs_sweep_iterations.png"}, {cOm, "sfs_sweep_omega.png"}, {cLi, "sfs_sweep_light.png"},
              {cNo, "sfs_sweep_noise.png"}};
  r.images.push_back({grid, "sfs_previews.png",
                      "Relief previews (each height map stretched to its own range): ground truth, Yang-Han mu = 0.02 (the thesis's "
                      "choice) and mu = 0.5 (Fig. 56: distorted) at 10 iterations, 200 iterations of mu = 0.02, Tsai-Shah at 2, height-lm."});
  return r;
}

} // namespace sb
