#include "surround/camera/pinhole_camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace surround::camera {
namespace {

PinholeCamera make_camera(double pitch, double yaw, double roll, bool distorted = false) {
  Intrinsics in;
  if (distorted) {
    in.k1 = -0.28;
    in.k2 = 0.07;
    in.p1 = 0.0012;
    in.p2 = -0.0008;
    in.k3 = -0.01;
  }
  Extrinsics ex;
  ex.pitch = pitch;
  ex.yaw = yaw;
  ex.roll = roll;
  ex.lateral_offset = 0.2;
  auto cam = PinholeCamera::create(in, ex);
  EXPECT_TRUE(cam.ok()) << cam.status().to_string();
  return *cam;
}

bool inside_image(const PinholeCamera& cam, const Eigen::Vector2d& uv) {
  return uv.x() >= 0 && uv.y() >= 0 && uv.x() < cam.intrinsics().width_px && uv.y() < cam.intrinsics().height_px;
}

struct Pose {
  double pitch, yaw, roll;  // [rad]
};
const Pose kPoses[] = {{0.0, 0.0, 0.0},    {0.02, 0.0, 0.0},  {0.1, 0.05, 0.0}, {-0.03, -0.1, 0.02},
                       {0.05, 0.2, -0.05}, {0.15, -0.3, 0.1}, {0.0, 0.0, 0.08}};

TEST(PinholeCamera, GroundPointInvertsProjectFrom5To80MetresAhead) {
  for (bool distorted : {false, true}) {
    for (const Pose& pose : kPoses) {
      const PinholeCamera cam = make_camera(pose.pitch, pose.yaw, pose.roll, distorted);
      const PinholeCamera ideal = make_camera(pose.pitch, pose.yaw, pose.roll, false);
      int checked = 0;
      for (double z = 5.0; z <= 80.0; z += 2.5) {
        for (double x = -8.0; x <= 8.0; x += 1.0) {
          auto uv = cam.project(x, z, 0.0);
          ASSERT_TRUE(uv.has_value()) << "x=" << x << " z=" << z;
          // Far outside the image the plumb-bob polynomial folds back and is not invertible (nor
          // calibrated); keep the points an ideal lens would show.
          if (distorted && !inside_image(ideal, *ideal.project(x, z, 0.0))) continue;
          auto ground = cam.ground_point(uv->x(), uv->y());
          ASSERT_TRUE(ground.has_value()) << "x=" << x << " z=" << z << " distorted=" << distorted;
          EXPECT_NEAR(ground->x(), x, 1e-6) << "pitch=" << pose.pitch << " yaw=" << pose.yaw << " roll=" << pose.roll;
          EXPECT_NEAR(ground->y(), z, 1e-6) << "pitch=" << pose.pitch << " yaw=" << pose.yaw << " roll=" << pose.roll;
          ++checked;
        }
      }
      EXPECT_GT(checked, 50);
    }
  }
}

TEST(PinholeCamera, DefaultConstructedCameraHasTheDefaultPose) {
  const PinholeCamera by_default;
  const PinholeCamera explicit_defaults(Intrinsics{}, Extrinsics{});
  auto a = by_default.project(-1.8, 10.0, 0.0);
  auto b = explicit_defaults.project(-1.8, 10.0, 0.0);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
  EXPECT_GT(a->y(), by_default.horizon_row_px() + 10.0);  // a ground point 10 m ahead is well below the horizon
}

TEST(PinholeCamera, LevelCameraProjectsKnownAnswer) {
  const PinholeCamera cam = make_camera(0.0, 0.0, 0.0);
  const auto& ex = cam.extrinsics();
  // A ground point straight ahead of the camera: u = cx, v = cy + fy * height / depth.
  auto uv = cam.project(ex.lateral_offset, ex.forward_offset + 20.0, 0.0);
  ASSERT_TRUE(uv.has_value());
  EXPECT_NEAR(uv->x(), cam.intrinsics().cx_px, 1e-9);
  EXPECT_NEAR(uv->y(), cam.intrinsics().cy_px + cam.intrinsics().fy_px * ex.height / 20.0, 1e-9);
  // A point to the right of the camera appears right of the centre.
  auto right = cam.project(ex.lateral_offset + 2.0, ex.forward_offset + 20.0, ex.height);
  ASSERT_TRUE(right.has_value());
  EXPECT_NEAR(right->x(), cam.intrinsics().cx_px + cam.intrinsics().fx_px * 2.0 / 20.0, 1e-9);
  EXPECT_NEAR(right->y(), cam.intrinsics().cy_px, 1e-9);
}

TEST(PinholeCamera, AngleSignsFollowTheDocumentedConventions) {
  const PinholeCamera level = make_camera(0.0, 0.0, 0.0);
  EXPECT_NEAR(level.horizon_row_px(), level.intrinsics().cy_px, 1e-9);
  // Pitched down: the horizon moves up the image.
  EXPECT_LT(make_camera(0.05, 0.0, 0.0).horizon_row_px(), level.intrinsics().cy_px);
  // Looking left: a point straight ahead appears right of the centre.
  const PinholeCamera left = make_camera(0.0, 0.1, 0.0);
  auto ahead = left.project(left.extrinsics().lateral_offset, 50.0, left.extrinsics().height);
  ASSERT_TRUE(ahead.has_value());
  EXPECT_GT(ahead->x(), left.intrinsics().cx_px);
  // Rolled clockwise from behind: the right side of the world appears higher.
  const PinholeCamera rolled = make_camera(0.0, 0.0, 0.05);
  auto far_right = rolled.project(30.0, 200.0, rolled.extrinsics().height);
  auto far_left = rolled.project(-30.0, 200.0, rolled.extrinsics().height);
  ASSERT_TRUE(far_right && far_left);
  EXPECT_LT(far_right->y(), far_left->y());
}

TEST(PinholeCamera, HorizonRowIsWhereAFarPointProjects) {
  for (bool distorted : {false, true}) {
    for (const Pose& pose : kPoses) {
      if (pose.roll != 0.0) continue;  // with roll the horizon is tilted; its row is quoted at the centre column
      const PinholeCamera cam = make_camera(pose.pitch, pose.yaw, 0.0, distorted);
      const auto& ex = cam.extrinsics();
      // Far along the camera's viewing direction, at the camera's own height: the ray is horizontal.
      const double distance = 1e7;  // [m]
      auto uv = cam.project(ex.lateral_offset - std::sin(ex.yaw) * distance,
                            ex.forward_offset + std::cos(ex.yaw) * distance, ex.height);
      ASSERT_TRUE(uv.has_value());
      EXPECT_NEAR(uv->y(), cam.horizon_row_px(), 1e-3) << "pitch=" << pose.pitch << " yaw=" << pose.yaw;
      // And a ground point far ahead approaches the horizon from below.
      auto ground =
          cam.project(ex.lateral_offset - std::sin(ex.yaw) * 1e4, ex.forward_offset + std::cos(ex.yaw) * 1e4, 0.0);
      ASSERT_TRUE(ground.has_value());
      EXPECT_GT(ground->y(), cam.horizon_row_px());
      EXPECT_NEAR(ground->y(), cam.horizon_row_px(), 0.1);
    }
  }
}

TEST(PinholeCamera, PixelsAboveTheHorizonHaveNoGroundPoint) {
  const PinholeCamera cam = make_camera(0.02, 0.0, 0.0);
  EXPECT_FALSE(cam.ground_point(cam.intrinsics().cx_px, cam.horizon_row_px() - 5.0).has_value());
  EXPECT_TRUE(cam.ground_point(cam.intrinsics().cx_px, cam.horizon_row_px() + 5.0).has_value());
}

TEST(PinholeCamera, PointBehindTheCameraDoesNotProject) {
  const PinholeCamera cam = make_camera(0.02, 0.0, 0.0);
  EXPECT_FALSE(cam.project(0.0, -10.0, 0.0).has_value());
  EXPECT_FALSE(cam.project(0.0, cam.extrinsics().forward_offset, 1.0).has_value());  // in the camera's plane
  EXPECT_FALSE(cam.project(0.0, cam.extrinsics().forward_offset + 0.05, cam.extrinsics().height).has_value());
  EXPECT_TRUE(cam.project(0.0, cam.extrinsics().forward_offset + 1.0, cam.extrinsics().height).has_value());
}

TEST(PinholeCamera, CreateRejectsInvalidFieldsNamingThem) {
  Intrinsics in;
  in.fx_px = -1;
  auto bad_focal = PinholeCamera::create(in, Extrinsics{});
  ASSERT_FALSE(bad_focal.ok());
  EXPECT_NE(bad_focal.status().message().find("fx_px"), std::string::npos) << bad_focal.status().message();
  Extrinsics ex;
  ex.pitch = 2.0;
  auto bad_pitch = PinholeCamera::create(Intrinsics{}, ex);
  ASSERT_FALSE(bad_pitch.ok());
  EXPECT_NE(bad_pitch.status().message().find("extrinsics.pitch"), std::string::npos);
  ex = Extrinsics{};
  ex.height = std::nan("");
  EXPECT_FALSE(PinholeCamera::create(Intrinsics{}, ex).ok());
}

TEST(PinholeCamera, YamlRoundTripPreservesEveryField) {
  Intrinsics in{1280, 720, 1000.125, 1001.5, 640.25, 359.75, -0.1234567890123, 0.0321, 0.000123, -0.000456, 0.00789};
  Extrinsics ex{1.4142135623730951, 1.7320508075688772, -0.123456789, 0.031415926535, -0.0271828, 0.0123456789};
  auto cam = PinholeCamera::create(in, ex);
  ASSERT_TRUE(cam.ok());
  const std::string path = (std::filesystem::temp_directory_path() / "surround_camera_roundtrip.yaml").string();
  ASSERT_TRUE(cam->save(path).ok());
  auto loaded = PinholeCamera::load(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status().to_string();
  const Intrinsics& a = loaded->intrinsics();
  EXPECT_EQ(a.width_px, in.width_px);
  EXPECT_EQ(a.height_px, in.height_px);
  EXPECT_EQ(a.fx_px, in.fx_px);
  EXPECT_EQ(a.fy_px, in.fy_px);
  EXPECT_EQ(a.cx_px, in.cx_px);
  EXPECT_EQ(a.cy_px, in.cy_px);
  EXPECT_EQ(a.k1, in.k1);
  EXPECT_EQ(a.k2, in.k2);
  EXPECT_EQ(a.p1, in.p1);
  EXPECT_EQ(a.p2, in.p2);
  EXPECT_EQ(a.k3, in.k3);
  const Extrinsics& b = loaded->extrinsics();
  EXPECT_EQ(b.height, ex.height);
  EXPECT_EQ(b.forward_offset, ex.forward_offset);
  EXPECT_EQ(b.lateral_offset, ex.lateral_offset);
  EXPECT_EQ(b.pitch, ex.pitch);
  EXPECT_EQ(b.yaw, ex.yaw);
  EXPECT_EQ(b.roll, ex.roll);
}

TEST(PinholeCamera, AbsentYamlKeysKeepTheDefaults) {
  auto cam = PinholeCamera::from_yaml("intrinsics:\n  fx_px: 800\n");
  ASSERT_TRUE(cam.ok()) << cam.status().to_string();
  EXPECT_EQ(cam->intrinsics().fx_px, 800.0);
  EXPECT_EQ(cam->intrinsics().fy_px, Intrinsics{}.fy_px);
  EXPECT_EQ(cam->extrinsics().height, Extrinsics{}.height);
}

TEST(PinholeCamera, BadYamlValueErrorNamesTheKey) {
  auto negative = PinholeCamera::from_yaml("intrinsics:\n  fx_px: -1\n", "calib.yaml");
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.status().message().find("intrinsics.fx_px = -1 is out of range"), std::string::npos)
      << negative.status().message();
  EXPECT_NE(negative.status().message().find("calib.yaml"), std::string::npos);

  auto not_a_number = PinholeCamera::from_yaml("extrinsics:\n  pitch: steep\n");
  ASSERT_FALSE(not_a_number.ok());
  EXPECT_NE(not_a_number.status().message().find("extrinsics.pitch"), std::string::npos);

  auto typo = PinholeCamera::from_yaml("extrinsics:\n  hieght: 1.2\n");
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.status().message().find("extrinsics.hieght"), std::string::npos) << typo.status().message();

  auto missing = PinholeCamera::load("/nonexistent/dir/calib.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("/nonexistent/dir/calib.yaml"), std::string::npos);
}

}  // namespace
}  // namespace surround::camera
