// sketchbench: the command line of SketchBench. Each subcommand assembles the
// same pipeline the GUI uses; results are JSON on stdout or in --out; errors
// are one line on stderr and a non-zero exit status.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPolyData.h>

#include "algorithms/core/camera.h"
#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/core/timer.h"
#include "evaluation/report.h"
#include "workbench/app/gui_main.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/offscreen_renderer.h"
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

  // info
  std::string infoMesh, infoOut;
  auto* cInfo = app.add_subcommand("info", "validate a mesh and print its statistics as JSON");
  cInfo->add_option("MESH", infoMesh, "mesh file (obj, ply, stl, off, vtp)")->required();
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

  // render
  std::string renMesh, renView = "0,0", renOut, renStyle = "surface";
  int renSize = 512;
  auto* cRen = app.add_subcommand("render", "render a mesh offscreen to a PNG (needs an X display)");
  cRen->add_option("MESH", renMesh, "mesh file")->required();
  cRen->add_option("--view", renView, "AZIMUTH,ELEVATION in degrees (0,0 looks along -Z)");
  cRen->add_option("--size", renSize, "image width and height in pixels")->check(CLI::Range(16, 8192));
  cRen->add_option("--style", renStyle, "surface, silhouette or lines")
      ->check(CLI::IsMember({"surface", "silhouette", "lines"}));
  cRen->add_option("--out", renOut, "PNG file")->required();

  // report
  sb::ReportOptions rep;
  auto* cRep = app.add_subcommand("report", "run the benchmarks and write the report (needs an X display for charts)");
  cRep->add_option("--out", rep.outDir, "report folder");
  cRep->add_flag("--quick", rep.quick, "fewer meshes and repeats (CI-sized)");
  cRep->add_option("--section", rep.only, "only these sections (repeatable): environment, mesh_io");

  // bench
  auto* cBench = app.add_subcommand("bench", "run one benchmark and print its tables as JSON");
  cBench->require_subcommand(1);
  std::string benchOut;
  bool benchQuick = false;
  auto* cBenchIo = cBench->add_subcommand("io", "mesh read/write throughput on the CGAL demo meshes");
  cBenchIo->add_option("--out", benchOut, "write the JSON here instead of stdout");
  cBenchIo->add_flag("--quick", benchQuick, "two meshes only");
  std::string benchDataset;
  cBenchIo->add_option("--dataset", benchDataset, "meshes from a data set: NAME:DIR or a short name (psb, ...); default cgal");
  cRep->add_option("--dataset", rep.dataset, "data set for the sections that read meshes (default: cgal)");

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
      emit(meshInfo(infoMesh), infoOut);
      return 0;
    }
    if (*cConv) {
      sb::Timer t;
      sb::MeshReadInfo info;
      sb::TriMesh mesh = sb::readMesh(convIn, &info);
      ojson changes = ojson::array();
      if (convClean) {
        sb::CleanParams p;
        p.mergeTolerance = convTol;
        sb::CleanResult r = sb::cleanMesh(mesh, p);
        for (const auto& c : r.report.changes()) changes.push_back(c);
        mesh = std::move(r.mesh);
      }
      sb::writeMesh(mesh, convOut);
      emit({{"input", convIn},
            {"output", convOut},
            {"vertices", mesh.vertexCount()},
            {"triangles", mesh.faceCount()},
            {"polygons_triangulated", info.polygonsTriangulated},
            {"cleaned", convClean},
            {"changes", changes},
            {"ms", t.milliseconds()}},
           "");
      return 0;
    }
    if (*cRen) {
      sb::requireDisplay("sketchbench render");
      const sb::TriMesh mesh = sb::readMesh(renMesh);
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
    if (*cBenchIo) {
      sb::ReportContext ctx;
      ctx.quick = benchQuick;
      ctx.dataset = benchDataset;
      ctx.command = commandLine(argc, argv);
      ctx.progress = stderrProgress();
      const sb::SectionResult r = sb::meshIoSection(ctx);
      ojson tables = ojson::object();
      for (const auto& t : r.tables) tables[t.name] = ojson::parse(t.toJsonText());
      emit({{"section", "mesh_io"}, {"tables", tables}}, benchOut);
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
