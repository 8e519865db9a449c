#pragma once
// Shipped scenarios (evaluation/scenario.h): scripts of a user's actions that
// build a whole character, kept as files under datasets/scenarios/ and made
// once by the seeded generators here (`sketchbench scenario make NAME`).
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace sb {

// The folder of the shipped scenario files.
std::string shippedScenarioDir();

// The names the generators make ("boxy-figure").
std::vector<std::string> scenarioGenerators();

// The scenario NAME as the generator makes it (its JSON); throws sb::Error for an unknown name.
nlohmann::json makeScenario(const std::string& name);

} // namespace sb
