// sketchbench scenario: list, run and make the shipped scenarios
// (evaluation/scenario.h): a whole character from a script of a user's
// strokes and commands, written as OBJ and glTF with front and side renders,
// the stage times and the number of user actions it took.
#include <filesystem>

#include <nlohmann/json.hpp>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "datasets/scenarios.h"
#include "evaluation/scenario.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/offscreen_renderer.h"
#include "workbench/filters/vtk_conversions.h"

namespace fs = std::filesystem;

namespace sb::cli {
namespace {

class ScenarioCommand final : public Subcommand {
public:
  explicit ScenarioCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("scenario", "replay a shipped scenario: a whole character from a script of strokes and commands")) {
    list_ = sub_->add_subcommand("list", "the shipped scenarios (datasets/scenarios/)");
    run_ = sub_->add_subcommand("run", "replay a scenario: the character (OBJ, glTF), front and side renders, stage times, user actions");
    run_->add_option("name", name_, "a shipped scenario's name, or a scenario file")->required();
    run_->add_option("--out", out_, "the folder for character.obj, character.gltf, front.png, side.png and scenario.json")->required();
    run_->add_option("--steps", steps_, "replay only the first N steps (0: all)")->check(CLI::NonNegativeNumber);
    run_->add_flag("--no-renders", noRenders_, "skip the front and side renders (they need an X display)");
    make_ = sub_->add_subcommand("make", "write a scenario as its seeded generator makes it (how the shipped files were made)");
    make_->add_option("name", makeName_, "the generator's name")->required()->check(CLI::IsMember(scenarioGenerators()));
    make_->add_option("--out", makeOut_, "the scenario file (atomic)")->required();
    sub_->require_subcommand(1);
  }

  int run(const RunContext&) override {
    if (*list_) {
      ojson rows = ojson::array();
      for (const auto& f : shippedScenarioFiles()) {
        const Scenario s = loadScenario(f);
        rows.push_back({{"name", s.name}, {"title", s.title}, {"system", s.system}, {"thesis_figures", s.thesisFigures},
                        {"steps", s.steps.size()}, {"file", f}});
      }
      emit({{"scenarios", rows}}, "");
      return 0;
    }
    if (*make_) {
      atomicWriteFile(makeOut_, makeScenario(makeName_).dump() + "\n");
      emit({{"out", makeOut_}, {"scenario", makeName_}}, "");
      return 0;
    }
    const Scenario s = findScenario(name_);
    if (!noRenders_) requireDisplay("sketchbench scenario run (its front and side renders; --no-renders skips them)");
    const ScenarioRun r = runScenario(s, interruptOnly(), steps_);
    fs::create_directories(out_);
    const fs::path dir(out_);
    writeMesh(r.character, (dir / "character.obj").string());
    writeMesh(r.character, (dir / "character.gltf").string());
    ojson renders = ojson::array();
    if (!noRenders_) {
      OffscreenRenderer renderer;
      for (const auto& [name, spec] : {std::pair<std::string, ViewSpec>{"front", {0, 0}}, {"side", {90, 0}}}) {
        const std::string file = (dir / (name + ".png")).string();
        writeImage(file, renderer.render(toPolyData(r.character), scenarioViewCamera(r, spec.azimuthDeg, 720)));
        renders.push_back(file);
      }
    }
    ojson steps = ojson::array();
    for (const auto& st : r.steps)
      steps.push_back({{"action", st.action}, {"summary", st.summary}, {"user_actions", st.userActions}, {"ms", st.ms}});
    const ojson j = {{"scenario", s.name},
                     {"title", s.title},
                     {"thesis_figures", s.thesisFigures},
                     {"steps", steps},
                     {"steps_run", r.steps.size()},
                     {"user_actions", r.userActions},
                     {"total_ms", r.totalMs},
                     {"parts", s.system == "hybrid" ? r.primitives.size() : r.modelled ? std::size_t{1} : r.parts.size()}, // a template's model is one part
                     {"muscles", std::count_if(r.parts.begin(), r.parts.end(), [](const BoxPart& p) { return !p.muscle.empty(); })},
                     {"closed_parts", r.closedParts},
                     {"roots", r.roots},
                     {"triangles", r.character.faceCount()},
                     {"system", s.system},
                     {"sketch_overlap", r.modelled ? ojson(r.iou) : ojson(nullptr)},
                     {"fit_mean_px", r.modelled ? ojson(r.fitMeanPx) : ojson(nullptr)},
                     {"flipped_faces", r.modelled || s.system == "hybrid" ? ojson(r.flippedFaces) : ojson(nullptr)},
                     {"unioned", s.system != "template" ? ojson(r.unioned) : ojson(nullptr)},
                     {"union_components", s.system == "boxes" ? ojson(r.unionComponents) : ojson(nullptr)},
                     {"union_failure", r.unionFailure.empty() ? ojson(nullptr) : ojson(r.unionFailure)},
                     {"detailed_vertices", s.system == "hybrid" ? ojson(r.detailed) : ojson(nullptr)},
                     {"relief_normal_deg", r.reliefNormalErrorDeg >= 0 ? ojson(r.reliefNormalErrorDeg) : ojson(nullptr)},
                     {"files", {(dir / "character.obj").string(), (dir / "character.gltf").string()}},
                     {"renders", renders}};
    atomicWriteFile((dir / "scenario.json").string(), j.dump(2) + "\n");
    emit(j, "");
    return 0;
  }

private:
  CLI::App *list_ = nullptr, *run_ = nullptr, *make_ = nullptr;
  std::string name_, out_, makeName_, makeOut_;
  int steps_ = 0;
  bool noRenders_ = false;
};

} // namespace

std::unique_ptr<Command> makeScenarioCommand(CLI::App& app) { return std::make_unique<ScenarioCommand>(app); }

} // namespace sb::cli
