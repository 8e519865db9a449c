// sketchbench session synth: a synthetic template-modelling session from a template's own contour.
#include <sstream>

#include "algorithms/core/error.h"
#include "algorithms/core/session.h"
#include "algorithms/skeleton/skeleton.h"
#include "datasets/synthetic_session.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"

namespace sb::cli {
namespace {

class SessionCommand final : public Subcommand {
public:
  explicit SessionCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("session", "template-modelling sessions (sketch, camera, guided contours, anchors)")) {
    sub_->require_subcommand(1);
    auto* syn = sub_->add_subcommand("synth", "make a synthetic session from a template's own occluding contour");
    syn->add_option("--template", template_, "mesh file, cgal:NAME or makehuman:VARIANT[@TRIANGLES]")->required();
    syn->add_option("--view", view_, "AZIMUTH,ELEVATION of the session camera");
    syn->add_option("--edit", edit_, "how the sketch redraws the outline: bump (pushed out, zero at both ends), crossing (out, then in: "
                                    "it crosses the outline) or stretch (scaled about its first point: a limb drawn longer)")
        ->check(CLI::IsMember({"bump", "crossing", "stretch"}));
    syn->add_option("--amplitude", params_.amplitudePx, "largest sideways push of the sketch, px (bump, crossing)");
    syn->add_option("--stretch", params_.stretch, "stretch: the stroke's length over the outline's (0.1 to 10)");
    syn->add_option("--fraction", params_.fraction, "share of the longest contour used")->check(CLI::Range(0.05, 1.0));
    syn->add_option("--centre", params_.centre, "where along the contour (0..1)")->check(CLI::Range(0.0, 1.0));
    syn->add_option("--seed", params_.seed, "seed of the hand jitter");
    syn->add_option("--near", near_, "X,Y: use the outline passing nearest this image point (fractions 0..1, y down)");
    syn->add_option("--max-length", params_.maxLengthPx, "longest guided contour, px of the session image");
    syn->add_flag("--longest-chain", params_.longestChain,
                  "use the zero set's longest chain, hidden folds included (a whole-body loop; not what a person draws)");
    syn->add_option("--out", out_, "session JSON")->required();
  }

  int run(const RunContext&) override {
    const sb::TriMesh mesh = loadTemplate(template_, nullptr);
    params_.view = sb::parseViewSpec(view_);
    params_.edit = edit_ == "crossing" ? sb::SketchEdit::Crossing : edit_ == "stretch" ? sb::SketchEdit::Stretch : sb::SketchEdit::Bump;
    if (!near_.empty()) {
      double x = 0, y = 0;
      char comma = 0;
      std::istringstream in(near_);
      if (!(in >> x >> comma >> y) || comma != ',' || x < 0 || x > 1 || y < 0 || y > 1)
        throw sb::Error(sb::ErrorCode::InvalidArgument, "--near must be X,Y with both in [0, 1], not '" + near_ + "'");
      params_.hasNear = true;
      params_.near = Eigen::Vector2d(x, y);
    }
    sb::Session s = sb::syntheticSession(mesh, params_);
    s.templateMesh = template_;
    sb::saveSession(s, out_);
    emit({{"out", out_}, {"template", template_}, {"sketch_points", s.sketch.strokes[0].points.size()},
          {"contour_points", s.curves[0].guidedContour.size()}, {"anchors", s.curves[0].anchors.size()}},
         "");
    return 0;
  }

private:
  std::string template_, view_ = "0,0", out_, near_, edit_ = "bump";
  sb::SyntheticSessionParams params_;
};

} // namespace

std::unique_ptr<Command> makeSessionCommand(CLI::App& app) { return std::make_unique<SessionCommand>(app); }

} // namespace sb::cli
