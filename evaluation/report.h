#pragma once
// The benchmark report (sketchbench report): sections registered by the
// capabilities, each returning tables and charts; written as index.html
// (self-contained apart from its PNGs), report.md, results.json and CSVs.
// results.json: {"meta": {...}, "sections": {id: {"title", "tables":
// {name: {"columns": {col: unit}, "rows": [...], "source"}}, "charts": [png]}}}.
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "algorithms/core/progress.h"
#include "evaluation/charts.h"
#include "evaluation/results_table.h"

namespace sb {

// The source tree's commit (git rev-parse --short HEAD; "unknown" outside a
// checkout) and the machine in one line (CPU, cores, memory): the provenance
// every results.json records in its "meta".
std::string sourceCommit();
std::string machineSummary();

struct ReportContext {
  std::string outDir;
  bool quick = false;      // fewer meshes and repeats: CI-sized
  std::string command;     // the command line, recorded as provenance
  std::string dataset;     // optional data set spec (NAME:DIR or short name) for sections that take one
  std::vector<std::string> descriptors; // retrieval: descriptor names (default: every one built)
  bool cache = true;       // retrieval: reuse cached distance matrices (distance_cache.h)
  std::string split;       // retrieval on a silhouette set: "tuning" or "test" half of the classes (shapeSetHalf), "" all
  bool galifSweep = false; // retrieval with galif on a mesh collection: the galif_sweep table (vocabulary, bandwidths)
  ProgressFn progress;
};

struct SectionChart {
  ChartSpec spec;
  std::string file; // PNG name inside the report folder
};

// A picture a section computed (e.g. a grid of relief previews), written as PNG beside the charts.
struct SectionImage {
  cv::Mat image; // CV_8U, 1 or 3 channels (BGR)
  std::string file, caption;
};

struct SectionResult {
  std::string summary; // a paragraph (markdown) under the section title
  std::vector<ResultsTable> tables;
  std::vector<SectionChart> charts;
  std::vector<SectionImage> images;
};

struct ReportSection {
  std::string id;    // e.g. "mesh_io"
  std::string title; // e.g. "Mesh I/O throughput"
  std::function<SectionResult(const ReportContext&)> run;
};

// The sections in report order. The foundation registers "environment" and
// "mesh_io"; each capability adds its own in registerReportSections().
const std::vector<ReportSection>& reportSections();

struct ReportOptions {
  std::string outDir = "reports/latest";
  bool quick = false;
  std::vector<std::string> only; // section ids; empty = all
  std::string command;
  std::string dataset; // passed to the sections (e.g. mesh_io reads its meshes from it)
  std::vector<std::string> descriptors; // passed to the retrieval section
  bool cache = true;                    // retrieval: reuse cached distance matrices
  std::string split;                    // retrieval: a half of a silhouette set's classes (ReportContext::split)
  bool galifSweep = false;              // retrieval: ReportContext::galifSweep
};

struct ReportOutcome {
  std::vector<std::string> files;        // written, relative to outDir
  std::vector<std::string> failedSections; // id: error (the rest of the report is still written)
};

// Runs the sections and writes the report; charts need an X display.
ReportOutcome writeReport(const ReportOptions& options, const ProgressFn& progress = {});

// Section runners, also used by `sketchbench bench ...` and the GUI panels.
SectionResult environmentSection(const ReportContext& ctx);
SectionResult meshIoSection(const ReportContext& ctx);
SectionResult deformationSection(const ReportContext& ctx);
SectionResult boxesSection(const ReportContext& ctx);
// Every shipped scenario's character, replayed, with front and side renders.
SectionResult gallerySection(const ReportContext& ctx);
SectionResult sfsSection(const ReportContext& ctx);
SectionResult reliabilitySection(const ReportContext& ctx);
SectionResult retrievalSection(const ReportContext& ctx);
// The descriptors retrievalSection runs when none are named, for silhouette
// data sets or (meshes) mesh collections; "NAME+diffusion" rows re-rank NAME.
std::vector<std::string> retrievalDescriptors(bool meshes);
// Sketch-like queries against the template collections: the
// sketch_queries table of the CGAL set, and of the PSB subset and the
// MakeHuman set where the research data are there (full runs only).
SectionResult sketchRetrievalSection(const ReportContext& ctx);
// Modelling from one full-body sketch on the shipped sketch set.
SectionResult modellingSection(const ReportContext& ctx);

} // namespace sb
