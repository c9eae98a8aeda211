#include "surround/tracking/multi_object_tracker.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <random>
#include <set>

#include "core/tracking/synthetic_scenario.hpp"
#include "surround/tracking/kalman_filter.hpp"

namespace surround::tracking {
namespace {

using testing::SyntheticScenario;
using testing::WorldObject;

constexpr double kScanPeriod = 0.1;  // [s] 10 Hz sensors
constexpr double kCanPeriod = 0.01;  // [s] 100 Hz CAN

// Feeds CAN up to and including t, then the scan.
struct Runner {
  SyntheticScenario& scenario;
  ego::EgoMotionEstimator ego{};
  double can_time = 0.0;  // [s] next CAN sample

  void can_until(double t) {
    while (can_time <= t + 1e-9) {
      ASSERT_TRUE(ego.add(scenario.can_at(can_time)).ok());
      can_time += kCanPeriod;
    }
  }
};

ObjectMeasurement at(double x, double z) {
  ObjectMeasurement m;
  m.position = Eigen::Vector2d(x, z);
  return m;
}

ObjectScan scan_of(double t, std::vector<ObjectMeasurement> objects, const std::string& sensor = "lidar_front") {
  ObjectScan s;
  s.timestamp_ns = seconds_to_ns(t);
  s.kind = SensorKind::kLidar;
  s.sensor_id = sensor;
  s.objects = std::move(objects);
  return s;
}

TEST(MultiObjectTracker, StationaryObjectSeenFromEgoAt25mpsHasNearZeroAbsoluteVelocity) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    SyntheticScenario scenario(25.0, 0.0, seed);
    scenario.add({.truth_id = 1, .position = {3.5, 70.0}});
    Runner run{scenario, ego::EgoMotionEstimator(), 0.0};
    MultiObjectTracker tracker(TrackerParams{});
    for (int k = 0; k <= 20; ++k) {  // 2 s
      const double t = k * kScanPeriod;
      run.can_until(t);
      ASSERT_TRUE(tracker.process_scan(scenario.scan_at(t, SensorKind::kLidar, "lidar_front", 0.1), run.ego).ok());
    }
    const auto tracks = tracker.tracks_at(seconds_to_ns(2.0), run.ego);
    ASSERT_EQ(tracks.size(), 1u) << "seed " << seed;
    EXPECT_LT(tracks[0].velocity.norm(), 0.3) << "seed " << seed << " v=" << tracks[0].velocity.transpose();
    EXPECT_NEAR((tracks[0].position - Eigen::Vector2d(3.5, 20.0)).norm(), 0.0, 0.3) << "seed " << seed;
  }
}

TEST(MultiObjectTracker, StationaryObjectSeenByRadarFromATurningEgoHasNearZeroAbsoluteVelocity) {
  // Radar reports velocity relative to the ego; the tracker must turn it into over-ground velocity.
  SyntheticScenario scenario(15.0, 0.2, 5);
  scenario.add({.truth_id = 1, .position = {-5.0, 40.0}});
  Runner run{scenario, ego::EgoMotionEstimator(), 0.0};
  MultiObjectTracker tracker(TrackerParams{});
  for (int k = 0; k <= 20; ++k) {
    const double t = k * kScanPeriod;
    run.can_until(t);
    ASSERT_TRUE(tracker.process_scan(scenario.scan_at(t, SensorKind::kRadar, "radar_front", 0.2, 0.1), run.ego).ok());
  }
  const auto tracks = tracker.tracks_at(seconds_to_ns(2.0), run.ego);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT(tracks[0].velocity.norm(), 0.3) << tracks[0].velocity.transpose();
  EXPECT_NEAR((tracks[0].position - scenario.truth_at(2.0)[0].position).norm(), 0.0, 0.3);
}

TEST(MultiObjectTracker, StraightDriveMovesAStationaryTrackByExactlyMinusVdt) {
  TrackerParams params;
  params.confirm_hits = 1;
  MultiObjectTracker tracker(params);
  SyntheticScenario scenario(25.0, 0.0, 1);
  Runner run{scenario, ego::EgoMotionEstimator(), 0.0};
  run.can_until(0.0);
  ASSERT_TRUE(tracker.process_scan(scan_of(0.0, {at(3.5, 40.0)}), run.ego).ok());
  for (double dt : {0.01, 0.1, 0.5, 1.0}) {
    const auto tracks = tracker.tracks_at(seconds_to_ns(dt), run.ego);
    ASSERT_EQ(tracks.size(), 1u);
    EXPECT_NEAR(tracks[0].position.x(), 3.5, 1e-9);
    EXPECT_NEAR(tracks[0].position.y(), 40.0 - 25.0 * dt, 1e-9) << "dt " << dt;
  }
}

TEST(MultiObjectTracker, StationaryTrackFollowsTheTurnOfEq74) {
  TrackerParams params;
  params.confirm_hits = 1;
  params.max_coast = 10.0;
  params.max_position_sigma = 100.0;
  MultiObjectTracker tracker(params);
  const double v = 12.0, omega = 0.4;  // [m/s], [rad/s] a left turn of radius 30 m
  SyntheticScenario scenario(v, omega, 1);
  Runner run{scenario, ego::EgoMotionEstimator(), 0.0};
  run.can_until(0.0);
  const Eigen::Vector2d p0(6.0, 25.0);
  ASSERT_TRUE(tracker.process_scan(scan_of(0.0, {at(p0.x(), p0.y())}), run.ego).ok());
  // Empty scans chain the compensated predictions every 0.1 s for 3 s (70 deg of turn).
  for (int k = 1; k <= 30; ++k) {
    const double t = k * kScanPeriod;
    run.can_until(t);
    ASSERT_TRUE(tracker.process_scan(scan_of(t, {}), run.ego).ok());
  }
  const auto tracks = tracker.tracks_at(seconds_to_ns(3.0), run.ego);
  ASSERT_EQ(tracks.size(), 1u);
  const Eigen::Vector2d expected = ego::transform_point(ego::ego_motion_arc(v, omega, 3.0), p0);
  EXPECT_NEAR((tracks[0].position - expected).norm(), 0.0, 1e-9) << tracks[0].position.transpose();
  // Cross-check the arc against small-step integration of the ego pose (0.1 mm over 36 m).
  Eigen::Vector2d ego_pos(0, 0);
  const int steps = 30000;
  for (int i = 0; i < steps; ++i) {
    const double psi = omega * (i + 0.5) * 3.0 / steps;
    ego_pos += v * 3.0 / steps * Eigen::Vector2d(-std::sin(psi), std::cos(psi));
  }
  const Eigen::Vector2d integrated = ego::rotation_matrix(-omega * 3.0) * (p0 - ego_pos);
  EXPECT_NEAR((tracks[0].position - integrated).norm(), 0.0, 1e-4);
  // The point is ahead-right of the start, so after a left turn it sits further right.
  EXPECT_GT(tracks[0].position.x(), p0.x());
  EXPECT_LT(tracks[0].velocity.norm(), 1e-12);
}

TEST(MultiObjectTracker, TwoCrossingTargetsKeepTheirIds) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    SyntheticScenario scenario(10.0, 0.0, seed);
    // X-shaped crossing at t = 2 s, 30 m ahead of the ego (world z = 30 + 20).
    scenario.add({.truth_id = 1, .position = {-10.0, 20.0}, .velocity = {5.0, 15.0}});
    scenario.add({.truth_id = 2, .position = {10.0, 20.0}, .velocity = {-5.0, 15.0}});
    Runner run{scenario, ego::EgoMotionEstimator(), 0.0};
    MultiObjectTracker tracker(TrackerParams{});
    std::map<int, std::set<std::uint32_t>> ids_of_truth;
    for (int k = 0; k <= 40; ++k) {
      const double t = k * kScanPeriod;
      run.can_until(t);
      ASSERT_TRUE(tracker.process_scan(scenario.scan_at(t, SensorKind::kLidar, "lidar_front", 0.15), run.ego).ok());
      const auto tracks = tracker.tracks_at(seconds_to_ns(t), run.ego);
      for (const auto& truth : scenario.truth_at(t)) {
        for (const auto& track : tracks) {
          if ((track.position - truth.position).norm() < 1.0 && (truth.position.x() < -1.0 || truth.position.x() > 1.0)) {
            ids_of_truth[truth.truth_id].insert(track.track_id);
          }
        }
      }
    }
    ASSERT_EQ(ids_of_truth[1].size(), 1u) << "seed " << seed << ": identity switch on target 1";
    ASSERT_EQ(ids_of_truth[2].size(), 1u) << "seed " << seed << ": identity switch on target 2";
    EXPECT_NE(*ids_of_truth[1].begin(), *ids_of_truth[2].begin());
  }
}

TEST(MultiObjectTracker, DisappearedTargetIsDeletedAfterMaxCoast) {
  TrackerParams params;
  params.max_coast = 0.5;
  params.max_position_sigma = 100.0;  // only the coast time decides here
  SyntheticScenario scenario(20.0, 0.0, 3);
  scenario.add({.truth_id = 1, .position = {0.0, 30.0}, .velocity = {0.0, 18.0}, .last_seen = 1.0});
  Runner run{scenario, ego::EgoMotionEstimator(), 0.0};
  MultiObjectTracker tracker(params);
  for (int k = 0; k <= 20; ++k) {
    const double t = k * kScanPeriod;
    run.can_until(t);
    ASSERT_TRUE(tracker.process_scan(scenario.scan_at(t, SensorKind::kLidar, "lidar_front", 0.15), run.ego).ok());
    const auto tracks = tracker.tracks_at(seconds_to_ns(t), run.ego, true);
    if (t <= 1.5 + 1e-9) {
      ASSERT_EQ(tracks.size(), 1u) << "t=" << t << ": coasting for at most max_coast keeps the track";
      EXPECT_NEAR(tracks[0].time_since_update, std::max(0.0, t - 1.0), 1e-9);
    } else {
      EXPECT_TRUE(tracks.empty()) << "t=" << t;
    }
  }
  EXPECT_EQ(tracker.track_count(), 0u);
}

TEST(MultiObjectTracker, NewTargetNeedsMHitsWithinNScansToBeConfirmed) {
  TrackerParams params;
  params.confirm_hits = 3;
  params.confirm_window = 5;
  ego::EgoMotionEstimator ego;  // at rest
  MultiObjectTracker tracker(params);
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(tracker.process_scan(scan_of(k * kScanPeriod, {at(1.0, 20.0)}), ego).ok());
    const auto confirmed = tracker.tracks_at(seconds_to_ns(k * kScanPeriod), ego);
    const auto all = tracker.tracks_at(seconds_to_ns(k * kScanPeriod), ego, true);
    ASSERT_EQ(all.size(), 1u);
    EXPECT_EQ(confirmed.size(), k == 2 ? 1u : 0u) << "after " << k + 1 << " hits";
  }

  // Hit, miss, hit, miss, hit: 3 of 5, confirmed on the fifth scan.
  MultiObjectTracker gappy(params);
  for (int k = 0; k < 5; ++k) {
    std::vector<ObjectMeasurement> objects;
    if (k % 2 == 0) objects.push_back(at(1.0, 20.0));
    ASSERT_TRUE(gappy.process_scan(scan_of(k * kScanPeriod, objects), ego).ok());
    EXPECT_EQ(gappy.tracks_at(seconds_to_ns(k * kScanPeriod), ego).size(), k == 4 ? 1u : 0u) << "scan " << k;
  }

  // A single false alarm never confirms and is gone after N scans of its sensor.
  MultiObjectTracker clutter(params);
  ASSERT_TRUE(clutter.process_scan(scan_of(0.0, {at(-4.0, 10.0)}), ego).ok());
  for (int k = 1; k < 5; ++k) {
    ASSERT_TRUE(clutter.process_scan(scan_of(k * kScanPeriod, {}), ego).ok());
    EXPECT_TRUE(clutter.tracks_at(seconds_to_ns(k * kScanPeriod), ego).empty());
  }
  EXPECT_EQ(clutter.track_count(), 0u);
}

TEST(MultiObjectTracker, ScansOfAnotherSensorDoNotCountAsMisses) {
  TrackerParams params;
  params.confirm_hits = 3;
  params.confirm_window = 3;
  ego::EgoMotionEstimator ego;
  MultiObjectTracker tracker(params);
  // The lidar sees the object; the interleaved radar covers another area and sees nothing.
  for (int k = 0; k < 3; ++k) {
    const double t = k * kScanPeriod;
    ASSERT_TRUE(tracker.process_scan(scan_of(t, {at(1.0, 20.0)}, "lidar_front"), ego).ok());
    ObjectScan radar = scan_of(t + 0.05, {}, "radar_rear_left");
    radar.kind = SensorKind::kRadar;
    ASSERT_TRUE(tracker.process_scan(radar, ego).ok());
  }
  EXPECT_EQ(tracker.tracks_at(seconds_to_ns(0.25), ego).size(), 1u);
}

TEST(MultiObjectTracker, OneObjectSeenByTwoSensorsGivesOneTrack) {
  SyntheticScenario scenario(20.0, 0.05, 11);
  scenario.add({.truth_id = 1, .position = {3.0, 30.0}, .velocity = {0.0, 22.0}});
  Runner run{scenario, ego::EgoMotionEstimator(), 0.0};
  MultiObjectTracker tracker(TrackerParams{});
  for (int k = 0; k < 20; ++k) {
    const double t = k * kScanPeriod;
    run.can_until(t);
    ASSERT_TRUE(tracker.process_scan(scenario.scan_at(t, SensorKind::kLidar, "lidar_front", 0.15), run.ego).ok());
    run.can_until(t + 0.04);
    ASSERT_TRUE(
        tracker.process_scan(scenario.scan_at(t + 0.04, SensorKind::kRadar, "radar_front", 0.3, 0.2), run.ego).ok());
  }
  const auto tracks = tracker.tracks_at(seconds_to_ns(1.94), run.ego, true);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_NEAR((tracks[0].velocity - scenario.truth_at(1.94)[0].velocity).norm(), 0.0, 0.5);
}

// Lidar (10 Hz) and radar (20 Hz) scans of the scenario at steps first_step..last_step of 0.05 s,
// with the CAN fed first. `after_scan(t)` runs after every scan.
template <typename AfterScan>
void run_lidar_and_radar(SyntheticScenario& scenario, Runner& run, MultiObjectTracker& tracker, int first_step,
                         int last_step, AfterScan after_scan) {
  for (int k = first_step; k <= last_step; ++k) {  // steps of 0.05 s
    const double t = 0.05 * k;
    run.can_until(t);
    if (k % 2 == 0) {
      ASSERT_TRUE(tracker.process_scan(scenario.scan_at(t, SensorKind::kLidar, "lidar_rear", 0.1), run.ego).ok());
      after_scan(t);
    }
    ObjectScan radar = scenario.scan_at(t, SensorKind::kRadar, "radar_rear_left", 0.25, 0.2);
    ASSERT_TRUE(tracker.process_scan(radar, run.ego).ok());
    after_scan(t);
  }
}

TEST(MultiObjectTracker, DuplicateTrackOfOneVehicleIsMergedIntoTheOlderTrack) {
  // A car 50 m behind at the ego's speed. After 1 s the radar reports it twice (a split
  // detection 0.5 m aside): the second report is unassigned and births a track inside the first
  // track's gate. Without merging the split leaves two tracks; with it, the older track keeps the car
  // and stays the only confirmed one.
  for (unsigned seed = 1; seed <= 10; ++seed) {
    for (const bool merging : {false, true}) {
      TrackerParams params;
      if (!merging) params.merge_chi2 = 0.0;
      SyntheticScenario scenario(25.0, 0.0, seed);
      scenario.add({.truth_id = 1, .position = {0.2, -50.0}, .velocity = {0.0, 25.0}});
      Runner run{scenario, ego::EgoMotionEstimator(), 0.0};
      MultiObjectTracker tracker(params);
      run_lidar_and_radar(scenario, run, tracker, 0, 20, [](double) {});
      const auto before = tracker.tracks_at(seconds_to_ns(1.0), run.ego, true);
      ASSERT_EQ(before.size(), 1u) << "seed " << seed;
      ASSERT_TRUE(before[0].confirmed);
      const std::uint32_t original_id = before[0].track_id;

      const double t_split = 1.05;  // [s]
      run.can_until(t_split);
      ObjectScan split = scenario.scan_at(t_split, SensorKind::kRadar, "radar_rear_left", 0.0, 0.0);
      split.objects.push_back(split.objects[0]);
      split.objects[1].position.x() += 0.5;
      ASSERT_TRUE(tracker.process_scan(split, run.ego).ok());
      if (!merging) {
        EXPECT_EQ(tracker.track_count(), 2u) << "seed " << seed << ": the split must birth a second track";
        continue;
      }
      EXPECT_EQ(tracker.track_count(), 1u) << "seed " << seed;
      run_lidar_and_radar(scenario, run, tracker, 22, 60, [&](double t) {
        // Confirmed tracks only: a radar outlier outside the gate may still birth a tentative one.
        const auto tracks = tracker.tracks_at(seconds_to_ns(t), run.ego);
        ASSERT_EQ(tracks.size(), 1u) << "seed " << seed << " t=" << t;
        EXPECT_EQ(tracks[0].track_id, original_id) << "seed " << seed << " t=" << t;
        EXPECT_LT((tracks[0].position - scenario.truth_at(t)[0].position).norm(), 0.5) << "seed " << seed;
      });
    }
  }
}

// Two vehicles `offset` [m] apart at the same speed, appearing in the same scan: from 0.5 s on,
// each must be covered by its own confirmed track, and by the same one throughout.
void expect_one_track_each_throughout(const Eigen::Vector2d& first, const Eigen::Vector2d& offset, unsigned seed) {
  SyntheticScenario scenario(25.0, 0.0, seed);
  scenario.add({.truth_id = 1, .position = first, .velocity = {0.0, 24.0}});
  scenario.add({.truth_id = 2, .position = first + offset, .velocity = {0.0, 24.0}});
  Runner run{scenario, ego::EgoMotionEstimator(), 0.0};
  MultiObjectTracker tracker(TrackerParams{});
  std::map<int, std::set<std::uint32_t>> ids_of_truth;
  run_lidar_and_radar(scenario, run, tracker, 0, 100, [&](double t) {
    if (t < 0.5) return;
    const auto tracks = tracker.tracks_at(seconds_to_ns(t), run.ego);
    for (const auto& truth : scenario.truth_at(t)) {
      int covering = 0;
      for (const auto& track : tracks) {
        if ((track.position - truth.position).norm() < 1.0) {
          ++covering;
          ids_of_truth[truth.truth_id].insert(track.track_id);
        }
      }
      ASSERT_GE(covering, 1) << "seed " << seed << " t=" << t << ": vehicle " << truth.truth_id << " lost its track";
    }
  });
  ASSERT_EQ(ids_of_truth[1].size(), 1u) << "seed " << seed;
  ASSERT_EQ(ids_of_truth[2].size(), 1u) << "seed " << seed;
  EXPECT_NE(*ids_of_truth[1].begin(), *ids_of_truth[2].begin()) << "seed " << seed;
}

TEST(MultiObjectTracker, VehiclesSideBySideInAdjacentLanesAreNotMerged) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    expect_one_track_each_throughout({-1.75, -40.0}, {3.5, 0.0}, seed);
  }
}

TEST(MultiObjectTracker, CloselyFollowingVehiclesAreNotMerged) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    expect_one_track_each_throughout({0.0, -30.0}, {0.0, -8.0}, seed);
  }
}

TEST(MultiObjectTracker, CoarseRadarReportsOfNeighboursAreNotMerged) {
  // Far-range radar reports of two cars in adjacent lanes (3.5 m apart, same speed) with a 2 m
  // lateral std. dev.: the tracks' state difference passes the chi-square gate (d^2 ~ 2), so only
  // the distance bound keeps the two cars apart.
  ego::EgoMotionEstimator ego;  // at rest; the cars are parked
  MultiObjectTracker tracker(TrackerParams{});
  Eigen::Matrix2d coarse;
  coarse << 4.0, 0.0, 0.0, 1.0;  // [m^2]
  for (int k = 0; k < 20; ++k) {
    ObjectScan radar = scan_of(0.05 * k, {at(-1.75, 80.0), at(1.75, 80.0)}, "radar_front");
    radar.kind = SensorKind::kRadar;
    for (ObjectMeasurement& m : radar.objects) {
      m.position_covariance = coarse;
      m.relative_velocity = Eigen::Vector2d::Zero();
    }
    ASSERT_TRUE(tracker.process_scan(radar, ego).ok());
    ASSERT_EQ(tracker.track_count(), 2u) << "t=" << 0.05 * k;
  }
  const auto tracks = tracker.tracks_at(seconds_to_ns(0.95), ego);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_NEAR(std::abs(tracks[0].position.x() - tracks[1].position.x()), 3.5, 1e-6);
}

TEST(MultiObjectTracker, HeadingIsCompensatedForEgoRotationAndYawRateIsOverGround) {
  // A parked car pointing along the initial forward axis, seen while the ego turns left at
  // 0.2 rad/s: in the ego frame its heading is -omega t, over ground it does not turn.
  const double omega = 0.2;  // [rad/s]
  SyntheticScenario scenario(10.0, omega, 4);
  scenario.add({.truth_id = 1, .position = {-4.0, 30.0}});
  Runner run{scenario, ego::EgoMotionEstimator(), 0.0};
  MultiObjectTracker tracker(TrackerParams{});
  for (int k = 0; k <= 20; ++k) {
    const double t = k * kScanPeriod;
    run.can_until(t);
    ObjectScan scan = scenario.scan_at(t, SensorKind::kLidar, "lidar_front", 0.05);
    scan.objects[0].heading = -omega * t;
    scan.objects[0].width = 1.9;
    scan.objects[0].length = 4.8;
    ASSERT_TRUE(tracker.process_scan(scan, run.ego).ok());
  }
  const auto tracks = tracker.tracks_at(seconds_to_ns(2.5), run.ego);  // 0.5 s predicted ahead
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_NEAR(tracks[0].heading, -omega * 2.5, 1e-9);
  EXPECT_NEAR(tracks[0].yaw_rate, 0.0, 1e-9);
  EXPECT_NEAR(tracks[0].width, 1.9, 1e-12);
  EXPECT_NEAR(tracks[0].length, 4.8, 1e-12);
  EXPECT_EQ(tracks[0].object_class, ObjectClass::kCar);
  EXPECT_NEAR(tracks[0].time_since_update, 0.5, 1e-9);
}

TEST(MultiObjectTracker, NoTracksBeforeTheFirstScan) {
  MultiObjectTracker tracker(TrackerParams{});
  ego::EgoMotionEstimator ego;
  EXPECT_TRUE(tracker.tracks_at(0, ego, true).empty());
  EXPECT_FALSE(tracker.time().has_value());
}

void expect_same_tracks(const std::vector<TrackedObject>& a, const std::vector<TrackedObject>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].track_id, b[i].track_id);
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].velocity, b[i].velocity);
    EXPECT_EQ(a[i].covariance, b[i].covariance);
    EXPECT_EQ(a[i].age_frames, b[i].age_frames);
    EXPECT_EQ(a[i].confirmed, b[i].confirmed);
  }
}

TEST(MultiObjectTracker, BadScansAreRejectedWithAMessageAndLeaveTheTrackerUnchanged) {
  ego::EgoMotionEstimator ego;
  MultiObjectTracker tracker(TrackerParams{});
  for (int k = 0; k < 5; ++k) {
    ASSERT_TRUE(tracker.process_scan(scan_of(1.0 + k * kScanPeriod, {at(1.0, 20.0), at(-3.0, 35.0)}), ego).ok());
  }
  const TimestampNs t_last = seconds_to_ns(1.4);
  const auto before = tracker.tracks_at(t_last + seconds_to_ns(0.1), ego, true);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  struct Case {
    ObjectScan scan;
    std::string expected;
  };
  std::vector<Case> cases;
  cases.push_back({scan_of(1.5, {at(1.0, 20.1), at(nan, 35.0)}), "objects[1].position"});
  {
    ObjectScan s = scan_of(1.5, {at(1.0, 20.1), at(-3.0, 35.0)});
    s.objects[0].relative_velocity = Eigen::Vector2d(0.0, inf);
    cases.push_back({s, "objects[0].relative_velocity"});
  }
  {
    ObjectScan s = scan_of(1.5, {at(1.0, 20.1), at(-3.0, 35.0)});
    Eigen::Matrix2d c;
    c << 1.0, 2.0, 2.0, 1.0;  // symmetric, indefinite
    s.objects[1].position_covariance = c;
    cases.push_back({s, "objects[1].position_covariance"});
  }
  {
    ObjectScan s = scan_of(1.5, {at(1.0, 20.1)});
    Eigen::Matrix2d c;
    c << 1.0, 0.5, 0.0, 1.0;  // not symmetric
    s.objects[0].position_covariance = c;
    cases.push_back({s, "objects[0].position_covariance"});
  }
  {
    ObjectScan s = scan_of(1.5, {at(1.0, 20.1)});
    s.objects[0].width = -1.0;
    cases.push_back({s, "objects[0].width"});
  }
  {
    ObjectScan s = scan_of(1.5, {at(1.0, 20.1)});
    s.objects[0].heading = nan;
    cases.push_back({s, "objects[0].heading"});
  }
  cases.push_back({scan_of(1.3, {at(1.0, 20.1)}), "timestamp_ns"});  // 0.1 s older than the newest

  for (const Case& c : cases) {
    const Status s = tracker.process_scan(c.scan, ego);
    ASSERT_FALSE(s.ok()) << c.expected;
    EXPECT_NE(s.message().find(c.expected), std::string::npos) << s.message();
    EXPECT_EQ(tracker.time(), t_last);
    expect_same_tracks(tracker.tracks_at(t_last + seconds_to_ns(0.1), ego, true), before);
  }
  // A scan slightly older than the newest, within the tolerance, is accepted.
  EXPECT_TRUE(tracker.process_scan(scan_of(1.398, {at(1.0, 20.0)}), ego).ok());
}

TEST(MultiObjectTracker, CovariancesStaySymmetricPositiveDefiniteOver1000RandomScans) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0), coin(0.0, 1.0), gap(0.001, 0.3);
  TrackerParams params;
  params.max_coast = 2.0;
  MultiObjectTracker tracker(params);
  ego::EgoMotionEstimator ego;
  double t = 0.0;
  std::vector<Eigen::Vector2d> objects = {{2, 20}, {-4, 40}, {0, -15}};
  for (int step = 0; step < 1000; ++step) {
    t += gap(rng);
    CanSample can;
    can.timestamp_ns = seconds_to_ns(t);
    can.speed = 15.0 + 10.0 * u(rng);
    can.yaw_rate = 0.3 * u(rng);
    ASSERT_TRUE(ego.add(can).ok());
    ObjectScan scan = scan_of(t, {}, coin(rng) < 0.5 ? "lidar_front" : "radar_front");
    scan.kind = scan.sensor_id == "lidar_front" ? SensorKind::kLidar : SensorKind::kRadar;
    for (const auto& p : objects) {
      if (coin(rng) < 0.3) continue;
      ObjectMeasurement m = at(p.x() + 3.0 * u(rng), p.y() + 3.0 * u(rng));
      if (coin(rng) < 0.5) m.relative_velocity = Eigen::Vector2d(5.0 * u(rng), -can.speed + 5.0 * u(rng));
      if (coin(rng) < 0.3) {
        Eigen::Matrix2d c;
        const double a = 0.01 + coin(rng), b = 0.01 + coin(rng), r = 0.9 * u(rng);
        c << a, r * std::sqrt(a * b), r * std::sqrt(a * b), b;
        m.position_covariance = c;
      }
      scan.objects.push_back(m);
    }
    ASSERT_TRUE(tracker.process_scan(scan, ego).ok()) << "step " << step;
    for (const auto& track : tracker.tracks_at(scan.timestamp_ns, ego, true)) {
      ASSERT_TRUE(is_symmetric_positive_definite(StateCovariance(track.covariance)))
          << "step " << step << " track " << track.track_id << "\n" << track.covariance;
      ASSERT_TRUE(track.position.allFinite() && track.velocity.allFinite());
    }
  }
}

TEST(MultiObjectTracker, IdsAreNeverReusedEvenAfterReset) {
  TrackerParams params;
  params.confirm_hits = 1;
  ego::EgoMotionEstimator ego;
  MultiObjectTracker tracker(params);
  std::set<std::uint32_t> seen;
  for (int round = 0; round < 3; ++round) {
    ASSERT_TRUE(tracker.process_scan(scan_of(round * 10.0, {at(1.0, 20.0), at(8.0, 50.0)}), ego).ok());
    for (const auto& track : tracker.tracks_at(seconds_to_ns(round * 10.0), ego)) {
      EXPECT_TRUE(seen.insert(track.track_id).second) << "id " << track.track_id << " reused";
    }
    tracker.reset();
    EXPECT_EQ(tracker.track_count(), 0u);
  }
  EXPECT_EQ(seen.size(), 6u);
}

}  // namespace
}  // namespace surround::tracking
