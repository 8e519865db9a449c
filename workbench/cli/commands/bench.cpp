// sketchbench bench SECTION: one benchmark section of the report, its tables
// as JSON on stdout, or with --out a report folder of it (charts need X).
// Sections: io, deformation, modelling, boxes, sfs, retrieval.
#include <cstdio>
#include <filesystem>
#include <deque>
#include <functional>

#include "algorithms/core/error.h"
#include "evaluation/report.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/offscreen_renderer.h"

namespace fs = std::filesystem;

namespace sb::cli {
namespace {

using SectionFn = std::function<sb::SectionResult(const sb::ReportContext&)>;

struct BenchSection {
  std::string id;
  SectionFn run;
  CLI::App* sub = nullptr;
  std::string out, dataset;
  bool quick = false;
};

class BenchCommand final : public Subcommand {
public:
  explicit BenchCommand(CLI::App& app) : Subcommand(app.add_subcommand("bench", "run one benchmark and print its tables as JSON")) {
    sub_->require_subcommand(1);
    BenchSection& io = add("io", "mesh_io", sb::meshIoSection, "mesh read/write throughput on the CGAL demo meshes", "two meshes only",
                           "write the JSON here instead of stdout");
    io.sub->add_option("--dataset", io.dataset, "meshes from a data set: NAME:DIR or a short name (psb, ...); default cgal");
    BenchSection& model = add("modelling", "modelling", sb::modellingSection,
                              "the whole online phase from full-body sketches on the sketch set, MVC / LME / ARAP", "two CGAL sketches",
                              "write a report folder (tables, CSV, charts, gallery) instead of JSON on stdout");
    model.sub->add_option("--set", model.dataset, "a sketch-set folder (sketchbench sketchset; default: datasets/sketch_set)");
    BenchSection& def = add("deformation", "deformation", sb::deformationSection,
                            "MVC vs LME vs ARAP timings and quality (needs X for --out charts)", "one template size, 3 repeats",
                            "write a report folder (tables, CSV, charts) instead of JSON on stdout");
    def.sub->add_option("--dataset", def.dataset, "base template mesh (default: the CGAL man)");
    add("boxes", "boxes", sb::boxesSection, "box inference accuracy and speed against corner noise", "fewer boxes",
        "write a report folder (tables, CSV, charts) instead of JSON on stdout");
    add("gallery", "gallery", sb::gallerySection, "every shipped scenario's character replayed, front and side renders (needs X for them)",
        "smaller renders", "write a report folder (table, CSV, renders) instead of JSON on stdout");
    add("sfs", "sfs", sb::sfsSection, "shape from shading errors, parameter sweeps and hybrid-modeller speed (thesis ch. 4)",
        "64 px surfaces, 3 repeats", "write a report folder (tables, CSV, charts, previews) instead of JSON on stdout");
    BenchSection& ret = add("retrieval", "retrieval", sb::retrievalSection,
                            "shape descriptors on a data set: PSB measures, bull's-eye / Kimia ranks, PR curve, GALIF speed",
                            "the first 10 classes only", "write a report folder (tables, CSV, PR chart) instead of JSON on stdout");
    ret.sub->add_option("--dataset", ret.dataset,
                        "mpeg7:DIR, kimia99:DIR, tari:DIR (silhouettes), psb:DIR, cgal (meshes) or a short name (default mpeg7)");
    ret.sub->add_option("--descriptor", descriptors_,
                        "comma-separated: fd, zernike, art, sc, idsc, css, sift-bof (silhouettes; sc variants: sc+mirror, sc+ordered, "
                        "sc+ordered+mirror, sc+absolute; idsc+mirror; parameters for sweeps as KEY=VALUE, e.g. idsc+mirror+skip=0.3+rbins=8: points, rbins, "
                        "abins, rinner, router, skip, shifts; css+minheight=0.02+maxshift=0.1+global=0.2+align=0.8+samples=200); d2, shd (shd+sigma=3), lfd (lfd+fields=10), spectrum, esf, vfh, galif (meshes); NAME+diffusion "
                        "re-ranks NAME's distances (LCDP). Default: every one for the data set (sc or idsc on MPEG-7: about a million "
                        "matchings, 4-8 min on 2 cores, then cached)")
        ->delimiter(',');
    ret.sub->add_option("--split", split_,
                        "a half of the data set, to choose parameters on one and report them on the other: tuning (a silhouette "
                        "set's 1st, 3rd, 5th, ... classes in its class order; a mesh collection's 1st, 3rd, ... model of each class) "
                        "or test (the 2nd, 4th, ...); default all")
        ->check(CLI::IsMember({"all", "tuning", "test"}));
    ret.sub->add_flag("--galif-sweep", galifSweep_,
                      "with galif on a mesh collection: the galif_sweep table (vocabulary 500/1000/2500, the Gabor bandwidths at half "
                      "and twice the default), chosen on the tuning half's sketch-like queries and reported on the test half's");
    ret.sub->add_flag("--no-cache", noCache_, "recompute distance matrices instead of reusing cached ones (datasets/cache/retrieval)");
  }

  int run(const RunContext& ctx) override {
    for (BenchSection& s : sections_)
      if (s.sub->parsed()) return runSection(s, ctx);
    throw sb::Error(sb::ErrorCode::InvalidArgument, "bench: name a section (see sketchbench bench --help)");
  }

private:
  BenchSection& add(const std::string& name, const std::string& id, SectionFn fn, const std::string& help,
                    const std::string& quickHelp, const std::string& outHelp) {
    sections_.push_back({id, std::move(fn), sub_->add_subcommand(name, help), {}, {}, false});
    BenchSection& s = sections_.back();
    s.sub->add_flag("--quick", s.quick, quickHelp);
    s.sub->add_option("--out", s.out, outHelp);
    return s;
  }

  int runSection(const BenchSection& s, const RunContext& ctx) const {
    const bool retrieval = s.id == "retrieval";
    // The mesh I/O section's --out is a JSON file; the others' a report folder.
    if (!s.out.empty() && s.id != "mesh_io") {
      sb::requireDisplay("sketchbench bench " + s.id + " --out (its charts)");
      sb::ReportOptions o;
      o.outDir = s.out;
      o.quick = s.quick;
      o.only = {s.id};
      o.dataset = s.dataset;
      if (retrieval) o.descriptors = descriptors_, o.split = split_, o.galifSweep = galifSweep_;
      o.cache = !noCache_;
      o.command = ctx.commandLine;
      const sb::ReportOutcome r = sb::writeReport(o, stderrProgress());
      for (const auto& f : r.failedSections) std::fprintf(stderr, "sketchbench: error: section %s\n", f.c_str());
      emit({{"out", fs::absolute(s.out).string()}, {"files", r.files}}, "");
      return r.failedSections.empty() ? 0 : 1;
    }
    sb::ReportContext rc;
    rc.quick = s.quick;
    rc.dataset = s.dataset;
    if (retrieval) rc.descriptors = descriptors_, rc.split = split_, rc.galifSweep = galifSweep_;
    rc.cache = !noCache_;
    rc.command = ctx.commandLine;
    rc.progress = stderrProgress();
    emit({{"section", s.id}, {"tables", sectionTablesJson(s.run(rc))}}, s.id == "mesh_io" ? s.out : std::string());
    return 0;
  }

  std::deque<BenchSection> sections_; // stable addresses: CLI11 keeps pointers to the members
  std::vector<std::string> descriptors_;
  std::string split_;
  bool noCache_ = false;
  bool galifSweep_ = false;
};

} // namespace

std::unique_ptr<Command> makeBenchCommand(CLI::App& app) { return std::make_unique<BenchCommand>(app); }

} // namespace sb::cli
