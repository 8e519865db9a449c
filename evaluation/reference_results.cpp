#include "evaluation/reference_results.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"

#ifndef SB_SOURCE_DIR
#error "SB_SOURCE_DIR must be defined by the build"
#endif

namespace sb {

namespace fs = std::filesystem;

const std::vector<ResultsTable>* ReferenceRun::section(const std::string& id) const {
  for (const auto& [name, tables] : sections)
    if (name == id) return &tables;
  return nullptr;
}

fs::path referenceDir() {
  if (const char* env = std::getenv("SKETCHBENCH_REFERENCE_DIR"); env && *env) return fs::path(env);
  return fs::path(SB_SOURCE_DIR) / "reports" / "reference";
}

std::vector<ReferenceRun> loadReferenceRuns(const fs::path& dir, std::vector<std::string>* problems) {
  std::vector<ReferenceRun> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    try {
      std::ifstream in(f);
      std::stringstream text;
      text << in.rdbuf();
      nlohmann::ordered_json j;
      try {
        j = nlohmann::ordered_json::parse(text.str());
      } catch (const nlohmann::json::exception& e) {
        throw Error(ErrorCode::FileFormat, std::string("not JSON (") + e.what() + ")");
      }
      if (!j.is_object() || !j.contains("meta") || !j["meta"].is_object() || !j.contains("sections") || !j["sections"].is_object())
        throw Error(ErrorCode::FileFormat, "not a results.json (it needs \"meta\" and \"sections\")");
      const auto& meta = j["meta"];
      ReferenceRun run;
      run.file = f.filename().string();
      const auto text_of = [&](const char* key) {
        return meta.contains(key) && meta[key].is_string() ? meta[key].get<std::string>() : std::string("unknown");
      };
      run.date = text_of("date");
      run.commit = text_of("commit");
      run.machine = text_of("machine");
      run.command = text_of("command");
      run.quick = meta.value("quick", false);
      for (const auto& [id, sec] : j["sections"].items()) {
        if (!sec.is_object() || !sec.contains("tables") || !sec["tables"].is_object()) continue; // a failed section has no tables
        std::vector<ResultsTable> tables;
        for (const auto& [name, table] : sec["tables"].items()) tables.push_back(ResultsTable::fromJsonText(name, table.dump()));
        run.sections.emplace_back(id, std::move(tables));
      }
      out.push_back(std::move(run));
    } catch (const Error& e) {
      if (problems) problems->push_back(f.filename().string() + ": " + e.what());
    }
  }
  return out;
}

std::vector<ResultsTable> referenceTablesToShow(const std::vector<ResultsTable>& thisRun, const std::vector<ResultsTable>& reference) {
  std::vector<ResultsTable> out;
  for (const ResultsTable& rt : reference)
    if (std::none_of(thisRun.begin(), thisRun.end(),
                     [&](const ResultsTable& t) { return t.name == rt.name && t.toJsonText() == rt.toJsonText(); }))
      out.push_back(rt);
  return out;
}

std::string referenceLabel(const ReferenceRun& run) {
  return "committed reference run (reports/reference/" + run.file + "): " + run.date + ", commit " + run.commit + ", " +
         run.machine + (run.quick ? ", quick mode" : "") + "; `" + run.command + "`";
}

} // namespace sb
