#pragma once
// Polylines in the view plane (pixels) and in 3D.
#include <vector>

#include <Eigen/Core>

namespace sb {

template <int D> struct Polyline {
  using Point = Eigen::Matrix<double, D, 1>;
  std::vector<Point, Eigen::aligned_allocator<Point>> points;
  bool closed = false;

  std::size_t size() const { return points.size(); }
  double length() const {
    double len = 0;
    for (std::size_t i = 1; i < points.size(); ++i) len += (points[i] - points[i - 1]).norm();
    if (closed && points.size() > 2) len += (points.front() - points.back()).norm();
    return len;
  }
};

using Polyline2 = Polyline<2>;
using Polyline3 = Polyline<3>;

} // namespace sb
