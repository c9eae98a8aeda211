// The comma2k19 CSV readers (good and malformed rows), the radar/CAN conversion's conventions,
// and the run summary on a hand-made run.
#include "surround/datasets/comma2k19.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/datasets/temp_dir.hpp"

namespace surround::datasets {
namespace {

using ::testing::HasSubstr;

const char* kRadarHeader = "t_boot_s,forward_dist_m,left_dist_m,rel_speed_mps,nan1,nan2,can_address,new_track\n";

TEST(Comma2k19Radar, ParsesRowsInAnyColumnOrder) {
  auto rows = parse_comma2k19_radar(std::string(kRadarHeader) + "100.5,29.3,-0.5,3.875,,,530,0\n100.55,18.26,2.88,-1.5,,,532,1\n",
                                    "radar.csv");
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_DOUBLE_EQ((*rows)[0].forward_dist, 29.3);
  EXPECT_DOUBLE_EQ((*rows)[0].left_dist, -0.5);
  EXPECT_DOUBLE_EQ((*rows)[0].rel_speed, 3.875);
  EXPECT_EQ((*rows)[0].address, 530);
  EXPECT_TRUE((*rows)[1].new_track);
  auto reordered = parse_comma2k19_radar(
      "can_address,new_track,t_boot_s,left_dist_m,forward_dist_m,rel_speed_mps\n531,0,7.0,1.0,40.0,0.5\n", "r.csv");
  ASSERT_TRUE(reordered.ok()) << reordered.status().message();
  EXPECT_DOUBLE_EQ((*reordered)[0].forward_dist, 40.0);
}

TEST(Comma2k19Radar, MalformedRowsNameFileLineAndField) {
  const std::string h = kRadarHeader;
  auto text = parse_comma2k19_radar(h + "100.5,far,-0.5,3.8,,,530,0\n", "radar.csv");
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.status().code(), StatusCode::kDataLoss);
  EXPECT_THAT(text.status().message(), HasSubstr("radar.csv line 2: forward_dist_m = 'far' is not a number"));
  auto address = parse_comma2k19_radar(h + "100.5,29,-0.5,3.8,,,608,0\n", "radar.csv");
  ASSERT_FALSE(address.ok());
  EXPECT_THAT(address.status().message(), HasSubstr("can_address = 608 is not a radar track id"));
  auto fields = parse_comma2k19_radar(h + "100.5,29,-0.5\n", "radar.csv");
  ASSERT_FALSE(fields.ok());
  EXPECT_THAT(fields.status().message(), HasSubstr("radar.csv line 2: 3 fields, the header has 8"));
  auto backwards = parse_comma2k19_radar(h + "100.5,29,0,0,,,530,0\n100.4,29,0,0,,,531,0\n", "radar.csv");
  ASSERT_FALSE(backwards.ok());
  EXPECT_THAT(backwards.status().message(), HasSubstr("radar.csv line 3: t_boot_s"));
  auto header = parse_comma2k19_radar("t_boot_s,forward_dist_m\n1,2\n", "radar.csv");
  ASSERT_FALSE(header.ok());
  EXPECT_THAT(header.status().message(), HasSubstr("radar.csv line 1: the header has no column 'left_dist_m'"));
}

TEST(Comma2k19Series, ReadsTheNamedColumn) {
  auto s = parse_comma2k19_series("t_boot_s,speed_mps\n1.0,7.5\n1.01,7.6\n", "speed_mps", "s.csv");
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s->size(), 2u);
  EXPECT_DOUBLE_EQ((*s)[1].value, 7.6);
  auto missing = parse_comma2k19_series("t_boot_s,speed_mps\n1.0,7.5\n", "w_down_rads", "s.csv");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.status().message(), HasSubstr("no column 'w_down_rads'"));
}

Comma2k19Log small_log() {
  Comma2k19Log log;
  // Two radar cycles 50 ms apart, two slots each; a lead 29.3 m ahead slightly left, one to the right.
  log.radar = {{10.000, 29.3, 0.5, 3.9, 530, false},
               {10.002, 18.0, -3.0, -1.5, 532, false},
               {10.050, 29.5, 0.5, 3.9, 530, false},
               {10.051, 17.9, -3.0, -1.5, 532, false}};
  log.speed = {{10.0, 20.0}, {10.5, 21.0}};
  log.steering_wheel = {{10.0, 15.0}};
  log.yaw_rate = {{9.9, 0.02}, {10.1, 0.04}};
  return log;
}

TEST(Comma2k19Convert, RadarLeftIsNegativeXAndForwardIsShiftedToTheEgoOrigin) {
  Comma2k19ImportParams params;
  params.radar_forward_offset = 0.9;
  auto d = convert_comma2k19(small_log(), params);
  ASSERT_TRUE(d.ok()) << d.status().message();
  ASSERT_EQ(d->scans.size(), 2u);  // grouped per cycle
  const ObjectScan& s = d->scans[0];
  EXPECT_EQ(s.kind, SensorKind::kRadar);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_DOUBLE_EQ(s.objects[0].position.x(), -0.5);  // 0.5 m LEFT -> x = -0.5
  EXPECT_DOUBLE_EQ(s.objects[0].position.y(), 30.2);
  EXPECT_DOUBLE_EQ(s.objects[1].position.x(), 3.0);
  ASSERT_TRUE(s.objects[0].relative_velocity.has_value());
  EXPECT_DOUBLE_EQ(s.objects[0].relative_velocity->y(), 3.9);
  EXPECT_DOUBLE_EQ(s.objects[0].relative_velocity->x(), 0.0);
  // Times from the earliest record of the log (the gyro's 9.9 s); a scan at its cycle's last message.
  EXPECT_EQ(s.timestamp_ns, 102'000'000);
  EXPECT_EQ(d->scans[1].timestamp_ns, 151'000'000);
  params.radar_velocity = false;
  auto without = convert_comma2k19(small_log(), params);
  ASSERT_TRUE(without.ok());
  EXPECT_FALSE(without->scans[0].objects[0].relative_velocity.has_value());
}

TEST(Comma2k19Convert, CanHasSpeedInterpolatedYawRateAndRoadWheelAngle) {
  Comma2k19ImportParams params;
  params.steering_ratio = 15.0;
  auto d = convert_comma2k19(small_log(), params);
  ASSERT_TRUE(d.ok());
  ASSERT_EQ(d->can.size(), 2u);
  EXPECT_DOUBLE_EQ(d->can[0].speed, 20.0);
  EXPECT_NEAR(d->can[0].yaw_rate, 0.03, 1e-12);                  // halfway between the gyro samples
  EXPECT_NEAR(d->can[0].steering_angle, 1.0 * 3.14159265358979 / 180.0, 1e-9);  // 15 deg wheel / 15
  EXPECT_NEAR(d->can[0].longitudinal_acceleration, 1.0, 1e-9);  // 20 -> 21 m/s over 0.5 s, +-0.25 s window
}

TEST(Comma2k19Read, GyroAboutDownBecomesLeftPositiveYawRate) {
  testing::TempDir dir("comma");
  dir.write("csv_derived/can_radar_tracks.csv", std::string(kRadarHeader) + "1.0,30,0,0,,,530,0\n");
  dir.write("csv_derived/can_speed.csv", "t_boot_s,speed_mps\n1.0,20\n");
  dir.write("csv_derived/can_steering_angle.csv", "t_boot_s,steering_angle_deg\n1.0,0\n");
  dir.write("csv_derived/imu_gyro.csv", "t_boot_s,w_forward_rads,w_right_rads,w_down_rads\n1.0,0,0,-0.05\n");
  auto log = read_comma2k19(dir.path().string());
  ASSERT_TRUE(log.ok()) << log.status().message();
  ASSERT_EQ(log->yaw_rate.size(), 1u);
  EXPECT_DOUBLE_EQ(log->yaw_rate[0].value, 0.05);  // negative about down = turning left
  EXPECT_TRUE(read_comma2k19((dir.path() / "csv_derived").string()).ok());
}

TEST(Comma2k19Read, MissingFilesAreNamed) {
  testing::TempDir dir("comma_missing");
  auto none = read_comma2k19(dir.path().string());
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.status().code(), StatusCode::kNotFound);
  EXPECT_THAT(none.status().message(), HasSubstr("can_radar_tracks.csv"));
  dir.write("csv_derived/can_radar_tracks.csv", std::string(kRadarHeader));
  auto no_speed = read_comma2k19(dir.path().string());
  ASSERT_FALSE(no_speed.ok());
  EXPECT_THAT(no_speed.status().message(), HasSubstr("can_speed.csv"));
}

TEST(Comma2k19Summary, LeadComparisonAndTrackLifeOnAHandMadeRun) {
  std::vector<pipeline::FrameInput> frames(3);
  std::vector<PerceptionResult> results(3);
  for (int i = 0; i < 3; ++i) {
    frames[i].timestamp_ns = i * 100'000'000LL;
    ObjectScan scan{frames[i].timestamp_ns, SensorKind::kRadar, "r", {}};
    ObjectMeasurement lead;
    lead.object_id = 530;
    lead.position = {0.2, 30.0};
    lead.relative_velocity = Eigen::Vector2d(0, 0);
    ObjectMeasurement post;  // stationary: relative speed = -ego speed
    post.object_id = 531;
    post.position = {5.0, 10.0};
    post.relative_velocity = Eigen::Vector2d(0, -20.0);
    scan.objects = {lead, post};
    frames[i].scans.push_back(scan);
    results[i].timestamp_ns = frames[i].timestamp_ns;
    results[i].ego_speed = 20.0;
    TrackedObject t;
    t.track_id = 4;
    t.position = {0.1, 30.5};
    t.lane_index = 0;
    if (i > 0) results[i].tracks.push_back(t);
  }
  const Comma2k19Summary s = summarise_comma2k19_run(frames, results, 1.85, 10);
  EXPECT_EQ(s.frames, 3);
  EXPECT_EQ(s.radar_measurements, 6);
  EXPECT_DOUBLE_EQ(s.radar_objects_per_scan, 2.0);
  EXPECT_EQ(s.radar_stationary_measurements, 3);
  EXPECT_EQ(s.radar_track_ids, 2);
  EXPECT_EQ(s.confirmed_tracks, 1);
  EXPECT_NEAR(s.track_life_max, 0.1, 1e-12);
  EXPECT_EQ(s.frames_with_radar_lead, 3);
  EXPECT_EQ(s.frames_with_track_lead, 2);
  EXPECT_EQ(s.frames_with_both, 2);
  EXPECT_NEAR(s.lead_distance_mean_abs_difference, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(s.lead_same_object_share, 1.0);
}

}  // namespace
}  // namespace surround::datasets
