#include "surround/dpdm/convex_quad.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace surround::dpdm {
namespace {

// A random convex quadrilateral, counter-clockwise: four sorted angles on a random ellipse.
ConvexQuad random_convex_quad(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (;;) {
    std::array<double, 4> angles;
    for (double& a : angles) a = 2.0 * M_PI * u(rng);
    std::sort(angles.begin(), angles.end());
    const Eigen::Vector2d centre(20.0 * u(rng) - 10.0, 60.0 * u(rng) - 30.0);
    const double rx = 0.5 + 4.0 * u(rng), rz = 0.5 + 6.0 * u(rng);
    std::array<Eigen::Vector2d, 4> corners;
    for (int i = 0; i < 4; ++i) corners[i] = centre + Eigen::Vector2d(rx * std::cos(angles[i]), rz * std::sin(angles[i]));
    ConvexQuad q = ConvexQuad::from_corners(corners);
    if (q.area() > 0.5) return q;  // skip slivers
  }
}

TEST(ConvexQuad, CornersAreInside) {
  std::mt19937 rng(1);
  for (int n = 0; n < 500; ++n) {
    const ConvexQuad q = random_convex_quad(rng);
    for (const Eigen::Vector2d& c : q.corners) EXPECT_TRUE(q.contains(c)) << c.transpose();
  }
}

TEST(ConvexQuad, PointsOnEdgesAreInsideAndJustOutsideAreNot) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 500; ++n) {
    const ConvexQuad q = random_convex_quad(rng);
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d& a = q.corners[i];
      const Eigen::Vector2d& b = q.corners[(i + 1) % 4];
      const Eigen::Vector2d on_edge = a + u(rng) * (b - a);
      EXPECT_TRUE(q.contains(on_edge)) << "edge " << i << " point " << on_edge.transpose();
      const Eigen::Vector2d outward(-q.lines[i].a, -q.lines[i].b);
      EXPECT_FALSE(q.contains(on_edge + 1e-6 * outward)) << "edge " << i;
      EXPECT_EQ(q.first_violated_edge(on_edge + 1e-6 * outward), i);
    }
  }
}

TEST(ConvexQuad, InteriorPointsAreInsideWithPositiveDepth) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 500; ++n) {
    const ConvexQuad q = random_convex_quad(rng);
    EXPECT_TRUE(q.contains(q.centroid()));
    // A convex combination with all weights positive lies strictly inside.
    double w[4], sum = 0;
    for (double& x : w) sum += (x = 0.05 + u(rng));
    Eigen::Vector2d p(0, 0);
    for (int i = 0; i < 4; ++i) p += (w[i] / sum) * q.corners[i];
    EXPECT_TRUE(q.contains(p));
    EXPECT_GT(q.depth(p), 0.0);
    EXPECT_EQ(q.first_violated_edge(p), -1);
  }
}

TEST(ConvexQuad, LinesAreUnitNormalsAndSignedDistancesInMetres) {
  const ConvexQuad q = ConvexQuad::from_corners({Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 0), Eigen::Vector2d(4, 5),
                                                 Eigen::Vector2d(0, 5)});
  for (const EdgeLine& l : q.lines) EXPECT_NEAR(std::hypot(l.a, l.b), 1.0, 1e-15);
  EXPECT_NEAR(q.lines[0].signed_distance({1, 2}), 2.0, 1e-12);   // rear edge z = 0
  EXPECT_NEAR(q.lines[1].signed_distance({1, 2}), 3.0, 1e-12);   // right edge x = 4
  EXPECT_NEAR(q.lines[2].signed_distance({1, 2}), 3.0, 1e-12);   // front edge z = 5
  EXPECT_NEAR(q.lines[3].signed_distance({1, 2}), 1.0, 1e-12);   // left edge x = 0
  EXPECT_NEAR(q.lines[3].signed_distance({-2, 2}), -2.0, 1e-12);
  EXPECT_NEAR(q.area(), 20.0, 1e-12);
}

}  // namespace
}  // namespace surround::dpdm
