// sketchbench sfs IMAGE: shape from shading (thesis 4.3.2.1): a height map, a preview and a relief mesh.
#include "algorithms/core/error.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "datasets/template_meshes.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"

namespace sb::cli {
namespace {

class SfsCommand final : public Subcommand {
public:
  explicit SfsCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("sfs", "shape from shading of an image (thesis 4.3.2.1): a height map, a preview, a relief mesh")) {
    sub_->add_option("IMAGE", image_, "the shaded image (PNG, TIFF, PGM, ...; grey levels / 255 are the intensities)")->required();
    sub_->add_option("--method", method_, "yang-han (gradient descent, eq 4.5-4.7) or tsai-shah (the linear baseline, Kalman form)")
        ->check(CLI::IsMember({"yang-han", "tsai-shah"}));
    sub_->add_option("--mu", mu_, "step (thesis: 0.02; 0.5 distorts, Fig. 56)")->check(CLI::PositiveNumber);
    sub_->add_option("--iterations", iterations_, "iterations (default: yang-han 10 as in the thesis, tsai-shah 2)")
        ->check(CLI::Range(0, 100000));
    sub_->add_option("--omega", omega_, "specular share w of the hybrid reflectance (eq 4.6)")->check(CLI::Range(0.0, 1.0));
    sub_->add_option("--exponent", exponent_, "specular exponent K")->check(CLI::Range(1.0, 1000.0));
    sub_->add_option("--light", light_, "light direction X,Y,Z (x along columns, y down the rows, z towards the viewer)")
        ->delimiter(',')
        ->expected(3);
    sub_->add_option("--mask", mask_, "the object's mask (non-zero inside); default: the pixels brighter than 0");
    sub_->add_option("--out", out_, "the height map, 32-bit float TIFF (pixels)")->required();
    sub_->add_option("--preview", preview_, "the height map scaled to 8 bits (PNG)");
    sub_->add_option("--mesh", mesh_, "the relief mesh (obj, ply, stl, off, vtp)");
    sub_->add_option("--relief-scale", reliefScale_, "height scale of the relief mesh")->check(CLI::PositiveNumber);
    sub_->add_option("--mesh-triangles", meshTriangles_,
                     "decimate the relief mesh to about this many triangles (quadric error; 0: the full grid)")
        ->check(CLI::NonNegativeNumber);
  }

  int run(const RunContext&) override {
    const cv::Mat raw = sb::readImage(image_, sb::ImageReadMode::Gray8);
    cv::Mat image;
    raw.convertTo(image, CV_64F, 1.0 / 255.0);
    cv::Mat mask;
    if (mask_.empty()) {
      mask = raw > 0;
    } else {
      mask = sb::readImage(mask_, sb::ImageReadMode::Gray8) > 0;
      if (mask.size() != image.size()) throw sb::Error(sb::ErrorCode::InvalidArgument, mask_ + ": the mask's size differs from the image's");
    }
    const sb::Reflectance R = sb::Reflectance::fromLight(Eigen::Vector3d(light_[0], light_[1], light_[2]), omega_, exponent_);
    sb::SfsResult r;
    int iterations = iterations_;
    if (method_ == "tsai-shah") {
      sb::TsaiShahParams p;
      if (iterations >= 0) p.iterations = iterations;
      iterations = p.iterations;
      r = sb::tsaiShah(image, mask, R, p);
    } else {
      sb::SfsParams p;
      p.mu = mu_;
      if (iterations >= 0) p.iterations = iterations;
      iterations = p.iterations;
      r = sb::yangHan(image, mask, R, p);
    }
    cv::Mat h32;
    r.height.convertTo(h32, CV_32F);
    sb::writeImage(out_, h32);
    ojson out = {{"method", method_}, {"iterations", iterations}, {"mu", method_ == "yang-han" ? ojson(mu_) : ojson()},
                 {"omega", omega_}, {"pixels", cv::countNonZero(mask)}, {"energy_first", r.energy.front()},
                 {"energy_last", r.energy.back()}, {"ms", r.ms}, {"out", out_}};
    if (!preview_.empty()) {
      sb::writeImage(preview_, sb::heightPreview(r.height, mask));
      out["preview"] = preview_;
    }
    if (!mesh_.empty()) {
      const sb::TriMesh relief = sb::decimateTo(sb::reliefMesh(r.height, mask, reliefScale_), meshTriangles_);
      sb::writeMesh(relief, mesh_);
      out["mesh"] = mesh_;
      out["mesh_triangles"] = relief.faceCount();
    }
    emit(out, "");
    return 0;
  }

private:
  std::string image_, method_ = "yang-han", out_, preview_, mesh_, mask_;
  std::vector<double> light_ = {0, 0, 1};
  double mu_ = 0.02, omega_ = 0, exponent_ = 20, reliefScale_ = 1.0;
  int iterations_ = -1, meshTriangles_ = 0;
};

} // namespace

std::unique_ptr<Command> makeSfsCommand(CLI::App& app) { return std::make_unique<SfsCommand>(app); }

} // namespace sb::cli
