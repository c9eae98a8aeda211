#include "surround/lane/road_model.hpp"

#include <gtest/gtest.h>

#include <random>

namespace surround::lane {
namespace {

TEST(RoadModel, RansacRecoversAParabolaWithFortyPercentOutliers) {
  const double a = -1.8, b = 0.02, C = 4e-4;  // X(Z) = a + b Z + C Z^2  (Eq. 5.5)
  std::mt19937 gen(7);
  std::normal_distribution<double> noise(0.0, 0.03);
  std::uniform_real_distribution<double> uz(6.0, 40.0), ux(-4.0, 1.0);
  std::vector<MarkingPoint> pts;
  for (int i = 0; i < 300; ++i) {
    const double z = uz(gen);
    if (i % 5 < 2) pts.push_back({ux(gen), z, 10.0, 0});  // 40 % outliers, spread over the band
    else pts.push_back({a + b * z + C * z * z + noise(gen), z, 10.0, 0});
  }
  std::mt19937 rng(1);
  RansacOptions o;
  o.iterations = 100;
  RoadFit fit = fit_road_model(pts, 1, o, rng);
  ASSERT_TRUE(fit.valid);
  // The fitted curve stays on the true one over the whole range (noise 3 cm, 40 % outliers) ...
  double worst = 0;
  for (double z = 6; z <= 40; z += 0.5) worst = std::max(worst, std::abs(fit.boundaries[0].x(z, fit.C) - (a + b * z + C * z * z)));
  EXPECT_LT(worst, 0.06);
  EXPECT_NEAR(fit.C, C, 1.5e-4);
  EXPECT_GE(fit.boundaries[0].inliers, 170);  // nearly all 180 inliers
  EXPECT_LT(fit.boundaries[0].inliers, 200);  // and hardly any outlier
}

TEST(RoadModel, JointFitSharesTheCurvatureOfBothBoundaries) {
  const double phi = 0.2, W = 3.6, bl = 0.01, br = 0.015, C = -3e-4;
  std::mt19937 gen(3);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<MarkingPoint> pts;
  for (double z = 6; z < 40; z += 0.25) {
    pts.push_back({phi - W / 2 + bl * z + C * z * z + noise(gen), z, 5.0, 0});
    if (z < 20) pts.push_back({phi + W / 2 + br * z + C * z * z + noise(gen), z, 5.0, 1});  // shorter right side
  }
  std::mt19937 rng(1);
  RoadFit fit = fit_road_model(pts, 2, RansacOptions{}, rng);
  ASSERT_TRUE(fit.boundaries[0].valid && fit.boundaries[1].valid);
  EXPECT_NEAR(fit.boundaries[0].a, phi - W / 2, 0.03);
  EXPECT_NEAR(fit.boundaries[1].a, phi + W / 2, 0.05);
  EXPECT_NEAR(fit.C, C, 5e-5);
}

TEST(RoadModel, TooFewPointsGiveNoFit) {
  std::vector<MarkingPoint> pts = {{0, 10, 1, 0}, {0, 12, 1, 0}, {0, 14, 1, 0}};
  std::mt19937 rng(1);
  EXPECT_FALSE(fit_road_model(pts, 1, RansacOptions{}, rng).valid);
}

TEST(RoadModel, IsDeterministicForAGivenSeed) {
  std::vector<MarkingPoint> pts;
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 100; ++i) pts.push_back({i % 2 ? 1.5 + 0.01 * i : u(gen), 6.0 + 0.3 * i, 1.0, 0});
  std::mt19937 r1(9), r2(9);
  const RoadFit a = fit_road_model(pts, 1, RansacOptions{}, r1);
  const RoadFit b = fit_road_model(pts, 1, RansacOptions{}, r2);
  EXPECT_EQ(a.boundaries[0].a, b.boundaries[0].a);
  EXPECT_EQ(a.C, b.C);
}

}  // namespace
}  // namespace surround::lane
