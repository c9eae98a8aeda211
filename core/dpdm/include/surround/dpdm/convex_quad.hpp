// A convex quadrilateral given dually by its four corners and its four edge lines (Table 7.1),
// and the point-in-quad test of Algorithm 1.
#pragma once

#include <Eigen/Core>
#include <array>

namespace surround::dpdm {

// The line a x + b z + c = 0 with (a, b) a unit normal pointing into the quad, so that
// signed_distance() is the distance [m] inside (positive) or outside (negative).
struct EdgeLine {
  double a = 0.0;  // unit normal, x part
  double b = 0.0;  // unit normal, z part
  double c = 0.0;  // [m]
  double signed_distance(const Eigen::Vector2d& p) const { return a * p.x() + b * p.y() + c; }
  // The same line with the other side inside (a neighbour's shared edge).
  EdgeLine flipped() const { return {-a, -b, -c}; }
};

// The line through `from` and `to` with the inside on its left, i.e. for a counter-clockwise
// polygon in (x, z) (x right, z forward) the interior.
EdgeLine edge_line_through(const Eigen::Vector2d& from, const Eigen::Vector2d& to);

// Tolerance of the edge test [m]: a point this close outside an edge still counts as on it, so
// that points computed on an edge (e.g. by interpolation) are inside despite rounding.
constexpr double kEdgeTolerance = 1e-9;  // [m]

struct ConvexQuad {
  // [m] (x, z), counter-clockwise: rear-left, rear-right, front-right, front-left for a map cell.
  std::array<Eigen::Vector2d, 4> corners{};
  // lines[i] runs from corners[i] to corners[(i + 1) % 4]: for a cell rear, right, front, left.
  std::array<EdgeLine, 4> lines{};

  static ConvexQuad from_corners(const std::array<Eigen::Vector2d, 4>& ccw_corners);

  // Algorithm 1: inside when the point's inner product with every line, [X Z 1] . [a b c], is not
  // negative; a point on an edge or a corner counts as inside.
  bool contains(const Eigen::Vector2d& p) const {
    for (const EdgeLine& l : lines) {
      if (l.signed_distance(p) < -kEdgeTolerance) return false;
    }
    return true;
  }
  // The same as contains(), evaluating every edge (branch-free; faster where the answer is mostly
  // "inside").
  bool contains_all_edges(const Eigen::Vector2d& p) const {
    const bool in0 = lines[0].signed_distance(p) >= -kEdgeTolerance;
    const bool in1 = lines[1].signed_distance(p) >= -kEdgeTolerance;
    const bool in2 = lines[2].signed_distance(p) >= -kEdgeTolerance;
    const bool in3 = lines[3].signed_distance(p) >= -kEdgeTolerance;
    return in0 & in1 & in2 & in3;
  }
  // The index of the first edge the point lies outside of, or -1 when inside (Algorithm 1's break).
  int first_violated_edge(const Eigen::Vector2d& p) const {
    for (int i = 0; i < 4; ++i) {
      if (lines[i].signed_distance(p) < -kEdgeTolerance) return i;
    }
    return -1;
  }
  // The distance [m] from p to the nearest edge line (negative outside): how deep inside p lies.
  double depth(const Eigen::Vector2d& p) const;
  Eigen::Vector2d centroid() const { return (corners[0] + corners[1] + corners[2] + corners[3]) / 4.0; }
  double area() const;  // [m^2]
};

}  // namespace surround::dpdm
