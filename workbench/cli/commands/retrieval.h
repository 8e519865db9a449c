#pragma once
// The retrieval subcommands of sketchbench: index build / merge /
// info, retrieve, views. Kept apart from main.cpp; they assemble the same
// pipeline the GUI's retrieval panel uses (datasets/model_collection.h).
#include <memory>

namespace CLI {
class App;
}

namespace sb::cli {

class RetrievalCommands {
public:
  explicit RetrievalCommands(CLI::App& app); // registers the subcommands
  ~RetrievalCommands();
  bool parsed() const; // one of its subcommands was given
  // Runs the parsed subcommand: true (and `status` set) when one of ours was given.
  bool run(int& status, const std::string& commandLine);

private:
  struct Options;
  std::unique_ptr<Options> o_;
};

} // namespace sb::cli
