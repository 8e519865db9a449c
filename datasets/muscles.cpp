#include "datasets/muscles.h"

#include "datasets/dataset_paths.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <vtkNew.h>
#include <vtkOBBTree.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "algorithms/deformation/cage_deformation.h"
#include "algorithms/core/error.h"
#include "datasets/makehuman.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb {

namespace {
enum class Shape { Fusiform, Fan, Sheet };

struct MuscleParams {
  Shape shape;
  double length, width, thickness; // cm-like units
  double taper;                    // profile exponent (higher: slimmer ends)
  double bend;                     // sideways bow, as a share of the length
};

// A closed tube along x: rings of an elliptical section, both ends closed by a pole vertex.
TriMesh belly(const MuscleParams& p) {
  const int rings = 24, seg = 16;
  TriMesh m;
  m.V.resize(2 + (rings - 1) * seg, 3);
  m.V.row(0) << 0, 0, 0;
  for (int i = 1; i < rings; ++i) {
    const double t = static_cast<double>(i) / rings;
    double prof = std::pow(std::sin(M_PI * t), p.taper);
    double halfW = 0.5 * p.width * prof, halfT = 0.5 * p.thickness * prof;
    if (p.shape == Shape::Fan) halfW *= 0.25 + 0.75 * t; // widening towards the insertion
    if (p.shape == Shape::Sheet) halfW = 0.5 * p.width * std::pow(std::sin(M_PI * t), 0.25);
    const double cy = p.bend * p.length * std::sin(M_PI * t);
    for (int j = 0; j < seg; ++j) {
      const double a = 2 * M_PI * j / seg;
      m.V.row(1 + (i - 1) * seg + j) << p.length * t, cy + halfW * std::cos(a), halfT * std::sin(a);
    }
  }
  m.V.row(m.V.rows() - 1) << p.length, 0, 0;
  std::vector<Eigen::Vector3i> f;
  const int last = static_cast<int>(m.V.rows()) - 1;
  for (int j = 0; j < seg; ++j) f.emplace_back(0, 1 + (j + 1) % seg, 1 + j);
  for (int i = 0; i + 2 < rings; ++i)
    for (int j = 0; j < seg; ++j) {
      const int a = 1 + i * seg + j, b = 1 + i * seg + (j + 1) % seg, c = a + seg, d = b + seg;
      f.emplace_back(a, b, d);
      f.emplace_back(a, d, c);
    }
  for (int j = 0; j < seg; ++j) f.emplace_back(last, 1 + (rings - 2) * seg + j, 1 + (rings - 2) * seg + (j + 1) % seg);
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t k = 0; k < f.size(); ++k) m.F.row(static_cast<Eigen::Index>(k)) = f[k].transpose();
  return m;
}

MuscleParams baseParams(const std::string& g) {
  if (g == "deltoid") return {Shape::Fan, 14, 12, 3.5, 0.7, 0.10};
  if (g == "biceps") return {Shape::Fusiform, 22, 6, 5, 1.2, 0.04};
  if (g == "triceps") return {Shape::Fusiform, 24, 8, 5, 1.0, 0.05};
  if (g == "forearm") return {Shape::Fusiform, 20, 5, 4, 1.6, 0.03}; // incl. supinator longus
  if (g == "pectorals") return {Shape::Fan, 18, 16, 2.5, 0.5, 0.02};
  if (g == "abdominals") return {Shape::Sheet, 30, 14, 2, 0.3, 0.0};
  if (g == "external-obliques") return {Shape::Sheet, 20, 12, 1.8, 0.4, 0.08};
  if (g == "latissimus-dorsi") return {Shape::Fan, 30, 22, 1.5, 0.4, 0.06};
  if (g == "trapezius") return {Shape::Fan, 26, 20, 1.5, 0.5, 0.04};
  if (g == "gluteus") return {Shape::Fusiform, 18, 15, 7, 0.6, 0.05};
  if (g == "quadriceps") return {Shape::Fusiform, 40, 12, 9, 0.9, 0.03}; // incl. sartorius
  if (g == "hamstrings") return {Shape::Fusiform, 38, 10, 7, 1.1, 0.03};
  if (g == "calves") return {Shape::Fusiform, 26, 9, 7, 1.4, 0.05};
  throw Error(ErrorCode::InvalidArgument, "unknown muscle group '" + g + "'");
}
} // namespace

const std::vector<std::string>& muscleGroups() {
  static const std::vector<std::string> g = {"deltoid",  "biceps",  "triceps",    "forearm",   "pectorals",
                                             "abdominals", "external-obliques", "latissimus-dorsi", "trapezius",
                                             "gluteus",  "quadriceps", "hamstrings", "calves"};
  return g;
}

OrientedBox orientedBox(const TriMesh& mesh) {
  if (mesh.vertexCount() < 4) throw Error(ErrorCode::InvalidMesh, "an oriented box needs at least 4 points");
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (int v = 0; v < mesh.vertexCount(); ++v) pts->InsertNextPoint(mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2));
  double corner[3], mx[3], md[3], mn[3], size[3];
  vtkOBBTree::ComputeOBB(pts, corner, mx, md, mn, size);
  OrientedBox b;
  b.corner = Eigen::Vector3d(corner[0], corner[1], corner[2]);
  const Eigen::Vector3d a[3] = {{mx[0], mx[1], mx[2]}, {md[0], md[1], md[2]}, {mn[0], mn[1], mn[2]}};
  for (int k = 0; k < 3; ++k) {
    b.lengths(k) = a[k].norm();
    b.axes.col(k) = b.lengths(k) > 0 ? Eigen::Vector3d(a[k] / b.lengths(k)) : Eigen::Vector3d::Unit(k);
  }
  if (b.axes.determinant() < 0) b.axes.col(2) = -b.axes.col(2), b.corner -= b.lengths(2) * b.axes.col(2);
  return b;
}

namespace {
MuscleEntry makeEntry(const std::string& group, int variant, const MuscleParams& p, std::string source) {
  MuscleEntry e;
  e.group = group;
  e.name = group + "-" + std::to_string(variant + 1);
  e.mesh = belly(p);
  e.obb = orientedBox(e.mesh);
  e.tree = vtkSmartPointer<vtkOBBTree>::New();
  e.tree->SetDataSet(toPolyData(e.mesh));
  e.tree->BuildLocator();
  e.source = std::move(source);
  return e;
}

enum class Side { All, Front, Back, FrontCentre, Outer, BackOuter };

struct Region {
  std::vector<std::string> bones;
  Side side;
  double thicknessShare; // of the region's smallest extent
  double minWeight = 0.5; // a vertex belongs to the region when its weights on the bones sum to this
};

// The body region of each group on MakeHuman's default rig (left side; the
// base mesh looks along +z with +x its left).
Region regionOf(const std::string& g) {
  if (g == "deltoid") return {{"shoulder01.L", "upperarm01.L"}, Side::Outer, 0.6};
  if (g == "biceps") return {{"upperarm01.L", "upperarm02.L"}, Side::Front, 0.6};
  if (g == "triceps") return {{"upperarm01.L", "upperarm02.L"}, Side::Back, 0.6};
  if (g == "forearm") return {{"lowerarm01.L", "lowerarm02.L"}, Side::Front, 0.6};
  if (g == "pectorals") return {{"breast.L", "clavicle.L", "spine04", "spine05"}, Side::Front, 0.3};
  if (g == "abdominals") return {{"spine01", "spine02", "spine03"}, Side::FrontCentre, 0.25};
  if (g == "external-obliques") return {{"spine01", "spine02", "spine03"}, Side::Outer, 0.25};
  if (g == "latissimus-dorsi") return {{"spine03", "spine04"}, Side::BackOuter, 0.2};
  if (g == "trapezius") return {{"neck01", "spine05", "clavicle.L"}, Side::Back, 0.25};
  if (g == "gluteus") return {{"pelvis.L"}, Side::Back, 0.5, 0.2}; // the pelvis bone's weights are spread thin
  if (g == "quadriceps") return {{"upperleg01.L", "upperleg02.L"}, Side::Front, 0.6};
  if (g == "hamstrings") return {{"upperleg01.L", "upperleg02.L"}, Side::Back, 0.6};
  if (g == "calves") return {{"lowerleg01.L", "lowerleg02.L"}, Side::Back, 0.6};
  throw Error(ErrorCode::InvalidArgument, "no MakeHuman region for muscle group '" + g + "'");
}

// Principal extents (descending) of the region's vertices on the body.
Eigen::Vector3d regionExtents(const HumanTemplate& body, const std::vector<std::string>& boneNames, const Region& r,
                              const std::string& group) {
  std::vector<int> cols;
  for (const auto& b : r.bones) {
    const auto it = std::find(boneNames.begin(), boneNames.end(), b);
    if (it == boneNames.end()) throw Error(ErrorCode::FileFormat, "MakeHuman rig: no bone " + b + " (muscle group " + group + ")");
    cols.push_back(static_cast<int>(it - boneNames.begin()));
  }
  std::vector<Eigen::Vector3d> pts;
  for (int v = 0; v < body.mesh.vertexCount(); ++v) {
    double w = 0;
    for (int c : cols) w += body.weights.coeff(v, c);
    if (w >= r.minWeight) pts.push_back(body.mesh.V.row(v).transpose());
  }
  if (pts.size() < 20)
    throw Error(ErrorCode::FileFormat, "MakeHuman region of " + group + " has " + std::to_string(pts.size()) + " vertices (too few)");
  Eigen::Vector3d c = Eigen::Vector3d::Zero(), lo = pts.front(), hi = pts.front();
  for (const auto& p : pts) {
    c += p / static_cast<double>(pts.size());
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::vector<Eigen::Vector3d> side;
  for (const auto& p : pts) {
    const bool front = p.z() >= c.z(), outer = p.x() >= c.x() + 0.2 * (hi.x() - c.x());
    const bool centre = std::abs(p.x()) <= 0.3 * std::max(std::abs(hi.x()), std::abs(lo.x()));
    const bool keep = r.side == Side::All || (r.side == Side::Front && front) || (r.side == Side::Back && !front) ||
                      (r.side == Side::FrontCentre && front && centre) || (r.side == Side::Outer && outer) ||
                      (r.side == Side::BackOuter && !front && p.x() >= 0);
    if (keep) side.push_back(p);
  }
  if (side.size() < 20)
    throw Error(ErrorCode::FileFormat, "MakeHuman region of " + group + " has too few vertices on its side");
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const auto& p : side) m += p / static_cast<double>(side.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : side) cov += (p - m) * (p - m).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d ext;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = eig.eigenvectors().col(2 - k); // largest first
    double a = 1e300, b = -1e300;
    for (const auto& p : side) {
      a = std::min(a, axis.dot(p));
      b = std::max(b, axis.dot(p));
    }
    ext(k) = b - a;
  }
  return ext;
}
} // namespace

std::vector<MuscleEntry> muscleDatabase(const MakeHumanData& data) {
  const char* bodies[3] = {"minmuscle", "averagemuscle", "maxmuscle"};
  std::vector<HumanTemplate> templ;
  for (const char* b : bodies) templ.push_back(makeHumanTemplate(data, parseHumanVariant(std::string("male-") + b + "-averageweight-A")));
  std::vector<MuscleEntry> db;
  for (const auto& g : muscleGroups()) {
    const Region r = regionOf(g);
    for (int v = 0; v < 3; ++v) {
      const Eigen::Vector3d ext = regionExtents(templ[static_cast<std::size_t>(v)], data.boneNames, r, g);
      MuscleParams p = baseParams(g); // shape, taper and bow of the group; the sizes from the body
      p.length = ext(0);
      p.width = ext(1);
      p.thickness = std::max(r.thicknessShare * ext(2), 0.05 * ext(0));
      db.push_back(makeEntry(g, v, p, std::string("makehuman:male-") + bodies[v] + "-averageweight-A"));
    }
  }
  return db;
}

std::vector<MuscleEntry> muscleDatabase() {
  std::vector<MuscleEntry> db;
  // Variants: 1 slimmer and longer, 2 the base, 3 bulkier and more bowed.
  const double scale[3][4] = {{1.1, 0.85, 0.85, 1.3}, {1.0, 1.0, 1.0, 1.0}, {0.92, 1.2, 1.25, 1.8}};
  for (const auto& g : muscleGroups()) {
    for (int v = 0; v < 3; ++v) {
      MuscleParams p = baseParams(g);
      p.length *= scale[v][0];
      p.width *= scale[v][1];
      p.thickness *= scale[v][2];
      p.bend *= scale[v][3];
      db.push_back(makeEntry(g, v, p, "procedural"));
    }
  }
  return db;
}

std::vector<MuscleMatch> retrieveMuscles(const std::vector<MuscleEntry>& db, const Eigen::Vector3d& boxLengths,
                                         const std::string& group, int top) {
  if (!(boxLengths.minCoeff() > 0)) throw Error(ErrorCode::InvalidArgument, "muscle retrieval needs a box with positive edge lengths");
  if (!group.empty() && std::find(muscleGroups().begin(), muscleGroups().end(), group) == muscleGroups().end())
    throw Error(ErrorCode::InvalidArgument, "unknown muscle group '" + group + "'");
  auto shape = [](Eigen::Vector3d l) {
    std::sort(l.data(), l.data() + 3, std::greater<double>());
    return Eigen::Vector3d(l / l.norm());
  };
  const Eigen::Vector3d q = shape(boxLengths);
  std::vector<MuscleMatch> out;
  for (int i = 0; i < static_cast<int>(db.size()); ++i) {
    if (!group.empty() && db[static_cast<std::size_t>(i)].group != group) continue;
    out.push_back({i, (shape(db[static_cast<std::size_t>(i)].obb.lengths) - q).norm()});
  }
  std::sort(out.begin(), out.end(), [](const MuscleMatch& a, const MuscleMatch& b) { return a.distance < b.distance; });
  if (top > 0 && static_cast<int>(out.size()) > top) out.resize(static_cast<std::size_t>(top));
  return out;
}

TriMesh fitMuscleIntoBox(const MuscleEntry& e, const BoxSolution& box) {
  // The cage: the OBB grown by 2% on each side, as a box mesh in the muscle's frame.
  const OrientedBox& o = e.obb;
  const Eigen::Vector3d grow = 0.02 * o.lengths;
  BoxSolution cageBox;
  cageBox.lengths = o.lengths + 2 * grow;
  cageBox.rotation = o.axes;
  TriMesh cage = boxMesh(cageBox); // origin at 0 in its frame
  const Eigen::Vector3d cageOrigin = o.corner - o.axes * grow;
  cage.V.rowwise() += cageOrigin.transpose();
  // The deformed cage: the user's box, its edges sorted by length to match the OBB's axes.
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return box.lengths(a) > box.lengths(b); });
  BoxSolution target;
  for (int k = 0; k < 3; ++k) {
    target.lengths(k) = box.lengths(order[static_cast<std::size_t>(k)]);
    target.rotation.col(k) = box.rotation.col(order[static_cast<std::size_t>(k)]);
  }
  if (target.rotation.determinant() < 0) target.rotation.col(2) = -target.rotation.col(2);
  // Place the target's origin at the user's box corner that its (possibly flipped) axes start from.
  const Eigen::Vector3d boxOrigin(box.originPx.x(), -box.originPx.y(), box.depth);
  const Eigen::Vector3d centre = boxOrigin + box.rotation * (0.5 * box.lengths);
  // Grown like the cage, so that the OBB itself lands exactly on the user's box.
  const Eigen::Vector3d grown = target.lengths.cwiseProduct(cageBox.lengths.cwiseQuotient(o.lengths.cwiseMax(1e-12)));
  const Eigen::Vector3d tOrigin = centre - target.rotation * (0.5 * grown);
  Eigen::MatrixX3d moved(8, 3);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d off(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    moved.row(i) = (tOrigin + target.rotation * grown.cwiseProduct(off)).transpose();
  }
  const CageDeformer def(cage, e.mesh.V);
  TriMesh out = e.mesh;
  out.V = def.deform(moved);
  out.N.resize(0, 3);
  return out;
}

const std::vector<MuscleEntry>& defaultMuscleDatabase() {
  static const std::vector<MuscleEntry> db = [] {
    const auto root = datasetsRoot();
    const std::string mh = root ? *root + "/makehuman-hm08" : "";
    std::error_code ec;
    if (!mh.empty() && std::filesystem::exists(mh + "/base/hm08/base.obj", ec)) {
      try {
        return muscleDatabase(loadMakeHuman(mh));
      } catch (const Error&) {
        // unreadable MakeHuman data: the procedural database below
      }
    }
    return muscleDatabase();
  }();
  return db;
}

} // namespace sb
