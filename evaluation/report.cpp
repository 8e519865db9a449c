#include "evaluation/report.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "evaluation/reference_results.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/offscreen_renderer.h"

namespace sb {

namespace fs = std::filesystem;

const std::vector<ReportSection>& reportSections() {
  static const std::vector<ReportSection> sections = {
      {"environment", "Environment", environmentSection},
      {"mesh_io", "Mesh I/O throughput", meshIoSection},
      {"deformation", "Template deformation: MVC vs LME vs ARAP", deformationSection},
      {"boxes", "Sketch-to-Box: box inference", boxesSection},
      {"sfs", "Shape from shading and detail (thesis ch. 4)", sfsSection},
      {"retrieval", "Shape retrieval: 2D descriptors", retrievalSection},
      {"sketch_retrieval", "Sketch retrieval: sketch-like queries of the template collections", sketchRetrievalSection},
      {"modelling", "Modelling from a sketch: the whole online phase on the sketch set", modellingSection},
      {"gallery", "Gallery: whole characters from the shipped scenarios", gallerySection},
      {"reliability", "Reliability: crash-safe saving", reliabilitySection},
  };
  return sections;
}

namespace {

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '&': out += "&amp;"; break;
    case '<': out += "&lt;"; break;
    case '>': out += "&gt;"; break;
    case '"': out += "&quot;"; break;
    default: out += c;
    }
  }
  return out;
}

std::string nowIso() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string markdownTable(const ResultsTable& t) {
  std::ostringstream md;
  md << "|";
  for (const auto& c : t.columns) md << " " << c.name << (c.unit.empty() ? "" : " (" + c.unit + ")") << " |";
  md << "\n|";
  for (std::size_t i = 0; i < t.columns.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& r : t.rows) {
    md << "|";
    for (const auto& c : r) md << " " << cellToString(c) << " |";
    md << "\n";
  }
  return md.str();
}

std::string htmlTable(const ResultsTable& t) {
  std::ostringstream h;
  h << "<table><thead><tr>";
  for (const auto& c : t.columns)
    h << "<th>" << htmlEscape(c.name) << (c.unit.empty() ? "" : "<br><small>" + htmlEscape(c.unit) + "</small>") << "</th>";
  h << "</tr></thead><tbody>";
  for (const auto& r : t.rows) {
    h << "<tr>";
    for (const auto& c : r)
      h << (std::holds_alternative<std::string>(c) ? "<td>" : "<td class=n>") << htmlEscape(cellToString(c)) << "</td>";
    h << "</tr>";
  }
  h << "</tbody></table>";
  return h.str();
}

const char* kCss =
    "body{font-family:system-ui,sans-serif;max-width:1100px;margin:2em auto;color:#222;padding:0 1em}"
    "h1{border-bottom:2px solid #0072b2}h2{margin-top:2em;color:#0072b2}"
    "table{border-collapse:collapse;margin:1em 0;font-size:13px}th,td{border:1px solid #ccc;padding:3px 8px}"
    "th{background:#eef4fa;text-align:left}td.n{text-align:right;font-variant-numeric:tabular-nums}"
    "img{max-width:100%;border:1px solid #ddd;margin:.5em 0}code{background:#f4f4f4;padding:1px 4px}"
    ".err{color:#b00;font-weight:bold}";

} // namespace

ReportOutcome writeReport(const ReportOptions& options, const ProgressFn& progress) {
  fs::create_directories(options.outDir);
  ReportContext ctx;
  ctx.outDir = options.outDir;
  ctx.quick = options.quick;
  ctx.command = options.command;
  ctx.dataset = options.dataset;
  ctx.descriptors = options.descriptors;
  ctx.split = options.split;
  ctx.galifSweep = options.galifSweep;
  ctx.cache = options.cache;
  ctx.progress = progress;

  ReportOutcome outcome;
  nlohmann::ordered_json results;
  results["meta"] = {{"generator", "sketchbench report"},
                     {"date", nowIso()},
                     {"quick", options.quick},
                     {"command", options.command},
                     {"commit", sourceCommit()},
                     {"machine", machineSummary()}};
  // The committed reference results (reports/reference), shown beside this run's.
  std::vector<std::string> referenceProblems;
  const std::vector<ReferenceRun> references = loadReferenceRuns(referenceDir(), &referenceProblems);
  results["sections"] = nlohmann::ordered_json::object();
  std::ostringstream md, html;
  md << "# SketchBench benchmark report\n\nGenerated " << nowIso() << " by `" << options.command << "`"
     << (options.quick ? " (quick mode: fewer meshes and repeats)" : "") << ".\n";
  html << "<!doctype html><html><head><meta charset=utf-8><title>SketchBench report</title><style>" << kCss
       << "</style></head><body><h1>SketchBench benchmark report</h1><p>Generated " << nowIso() << " by <code>"
       << htmlEscape(options.command) << "</code>" << (options.quick ? " (quick mode)" : "") << ".</p>";
  for (const std::string& p : referenceProblems) {
    md << "\n**Reference file skipped:** " << p << "\n";
    html << "<p class=err>Reference file skipped: " << htmlEscape(p) << "</p>";
  }

  const auto& sections = reportSections();
  std::vector<const ReportSection*> chosen;
  for (const auto& s : sections)
    if (options.only.empty() || std::find(options.only.begin(), options.only.end(), s.id) != options.only.end())
      chosen.push_back(&s);
  for (const auto& id : options.only)
    if (std::none_of(sections.begin(), sections.end(), [&](const ReportSection& s) { return s.id == id; }))
      throw Error(ErrorCode::InvalidArgument, "unknown report section '" + id + "'");

  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const ReportSection& sec = *chosen[i];
    reportProgress(progress, static_cast<double>(i) / chosen.size(), "section " + sec.id);
    md << "\n## " << sec.title << "\n\n";
    html << "<h2 id=\"" << sec.id << "\">" << htmlEscape(sec.title) << "</h2>";
    nlohmann::ordered_json jsec = {{"title", sec.title}};
    // A reference table that repeats this run's (published constants) is not
    // printed again; a table with a differing reference is titled "(this run)".
    const auto hasDifferingReference = [&](const ResultsTable& t) {
      return std::any_of(references.begin(), references.end(), [&](const ReferenceRun& r) {
        const auto* tables = r.section(sec.id);
        if (!tables) return false;
        for (const ResultsTable& rt : referenceTablesToShow({t}, *tables))
          if (rt.name == t.name) return true;
        return false;
      });
    };
    std::vector<ResultsTable> shownTables; // this run's, for the comparison below
    jsec["tables"] = nlohmann::ordered_json::object();
    jsec["charts"] = nlohmann::ordered_json::array();
    try {
      SectionResult r = sec.run(ctx);
      if (!r.summary.empty()) {
        md << r.summary << "\n\n";
        html << "<p>" << htmlEscape(r.summary) << "</p>";
      }
      for (const auto& t : r.tables) {
        const std::string csv = sec.id + "_" + t.name + ".csv";
        atomicWriteFile((fs::path(options.outDir) / csv).string(), t.toCsv());
        outcome.files.push_back(csv);
        jsec["tables"][t.name] = nlohmann::ordered_json::parse(t.toJsonText());
        const std::string thisRun = hasDifferingReference(t) ? " (this run)" : "";
        shownTables.push_back(t);
        md << "### " << t.title << thisRun << "\n\n" << markdownTable(t) << "\nSource: `" << t.source << "` ([CSV](" << csv << "))\n\n";
        html << "<h3>" << htmlEscape(t.title + thisRun) << "</h3>" << htmlTable(t) << "<p><small>Source: <code>" << htmlEscape(t.source)
             << "</code> · <a href=\"" << csv << "\">CSV</a></small></p>";
      }
      for (const auto& c : r.charts) {
        renderChartPng(c.spec, (fs::path(options.outDir) / c.file).string());
        outcome.files.push_back(c.file);
        jsec["charts"].push_back(c.file);
        md << "![" << c.spec.title << "](" << c.file << ")\n\n";
        html << "<img src=\"" << c.file << "\" alt=\"" << htmlEscape(c.spec.title) << "\">";
      }
      for (const auto& im : r.images) {
        writeImage((fs::path(options.outDir) / im.file).string(), im.image);
        outcome.files.push_back(im.file);
        jsec["charts"].push_back(im.file);
        md << "![" << im.caption << "](" << im.file << ")\n\n" << im.caption << "\n\n";
        html << "<figure><img src=\"" << im.file << "\" alt=\"" << htmlEscape(im.caption) << "\"><figcaption>" << htmlEscape(im.caption)
             << "</figcaption></figure>";
      }
    } catch (const Error& e) {
      if (e.code() == ErrorCode::Cancelled) throw;
      outcome.failedSections.push_back(sec.id + ": " + e.what());
      jsec["error"] = e.what();
      md << "**Section failed:** " << e.what() << "\n\n";
      html << "<p class=err>Section failed: " << htmlEscape(e.what()) << "</p>";
    }
    // The committed reference runs of this section, labelled, after this run's.
    nlohmann::ordered_json jref = nlohmann::ordered_json::array();
    for (const ReferenceRun& ref : references) {
      const std::vector<ResultsTable>* all = ref.section(sec.id);
      if (!all) continue;
      const std::vector<ResultsTable> differing = referenceTablesToShow(shownTables, *all);
      const std::vector<ResultsTable>* tables = &differing;
      if (tables->empty()) continue;
      md << "### Reference results, not this run\n\nFrom the " << referenceLabel(ref) << ".\n\n";
      html << "<h3>Reference results, not this run</h3><p><small>From the " << htmlEscape(referenceLabel(ref)) << ".</small></p>";
      nlohmann::ordered_json jr = {{"file", ref.file}, {"date", ref.date}, {"commit", ref.commit}, {"machine", ref.machine},
                                   {"command", ref.command}, {"quick", ref.quick}};
      jr["tables"] = nlohmann::ordered_json::object();
      for (const ResultsTable& t : *tables) {
        md << "#### " << t.title << " (reference)\n\n" << markdownTable(t) << "\n";
        html << "<h4>" << htmlEscape(t.title) << " (reference)</h4>" << htmlTable(t);
        jr["tables"][t.name] = nlohmann::ordered_json::parse(t.toJsonText());
      }
      jref.push_back(jr);
    }
    if (!jref.empty()) jsec["reference"] = jref;
    results["sections"][sec.id] = jsec;
  }
  html << "</body></html>\n";
  atomicWriteFile((fs::path(options.outDir) / "results.json").string(), results.dump(1) + "\n");
  atomicWriteFile((fs::path(options.outDir) / "report.md").string(), md.str());
  atomicWriteFile((fs::path(options.outDir) / "index.html").string(), html.str());
  outcome.files.insert(outcome.files.end(), {"results.json", "report.md", "index.html"});
  reportProgress(progress, 1.0, "report written");
  return outcome;
}

} // namespace sb
