// sketchbench convert IN OUT: between mesh formats, optionally cleaned and Loop-subdivided.
#include "algorithms/core/mesh_validation.h"
#include "algorithms/core/timer.h"
#include "datasets/template_meshes.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/mesh_io.h"

namespace sb::cli {
namespace {

class ConvertCommand final : public Subcommand {
public:
  explicit ConvertCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("convert", "convert a mesh between formats (optionally cleaning it)")) {
    sub_->add_option("IN", in_, "input mesh (obj, ply, stl, off, vtp)")->required();
    sub_->add_option("OUT", out_, "output mesh (obj, ply, stl, off, vtp, gltf)")->required();
    sub_->add_flag("--clean", clean_, "validate and clean (merge duplicates, drop degenerate faces, fix non-manifold)");
    sub_->add_option("--merge-tolerance", tolerance_, "with --clean: merge distance as a fraction of the bbox diagonal")
        ->check(CLI::Range(0.0, 0.1));
    sub_->add_option("--loop", loop_, "Loop-subdivide N times after cleaning (4^N x the triangles; needs a manifold mesh)")
        ->check(CLI::Range(0, 6));
  }

  int run(const RunContext&) override {
    sb::Timer t;
    sb::MeshReadInfo info;
    sb::TriMesh mesh = sb::readMesh(meshPath(in_), &info);
    ojson changes = ojson::array();
    if (clean_) {
      sb::CleanParams p;
      p.mergeTolerance = tolerance_;
      sb::CleanResult r = sb::cleanMesh(mesh, p);
      for (const auto& c : r.report.changes()) changes.push_back(c);
      mesh = std::move(r.mesh);
    }
    for (int k = 0; k < loop_; ++k) mesh = sb::loopSubdivide(mesh);
    sb::writeMesh(mesh, out_);
    emit({{"input", in_},
          {"output", out_},
          {"vertices", mesh.vertexCount()},
          {"triangles", mesh.faceCount()},
          {"polygons_triangulated", info.polygonsTriangulated},
          {"cleaned", clean_},
          {"loop_steps", loop_},
          {"changes", changes},
          {"ms", t.milliseconds()}},
         "");
    return 0;
  }

private:
  std::string in_, out_;
  bool clean_ = false;
  double tolerance_ = 0.0;
  int loop_ = 0;
};

} // namespace

std::unique_ptr<Command> makeConvertCommand(CLI::App& app) { return std::make_unique<ConvertCommand>(app); }

} // namespace sb::cli
