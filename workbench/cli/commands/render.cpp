// sketchbench render MESH: an offscreen picture of a mesh from a view.
#include <vtkPolyData.h>

#include "algorithms/core/camera.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/offscreen_renderer.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb::cli {
namespace {

class RenderCommand final : public Subcommand {
public:
  explicit RenderCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("render", "render a mesh offscreen to a PNG (needs an X display)")) {
    sub_->add_option("MESH", mesh_, "mesh file or cgal:NAME")->required();
    sub_->add_option("--view", view_, "AZIMUTH,ELEVATION in degrees (0,0 looks along -Z)");
    sub_->add_option("--size", size_, "image width and height in pixels")->check(CLI::Range(16, 8192));
    sub_->add_option("--style", style_, "surface, silhouette or lines")->check(CLI::IsMember({"surface", "silhouette", "lines"}));
    sub_->add_option("--out", out_, "PNG file")->required();
  }

  int run(const RunContext&) override {
    sb::requireDisplay("sketchbench render");
    const sb::TriMesh mesh = sb::readMesh(meshPath(mesh_));
    const sb::Camera cam = sb::cameraForView(sb::parseViewSpec(view_), mesh, size_);
    sb::RenderOptions opt;
    opt.style = style_ == "silhouette" ? sb::RenderStyle::Silhouette
                : style_ == "lines"    ? sb::RenderStyle::Lines
                                       : sb::RenderStyle::Surface;
    sb::OffscreenRenderer renderer;
    sb::writeImage(out_, renderer.render(sb::toPolyData(mesh), cam, opt));
    emit({{"mesh", mesh_}, {"view", view_}, {"style", style_}, {"size", size_}, {"out", out_},
          {"camera", {{"position", vec(cam.position)}, {"focal_point", vec(cam.focalPoint)}, {"up", vec(cam.up)},
                      {"parallel_scale", cam.parallelScale}}}},
         "");
    return 0;
  }

private:
  std::string mesh_, view_ = "0,0", out_, style_ = "surface";
  int size_ = 512;
};

} // namespace

std::unique_ptr<Command> makeRenderCommand(CLI::App& app) { return std::make_unique<RenderCommand>(app); }

} // namespace sb::cli
