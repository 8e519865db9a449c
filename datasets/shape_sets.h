#pragma once
// 2D silhouette data sets for the retrieval benchmarks (EVALUATION.md
// "2D protocols"): MPEG-7 CE-Shape-1 (`mpeg7:DIR`, GIF, the class the name
// before the last '-'), Kimia-99 (`kimia99:DIR`, trainimage{class}_{i}.png) and
// Tari-1000 (`tari:DIR`, obj{class}_{i}.png); short names resolve under the
// research data root (dataset_paths.h).
#include <string>
#include <vector>

#include "algorithms/core/progress.h"

namespace sb {

struct ShapeSet {
  std::string name;                    // mpeg7, kimia99 or tari
  std::string folder;
  std::vector<std::string> files;      // sorted by class, then by name
  std::vector<int> classes;            // one per file
  std::vector<std::string> classNames; // by class id
};

// Throws sb::Error for an unknown kind, a missing folder or one without shapes.
// `maxClasses` > 0 keeps the first classes only (quick runs).
ShapeSet loadShapeSet(const std::string& spec, int maxClasses = 0);

// A tuning split of a shape set by classes (EVALUATION.md's rule: a
// parameter is chosen on one half and reported on the other): "tuning" keeps
// the 1st, 3rd, 5th, ... classes in the set's class order, "test" the 2nd,
// 4th, ...; "" or "all" keeps every class. Class ids are renumbered from 0.
// Throws sb::Error for another name.
ShapeSet shapeSetHalf(const ShapeSet& set, const std::string& half);

// The members (indices into `classes`, in order) of a half: by class (class id
// parity, ids in class order: shapeSetHalf's rule) or by model (the parity of
// a model's rank within its class: meshSetHalf's rule). Throws for a half
// other than tuning, test, all or "" and for a negative class id.
std::vector<int> halfMembers(const std::vector<int>& classes, const std::string& half, bool byModel);

// The class of a file name under a kind's naming rule ("" when it does not follow it).
std::string shapeClassOf(const std::string& kind, const std::string& fileName);

// A Princeton Shape Benchmark style collection (`psb:DIR`): Class/m<id>.obj
// folders and one .cla class file (PSB 1; numClasses numModels; per class
// "Name parent count" and one model id per line). Files listed in the .cla
// but absent are refused by name.
struct MeshSet {
  std::string name, folder;
  std::vector<std::string> files;
  std::vector<int> classes;
  std::vector<std::string> classNames;
};
// `cgal` is the embedded default: the CGAL demo meshes with the class labels of
// cgalMeshClasses() (humans, quadrupeds, hands, heads, mechanical, blobs, tori).
// `makehuman:DIR` is a MakeHuman template set: when DIR is a MakeHuman data
// folder (base/hm08/base.obj), the templates of makeHumanTemplateSet() are
// generated once into the cache (makeHumanSetCacheDir) and read from there;
// otherwise DIR holds Class/<name>.{obj,off,ply,stl,vtp} folders (exported
// characters), the folder name being the class.
MeshSet loadMeshSet(const std::string& spec, int maxClasses = 0, const ProgressFn& progress = {});
// A tuning split of a mesh collection by models (its classes are too few to
// halve): "tuning" keeps the 1st, 3rd, 5th, ... model of each class in the
// set's order, "test" the 2nd, 4th, ...; "" or "all" keeps every model.
// Classes keep their ids and names (a one-model class has no test member).
MeshSet meshSetHalf(const MeshSet& set, const std::string& half);
const std::vector<std::pair<std::string, std::vector<std::string>>>& cgalMeshClasses();

// The generated MakeHuman template set: female and male, minimum, average and
// maximum muscle and weight, in A and T pose (36 templates); the class is
// gender and pose ("female-A", ..., 4 classes of 9): what a sketch of a
// character's silhouette can tell apart.
std::vector<std::string> makeHumanTemplateSet();
std::string makeHumanSetClass(const std::string& variantName);
// Where the generated templates of the MakeHuman folder `dir` are kept
// ($SKETCHBENCH_CACHE_DIR/makehuman/<hash>, else <source>/datasets/cache/makehuman/<hash>).
std::string makeHumanSetCacheDir(const std::string& dir);
const std::vector<std::pair<std::string, std::vector<std::string>>>& cgalMeshClasses();
// Parses .cla text: (class name, model ids) in file order. Throws sb::Error naming the line.
std::vector<std::pair<std::string, std::vector<int>>> parseClaFile(const std::string& text);

} // namespace sb
