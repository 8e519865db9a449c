#include "algorithms/deformation/fold_relaxation.h"

#include <algorithm>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"

namespace sb {

SkinnedFrames skinnedFrames(const TriMesh& rest, const SkinWeights& weights, const std::vector<Eigen::Affine3d>& boneTransforms) {
  if (weights.rows() != rest.vertexCount()) throw Error(ErrorCode::InvalidArgument, "skinned frames: the weights do not match the mesh's vertices");
  if (weights.cols() != static_cast<Eigen::Index>(boneTransforms.size()))
    throw Error(ErrorCode::InvalidArgument, "skinned frames: the weights do not match the bones");
  SkinnedFrames out;
  out.vertexLinear.assign(static_cast<std::size_t>(rest.vertexCount()), Eigen::Matrix3d::Identity());
  for (int v = 0; v < rest.vertexCount(); ++v) {
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    double sum = 0;
    for (SkinWeights::InnerIterator it(weights, v); it; ++it) {
      a += it.value() * boneTransforms[static_cast<std::size_t>(it.col())].linear();
      sum += it.value();
    }
    if (sum > 0) out.vertexLinear[static_cast<std::size_t>(v)] = a / sum;
  }
  const Eigen::MatrixX3d n = faceNormals(rest);
  out.faceNormals.resize(rest.faceCount(), 3);
  for (int f = 0; f < rest.faceCount(); ++f) {
    const Eigen::Matrix3d a = (out.vertexLinear[static_cast<std::size_t>(rest.F(f, 0))] + out.vertexLinear[static_cast<std::size_t>(rest.F(f, 1))] +
                               out.vertexLinear[static_cast<std::size_t>(rest.F(f, 2))]) /
                              3.0;
    // Normals transform by the cofactor matrix, det(A) A^-T (defined for a singular A too).
    Eigen::Matrix3d cof;
    cof.col(0) = a.col(1).cross(a.col(2));
    cof.col(1) = a.col(2).cross(a.col(0));
    cof.col(2) = a.col(0).cross(a.col(1));
    const Eigen::Vector3d m = cof * n.row(f).transpose();
    out.faceNormals.row(f) = m.norm() > 0 ? Eigen::Vector3d(m.normalized()) : Eigen::Vector3d(n.row(f).transpose());
  }
  return out;
}

std::vector<int> facesTurnedAgainst(const TriMesh& mesh, const Eigen::MatrixX3d& expected) {
  if (expected.rows() != mesh.faceCount()) throw Error(ErrorCode::InvalidArgument, "turned-over faces: one expected normal per face is needed");
  const Eigen::MatrixX3d n = faceNormals(mesh);
  std::vector<int> out;
  for (int f = 0; f < mesh.faceCount(); ++f)
    if (n.row(f).dot(expected.row(f)) < 0) out.push_back(f);
  return out;
}

FoldRelaxResult relaxFolds(TriMesh& posed, const TriMesh& rest, const SkinnedFrames& frames, const FoldRelaxParams& params) {
  if (params.rounds < 0 || params.rings < 0) throw Error(ErrorCode::InvalidArgument, "fold relaxation: rounds and rings must be at least 0");
  if (rest.vertexCount() != posed.vertexCount() || rest.faceCount() != posed.faceCount() ||
      static_cast<int>(frames.vertexLinear.size()) != rest.vertexCount())
    throw Error(ErrorCode::InvalidArgument, "fold relaxation: the posed mesh, the rest mesh and the frames differ in size");
  FoldRelaxResult r;
  std::vector<int> turned = facesTurnedAgainst(posed, frames.faceNormals);
  r.turnedBefore = r.turnedAfter = static_cast<int>(turned.size());
  if (turned.empty() || params.rounds == 0) return r;
  const std::vector<std::vector<int>> nb = vertexNeighbours(rest);
  const Eigen::MatrixX3d skinned = posed.V; // the region's border is held here, every round
  Eigen::MatrixX3d best = skinned;          // the positions with the fewest faces turned over
  int fewest = r.turnedBefore;
  std::vector<char> in(static_cast<std::size_t>(rest.vertexCount()), 0);
  std::vector<int> front;
  auto grow = [&](int rings) {
    for (int ring = 0; ring < rings; ++ring) {
      std::vector<int> next;
      for (int v : front)
        for (int w : nb[static_cast<std::size_t>(v)])
          if (!in[static_cast<std::size_t>(w)]) in[static_cast<std::size_t>(w)] = 1, next.push_back(w);
      front = std::move(next);
    }
  };
  for (int round = 0; round < params.rounds && !turned.empty(); ++round) {
    // The turned-over faces' vertices join the region; it grows by rings about them.
    for (int f : turned)
      for (int c = 0; c < 3; ++c)
        if (!in[static_cast<std::size_t>(rest.F(f, c))]) in[static_cast<std::size_t>(rest.F(f, c))] = 1, front.push_back(rest.F(f, c));
    grow(round == 0 ? params.rings : 1);
    std::vector<int> index(static_cast<std::size_t>(rest.vertexCount()), -1), region;
    for (int v = 0; v < rest.vertexCount(); ++v)
      if (in[static_cast<std::size_t>(v)] && !nb[static_cast<std::size_t>(v)].empty()) {
        index[static_cast<std::size_t>(v)] = static_cast<int>(region.size());
        region.push_back(v);
      }
    // L x = A_v delta_v on the region (uniform weights), its neighbours outside held at the skinning's positions.
    const int n = static_cast<int>(region.size());
    std::vector<Eigen::Triplet<double>> t;
    Eigen::MatrixX3d rhs(n, 3);
    for (int i = 0; i < n; ++i) {
      const int v = region[static_cast<std::size_t>(i)];
      const auto& ring = nb[static_cast<std::size_t>(v)];
      const double w = 1.0 / static_cast<double>(ring.size());
      Eigen::RowVector3d delta = rest.V.row(v);
      t.emplace_back(i, i, 1.0);
      Eigen::RowVector3d held = Eigen::RowVector3d::Zero();
      for (int u : ring) {
        delta -= w * rest.V.row(u);
        const int j = index[static_cast<std::size_t>(u)];
        if (j >= 0) t.emplace_back(i, j, -w);
        else held += w * skinned.row(u);
      }
      rhs.row(i) = (frames.vertexLinear[static_cast<std::size_t>(v)] * delta.transpose()).transpose() + held;
    }
    Eigen::SparseMatrix<double> L(n, n);
    L.setFromTriplets(t.begin(), t.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(L);
    // A region that holds a whole component has no border: its Laplacian is singular; keep the skinning there.
    if (lu.info() != Eigen::Success) break;
    const Eigen::MatrixX3d x = lu.solve(rhs);
    if (lu.info() != Eigen::Success || !x.allFinite()) break;
    posed.V = skinned;
    for (int i = 0; i < n; ++i) posed.V.row(region[static_cast<std::size_t>(i)]) = x.row(i);
    r.rounds = round + 1;
    r.relaxedVertices = n;
    turned = facesTurnedAgainst(posed, frames.faceNormals);
    if (static_cast<int>(turned.size()) < fewest) fewest = static_cast<int>(turned.size()), best = posed.V;
  }
  posed.V = best;
  r.turnedAfter = fewest;
  posed.N.resize(0, 3);
  return r;
}

} // namespace sb
