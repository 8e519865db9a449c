// Report section "mesh_io": read and write throughput of the mesh I/O layer
// on the CGAL demo meshes (median of 5 runs after one warm-up).
#include <filesystem>

#include <unistd.h>

#include "algorithms/core/file_util.h"
#include "datasets/dataset_paths.h"
#include "evaluation/benchmark.h"
#include "evaluation/report.h"
#include "workbench/filters/mesh_io.h"

namespace sb {

namespace fs = std::filesystem;

SectionResult meshIoSection(const ReportContext& ctx) {
  std::vector<std::string> meshes;
  std::string source = "the CGAL demo meshes";
  if (ctx.dataset.empty() || ctx.dataset == "cgal") {
    meshes = cgalDemoMeshes();
    if (meshes.empty()) throw Error(ErrorCode::FileNotFound, "no CGAL demo meshes in " + cgalDataDir() + "; run ./run setup");
  } else {
    const DatasetLocation loc = resolveDataset(ctx.dataset);
    meshes = listMeshFiles(loc.path, 6);
    source = "data set " + loc.name + " (" + loc.path + ", first " + std::to_string(meshes.size()) + " meshes)";
    if (meshes.empty()) throw Error(ErrorCode::FileNotFound, "data set " + ctx.dataset + " has no mesh files");
  }
  if (ctx.quick && meshes.size() > 2) meshes.resize(2);
  const int repeats = 5;

  ResultsTable t;
  t.name = "throughput";
  t.title = "Mesh read/write throughput (median of " + std::to_string(repeats) + " runs)";
  t.source = ctx.command.empty() ? "sketchbench bench io" : ctx.command;
  t.addColumn("mesh").addColumn("triangles").addColumn("format").addColumn("operation").addColumn("bytes", "B")
      .addColumn("median_ms", "ms").addColumn("min_ms", "ms").addColumn("max_ms", "ms").addColumn("mb_per_s", "MB/s")
      .addColumn("mtriangles_per_s", "Mtri/s");

  const fs::path tmp = fs::temp_directory_path() / ("sketchbench-io-" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  struct Cleanup {
    fs::path p;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  } cleanup{tmp};

  const std::vector<std::string> formats = {"off", "obj", "ply", "stl", "vtp"};
  const double steps = static_cast<double>(meshes.size() * formats.size());
  int step = 0;
  for (const auto& path : meshes) {
    const std::string name = fs::path(path).filename().string();
    const TriMesh mesh = readMesh(path);
    for (const auto& fmt : formats) {
      reportProgress(ctx.progress, step++ / steps, "mesh I/O: " + name + " as " + fmt);
      const std::string file = (tmp / ("m." + fmt)).string();
      auto addRow = [&](const std::string& op, const TimingStats& s, std::uintmax_t bytes) {
        t.addRow({{"mesh", name},
                  {"triangles", static_cast<long long>(mesh.faceCount())},
                  {"format", fmt},
                  {"operation", op},
                  {"bytes", static_cast<long long>(bytes)},
                  {"median_ms", s.medianMs},
                  {"min_ms", s.minMs},
                  {"max_ms", s.maxMs},
                  {"mb_per_s", bytes / 1e6 / (s.medianMs / 1e3)},
                  {"mtriangles_per_s", mesh.faceCount() / 1e6 / (s.medianMs / 1e3)}});
      };
      const TimingStats w = measure([&] { writeMesh(mesh, file); }, repeats);
      const std::uintmax_t bytes = fileSize(file);
      addRow("write", w, bytes);
      const TimingStats r = measure([&] { readMesh(file); }, repeats);
      addRow("read", r, bytes);
    }
  }

  SectionResult out;
  out.summary = "Throughput of SketchBench's validating mesh readers and its writers (OBJ/OFF own code, PLY/STL/VTP "
                "through VTK writers) on " + source + ". Reading includes validation and triangulation.";
  out.tables.push_back(t);
  ResultsTable reads = t, writes = t;
  reads.rows.clear();
  writes.rows.clear();
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    (cellToString(t.at(r, "operation")) == "read" ? reads : writes).rows.push_back(t.rows[r]);
  out.charts.push_back({barChartFromTable(reads, "format", "mesh", "mtriangles_per_s", "Read throughput"), "mesh_io_read.png"});
  out.charts.push_back({barChartFromTable(writes, "format", "mesh", "mtriangles_per_s", "Write throughput"), "mesh_io_write.png"});
  return out;
}

} // namespace sb
