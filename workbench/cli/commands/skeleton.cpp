// sketchbench skeleton SKETCH: the 2D skeleton of a sketch's enclosed region, as JSON or a figure.
#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "workbench/project/project.h"
#include "algorithms/core/session.h"
#include "algorithms/core/timer.h"
#include "algorithms/skeleton/sketch_skeleton.h"
#include "evaluation/line_figures.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/image_io.h"

namespace sb::cli {
namespace {

class SkeletonCommand final : public Subcommand {
public:
  explicit SkeletonCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("skeleton", "2D skeleton of a sketch's enclosed region (thesis 3.3.5.1) as JSON or PNG")) {
    sub_->add_option("SKETCH", in_, "sketch JSON, session JSON or project file")->required();
    sub_->add_option("--out", out_, "skeleton.json (joints, radii, bones) or skeleton.png (drawn over the strokes)")->required();
  }

  int run(const RunContext&) override {
    const nlohmann::json j = nlohmann::json::parse(sb::readFile(in_), nullptr, false);
    if (j.is_discarded()) throw sb::Error(sb::ErrorCode::FileFormat, in_ + ": not valid JSON");
    const std::string format = j.value("format", std::string());
    const sb::Sketch sketch = format == "sketchbench-session"   ? sb::sessionFromJson(j).sketch
                              : format == "sketchbench-project" ? sb::loadProject(in_).sketch
                                                                : sb::sketchFromJson(j);
    sb::Timer t;
    const sb::SketchSkeleton s = sb::sketchSkeleton(sketch);
    const double ms = t.milliseconds();
    if (sb::fileExtension(out_) == "png") {
      sb::writeImage(out_, sb::sketchSkeletonFigure(sketch, s));
    } else {
      ojson joints = ojson::array(), bones = ojson::array();
      for (std::size_t i = 0; i < s.joints.size(); ++i)
        joints.push_back({{"position", {s.joints[i].x(), s.joints[i].y()}}, {"radius", s.jointRadius[i]}, {"degree", s.jointDegree[i]}});
      for (const auto& [a, b] : s.bones) bones.push_back({a, b});
      emit({{"sketch", in_}, {"joints", joints}, {"bones", bones}, {"ms", ms}}, out_);
    }
    emit({{"out", out_}, {"joints", s.joints.size()}, {"bones", s.bones.size()}, {"ms", ms}}, "");
    return 0;
  }

private:
  std::string in_, out_;
};

} // namespace

std::unique_ptr<Command> makeSkeletonCommand(CLI::App& app) { return std::make_unique<SkeletonCommand>(app); }

} // namespace sb::cli
