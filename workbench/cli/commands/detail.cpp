// sketchbench detail: a relief laid onto a target region through the discrete exponential map (thesis 4.3.2.2).
#include <memory>
#include <set>

#include "algorithms/detail/detail_transfer.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/schema_options.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/mesh_io.h"

namespace sb::cli {
namespace {

class DetailCommand final : public Subcommand {
public:
  explicit DetailCommand(CLI::App& app)
      : Subcommand(app.add_subcommand(
            "detail", "detail transfer (thesis 4.3.2.2): a relief laid onto a target region through the discrete exponential map")) {
    sub_->add_option("--target", target_, "the target mesh (or cgal:NAME)")->required();
    sub_->add_option("--relief", relief_, "the relief mesh facing +z (sketchbench sfs --mesh)")->required();
    sub_->add_option("--out", out_, "the detailed mesh (obj, ply, stl, off, vtp)")->required();
    sub_->add_option("--tangent", tangent_, "direction X,Y,Z of the relief's x axis at the seed")->delimiter(',')->expected(3);
    // --seed, --radius, --scale, --rotation, --tile, --tile-size, --feather, --edge-length: from the method's schema.
    params_ = std::make_unique<SchemaOptions<sb::DetailParams>>(sub_, sb::detailTransferSchema(), "", std::set<std::string>{},
                                                                "Detail transfer (thesis 4.3.2.2)");
  }

  int run(const RunContext&) override {
    const sb::TriMesh target = sb::readMesh(meshPath(target_));
    const sb::TriMesh relief = sb::readMesh(relief_);
    if (!params_->given("Seed") || !params_->given("Radius"))
      throw sb::Error(sb::ErrorCode::InvalidArgument, "detail: give --seed (the target vertex) and --radius (the region's size)");
    sb::DetailParams params;
    params_->apply(params);
    if (!tangent_.empty()) params.tangent = Eigen::Vector3d(tangent_[0], tangent_[1], tangent_[2]);
    const sb::DetailResult r = sb::transferDetail(target, relief, params);
    sb::writeMesh(r.mesh, out_);
    emit({{"out", out_}, {"vertices", r.mesh.vertexCount()}, {"triangles", r.mesh.faceCount()}, {"added_vertices", r.addedVertices},
          {"refine_passes", r.refinePasses}, {"displaced", r.displaced}, {"max_displacement", r.maxDisplacement},
          {"rescaled", r.rescaled}, {"ms_refine", r.msRefine}, {"ms_map", r.msMap}, {"ms_displace", r.msDisplace}},
         "");
    return 0;
  }

private:
  std::string target_, relief_, out_;
  std::unique_ptr<SchemaOptions<sb::DetailParams>> params_;
  std::vector<double> tangent_;
};

} // namespace

std::unique_ptr<Command> makeDetailCommand(CLI::App& app) { return std::make_unique<DetailCommand>(app); }

} // namespace sb::cli
