#include "algorithms/skeleton/sketch_skeleton.h"

#include <map>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "algorithms/core/error.h"

namespace sb {

namespace {

const int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
const int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

// Rutovitz crossing number: 0->1 transitions around the pixel (1 = end,
// 2 = on a branch, >= 3 = junction). Unlike the neighbour count it is 2 on the
// staircases of diagonal branches.
int crossings(const cv::Mat& s, int x, int y) {
  auto at = [&](int k) {
    const int u = x + kDx[k % 8], v = y + kDy[k % 8];
    return u >= 0 && v >= 0 && u < s.cols && v < s.rows && s.at<uchar>(v, u) ? 1 : 0;
  };
  int n = 0;
  for (int k = 0; k < 8; ++k) n += (at(k) == 0 && at(k + 1) == 1) ? 1 : 0;
  return n;
}

struct Trace {
  std::vector<cv::Point> path; // from a node, through degree-2 pixels, to a node
};

// Traces every branch of a one-pixel-wide skeleton between its nodes (pixels whose neighbour count is not 2).
std::vector<Trace> traceBranches(const cv::Mat& s, cv::Mat& isNode) {
  isNode = cv::Mat::zeros(s.size(), CV_8U);
  for (int y = 0; y < s.rows; ++y)
    for (int x = 0; x < s.cols; ++x)
      if (s.at<uchar>(y, x) && crossings(s, x, y) != 2) isNode.at<uchar>(y, x) = 1;
  cv::Mat visited = cv::Mat::zeros(s.size(), CV_8U); // degree-2 pixels already on a branch
  std::vector<Trace> out;
  for (int y = 0; y < s.rows; ++y)
    for (int x = 0; x < s.cols; ++x) {
      if (!isNode.at<uchar>(y, x)) continue;
      for (int k = 0; k < 8; ++k) {
        int u = x + kDx[k], v = y + kDy[k];
        if (u < 0 || v < 0 || u >= s.cols || v >= s.rows || !s.at<uchar>(v, u)) continue;
        if (!isNode.at<uchar>(v, u) && visited.at<uchar>(v, u)) continue;
        if (isNode.at<uchar>(v, u) && (v < y || (v == y && u < x))) continue; // node-node: once
        Trace t;
        t.path.emplace_back(x, y);
        cv::Point prev(x, y), cur(u, v);
        while (true) {
          t.path.push_back(cur);
          if (isNode.at<uchar>(cur.y, cur.x)) break;
          visited.at<uchar>(cur.y, cur.x) = 1;
          bool moved = false;
          for (int j = 0; j < 8 && !moved; ++j) {
            const cv::Point nx(cur.x + kDx[j], cur.y + kDy[j]);
            if (nx == prev || nx.x < 0 || nx.y < 0 || nx.x >= s.cols || nx.y >= s.rows || !s.at<uchar>(nx.y, nx.x)) continue;
            if (!isNode.at<uchar>(nx.y, nx.x) && visited.at<uchar>(nx.y, nx.x)) continue;
            prev = cur;
            cur = nx;
            moved = true;
          }
          if (!moved) break;
        }
        out.push_back(std::move(t));
      }
    }
  return out;
}

double pathLength(const std::vector<cv::Point>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += cv::norm(p[i] - p[i - 1]);
  return l;
}

} // namespace

SketchSkeleton sketchSkeleton(const Sketch& sketch, const SketchSkeletonParams& p) {
  if (sketch.strokes.empty()) throw Error(ErrorCode::InvalidSketch, "the sketch has no strokes to take a skeleton of");
  if (!(p.scale > 0 && p.scale <= 1)) throw Error(ErrorCode::InvalidArgument, "skeleton scale must lie in (0, 1]");
  const double sc = p.scale;
  cv::Mat ink = cv::Mat::zeros(cvRound(sketch.canvasHeight * sc) + 2, cvRound(sketch.canvasWidth * sc) + 2, CV_8U); // 1 px free border
  for (const auto& st : sketch.strokes) {
    std::vector<cv::Point> pts;
    for (const auto& q : st.points) pts.emplace_back(cvRound(q.position.x() * sc) + 1, cvRound(q.position.y() * sc) + 1);
    const int width = std::max(1, cvRound(p.strokeWidthPx * sc));
    if (pts.size() == 1) cv::circle(ink, pts[0], width, 255, -1);
    else cv::polylines(ink, pts, false, 255, width, cv::LINE_8);
  }
  const int close = std::max(1, cvRound(p.closeRadiusPx * sc));
  cv::morphologyEx(ink, ink, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * close + 1, 2 * close + 1)));
  // Inside = not reachable from the border without crossing ink.
  cv::Mat outside = ink.clone();
  cv::floodFill(outside, cv::Point(0, 0), 128);
  // The region: every piece of the not-outside mask that holds enclosed
  // interior, with the ink inside it (inner strokes such as a drawn fold or
  // an arm in front of the body are detail, not holes: the silhouette is
  // filled); strokes that bound no interior (loose lines) are not part of any body.
  const cv::Mat interior = (outside != 128) & (ink == 0);
  cv::Mat labels;
  const int pieces = cv::connectedComponents(outside != 128, labels, 8, CV_32S);
  std::vector<char> holds(static_cast<std::size_t>(pieces), 0);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
      if (interior.at<uchar>(y, x)) holds[static_cast<std::size_t>(labels.at<int>(y, x))] = 1;
  cv::Mat region = cv::Mat::zeros(ink.size(), CV_8U);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
      if (labels.at<int>(y, x) > 0 && holds[static_cast<std::size_t>(labels.at<int>(y, x))]) region.at<uchar>(y, x) = 255;
  if (cv::countNonZero(interior) < p.minAreaPx * sc * sc)
    throw Error(ErrorCode::InvalidSketch, "the strokes enclose no region: close the silhouette (gaps of up to " +
                                              std::to_string(2 * p.closeRadiusPx) + " px are closed automatically)");
  cv::Mat dist;
  cv::distanceTransform(region, dist, cv::DIST_L2, 5);
  cv::Mat skel;
  cv::ximgproc::thinning(region, skel, cv::ximgproc::THINNING_ZHANGSUEN);
  skel = skel > 0;
  // Prune short end branches once, then trace the final graph.
  cv::Mat isNode;
  for (const auto& t : traceBranches(skel, isNode)) {
    const cv::Point a = t.path.front(), b = t.path.back();
    const bool endA = crossings(skel, a.x, a.y) == 1, endB = crossings(skel, b.x, b.y) == 1;
    if ((endA != endB) && pathLength(t.path) < p.pruneLengthPx * sc) {
      // Erase the branch except its junction pixel.
      for (const auto& q : t.path)
        if (!(endA ? q == b : q == a)) skel.at<uchar>(q.y, q.x) = 0;
    }
  }
  cv::ximgproc::thinning(skel, skel, cv::ximgproc::THINNING_ZHANGSUEN); // junctions may thicken after pruning
  skel = skel > 0;
  const std::vector<Trace> branches = traceBranches(skel, isNode);
  SketchSkeleton out;
  std::map<std::pair<int, int>, int> nodeIndex;
  auto node = [&](const cv::Point& q) {
    auto [it, fresh] = nodeIndex.emplace(std::make_pair(q.x, q.y), static_cast<int>(out.joints.size()));
    if (fresh) {
      out.joints.emplace_back((q.x - 1) / sc, (q.y - 1) / sc);
      out.jointRadius.push_back(dist.at<float>(q.y, q.x) / sc);
      out.jointDegree.push_back(crossings(skel, q.x, q.y));
    }
    return it->second;
  };
  for (const auto& t : branches) {
    if (t.path.size() < 2) continue;
    const int a = node(t.path.front()), b = node(t.path.back());
    if (a == b && t.path.size() < 4) continue;
    out.bones.emplace_back(a, b);
    std::vector<Eigen::Vector2d> path;
    for (const auto& q : t.path) path.emplace_back((q.x - 1) / sc, (q.y - 1) / sc);
    out.branches.push_back(std::move(path));
  }
  if (out.bones.empty()) throw Error(ErrorCode::InvalidSketch, "the enclosed region is too thin or small for a skeleton");
  return out;
}

} // namespace sb
