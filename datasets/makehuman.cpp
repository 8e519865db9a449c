#include "datasets/makehuman.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/json_util.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/skeleton/skin_weights.h"
#include "datasets/template_meshes.h"

namespace sb {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void bad(const std::string& path, const std::string& what) { throw Error(ErrorCode::FileFormat, path + ": " + what); }

// The base OBJ: every vertex, and the faces of group "body".
void readBaseObj(const std::string& path, MakeHumanData& d) {
  std::istringstream in(readFile(path));
  std::string line, group;
  std::vector<Eigen::Vector3d> verts;
  while (std::getline(in, line)) {
    if (line.size() < 2) continue;
    if (line[0] == 'v' && line[1] == ' ') {
      std::istringstream ls(line.substr(2));
      Eigen::Vector3d v;
      if (!(ls >> v.x() >> v.y() >> v.z()) || !v.allFinite()) bad(path, "bad vertex line '" + line + "'");
      verts.push_back(v);
    } else if (line[0] == 'g' && line[1] == ' ') {
      group = line.substr(2);
      while (!group.empty() && (group.back() == '\r' || group.back() == ' ')) group.pop_back();
    } else if (line[0] == 'f' && line[1] == ' ' && group == "body") {
      std::istringstream ls(line.substr(2));
      std::string tok;
      std::vector<int> face;
      while (ls >> tok) {
        const int idx = std::atoi(tok.c_str());
        if (idx <= 0) bad(path, "bad face index in '" + line + "'");
        face.push_back(idx - 1);
      }
      if (face.size() < 3) bad(path, "face with fewer than 3 corners");
      d.bodyFaces.push_back(face);
    }
  }
  d.fullV.resize(static_cast<Eigen::Index>(verts.size()), 3);
  for (std::size_t i = 0; i < verts.size(); ++i) d.fullV.row(static_cast<Eigen::Index>(i)) = verts[i];
  for (const auto& f : d.bodyFaces)
    for (int i : f)
      if (i >= static_cast<int>(verts.size())) bad(path, "face index beyond the vertex list");
  if (d.bodyFaces.empty()) bad(path, "no faces in group 'body'");
}

Eigen::Vector3d jointPosition(const Eigen::MatrixX3d& V, const std::vector<int>& idx) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i : idx) p += V.row(i).transpose();
  return idx.empty() ? p : Eigen::Vector3d(p / static_cast<double>(idx.size()));
}

// Interpolation weights of a macro value v in [0,1] between min, average (none: the base) and max.
std::map<std::string, double> minAvgMax(double v) {
  return {{"min", v < 0.5 ? 1 - 2 * v : 0.0}, {"average", 1 - std::abs(2 * v - 1)}, {"max", v > 0.5 ? 2 * v - 1 : 0.0}};
}

} // namespace

std::vector<std::pair<int, Eigen::Vector3d>> readTarget(const std::string& path, int vertexCount) {
  std::istringstream in(readFile(path));
  std::string line;
  std::vector<std::pair<int, Eigen::Vector3d>> out;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    long long idx = -1;
    Eigen::Vector3d d;
    if (!(ls >> idx >> d.x() >> d.y() >> d.z())) bad(path, "line " + std::to_string(lineNo) + " is not 'index dx dy dz'");
    if (idx < 0 || idx >= vertexCount) bad(path, "line " + std::to_string(lineNo) + ": vertex " + std::to_string(idx) + " out of range");
    if (!d.allFinite()) bad(path, "line " + std::to_string(lineNo) + ": non-finite offset");
    out.emplace_back(static_cast<int>(idx), d);
  }
  return out;
}

namespace {
// A JSON vertex index: an integer in [0, nv) (a huge or fractional number is a
// format error, not a conversion: found by fuzzing, mh_weights).
int vertexIndexOf(const json& v, int nv, const std::string& path, const std::string& what) {
  if (!v.is_number_integer()) bad(path, what + ": vertex index " + v.dump() + " is not an integer");
  const long long i = v.get<long long>();
  if (i < 0 || i >= nv) bad(path, what + " uses vertex " + std::to_string(i) + " (the mesh has " + std::to_string(nv) + ")");
  return static_cast<int>(i);
}
} // namespace

void parseMhskel(const std::string& text, const std::string& skelPath, int nv, MakeHumanData& d) {
  const json skel = parseJson(text, skelPath);
  d.boneNames.clear(), d.boneParents.clear(), d.headJoint.clear(), d.tailJoint.clear();
  try {
    const json& bones = skel.at("bones");
    const json& joints = skel.at("joints");
    if (!bones.is_object() || !joints.is_object()) bad(skelPath, "\"bones\" and \"joints\" must be objects");
    std::map<std::string, int> index;
    for (const auto& [name, b] : bones.items()) {
      index[name] = static_cast<int>(d.boneNames.size());
      d.boneNames.push_back(name);
    }
    for (const auto& [name, b] : bones.items()) {
      const json& parent = b.at("parent");
      if (!parent.is_null() && !index.count(parent.get<std::string>())) bad(skelPath, "bone " + name + " has an unknown parent");
      d.boneParents.push_back(parent.is_null() ? -1 : index.at(parent.get<std::string>()));
      for (int which = 0; which < 2; ++which) {
        std::vector<int> idx;
        const json& list = joints.at(b.at(which == 0 ? "head" : "tail").get<std::string>());
        if (!list.is_array()) bad(skelPath, "joint of bone " + name + " is not a list of vertices");
        for (const auto& v : list) idx.push_back(vertexIndexOf(v, nv, skelPath, "joint of bone " + name));
        (which == 0 ? d.headJoint : d.tailJoint).push_back(idx);
      }
    }
  } catch (const json::exception& e) {
    bad(skelPath, std::string("unexpected layout: ") + e.what());
  }
}

SkinWeights parseMhw(const std::string& text, const std::string& wPath, int nv, const std::vector<std::string>& boneNames) {
  const json wj = parseJson(text, wPath);
  std::vector<Eigen::Triplet<double>> trip;
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < boneNames.size(); ++i) index[boneNames[i]] = static_cast<int>(i);
  try {
    const json& weights = wj.at("weights");
    if (!weights.is_object()) bad(wPath, "\"weights\" must be an object");
    for (const auto& [bone, list] : weights.items()) {
      const auto it = index.find(bone);
      if (it == index.end()) continue; // weights of bones the rig does not have
      if (!list.is_array()) bad(wPath, "the weights of bone " + bone + " are not a list");
      for (const auto& pair : list) {
        const int v = vertexIndexOf(pair.at(0), nv, wPath, "weight of bone " + bone);
        const double w = pair.at(1).get<double>();
        if (!(w >= 0) || !std::isfinite(w)) bad(wPath, "bad weight entry for bone " + bone);
        trip.emplace_back(v, it->second, w);
      }
    }
  } catch (const json::exception& e) {
    bad(wPath, std::string("unexpected layout: ") + e.what());
  }
  SkinWeights W(nv, static_cast<Eigen::Index>(boneNames.size()));
  W.setFromTriplets(trip.begin(), trip.end());
  // Normalise each vertex's weights (the file's sums range 0.954-1.063).
  for (Eigen::Index v = 0; v < W.rows(); ++v) {
    double s = 0;
    for (SkinWeights::InnerIterator it(W, v); it; ++it) s += it.value();
    if (s > 0)
      for (SkinWeights::InnerIterator it(W, v); it; ++it) it.valueRef() /= s;
  }
  return W;
}

MakeHumanData loadMakeHuman(const std::string& dir) {
  MakeHumanData d;
  d.dir = dir;
  readBaseObj((fs::path(dir) / "base/hm08/base.obj").string(), d);
  const int nv = static_cast<int>(d.fullV.rows());
  const std::string skelPath = (fs::path(dir) / "rigs/hm08/default.mhskel").string();
  parseMhskel(readFile(skelPath), skelPath, nv, d);
  const std::string wPath = (fs::path(dir) / "rigs/hm08/default_weights.mhw").string();
  d.weights = parseMhw(readFile(wPath), wPath, nv, d.boneNames);
  return d;
}

std::string HumanVariant::name() const {
  auto level = [](double v) { return v < 0.25 ? "min" : v > 0.75 ? "max" : "average"; };
  return std::string(gender < 0.5 ? "female" : "male") + "-" + level(muscle) + "muscle-" + level(weight) + "weight-" +
         (pose == HumanPose::A ? "A" : pose == HumanPose::T ? "T" : "rest");
}

HumanVariant parseHumanVariant(const std::string& name) {
  std::vector<std::string> parts;
  std::stringstream ss(name);
  for (std::string p; std::getline(ss, p, '-');) parts.push_back(p);
  auto fail = [&](const std::string& why) -> HumanVariant {
    throw Error(ErrorCode::InvalidArgument, "MakeHuman variant '" + name + "': " + why +
                                                " (expected GENDER-LEVELmuscle-LEVELweight-POSE, e.g. male-maxmuscle-averageweight-T)");
  };
  if (parts.size() != 4) return fail("four parts needed");
  HumanVariant v;
  if (parts[0] == "female") v.gender = 0;
  else if (parts[0] == "male") v.gender = 1;
  else return fail("gender must be female or male");
  auto level = [&](const std::string& p, const std::string& suffix, double& out) {
    if (p.size() <= suffix.size() || p.compare(p.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
    const std::string l = p.substr(0, p.size() - suffix.size());
    if (l == "min") out = 0;
    else if (l == "average") out = 0.5;
    else if (l == "max") out = 1;
    else return false;
    return true;
  };
  if (!level(parts[1], "muscle", v.muscle)) return fail("bad muscle level");
  if (!level(parts[2], "weight", v.weight)) return fail("bad weight level");
  if (parts[3] == "A") v.pose = HumanPose::A;
  else if (parts[3] == "T") v.pose = HumanPose::T;
  else if (parts[3] == "rest") v.pose = HumanPose::Rest;
  else return fail("pose must be A, T or rest");
  return v;
}

HumanTemplate makeHumanTemplate(const MakeHumanData& d, const HumanVariant& var) {
  for (double x : {var.gender, var.muscle, var.weight})
    if (!(x >= 0 && x <= 1)) throw Error(ErrorCode::InvalidArgument, "MakeHuman macro values must lie in [0, 1]");
  const int nv = static_cast<int>(d.fullV.rows());
  Eigen::MatrixX3d V = d.fullV;
  // Macro blend: weight(file) = w_gender * w_muscle * w_weight (age: young).
  const auto mus = minAvgMax(var.muscle), wei = minAvgMax(var.weight);
  const std::map<std::string, double> gen = {{"female", 1 - var.gender}, {"male", var.gender}};
  for (const auto& [g, wg] : gen)
    for (const auto& [m, wm] : mus)
      for (const auto& [w, ww] : wei) {
        const double weight = wg * wm * ww;
        if (weight <= 0 || (m == "average" && w == "average")) continue; // the average is the base itself
        const fs::path file = fs::path(d.dir) / "target/hm08/macro_muscle" /
                              (g + "-young-" + m + "muscle-" + w + "weight.target");
        if (!fs::exists(file)) throw Error(ErrorCode::FileNotFound, "MakeHuman target missing: " + file.string());
        for (const auto& [i, off] : readTarget(file.string(), nv)) V.row(i) += weight * off.transpose();
      }
  // Gender and age through the ethnic-gender-age targets of macro_age (age:
  // young; the three ethnicities at MakeHuman's default of 1/3 each).
  for (const char* ethnic : {"african", "asian", "caucasian"})
    for (const auto& [g, wg] : gen) {
      const double weight = wg / 3.0;
      if (weight <= 0) continue;
      const fs::path file = fs::path(d.dir) / "target/hm08/macro_age" / (std::string(ethnic) + "-" + g + "-young.target");
      if (!fs::exists(file)) throw Error(ErrorCode::FileNotFound, "MakeHuman target missing: " + file.string());
      for (const auto& [i, off] : readTarget(file.string(), nv)) V.row(i) += weight * off.transpose();
    }
  // Skeleton on the full (morphed) mesh.
  std::vector<Bone> bones(d.boneNames.size());
  for (std::size_t b = 0; b < bones.size(); ++b) {
    bones[b].name = d.boneNames[b];
    bones[b].parent = d.boneParents[b];
    bones[b].head = jointPosition(V, d.headJoint[b]);
    bones[b].tail = jointPosition(V, d.tailJoint[b]);
  }
  // Pose: rotate each upper arm about its head, in the frontal (x, y) plane, to the pose's elevation.
  if (var.pose != HumanPose::Rest) {
    std::vector<Eigen::Affine3d> T(bones.size(), Eigen::Affine3d::Identity());
    const double target = var.pose == HumanPose::T ? 0.0 : -45.0 * M_PI / 180.0;
    for (std::size_t b = 0; b < bones.size(); ++b) {
      if (bones[b].name != "upperarm01.L" && bones[b].name != "upperarm01.R") continue;
      const Eigen::Vector3d dir = bones[b].tail - bones[b].head;
      const double side = dir.x() >= 0 ? 1.0 : -1.0;
      const double current = std::atan2(dir.y(), std::abs(dir.x()));
      const Eigen::Affine3d R = Eigen::Translation3d(bones[b].head) *
                                Eigen::AngleAxisd(side * (target - current), Eigen::Vector3d::UnitZ()) *
                                Eigen::Translation3d(-bones[b].head);
      // The bone and all its descendants.
      for (std::size_t c = 0; c < bones.size(); ++c) {
        for (int a = static_cast<int>(c); a >= 0; a = bones[static_cast<std::size_t>(a)].parent)
          if (a == static_cast<int>(b)) {
            T[c] = R * T[c];
            break;
          }
      }
    }
    V = linearBlendSkinning(V, d.weights, T);
    for (std::size_t b = 0; b < bones.size(); ++b) {
      bones[b].head = T[b] * bones[b].head;
      bones[b].tail = T[b] * bones[b].tail;
    }
  }
  // Body only: compact the used vertices, triangulate the quads.
  std::vector<int> newIndex(static_cast<std::size_t>(nv), -1), oldIndex;
  for (const auto& f : d.bodyFaces)
    for (int i : f)
      if (newIndex[i] < 0) {
        newIndex[i] = static_cast<int>(oldIndex.size());
        oldIndex.push_back(i);
      }
  PolygonSoup soup;
  for (int i : oldIndex) soup.points.push_back(V.row(i).transpose());
  for (const auto& f : d.bodyFaces) {
    std::vector<int> p;
    for (int i : f) p.push_back(newIndex[i]);
    soup.polygons.push_back(p);
  }
  HumanTemplate out;
  out.mesh = triangulate(soup);
  std::vector<Eigen::Triplet<double>> trip;
  for (std::size_t k = 0; k < oldIndex.size(); ++k)
    for (SkinWeights::InnerIterator it(d.weights, oldIndex[k]); it; ++it)
      trip.emplace_back(static_cast<int>(k), static_cast<int>(it.col()), it.value());
  out.weights.resize(static_cast<Eigen::Index>(oldIndex.size()), d.weights.cols());
  out.weights.setFromTriplets(trip.begin(), trip.end());
  out.bones = bones;
  return out;
}

HumanTemplate resizeHumanTemplate(const HumanTemplate& tpl, int triangles) {
  if (triangles <= 0) throw Error(ErrorCode::InvalidArgument, "template size must be a positive triangle count");
  if (triangles == tpl.mesh.faceCount()) return tpl;
  HumanTemplate out;
  out.mesh = templateOfSize(tpl.mesh, triangles);
  out.weights = transferSkinWeights(tpl.mesh, tpl.weights, out.mesh);
  out.bones = tpl.bones;
  return out;
}

HumanTemplate makeHumanTemplate(const MakeHumanData& data, const std::string& spec) {
  const auto at = spec.find('@');
  const HumanTemplate tpl = makeHumanTemplate(data, parseHumanVariant(spec.substr(0, at)));
  if (at == std::string::npos) return tpl;
  const std::string size = spec.substr(at + 1);
  char* end = nullptr;
  const long n = std::strtol(size.c_str(), &end, 10);
  if (size.empty() || *end != '\0' || n <= 0 || n > 10000000)
    throw Error(ErrorCode::InvalidArgument, "template size '" + size + "' in '" + spec + "' is not a triangle count (e.g. @39000)");
  return resizeHumanTemplate(tpl, static_cast<int>(n));
}

} // namespace sb
