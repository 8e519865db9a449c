// sketchbench detail: a relief laid onto a target region through the discrete exponential map (thesis 4.3.2.2).
#include "algorithms/detail/detail_transfer.h"
#include "workbench/cli/commands/common.h"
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
    sub_->add_option("--seed", params_.seed, "target vertex at the relief's centre")->required()->check(CLI::NonNegativeNumber);
    sub_->add_option("--radius", params_.radius, "geodesic radius of the region (target units)")->required()->check(CLI::PositiveNumber);
    sub_->add_option("--out", out_, "the detailed mesh (obj, ply, stl, off, vtp)")->required();
    sub_->add_option("--scale", params_.scale, "height multiplier (1: the relief's own proportions)");
    sub_->add_option("--rotation", params_.rotationDeg, "turn of the relief about the seed normal, degrees");
    sub_->add_option("--tangent", tangent_, "direction X,Y,Z of the relief's x axis at the seed")->delimiter(',')->expected(3);
    sub_->add_flag("--tile", params_.tile, "repeat the relief (Fig. 49) instead of one copy over the disk");
    sub_->add_option("--tile-size", params_.tileSize, "target units per relief tile (default: the radius)")->check(CLI::NonNegativeNumber);
    sub_->add_option("--feather", params_.feather, "share of the radius over which the detail fades at the rim")->check(CLI::Range(0.0, 1.0));
    sub_->add_option("--edge-length", params_.edgeLength, "refinement target (0: one relief sample; negative: no refinement)");
  }

  int run(const RunContext&) override {
    const sb::TriMesh target = sb::readMesh(meshPath(target_));
    const sb::TriMesh relief = sb::readMesh(relief_);
    if (!tangent_.empty()) params_.tangent = Eigen::Vector3d(tangent_[0], tangent_[1], tangent_[2]);
    const sb::DetailResult r = sb::transferDetail(target, relief, params_);
    sb::writeMesh(r.mesh, out_);
    emit({{"out", out_}, {"vertices", r.mesh.vertexCount()}, {"triangles", r.mesh.faceCount()}, {"added_vertices", r.addedVertices},
          {"refine_passes", r.refinePasses}, {"displaced", r.displaced}, {"max_displacement", r.maxDisplacement},
          {"rescaled", r.rescaled}, {"ms_refine", r.msRefine}, {"ms_map", r.msMap}, {"ms_displace", r.msDisplace}},
         "");
    return 0;
  }

private:
  std::string target_, relief_, out_;
  sb::DetailParams params_;
  std::vector<double> tangent_;
};

} // namespace

std::unique_ptr<Command> makeDetailCommand(CLI::App& app) { return std::make_unique<DetailCommand>(app); }

} // namespace sb::cli
