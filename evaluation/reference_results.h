#pragma once
// Committed reference results: reports/reference/ keeps the
// results.json of the last full runs of the benchmarks, each with the date,
// commit, machine and command that made it (results.json's "meta"). The
// report shows a section's reference tables beside this run's, labelled as
// such, so a fresh clone's quick report still shows what the full runs
// measured, and a person can tell the two apart.
#include <filesystem>
#include <string>
#include <vector>

#include "evaluation/results_table.h"

namespace sb {

struct ReferenceRun {
  std::string file;                 // its name inside the reference folder
  std::string date, commit, machine, command;
  bool quick = false;
  // Per section id: its tables, in the file's order.
  std::vector<std::pair<std::string, std::vector<ResultsTable>>> sections;
  const std::vector<ResultsTable>* section(const std::string& id) const;
};

// Every *.json of `dir` (sorted by name) as reference runs. A file that is
// not a results.json is reported in `problems` ("FILE: why") and skipped; an
// absent folder gives none.
std::vector<ReferenceRun> loadReferenceRuns(const std::filesystem::path& dir, std::vector<std::string>* problems = nullptr);

// The folder the report reads: $SKETCHBENCH_REFERENCE_DIR, else the source
// tree's reports/reference.
std::filesystem::path referenceDir();

// The tables of a reference section worth showing beside this run's: those
// that are not the same table as this run's of their name (a table of
// published constants is the same in both and not printed twice).
std::vector<ResultsTable> referenceTablesToShow(const std::vector<ResultsTable>& thisRun, const std::vector<ResultsTable>& reference);

// One line naming a reference run for people: "committed reference run
// (reports/reference/FILE): DATE, commit C, MACHINE; `COMMAND`".
std::string referenceLabel(const ReferenceRun& run);

} // namespace sb
