#pragma once
// The usual shape of a subcommand: one CLI11 subcommand holding its options.
#include <CLI/CLI.hpp>

#include "workbench/cli/commands/command.h"

namespace sb::cli {

class Subcommand : public Command {
public:
  bool parsed() const override { return sub_->parsed(); }

protected:
  explicit Subcommand(CLI::App* sub) : sub_(sub) {}
  CLI::App* sub_;
};

} // namespace sb::cli
