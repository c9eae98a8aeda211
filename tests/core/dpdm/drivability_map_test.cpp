#include "surround/dpdm/drivability_map.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/dpdm/dpdm_scene.hpp"

namespace surround::dpdm {
namespace {

using testing::make_boundary;
using testing::make_car;
using testing::three_lanes;

constexpr TimestampNs kStep = 100'000'000;  // [ns] 10 Hz

DrivabilityMap make_map(const DpdmParams& params = {}) {
  auto map = DrivabilityMap::create(params);
  EXPECT_TRUE(map.ok()) << map.status().to_string();
  return std::move(map).value();
}

std::vector<LaneBoundary> curved_lanes() {
  return three_lanes(MarkingType::kDashed, MarkingType::kDashed, 3.6, 0.02, 2e-3, -4e-5);
}

TEST(DrivabilityMap, CreateRejectsBadParamsNamingTheField) {
  DpdmParams p;
  p.lanes = 4;
  auto map = DrivabilityMap::create(p);
  ASSERT_FALSE(map.ok());
  EXPECT_NE(map.status().message().find("dpdm.lanes"), std::string::npos);
}

TEST(DrivabilityMap, CellsAreCounterClockwiseConvexAndShareCorners) {
  DrivabilityMap map = make_map();
  ASSERT_TRUE(map.update(0, curved_lanes(), {}, 25.0, 0.0).ok());
  const int m = map.lanes_per_side();
  ASSERT_EQ(map.cells().size(), 100u);
  for (int r = 0; r < map.rows(); ++r) {
    for (int l = -m; l <= m; ++l) {
      const MapCell& c = map.cell(r, l);
      EXPECT_EQ(c.row, r);
      EXPECT_EQ(c.lane, l);
      EXPECT_GT(c.quad.area(), 0.0);
      for (int i = 0; i < 4; ++i) {  // convex: every corner inside the other edges' half planes
        for (int k = 0; k < 4; ++k) EXPECT_GE(c.quad.lines[k].signed_distance(c.quad.corners[i]), -1e-9);
      }
      EXPECT_NEAR(c.quad.corners[2].y() - c.quad.corners[1].y(), map.cell_length(), 1e-12);
      if (l < m) {  // the right neighbour shares the right edge
        const MapCell& n = map.cell(r, l + 1);
        EXPECT_EQ(c.quad.corners[1], n.quad.corners[0]);
        EXPECT_EQ(c.quad.corners[2], n.quad.corners[3]);
      }
      if (r + 1 < map.rows()) {  // the front neighbour shares the front edge
        const MapCell& n = map.cell(r + 1, l);
        EXPECT_EQ(c.quad.corners[3], n.quad.corners[0]);
        EXPECT_EQ(c.quad.corners[2], n.quad.corners[1]);
      }
    }
  }
}

// Points sampled over the lanes' span lie in exactly one cell (points within 1e-6 m of an edge of
// a cell that claims them, i.e. on a shared edge, are skipped), and locate() finds that cell.
TEST(DrivabilityMap, CellsTileTheLanesWithoutGapOrOverlap) {
  for (const auto& lanes : {curved_lanes(), three_lanes(MarkingType::kSolid, MarkingType::kDashed, 3.2),
                            std::vector<LaneBoundary>{}}) {
    DrivabilityMap map = make_map();
    ASSERT_TRUE(map.update(0, lanes, {}, 20.0, 0.05).ok());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double z_min = map.row_start_z(0), z_max = map.row_start_z(map.rows());
    int tested = 0;
    for (int n = 0; n < 20000; ++n) {
      const double z = z_min + (z_max - z_min) * u(rng);
      const int row = std::min(map.rows() - 1, static_cast<int>((z - z_min) / map.cell_length()));
      // The row's outer boundaries at z, on its straight edges.
      const ConvexQuad& left = map.cell(row, -map.lanes_per_side()).quad;
      const ConvexQuad& right = map.cell(row, map.lanes_per_side()).quad;
      const double s = (z - left.corners[0].y()) / map.cell_length();
      const double x_left = left.corners[0].x() + s * (left.corners[3].x() - left.corners[0].x());
      const double x_right = right.corners[1].x() + s * (right.corners[2].x() - right.corners[1].x());
      const Eigen::Vector2d p(x_left + (x_right - x_left) * u(rng), z);
      int containing = 0, index = -1;
      bool near_edge = false;
      for (std::size_t i = 0; i < map.map_cells().size(); ++i) {
        const ConvexQuad& q = map.map_cells()[i].quad;
        if (q.contains(p)) {
          ++containing;
          index = static_cast<int>(i);
          near_edge = near_edge || q.depth(p) < 1e-6;
        }
      }
      if (near_edge) continue;
      ++tested;
      ASSERT_EQ(containing, 1) << "point " << p.transpose();
      const auto located = map.locate(p);
      ASSERT_TRUE(located.has_value()) << p.transpose();
      EXPECT_EQ(*located, index);
    }
    EXPECT_GT(tested, 19000);
  }
}

TEST(DrivabilityMap, PointsOutsideTheLanesAreNotLocated) {
  DrivabilityMap map = make_map();
  ASSERT_TRUE(map.update(0, three_lanes(MarkingType::kDashed, MarkingType::kDashed), {}, 20.0, 0.0).ok());
  EXPECT_FALSE(map.locate({0.0, 50.5}).has_value());
  EXPECT_FALSE(map.locate({0.0, -50.5}).has_value());
  EXPECT_FALSE(map.locate({-9.5, 0.0}).has_value());  // five 3.7 m lanes end at +-9.25 m
  EXPECT_FALSE(map.locate({9.5, 0.0}).has_value());
  EXPECT_TRUE(map.locate({9.2, 0.0}).has_value());
  EXPECT_EQ(map.lane_at(0.0, 80.0), 0);     // beyond the rows, from the boundaries
  EXPECT_EQ(map.lane_at(-3.7, -80.0), -1);
  EXPECT_EQ(map.lane_at(20.0, 0.0), kLaneUnknown);
}

TEST(DrivabilityMap, AnObjectOccupiesEveryCellItSpansWithTable71Attributes) {
  DpdmParams params;
  params.prediction_horizon = 0.0;
  DrivabilityMap map = make_map(params);
  TrackedObject car = make_car(7, 3.7, 20.0, 30.0);  // right lane, z 17.75 .. 22.25
  car.heading = 0.01;
  car.yaw_rate = 0.02;
  const TrackedObject truck = make_car(8, -3.7, -1.5, 22.0, 16.0, 2.5);  // left lane, z -9.5 .. 6.5
  ASSERT_TRUE(map.update(0, three_lanes(MarkingType::kDashed, MarkingType::kDashed), {car, truck}, 25.0, 0.0).ok());
  const int ego = map.ego_row();
  for (int r = 0; r < map.rows(); ++r) {
    for (int l = -2; l <= 2; ++l) {
      const bool car_here = l == 1 && (r == ego + 3 || r == ego + 4);
      const bool truck_here = l == -1 && r >= ego - 2 && r <= ego + 1;
      EXPECT_EQ(map.cell(r, l).occupied, car_here || truck_here) << "row " << r << " lane " << l;
    }
  }
  const MapCell& c = map.cell(ego + 4, 1);
  ASSERT_EQ(c.occupants.size(), 1u);
  EXPECT_EQ(c.occupants[0].track_id, 7u);
  EXPECT_EQ(c.occupants[0].position, car.position);
  EXPECT_EQ(c.occupants[0].velocity, car.velocity);
  EXPECT_EQ(c.occupants[0].length, car.length);
  EXPECT_EQ(c.occupants[0].width, car.width);
  EXPECT_EQ(c.occupants[0].heading, car.heading);
  EXPECT_EQ(c.occupants[0].yaw_rate, car.yaw_rate);
  EXPECT_EQ(map.cells()[map.cell_index(ego + 4, 1)].occupant_track_ids, std::vector<std::uint32_t>{7u});
  // The truck's middle cells hold no corner of it, yet are occupied (points along its sides).
  EXPECT_EQ(map.cell(ego - 1, -1).occupants.size(), 1u);
  ASSERT_EQ(map.objects().size(), 2u);
  EXPECT_EQ(map.objects()[0].lane, 1);
  EXPECT_EQ(map.objects()[1].lane, -1);
  // An occupied cell's P(D) drops, a free one's rises, from the initial 0.5.
  EXPECT_LT(map.cell(ego + 4, 1).probability_drivable, 0.1);
  EXPECT_GT(map.cell(ego + 4, 0).probability_drivable, 0.9);
}

TEST(DrivabilityMap, ObjectsArePredictedAheadWithEgoMotion) {
  DpdmParams params;
  params.prediction_horizon = 0.5;
  DrivabilityMap map = make_map(params);
  // A stopped car 40 m ahead while the ego drives 20 m/s: in 0.5 s it is 10 m closer.
  const TrackedObject stopped = make_car(1, 0.0, 40.0, 0.0);
  ASSERT_TRUE(map.update(0, three_lanes(MarkingType::kDashed, MarkingType::kDashed), {stopped}, 20.0, 0.0).ok());
  const MapObject& o = map.objects()[0];
  EXPECT_NEAR(o.predicted.position.y(), 30.0, 1e-9);
  EXPECT_NEAR(o.predicted.position.x(), 0.0, 1e-9);
  EXPECT_GT(o.predicted.covariance(2, 2), stopped.covariance(2, 2));  // Eq. 7.3: Sigma grows
  // Both footprints occupy: now (37.75 .. 42.25) and ahead (27.75 .. 32.25).
  const int ego = map.ego_row();
  EXPECT_TRUE(map.cell(ego + 7, 0).occupied);
  EXPECT_TRUE(map.cell(ego + 8, 0).occupied);
  EXPECT_TRUE(map.cell(ego + 5, 0).occupied);
  EXPECT_TRUE(map.cell(ego + 6, 0).occupied);
  EXPECT_FALSE(map.cell(ego + 4, 0).occupied);
  // Turning left at 0.2 rad/s, a point ahead moves right in the new frame.
  ASSERT_TRUE(map.update(kStep, {}, {stopped}, 20.0, 0.2).ok());
  EXPECT_GT(map.objects()[0].predicted.position.x(), 0.5);
}

// Algorithm 1 over both footprints: every corner of the object now and delta-t ahead lies in an
// occupied cell, also when the ego turns hard and the objects yaw.
TEST(DrivabilityMap, EveryCornerOfBothFootprintsLiesInAnOccupiedCell) {
  DpdmParams params;
  params.prediction_horizon = 0.8;
  DrivabilityMap map = make_map(params);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  TimestampNs t = 0;
  for (int k = 0; k < 50; ++k) {
    std::vector<TrackedObject> objects;
    for (int i = 0; i < 20; ++i) {
      TrackedObject o = make_car(i, 16.0 * u(rng) - 8.0, 90.0 * u(rng) - 45.0, 30.0 * u(rng), 3.0 + 10.0 * u(rng));
      o.velocity.x() = 4.0 * u(rng) - 2.0;
      o.heading = 1.0 * u(rng) - 0.5;
      o.yaw_rate = k % 2 == 0 ? 0.0 : 1.0 * u(rng) - 0.5;
      objects.push_back(o);
    }
    t += kStep;
    ASSERT_TRUE(map.update(t, curved_lanes(), objects, 20.0 * u(rng), 1.0 * u(rng) - 0.5).ok());
    for (const MapObject& mo : map.objects()) {
      for (const TrackedObject* o : {&mo.object, &mo.predicted}) {
        const Eigen::Vector2d f(-std::sin(o->heading), std::cos(o->heading));
        const Eigen::Vector2d r(std::cos(o->heading), std::sin(o->heading));
        for (const double sl : {-0.5, 0.5}) {
          for (const double sw : {-0.5, 0.5}) {
            const Eigen::Vector2d corner = o->position + sl * o->length * f + sw * o->width * r;
            for (const MapCell& c : map.map_cells()) {
              // Skip corners within 1 mm of an edge (the hash may give either neighbour).
              if (c.quad.contains(corner) && c.quad.depth(corner) > 1e-3) {
                EXPECT_TRUE(c.occupied) << "object " << o->track_id << " corner " << corner.transpose();
              }
            }
          }
        }
      }
    }
  }
}

TEST(DrivabilityMap, SolidAndUndetectedBoundariesBlockTheCellsBeyondThem) {
  DrivabilityMap map = make_map();
  // Ego left solid, ego right dashed, outer ones solid.
  ASSERT_TRUE(map.update(0, three_lanes(MarkingType::kSolid, MarkingType::kDashed), {}, 25.0, 0.0).ok());
  for (int r = 0; r < map.rows(); ++r) {
    EXPECT_TRUE(map.cell(r, 0).lane_passable);
    EXPECT_FALSE(map.cell(r, -1).lane_passable);
    EXPECT_FALSE(map.cell(r, -2).lane_passable);
    EXPECT_TRUE(map.cell(r, 1).lane_passable);
    EXPECT_FALSE(map.cell(r, 2).lane_passable);
  }
  EXPECT_FALSE(map.crossing_allowed(Side::kLeft));
  EXPECT_TRUE(map.crossing_allowed(Side::kRight));
  // Only the ego lane known, dashed: the lanes beyond the extrapolated (undetected) ones are blocked.
  ASSERT_TRUE(map.update(kStep,
                         {make_boundary(BoundaryPosition::kEgoLeft, -1.8, MarkingType::kDashed),
                          make_boundary(BoundaryPosition::kEgoRight, 1.8, MarkingType::kBottsDots)},
                         {}, 25.0, 0.0)
                  .ok());
  EXPECT_TRUE(map.cell(5, -1).lane_passable);
  EXPECT_TRUE(map.cell(5, 1).lane_passable);
  EXPECT_FALSE(map.cell(5, -2).lane_passable);
  EXPECT_FALSE(map.cell(5, 2).lane_passable);
  // With undetected_marking_blocks off they are not.
  DpdmParams lenient;
  lenient.undetected_marking_blocks = false;
  DrivabilityMap open = make_map(lenient);
  ASSERT_TRUE(open.update(0, {}, {}, 25.0, 0.0).ok());
  EXPECT_TRUE(open.cell(5, -2).lane_passable);
}

TEST(DrivabilityMap, ProbabilitiesStayInTheUnitInterval) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  DrivabilityMap map = make_map();
  TimestampNs t = 0;
  for (int k = 0; k < 300; ++k) {
    std::vector<TrackedObject> objects;
    const int n = static_cast<int>(40 * u(rng));
    for (int i = 0; i < n; ++i) {
      objects.push_back(make_car(i, 20.0 * u(rng) - 10.0, 120.0 * u(rng) - 60.0, 40.0 * u(rng), 3 + 15 * u(rng)));
      objects.back().heading = 0.6 * u(rng) - 0.3;
    }
    const MarkingType kinds[] = {MarkingType::kNotDetected, MarkingType::kSolid, MarkingType::kDashed,
                                 MarkingType::kBottsDots};
    auto lanes = three_lanes(kinds[k % 4], kinds[(k / 4) % 4], 3.0 + u(rng), 0.1 * u(rng) - 0.05, 4e-3 * u(rng) - 2e-3);
    if (k % 7 == 0) lanes.resize(k % 3);
    t += static_cast<TimestampNs>(3e8 * u(rng));  // 0 .. 0.3 s, including repeats of t
    ASSERT_TRUE(map.update(t, lanes, objects, 30.0 * u(rng), 0.4 * u(rng) - 0.2).ok());
    for (const MapCell& c : map.map_cells()) {
      ASSERT_GE(c.probability_drivable, 0.0);
      ASSERT_LE(c.probability_drivable, 1.0);
      ASSERT_LE(c.probability_drivable, c.probability_given_vehicles);
      ASSERT_LE(c.probability_drivable, c.probability_given_lanes);
    }
  }
}

// With the same observations every 0.1 s each cell converges to the fixed point of Eq. 7.8 + 7.5:
// the lower of the two evidence streams' stationary values.
TEST(DrivabilityMap, TheMarkovFilterConvergesToItsStationaryValue) {
  const DpdmParams params;
  DrivabilityMap map = make_map(params);
  const TrackedObject car = make_car(1, 3.7, 22.5, 25.0);  // right lane, rows ego+4 (z 20 .. 25)
  for (int k = 0; k < 200; ++k) {
    ASSERT_TRUE(map.update(k * kStep, three_lanes(MarkingType::kDashed, MarkingType::kDashed), {car}, 25.0, 0.0).ok());
  }
  const BinaryObservationModel vehicles{params.p_vehicle_free_given_drivable, params.p_vehicle_free_given_blocked};
  const BinaryObservationModel lanes{params.p_lane_pass_given_drivable, params.p_lane_pass_given_blocked};
  const double dt = 0.1;
  const double free_and_passable = std::min(stationary_probability(map.chain(), dt, vehicles, true),
                                            stationary_probability(map.chain(), dt, lanes, true));
  const double occupied = stationary_probability(map.chain(), dt, vehicles, false);
  const double beyond_solid = stationary_probability(map.chain(), dt, lanes, false);
  const int ego = map.ego_row();
  EXPECT_NEAR(map.cell(ego, 0).probability_drivable, free_and_passable, 1e-9);
  EXPECT_NEAR(map.cell(ego, -1).probability_drivable, free_and_passable, 1e-9);
  EXPECT_NEAR(map.cell(ego + 4, 1).probability_drivable, occupied, 1e-9);
  EXPECT_NEAR(map.cell(ego, 2).probability_drivable, beyond_solid, 1e-9);
  EXPECT_GT(free_and_passable, 0.95);
  EXPECT_LT(occupied, 0.05);
}

TEST(DrivabilityMap, RejectsBadInputsAndKeepsItsState) {
  DrivabilityMap map = make_map();
  const auto lanes = three_lanes(MarkingType::kDashed, MarkingType::kDashed);
  ASSERT_TRUE(map.update(kStep, lanes, {make_car(1, 0, 10, 20)}, 25.0, 0.0).ok());
  const std::vector<DrivabilityCell> before = map.cells();

  const Status back = map.update(0, lanes, {}, 25.0, 0.0);
  EXPECT_EQ(back.code(), StatusCode::kOutOfRange);
  TrackedObject nan_car = make_car(2, 0, 10, 20);
  nan_car.position.x() = std::nan("");
  Status s = map.update(2 * kStep, lanes, {nan_car}, 25.0, 0.0);
  EXPECT_EQ(s.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("objects[0].position"), std::string::npos) << s.message();
  auto twice = lanes;
  twice.push_back(lanes[1]);
  s = map.update(2 * kStep, twice, {}, 25.0, 0.0);
  EXPECT_NE(s.message().find("boundaries[4].position"), std::string::npos) << s.message();
  EXPECT_FALSE(map.update(2 * kStep, lanes, {}, -1.0, 0.0).ok());
  EXPECT_FALSE(map.update(2 * kStep, lanes, {}, 25.0, 5.0).ok());
  TrackedObject flat = make_car(3, 0, 10, 20);
  flat.width = 0.0;
  EXPECT_FALSE(map.update(2 * kStep, lanes, {flat}, 25.0, 0.0).ok());

  ASSERT_EQ(*map.last_update(), kStep);
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(map.cells()[i].probability_drivable, before[i].probability_drivable);
    EXPECT_EQ(map.cells()[i].occupant_track_ids, before[i].occupant_track_ids);
  }
  map.reset();
  EXPECT_FALSE(map.updated());
  EXPECT_TRUE(map.update(0, lanes, {}, 25.0, 0.0).ok());
}

TEST(DrivabilityMap, ExportedCellsMirrorTheMapCells) {
  DrivabilityMap map = make_map();
  ASSERT_TRUE(map.update(0, curved_lanes(), {make_car(4, 0.3, 8.0, 20.0)}, 25.0, 0.0).ok());
  for (std::size_t i = 0; i < map.cells().size(); ++i) {
    const DrivabilityCell& e = map.cells()[i];
    const MapCell& c = map.map_cells()[i];
    EXPECT_EQ(e.row, c.row);
    EXPECT_EQ(e.lane, c.lane);
    EXPECT_EQ(e.corners, c.quad.corners);
    EXPECT_EQ(e.probability_drivable, c.probability_drivable);
    EXPECT_EQ(e.occupant_track_ids.size(), c.occupants.size());
  }
}

}  // namespace
}  // namespace surround::dpdm

namespace surround::dpdm {
namespace {

// The cell geometry and Eq. 7.6 flags a map holds, to compare two maps.
void expect_same_geometry(const DrivabilityMap& a, const DrivabilityMap& b, const std::string& when) {
  ASSERT_EQ(a.map_cells().size(), b.map_cells().size());
  for (std::size_t i = 0; i < a.map_cells().size(); ++i) {
    const MapCell& ca = a.map_cells()[i];
    const MapCell& cb = b.map_cells()[i];
    EXPECT_EQ(ca.lane_passable, cb.lane_passable) << when << ", cell " << i;
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(ca.quad.corners[k], cb.quad.corners[k]) << when << ", cell " << i << " corner " << k;
      EXPECT_EQ(ca.quad.lines[k].c, cb.quad.lines[k].c) << when << ", cell " << i << " line " << k;
    }
  }
  EXPECT_EQ(a.crossing_allowed(Side::kLeft), b.crossing_allowed(Side::kLeft)) << when;
  EXPECT_EQ(a.crossing_allowed(Side::kRight), b.crossing_allowed(Side::kRight)) << when;
}

// The map keeps its cells while the boundaries (and, without boundaries, the path curvature) are
// the same, and rebuilds them as soon as anything they are built from changes: after every update
// its cells equal those of a new map given only that update.
TEST(DrivabilityMap, RebuildsItsCellsWhenTheLanesChangeAndOnlyThen) {
  const std::vector<LaneBoundary> straight = three_lanes(MarkingType::kDashed, MarkingType::kDashed);
  const std::vector<LaneBoundary> curved = three_lanes(MarkingType::kDashed, MarkingType::kDashed, 3.7, 0.02, 1e-3);
  std::vector<LaneBoundary> solid_left = straight;
  solid_left[1].marking = MarkingType::kSolid;
  std::vector<LaneBoundary> less_sure = straight;
  less_sure[2].confidence = 0.3;
  std::vector<LaneBoundary> reordered = {straight[2], straight[0], straight[3], straight[1]};
  struct Step {
    std::vector<LaneBoundary> lanes;
    double speed;     // [m/s]
    double yaw_rate;  // [rad/s]
  };
  const std::vector<Step> steps = {{straight, 25, 0.0},    {straight, 25, 0.0},  {curved, 25, 0.0},
                                   {curved, 25, 0.1},      {straight, 25, 0.0},  {solid_left, 25, 0.0},
                                   {straight, 25, 0.0},    {less_sure, 25, 0.0}, {reordered, 25, 0.0},
                                   {{}, 25, 0.0},          {{}, 25, 0.2},        {{}, 20, 0.2},
                                   {{}, 1.0, 0.2},         {{}, 1.5, 0.3},       {{straight[1]}, 25, 0.0},
                                   {{straight[2]}, 25, 0.0}};
  auto map = DrivabilityMap::create(DpdmParams{});
  ASSERT_TRUE(map.ok());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Step& s = steps[k];
    ASSERT_TRUE(map->update(static_cast<TimestampNs>(k) * kStep, s.lanes, {}, s.speed, s.yaw_rate).ok());
    auto fresh = DrivabilityMap::create(DpdmParams{});
    ASSERT_TRUE(fresh.ok());
    ASSERT_TRUE(fresh->update(0, s.lanes, {}, s.speed, s.yaw_rate).ok());
    expect_same_geometry(*map, *fresh, "step " + std::to_string(k));
  }
}

}  // namespace
}  // namespace surround::dpdm
