// sketchbench info MESH: validation and statistics of a mesh as JSON.
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"

namespace sb::cli {
namespace {

class InfoCommand final : public Subcommand {
public:
  explicit InfoCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("info", "validate a mesh and print its statistics as JSON")) {
    sub_->add_option("MESH", mesh_, "mesh file (obj, ply, stl, off, vtp) or cgal:NAME")->required();
    sub_->add_option("--out", out_, "write the JSON here instead of stdout");
  }

  int run(const RunContext&) override {
    emit(meshInfo(meshPath(mesh_)), out_);
    return 0;
  }

private:
  std::string mesh_, out_;
};

} // namespace

std::unique_ptr<Command> makeInfoCommand(CLI::App& app) { return std::make_unique<InfoCommand>(app); }

} // namespace sb::cli
