#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "sim_test_helpers.hpp"
#include "surround/sim/sensors.hpp"

namespace surround::sim {
namespace {

using testing::add_vehicle;
using testing::empty_world;
using testing::make_simulator;

ObjectSensor make_sensor(const ObjectSensorParams& params, std::uint64_t seed = 1) {
  Result<ObjectSensor> sensor = ObjectSensor::create(params, seed);
  EXPECT_TRUE(sensor.ok()) << sensor.status().to_string();
  return std::move(sensor).value();
}

std::vector<ObjectSensorParams> all_sensors() {
  return {default_radar_rear_left(), default_radar_rear_right(), default_lidar_front(), default_lidar_rear()};
}

TEST(ObjectSensor, NothingIsReportedOutsideTheFieldOfViewOrRange) {
  Simulator sim = make_simulator("dense", 3);
  std::vector<ObjectSensor> sensors;
  for (const auto& p : all_sensors()) sensors.push_back(make_sensor(p));
  int reported = 0;
  for (int i = 0; i < 3000; ++i) {
    sim.step();
    if (i % 10 != 0) continue;
    for (ObjectSensor& s : sensors) {
      for (const ObjectMeasurement& m : s.scan(sim.world()).objects) {
        ++reported;
        EXPECT_TRUE(s.covers(m.position)) << s.params().sensor_id << " at (" << m.position.transpose() << ")";
        const Eigen::Vector2d q = m.position - s.params().mount_position;
        EXPECT_LE(q.norm(), s.params().max_range);
      }
    }
  }
  EXPECT_GT(reported, 1000);
}

TEST(ObjectSensor, PositionNoiseMatchesTheParameters) {
  for (const ObjectSensorParams& base : {default_lidar_front(), default_radar_rear_left()}) {
    ObjectSensorParams p = base;
    p.detection_probability = 1.0;
    p.clutter_rate = 0.0;
    World world = empty_world();
    // In front for the front lidar, behind on the left for the rear-left radar.
    const bool front = p.boresight == 0.0;
    add_vehicle(world, 7, front ? 1 : 0, front ? 30.0 : -20.0, world.ego().speed);
    const Eigen::Vector2d truth = world.vehicles_in_ego_frame(150.0).front().position;
    ObjectSensor sensor = make_sensor(p, 5);
    double sx = 0, sz = 0, sxx = 0, szz = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      const ObjectScan scan = sensor.scan(world);
      ASSERT_EQ(scan.objects.size(), 1u);
      const Eigen::Vector2d e = scan.objects.front().position - truth;
      sx += e.x();
      sz += e.y();
      sxx += e.x() * e.x();
      szz += e.y() * e.y();
    }
    const double std_x = std::sqrt(sxx / n - (sx / n) * (sx / n));
    const double std_z = std::sqrt(szz / n - (sz / n) * (sz / n));
    EXPECT_NEAR(std_x, p.lateral_noise, 0.05 * p.lateral_noise) << p.sensor_id;
    EXPECT_NEAR(std_z, p.longitudinal_noise, 0.05 * p.longitudinal_noise) << p.sensor_id;
    EXPECT_NEAR(sx / n, 0.0, 4.0 * p.lateral_noise / std::sqrt(n)) << p.sensor_id;
    EXPECT_NEAR(sz / n, 0.0, 4.0 * p.longitudinal_noise / std::sqrt(n)) << p.sensor_id;
  }
}

TEST(ObjectSensor, StationaryObjectHasTheConventionalRelativeVelocity) {
  ObjectSensorParams p = default_lidar_front();
  p.detection_probability = 1.0;
  p.velocity_noise = 0.0;
  p.lateral_noise = 0.0;
  p.longitudinal_noise = 0.0;
  World world = empty_world();
  add_vehicle(world, 3, 0, 25.0, 0.0);
  world.ego_motion.speed = 20.0;
  world.ego_motion.yaw_rate = 0.05;  // turning left
  const Eigen::Vector2d pos = world.vehicles_in_ego_frame(150.0).front().position;
  ObjectSensor sensor = make_sensor(p);
  const ObjectScan scan = sensor.scan(world);
  ASSERT_EQ(scan.objects.size(), 1u);
  ASSERT_TRUE(scan.objects[0].relative_velocity.has_value());
  const Eigen::Vector2d expected(0.05 * pos.y(), -20.0 - 0.05 * pos.x());
  EXPECT_NEAR(scan.objects[0].relative_velocity->x(), expected.x(), 1e-9);
  EXPECT_NEAR(scan.objects[0].relative_velocity->y(), expected.y(), 1e-9);
}

TEST(ObjectSensor, KeepsItsObjectIdsAcrossScans) {
  ObjectSensorParams p = default_lidar_front();
  p.detection_probability = 1.0;
  World world = empty_world();
  add_vehicle(world, 11, 0, 20.0, world.ego().speed);
  add_vehicle(world, 12, 2, 35.0, world.ego().speed);
  ObjectSensor sensor = make_sensor(p);
  std::map<std::int32_t, int> counts;
  for (int i = 0; i < 20; ++i) {
    world.time_ns += seconds_to_ns(0.1);
    for (const ObjectMeasurement& m : sensor.scan(world).objects) ++counts[m.object_id];
  }
  ASSERT_EQ(counts.size(), 2u);
  for (const auto& [id, n] : counts) EXPECT_EQ(n, 20) << id;
}

TEST(ObjectSensor, LidarDoesNotSeeAVehicleHiddenBehindANearerOne) {
  ObjectSensorParams p = default_lidar_front();
  p.detection_probability = 1.0;
  World world = empty_world();
  add_vehicle(world, 1, 1, 15.0, world.ego().speed, ObjectClass::kTruck);
  add_vehicle(world, 2, 1, 45.0, world.ego().speed);
  ObjectSensor sensor = make_sensor(p);
  const ObjectScan scan = sensor.scan(world);
  ASSERT_EQ(scan.objects.size(), 1u);
  EXPECT_LT(scan.objects[0].position.y(), 30.0);
  ASSERT_TRUE(scan.objects[0].length.has_value());
  EXPECT_NEAR(*scan.objects[0].length, 12.0, 0.5);
  EXPECT_EQ(scan.objects[0].object_class, ObjectClass::kTruck);
}

TEST(ObjectSensor, DetectionProbabilityAndClutterRateAreHonoured) {
  ObjectSensorParams p = default_radar_rear_right();
  p.detection_probability = 0.8;
  p.clutter_rate = 0.5;
  World world = empty_world();
  add_vehicle(world, 5, 2, -15.0, world.ego().speed);
  ObjectSensor sensor = make_sensor(p, 9);
  int detections = 0, clutter = 0;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    world.time_ns += seconds_to_ns(0.05);
    for (const ObjectMeasurement& m : sensor.scan(world).objects) {
      // The real vehicle is the one near its true position.
      (m.position - world.vehicles_in_ego_frame(150.0).front().position).norm() < 3.0 ? ++detections : ++clutter;
    }
  }
  EXPECT_NEAR(static_cast<double>(detections) / n, 0.8, 0.03);
  EXPECT_NEAR(static_cast<double>(clutter) / n, 0.5, 0.05);
}

TEST(SensorSuite, RunsEachSensorAtItsRate) {
  Simulator sim = make_simulator("free-flow", 2);
  SensorSuite suite = SensorSuite::create(SensorSuiteParams{}, 4, sim.now()).value();
  std::vector<CanSample> can;
  std::vector<ObjectScan> scans;
  for (int i = 0; i <= 1000; ++i) {  // 10 s, both ends included
    suite.sample(sim.world(), can, scans);
    if (i < 1000) sim.step();
  }
  std::map<std::string, int> per_sensor;
  for (const ObjectScan& s : scans) ++per_sensor[s.sensor_id];
  EXPECT_EQ(can.size(), 501u);
  EXPECT_EQ(per_sensor["radar_rear_left"], 201);
  EXPECT_EQ(per_sensor["radar_rear_right"], 201);
  EXPECT_EQ(per_sensor["lidar_front"], 101);
  EXPECT_EQ(per_sensor["lidar_rear"], 101);
  for (std::size_t i = 1; i < can.size(); ++i) EXPECT_GT(can[i].timestamp_ns, can[i - 1].timestamp_ns);
}

TEST(SensorSuite, SameSeedSameOutputsDifferentSeedDifferent) {
  auto run = [](std::uint64_t sensor_seed) {
    Simulator sim = make_simulator("dense", 2);
    SensorSuite suite = SensorSuite::create(SensorSuiteParams{}, sensor_seed, sim.now()).value();
    std::vector<CanSample> can;
    std::vector<ObjectScan> scans;
    for (int i = 0; i < 500; ++i) {
      suite.sample(sim.world(), can, scans);
      sim.step();
    }
    std::vector<double> values;
    for (const CanSample& c : can) values.push_back(c.speed);
    for (const ObjectScan& s : scans) {
      for (const ObjectMeasurement& m : s.objects) {
        values.push_back(m.position.x());
        values.push_back(m.position.y());
        values.push_back(m.object_id);
      }
    }
    return values;
  };
  EXPECT_EQ(run(1), run(1));
  EXPECT_NE(run(1), run(2));
}

TEST(CanSensor, SpeedNoiseMatchesTheParameter) {
  CanParams p;
  p.speed_noise = 0.1;
  World world = empty_world();
  CanSensor can = CanSensor::create(p, 3).value();
  double s = 0, ss = 0;
  const int n = 5000;
  for (int i = 0; i < n; ++i) {
    const double e = can.sample(world).speed - world.ego_motion.speed;
    s += e;
    ss += e * e;
  }
  EXPECT_NEAR(std::sqrt(ss / n - (s / n) * (s / n)), 0.1, 0.005);
}

TEST(ObjectSensor, InvalidParamsNameTheField) {
  ObjectSensorParams p = default_lidar_rear();
  p.max_range = -1.0;
  Result<ObjectSensor> s = ObjectSensor::create(p, 1);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("lidar_rear.max_range"), std::string::npos) << s.status().message();
}

}  // namespace
}  // namespace surround::sim
