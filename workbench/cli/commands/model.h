#pragma once
// `sketchbench model`: the thesis's whole online phase from one
// full-body sketch (algorithms/deformation/model_from_sketch.h), with the
// template given or retrieved from an index. Kept apart from main.cpp like
// the retrieval subcommands.
#include <memory>

namespace CLI {
class App;
}

namespace sb::cli {

class ModelCommands {
public:
  explicit ModelCommands(CLI::App& app); // registers the subcommand
  ~ModelCommands();
  bool parsed() const; // one of its subcommands was given
  // Runs the parsed subcommand: true (and `status` set) when ours was given.
  bool run(int& status);

private:
  void registerSketchSet(CLI::App& app);
  struct Options;
  std::unique_ptr<Options> o_;
};

} // namespace sb::cli
