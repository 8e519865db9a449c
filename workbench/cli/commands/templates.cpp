// sketchbench templates: MakeHuman template variants (thesis 3.3.2.1) as OBJ files.
#include <filesystem>

#include "algorithms/core/timer.h"
#include "datasets/dataset_paths.h"
#include "datasets/makehuman.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/mesh_io.h"

namespace fs = std::filesystem;

namespace sb::cli {
namespace {

class TemplatesCommand final : public Subcommand {
public:
  explicit TemplatesCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("templates", "generate MakeHuman template variants (thesis 3.3.2.1) as OBJ files")) {
    sub_->add_option("--dataset", dataset_, "makehuman or makehuman:DIR (a MakeHuman hm08 folder)");
    sub_->add_option("--out", out_, "folder for the OBJ files and templates.json")->required();
    sub_->add_flag("--quick", quick_, "two variants only");
  }

  int run(const RunContext&) override {
    const sb::DatasetLocation loc = sb::resolveDataset(dataset_);
    const sb::MakeHumanData data = sb::loadMakeHuman(loc.path);
    fs::create_directories(out_);
    ojson list = ojson::array();
    std::vector<sb::HumanVariant> variants;
    for (double g : {0.0, 1.0})
      for (double m : {0.5, 1.0})
        for (double w : {0.0, 0.5, 1.0})
          for (sb::HumanPose p : {sb::HumanPose::A, sb::HumanPose::T}) variants.push_back({g, m, w, p});
    if (quick_) variants = {{0.0, 0.5, 0.5, sb::HumanPose::A}, {1.0, 1.0, 0.5, sb::HumanPose::T}};
    const sb::ProgressFn progress = stderrProgress();
    for (std::size_t i = 0; i < variants.size(); ++i) {
      sb::Timer t;
      const sb::HumanTemplate h = sb::makeHumanTemplate(data, variants[i]);
      const std::string file = (fs::path(out_) / (variants[i].name() + ".obj")).string();
      sb::writeMesh(h.mesh, file);
      list.push_back({{"name", variants[i].name()}, {"file", file}, {"vertices", h.mesh.vertexCount()},
                      {"triangles", h.mesh.faceCount()}, {"bones", h.bones.size()}, {"ms", t.milliseconds()}});
      progress(static_cast<double>(i + 1) / variants.size(), variants[i].name());
    }
    emit({{"dataset", loc.path}, {"templates", list}}, (fs::path(out_) / "templates.json").string());
    emit({{"out", out_}, {"templates", list.size()}}, "");
    return 0;
  }

private:
  std::string dataset_ = "makehuman", out_;
  bool quick_ = false;
};

} // namespace

std::unique_ptr<Command> makeTemplatesCommand(CLI::App& app) { return std::make_unique<TemplatesCommand>(app); }

} // namespace sb::cli
