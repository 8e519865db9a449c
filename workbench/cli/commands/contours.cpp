// sketchbench contours MESH: occluding (and suggestive) contours of a view, as JSON or a figure.
#include <iostream>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/contours/suggestive_contours.h"
#include "algorithms/core/camera.h"
#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/timer.h"
#include "evaluation/line_figures.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"

namespace sb::cli {
namespace {

class ContoursCommand final : public Subcommand {
public:
  explicit ContoursCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("contours", "occluding contours of a mesh in a view (thesis 3.3.3) as JSON or PNG")) {
    sub_->add_option("MESH", mesh_, "mesh file or cgal:NAME")->required();
    sub_->add_option("--view", view_, "AZIMUTH,ELEVATION in degrees");
    sub_->add_option("--size", size_, "image size of the view in pixels")->check(CLI::Range(16, 8192));
    sub_->add_option("--band", band_, "|n.v| threshold of the band of eq 3.6")->check(CLI::Range(0.0, 1.0));
    sub_->add_option("--out", out_, "contours.json (curves in 3D and pixels) or contours.png (drawn)")->required();
    sub_->add_flag("--suggestive", suggestive_, "also the suggestive contours (DeCarlo 2003), drawn in blue");
  }

  int run(const RunContext&) override {
    const std::string ext = sb::fileExtension(out_);
    if (ext != "png" && ext != "json") throw sb::Error(sb::ErrorCode::InvalidArgument, "--out must end in .json or .png");
    const sb::TriMesh mesh = sb::readMesh(meshPath(mesh_));
    const sb::Camera cam = sb::cameraForView(sb::parseViewSpec(view_), mesh, size_);
    sb::OccludingContourParams p;
    p.bandThreshold = band_;
    sb::Timer t;
    const sb::OccludingContours oc = sb::occludingContours(mesh, cam, p);
    const double ms = t.milliseconds();
    const auto px = sb::projectCurves(oc.curves, cam);
    std::vector<sb::Polyline2> spx;
    std::vector<sb::Polyline3> s3;
    if (suggestive_) {
      s3 = sb::suggestiveContours(mesh, cam).curves;
      spx = sb::projectCurves(s3, cam);
    }
    if (ext == "png") {
      sb::writeImage(out_, sb::contoursFigure(size_, px, spx));
    } else {
      ojson curves = ojson::array();
      for (std::size_t i = 0; i < oc.curves.size(); ++i) {
        ojson p2 = ojson::array();
        for (const auto& q : px[i].points) p2.push_back({q.x(), q.y()});
        curves.push_back({{"closed", oc.curves[i].closed}, {"points", polylineJson(oc.curves[i].points)}, {"pixels", p2}});
      }
      ojson sug = ojson::array();
      for (std::size_t i = 0; i < s3.size(); ++i) sug.push_back({{"closed", s3[i].closed}, {"points", polylineJson(s3[i].points)}});
      emit({{"mesh", mesh_}, {"view", view_}, {"camera", ojson::parse(sb::toJson(cam).dump())}, {"curves", curves},
            {"suggestive", sug}, {"band_vertices", oc.bandVertices.size()}, {"band_threshold", band_}, {"ms", ms}},
           out_);
    }
    std::cout << ojson({{"out", out_}, {"curves", oc.curves.size()}, {"band_vertices", oc.bandVertices.size()}, {"ms", ms}}).dump(2)
              << "\n";
    return 0;
  }

private:
  std::string mesh_, view_ = "0,0", out_;
  int size_ = 1024;
  double band_ = 0.3;
  bool suggestive_ = false;
};

} // namespace

std::unique_ptr<Command> makeContoursCommand(CLI::App& app) { return std::make_unique<ContoursCommand>(app); }

} // namespace sb::cli
