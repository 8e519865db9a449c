// sketchbench primitives: the hybrid modeller's base mesh (thesis 4.3.1), the union of a project's primitives.
#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/mesh_validation.h"
#include "workbench/project/project.h"
#include "algorithms/primitives/primitives.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/mesh_io.h"

namespace sb::cli {
namespace {

class PrimitivesCommand final : public Subcommand {
public:
  explicit PrimitivesCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("primitives", "the hybrid modeller's base mesh (thesis 4.3.1): the union of a project's primitives")) {
    sub_->add_option("--project", project_, "project file with \"primitives\" (cylinder, ellipsoid, box)")->required();
    sub_->add_option("--out", out_, "the watertight base mesh (obj, ply, stl, off, vtp)")->required();
  }

  int run(const RunContext&) override {
    const sb::Project p = sb::loadProject(project_);
    const sb::BaseMeshResult b = sb::baseMesh(p.primitives);
    sb::writeMesh(b.mesh, out_);
    const sb::MeshReport r = sb::validateMesh(b.mesh);
    emit({{"out", out_}, {"primitives", p.primitives.size()}, {"triangles_per_primitive", b.trianglesPerPrimitive},
          {"triangles", b.mesh.faceCount()}, {"closed", r.closed() && r.manifold()}, {"perturbed_unions", b.perturbed},
          {"volume", sb::meshVolume(b.mesh)}, {"ms", b.ms}},
         "");
    return 0;
  }

private:
  std::string project_, out_;
};

} // namespace

std::unique_ptr<Command> makePrimitivesCommand(CLI::App& app) { return std::make_unique<PrimitivesCommand>(app); }

} // namespace sb::cli
