// sketchbench sfs IMAGE: shape from shading (thesis 4.3.2.1): a height map, a preview and a relief mesh.
#include <iomanip>
#include <memory>
#include <sstream>

#include "algorithms/core/error.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "datasets/template_meshes.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/schema_options.h"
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
    // The method's parameters, from its schema (--method, --mu, --iterations, --tsai-shah-iterations, ...).
    params_ = std::make_unique<SchemaOptions<sb::ShapeFromShadingOptions>>(sub_, sb::shapeFromShadingSchema());
    sub_->add_option("--light", light_, "shorthand for --light-x X --light-y Y --light-z Z (x along columns, y down the rows, z towards the viewer)")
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
    // The parameters first: a bad value is refused before any work.
    sb::ShapeFromShadingOptions o;
    if (!light_.empty()) {
      const auto text = [](double v) {
        std::ostringstream s;
        s << std::setprecision(17) << v;
        return s.str();
      };
      params_->give("LightX", text(light_[0]));
      params_->give("LightY", text(light_[1]));
      params_->give("LightZ", text(light_[2]));
    }
    params_->apply(o);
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
    const sb::SfsResult r = sb::shapeFromShading(image, mask, o);
    const bool tsai = o.method == "tsai-shah";
    cv::Mat h32;
    r.height.convertTo(h32, CV_32F);
    sb::writeImage(out_, h32);
    const bool lm = o.method == "height-lm";
    ojson out = {{"method", o.method},
                 {"iterations", tsai ? o.tsaiShah.iterations : lm ? o.heightLm.iterations : o.yangHan.iterations},
                 {"mu", tsai || lm ? ojson() : ojson(o.yangHan.mu)}, {"omega", o.omega}, {"light", {o.light.x(), o.light.y(), o.light.z()}},
                 {"pixels", cv::countNonZero(mask)}, {"energy_first", r.energy.front()},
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
  std::string image_, out_, preview_, mesh_, mask_;
  std::unique_ptr<SchemaOptions<sb::ShapeFromShadingOptions>> params_;
  std::vector<double> light_;
  double reliefScale_ = 1.0;
  int meshTriangles_ = 0;
};

} // namespace

std::unique_ptr<Command> makeSfsCommand(CLI::App& app) { return std::make_unique<SfsCommand>(app); }

} // namespace sb::cli
