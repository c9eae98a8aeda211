#include "surround/dpdm/convex_quad.hpp"

#include <algorithm>
#include <cmath>

namespace surround::dpdm {

EdgeLine edge_line_through(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  const double n = d.norm();
  EdgeLine l;
  if (n <= 0.0) return l;  // degenerate edge: every point is "on" it
  // Left normal of the direction (dx, dz) is (-dz, dx).
  l.a = -d.y() / n;
  l.b = d.x() / n;
  l.c = -(l.a * from.x() + l.b * from.y());
  return l;
}

ConvexQuad ConvexQuad::from_corners(const std::array<Eigen::Vector2d, 4>& ccw_corners) {
  ConvexQuad q;
  q.corners = ccw_corners;
  for (int i = 0; i < 4; ++i) q.lines[i] = edge_line_through(ccw_corners[i], ccw_corners[(i + 1) % 4]);
  return q;
}

double ConvexQuad::depth(const Eigen::Vector2d& p) const {
  double d = lines[0].signed_distance(p);
  for (int i = 1; i < 4; ++i) d = std::min(d, lines[i].signed_distance(p));
  return d;
}

double ConvexQuad::area() const {
  double twice = 0.0;  // shoelace
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& p = corners[i];
    const Eigen::Vector2d& q = corners[(i + 1) % 4];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

}  // namespace surround::dpdm
