#include "surround/hud/hud_renderer.hpp"

#include <gtest/gtest.h>

namespace surround::hud {
namespace {

camera::PinholeCamera level_camera() {
  camera::Extrinsics ex;
  ex.pitch = 0.0;
  return camera::PinholeCamera(camera::Intrinsics{}, ex);  // 704x480, f = 600 px
}

TrackedObject track_ahead(double z, int lane_index) {
  TrackedObject t;
  t.track_id = 4;
  t.position = {0.0, z};
  t.velocity = {0.0, 25.0};
  t.lane_index = lane_index;
  t.confirmed = true;
  return t;
}

cv::Vec3b pixel(const cv::Mat& image, cv::Point2d p) { return image.at<cv::Vec3b>(cvRound(p.y), cvRound(p.x)); }

cv::Vec3b as_vec(const cv::Scalar& s) {
  return {static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2])};
}

TEST(HudRenderer, OutputIsCameraPlusPanelWideAndCameraHigh) {
  HudParams params;
  const PerceptionResult empty;
  HudRenderer with_camera(params, level_camera());
  cv::Mat image(300, 400, CV_8UC3, cv::Scalar(90, 90, 90));
  EXPECT_EQ(with_camera.render(image, empty).size(), cv::Size(400 + params.panel_width_px, 300));
  // No image: the camera's size.
  EXPECT_EQ(with_camera.render(cv::Mat(), empty).size(), cv::Size(704 + params.panel_width_px, 480));
  // Neither image nor camera: the placeholder size.
  params.panel_width_px = 200;
  HudRenderer without_camera(params, std::nullopt);
  const cv::Mat out = without_camera.render(cv::Mat(), empty);
  EXPECT_EQ(out.size(), cv::Size(704 + 200, 480));
  EXPECT_EQ(out.type(), CV_8UC3);
  // A grey input is accepted.
  EXPECT_EQ(without_camera.render(cv::Mat(120, 160, CV_8UC1, cv::Scalar(50)), empty).size(), cv::Size(360, 120));
}

TEST(HudRenderer, LaneColoursAreDistinctPerLaneIndex) {
  const int lanes[] = {kLaneUnknown, -2, -1, 0, 1, 2};
  for (int a : lanes) {
    for (int b : lanes) {
      if (a != b) {
        EXPECT_NE(lane_color(a), lane_color(b)) << a << " vs " << b;
      }
    }
  }
  EXPECT_EQ(lane_color(kLaneUnknown), lane_color(57));  // anything unexpected is grey too
}

TEST(HudRenderer, CameraVehiclesAreThickBoxesInTheirLaneColourOverThinDetections) {
  PerceptionResult r;
  const int lanes[] = {-2, -1, 0, 1, 2, kLaneUnknown};
  for (int i = 0; i < 6; ++i) {
    ImageVehicle v;
    v.track_id = i;
    v.left_px = 20 + 110 * i;
    v.top_px = 300;
    v.width_px = 80;
    v.height_px = 60;
    v.lane_index = lanes[i];
    r.vehicles.push_back(v);
    ImageDetection d;  // the detection of the same vehicle, slightly off
    d.left_px = v.left_px + 1;
    d.top_px = v.top_px + 1;
    d.width_px = v.width_px;
    d.height_px = v.height_px;
    d.track_id = i;
    r.detections.push_back(d);
  }
  ImageDetection raw;  // not a vehicle
  raw.left_px = 300;
  raw.top_px = 100;
  raw.width_px = 60;
  raw.height_px = 40;
  r.detections.push_back(raw);
  const cv::Mat image(480, 704, CV_8UC3, cv::Scalar(90, 90, 90));
  for (const auto& camera : {std::optional<camera::PinholeCamera>(level_camera()), std::optional<camera::PinholeCamera>()}) {
    const cv::Mat out = HudRenderer(HudParams{}, camera).render(image, r);
    for (const ImageVehicle& v : r.vehicles) {
      // Bottom edge, 3 px thick: every row of it has the lane colour (the detection's 1 px line is under it).
      const double u = v.left_px + v.width_px / 2, bottom = v.top_px + v.height_px;
      for (double dv : {-1.0, 0.0, 1.0}) {
        EXPECT_EQ(pixel(out, {u, bottom + dv}), as_vec(lane_color(v.lane_index))) << "lane " << v.lane_index;
      }
    }
    // The raw detection: a thin line, the image just inside it.
    // (cv::rectangle's last row is top + height - 1.)
    const double last_row = raw.top_px + raw.height_px - 1;
    EXPECT_NE(pixel(out, {raw.left_px + 30, last_row}), pixel(image, {0, 0}));
    EXPECT_EQ(pixel(out, {raw.left_px + 30, last_row - 1}), pixel(image, {0, 0}));
  }
}

TEST(HudRenderer, ACameraVehiclesOwnTrackIsNotDrawnTwiceInTheCameraView) {
  HudRenderer hud(HudParams{}, level_camera());
  const cv::Mat image(480, 704, CV_8UC3, cv::Scalar(90, 90, 90));
  PerceptionResult r;
  TrackedObject t = track_ahead(20.0, 0);
  t.track_id = 0x40000000u + 3u;  // core/fusion's camera-only track of image track 3
  r.tracks.push_back(t);
  const cv::Mat as_track = hud.render(image, r);  // no vehicle 3: drawn as a track
  ImageVehicle v;
  v.track_id = 3;
  v.left_px = 10;
  v.top_px = 10;
  v.width_px = 20;
  v.height_px = 20;
  v.lane_index = 0;
  r.vehicles.push_back(v);
  const cv::Mat as_vehicle = hud.render(image, r);
  const auto rear = hud.camera_pixel(0.0, 20.0 - t.length / 2, 0.0, image.size());
  ASSERT_TRUE(rear.has_value());
  EXPECT_EQ(pixel(as_track, *rear), as_vec(lane_color(0)));
  EXPECT_EQ(pixel(as_vehicle, *rear), pixel(image, {0, 0}));  // no 3D box over the road
  // The panel still shows it.
  const cv::Point2d in_panel = hud.panel_pixel(0.0, 20.0, image.size());
  EXPECT_EQ(pixel(as_vehicle, in_panel), pixel(as_track, in_panel));
}

TEST(HudRenderer, TrackAheadIsDrawnInItsLaneColourInCameraViewAndPanel) {
  HudRenderer hud(HudParams{}, level_camera());
  const cv::Mat image(480, 704, CV_8UC3, cv::Scalar(100, 100, 100));
  PerceptionResult without;
  PerceptionResult with;
  with.tracks.push_back(track_ahead(20.0, 0));
  const cv::Mat before = hud.render(image, without);
  const cv::Mat after = hud.render(image, with);
  const cv::Size view = hud.camera_view_size(image);
  const TrackedObject& t = with.tracks[0];

  // Camera view: the box's bottom rear edge passes through the projection of its midpoint.
  auto rear = hud.camera_pixel(0.0, t.position.y() - t.length / 2.0, 0.0, view);
  ASSERT_TRUE(rear.has_value());
  EXPECT_EQ(pixel(after, *rear), as_vec(lane_color(0)));
  EXPECT_NE(pixel(before, *rear), pixel(after, *rear));
  // Above the box's centre the translucent fill tints the image toward the lane colour (red).
  auto centre = hud.camera_pixel(0.0, t.position.y() - t.length / 2.0, 0.75, view);
  ASSERT_TRUE(centre.has_value());
  const cv::Vec3b tinted = pixel(after, *centre);
  EXPECT_GT(tinted[2], 120);
  EXPECT_LT(tinted[0], 100);

  // Panel: the rectangle is filled with the lane colour (the rear quarter is clear of the arrow).
  const cv::Point2d in_panel = hud.panel_pixel(0.0, t.position.y() - t.length / 4.0, view);
  EXPECT_GT(in_panel.x, view.width);
  EXPECT_EQ(pixel(after, in_panel), as_vec(lane_color(0)));
  EXPECT_NE(pixel(before, in_panel), pixel(after, in_panel));

  // The same track in the right lane takes the right lane's colour.
  with.tracks[0].lane_index = 1;
  EXPECT_EQ(pixel(hud.render(image, with), in_panel), as_vec(lane_color(1)));
}

TEST(HudRenderer, FootprintModeDrawsTheGroundRectangleOnly) {
  HudParams params;
  params.draw_boxes_3d = false;
  HudRenderer hud(params, level_camera());
  PerceptionResult result;
  result.tracks.push_back(track_ahead(20.0, -1));
  const cv::Mat out = hud.render(cv::Mat(), result);
  const cv::Size view = hud.camera_view_size(cv::Mat());
  auto rear = hud.camera_pixel(0.0, 20.0 - 2.25, 0.0, view);
  auto top = hud.camera_pixel(0.9, 20.0 - 2.25, 1.5, view);
  ASSERT_TRUE(rear && top);
  EXPECT_EQ(pixel(out, *rear), as_vec(lane_color(-1)));
  EXPECT_NE(pixel(out, *top), as_vec(lane_color(-1)));  // no top edge
}

TEST(HudRenderer, CellsAreGreenWhereDrivableAndRedWhereNot) {
  HudRenderer hud(HudParams{}, std::nullopt);
  PerceptionResult result;
  auto cell = [](int lane, double x0, double x1, double z0, double z1, double p) {
    DrivabilityCell c;
    c.lane = lane;
    c.row = 3;
    c.corners = {Eigen::Vector2d(x0, z0), Eigen::Vector2d(x1, z0), Eigen::Vector2d(x1, z1), Eigen::Vector2d(x0, z1)};
    c.probability_drivable = p;
    return c;
  };
  result.cells.push_back(cell(-1, -5.4, -1.8, 30.0, 40.0, 1.0));
  result.cells.push_back(cell(1, 1.8, 5.4, 30.0, 40.0, 0.0));
  const cv::Mat out = hud.render(cv::Mat(), result);
  const cv::Size view = hud.camera_view_size(cv::Mat());
  const cv::Vec3b drivable = pixel(out, hud.panel_pixel(-3.6, 35.0, view));
  const cv::Vec3b blocked = pixel(out, hud.panel_pixel(3.6, 35.0, view));
  EXPECT_GT(drivable[1], drivable[2] + 60) << drivable;  // green over red
  EXPECT_LT(drivable[0], 60);
  EXPECT_GT(blocked[2], blocked[1] + 60) << blocked;  // red over green
  EXPECT_LT(blocked[0], 60);
  // Semi-transparent: not the pure colours.
  EXPECT_LT(drivable[1], 255);
  EXPECT_LT(blocked[2], 255);
}

TEST(HudRenderer, LanesAndRecommendationsAndTruthChangeTheImage) {
  HudRenderer hud(HudParams{}, level_camera());
  const PerceptionResult empty;
  PerceptionResult result;
  for (auto [position, offset, marking] :
       {std::tuple{BoundaryPosition::kEgoLeft, -1.8, MarkingType::kDashed},
        std::tuple{BoundaryPosition::kEgoRight, 1.8, MarkingType::kSolid},
        std::tuple{BoundaryPosition::kRightOfRightLane, 5.4, MarkingType::kBottsDots},
        std::tuple{BoundaryPosition::kLeftOfLeftLane, -5.4, MarkingType::kNotDetected}}) {
    LaneEstimate lane;
    lane.boundary.position = position;
    lane.boundary.lateral_offset = offset;
    lane.boundary.marking = marking;
    result.lanes.push_back(lane);
  }
  const cv::Size view = hud.camera_view_size(cv::Mat());
  const cv::Mat base = hud.render(cv::Mat(), empty);
  const cv::Mat lanes = hud.render(cv::Mat(), result);
  // The solid right boundary at 10 m is drawn in both views; the undetected one is not.
  auto solid = hud.camera_pixel(1.8, 10.0, 0.0, view);
  ASSERT_TRUE(solid.has_value());
  EXPECT_NE(pixel(base, *solid), pixel(lanes, *solid));
  EXPECT_NE(pixel(base, hud.panel_pixel(1.8, 15.0, view)), pixel(lanes, hud.panel_pixel(1.8, 15.0, view)));
  auto undetected = hud.camera_pixel(-5.4, 10.0, 0.0, view);
  ASSERT_TRUE(undetected.has_value());
  EXPECT_EQ(pixel(base, *undetected), pixel(lanes, *undetected));

  Recommendation left;
  left.side = Side::kLeft;
  left.valid = true;
  left.acceleration = 0.8;
  left.timing = 2.1;
  Recommendation right;
  right.side = Side::kRight;
  EXPECT_EQ(recommendation_text(left), "a=+0.8 m/s^2 t=2.1 s");
  EXPECT_EQ(recommendation_text(right), "blocked");
  PerceptionResult advised;
  advised.recommendations = {left, right};
  EXPECT_GT(cv::norm(hud.render(cv::Mat(), advised), base, cv::NORM_L1), 0.0);

  std::vector<drive::VehicleTruth> truth(1);
  truth[0].position = {3.6, 30.0};
  const cv::Mat with_truth = hud.render(cv::Mat(), empty, &truth);
  const cv::Point2d rear_edge = hud.panel_pixel(3.6, 30.0 - truth[0].length / 2.0, view);
  EXPECT_GT(cv::norm(with_truth(cv::Rect(cvRound(rear_edge.x) - 3, cvRound(rear_edge.y) - 3, 7, 7)),
                     base(cv::Rect(cvRound(rear_edge.x) - 3, cvRound(rear_edge.y) - 3, 7, 7)), cv::NORM_L1),
            0.0);
}

TEST(HudRenderer, ImageOfAnotherSizeThanTheCalibrationIsScaled) {
  HudRenderer hud(HudParams{}, level_camera());
  auto full = hud.camera_pixel(0.0, 20.0, 0.0, {704, 480});
  auto half = hud.camera_pixel(0.0, 20.0, 0.0, {352, 240});
  ASSERT_TRUE(full && half);
  EXPECT_NEAR(half->x, full->x / 2, 1e-9);
  EXPECT_NEAR(half->y, full->y / 2, 1e-9);
  EXPECT_FALSE(hud.camera_pixel(0.0, -5.0, 0.0, {704, 480}).has_value());
}

TEST(HudParams, ValidateAndConfigNameTheKey) {
  HudParams params;
  EXPECT_TRUE(params.validate().ok());
  params.panel_half_width = -1;
  Status s = params.validate();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("hud.panel_half_width"), std::string::npos) << s.message();

  auto cfg = ConfigReader::from_string("hud:\n  panel_width_px: 400\n  cell_alpha: 2\n");
  ASSERT_TRUE(cfg.ok());
  HudParams read;
  ConfigReader section = cfg->section("hud");
  read_hud_params(section, read);
  EXPECT_EQ(read.panel_width_px, 400);
  Status finish = cfg->finish();
  ASSERT_FALSE(finish.ok());
  EXPECT_NE(finish.message().find("hud.cell_alpha = 2 is out of range"), std::string::npos) << finish.message();
}

}  // namespace
}  // namespace surround::hud
