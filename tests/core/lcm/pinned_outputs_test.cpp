// Pins the outputs of the map and the recommender on fixed, seeded scenes: every cell's P(D),
// occupancy, occupants and corners, the objects' lanes and predictions, and every side's DP table
// and recommendation. Speed work on core/dpdm and core/lcm must not change any of them. The
// golden values were printed by this test (SURROUND_PRINT_PINNED=1) before that work.
// Re-pinned once, on purpose (session 5): the RSS rule's lane-order shielding now uses the order at
// the change start, not now (a car the ego passes while preparing no longer hides the ones beyond
// it). That changed frames 34, 35, 36 and 39 of 60, all on the left side's rearward plan: target
// cells turned infeasible (their flags, the sums of their local and cumulative costs), and in frame
// 36 the left recommendation itself (its cost, acceleration and timing); nothing else moved.
// Recommender.ACarPassedWhilePreparingNoLongerShieldsTheOnesBeyondIt tests the rule.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/dpdm/dpdm_scene.hpp"
#include "surround/lcm/recommender.hpp"

namespace surround::lcm {
namespace {

using dpdm::testing::make_boundary;

constexpr TimestampNs kStep = 100'000'000;  // [ns] 10 Hz

// A seeded road: `count` vehicles over five lanes within +-range m of the ego, some trucks, some
// drifting sideways, some turning, with non-trivial covariances.
std::vector<TrackedObject> traffic(unsigned seed, int count, double range, double speed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<TrackedObject> objects;
  for (int i = 0; i < count; ++i) {
    TrackedObject o;
    o.track_id = static_cast<std::uint32_t>(i + 1);
    const double lane = std::floor(5.0 * u(rng)) - 2.0;
    o.position = {3.7 * lane + 1.2 * u(rng) - 0.6, 2.0 * range * u(rng) - range};  // [m]
    o.velocity = {0.8 * u(rng) - 0.4, speed + 8.0 * u(rng) - 4.0};                // [m/s]
    o.length = i % 6 == 0 ? 12.0 : 4.5;
    o.width = i % 6 == 0 ? 2.5 : 1.8;
    o.heading = 0.04 * u(rng) - 0.02;
    o.yaw_rate = i % 4 == 0 ? 0.1 * u(rng) - 0.05 : 0.0;
    o.covariance.diagonal() << 0.2 + u(rng), 0.1 + u(rng), 0.3 + u(rng), 0.2 + u(rng);
    o.covariance(0, 1) = o.covariance(1, 0) = 0.05;
    o.confirmed = true;
    objects.push_back(o);
  }
  return objects;
}

// Moves the vehicles by dt [s] relative to an ego at ego_speed [m/s] going straight.
void advance(std::vector<TrackedObject>& objects, double dt, double ego_speed) {
  for (TrackedObject& o : objects) {
    o.position.x() += o.velocity.x() * dt;
    o.position.y() += (o.velocity.y() - ego_speed) * dt;
    o.heading += o.yaw_rate * dt;
  }
}

struct Frame {
  std::vector<LaneBoundary> lanes;
  std::vector<TrackedObject> objects;
  double ego_speed = 25.0;  // [m/s]
  double ego_yaw_rate = 0.0;  // [rad/s]
  ManeuverContext context;
};

// The scenes: a curved 5-lane highway whose lanes stay the same for some frames and then change
// (and lose a boundary), a sparse highway with a merge, and slow urban traffic with no boundaries
// (lanes from the path curvature) and a changing yaw rate.
std::vector<std::vector<Frame>> scenes() {
  std::vector<std::vector<Frame>> all;
  {
    std::vector<Frame> s;
    std::vector<TrackedObject> objects = traffic(7, 30, 60.0, 25.0);
    for (int k = 0; k < 8; ++k) {
      Frame f;
      const double shift = k < 4 ? 0.0 : 0.05 * (k - 3);  // [m] lanes constant, then moving
      f.lanes = {make_boundary(BoundaryPosition::kLeftOfLeftLane, -5.55 + shift, MarkingType::kDashed, 0.01, 1e-3,
                               -1e-5),
                 make_boundary(BoundaryPosition::kEgoLeft, -1.85 + shift, MarkingType::kDashed, 0.01, 1e-3, -1e-5),
                 make_boundary(BoundaryPosition::kEgoRight, 1.85 + shift, MarkingType::kDashed, 0.01, 1e-3, -1e-5),
                 make_boundary(BoundaryPosition::kRightOfRightLane, 5.55 + shift, MarkingType::kSolid, 0.01, 1e-3,
                               -1e-5)};
      if (k >= 6) f.lanes.pop_back();
      f.objects = objects;
      f.ego_speed = 25.0;
      f.ego_yaw_rate = 0.01;
      s.push_back(f);
      advance(objects, 0.1, 25.0);
    }
    all.push_back(s);
  }
  {
    std::vector<Frame> s;
    std::vector<TrackedObject> objects = traffic(11, 6, 120.0, 27.0);
    for (TrackedObject& o : objects) {  // nobody in or moving to the left lane
      if (o.position.x() < -1.8) o.position.x() += 7.4;
      o.velocity.x() = 0.0;
    }
    for (int k = 0; k < 6; ++k) {
      Frame f;
      f.lanes = {make_boundary(BoundaryPosition::kEgoLeft, -1.8, MarkingType::kDashed),
                 make_boundary(BoundaryPosition::kEgoRight, 1.9, k < 3 ? MarkingType::kSolid : MarkingType::kDashed)};
      f.objects = objects;
      f.ego_speed = 27.0;
      if (k >= 2) {
        f.context.merge_side = Side::kLeft;
        f.context.ego_lane_end = 120.0;
      }
      s.push_back(f);
      advance(objects, 0.1, 27.0);
    }
    all.push_back(s);
  }
  {
    std::vector<Frame> s;
    std::vector<TrackedObject> objects = traffic(23, 12, 50.0, 11.0);
    for (int k = 0; k < 6; ++k) {
      Frame f;
      if (k >= 2) {
        f.lanes = {make_boundary(BoundaryPosition::kEgoLeft, -1.7, MarkingType::kDashed, 0.02, -2e-3),
                   make_boundary(BoundaryPosition::kEgoRight, 1.7, MarkingType::kDashed, 0.02, -2e-3)};
      }
      f.objects = objects;
      f.ego_speed = 11.0 + 0.2 * k;
      f.ego_yaw_rate = 0.02 * k - 0.04;
      s.push_back(f);
      advance(objects, 0.1, f.ego_speed);
    }
    all.push_back(s);
  }
  return all;
}

struct Fingerprint {
  std::vector<double> values;
  std::string discrete;
};

void add(Fingerprint& fp, double v) { fp.values.push_back(std::isfinite(v) ? v : 1e300); }

void add_plan(Fingerprint& fp, const ManeuverPlan& plan) {
  std::ostringstream os;
  os << "p" << plan.valid << plan.target_row << ":" << plan.target_offset << "[";
  for (const PathCell& c : plan.path) os << c.lane << "," << c.row << ";";
  os << "]s";
  for (bool b : plan.switched_at) os << b;
  os << "f";
  for (int i = 0; i < 2; ++i) {
    for (const CellCost& c : plan.cells[i]) os << c.available << c.feasible;
  }
  fp.discrete += os.str();
  add(fp, plan.cost);
  add(fp, plan.acceleration);
  add(fp, plan.timing);
  for (int i = 0; i < 2; ++i) {
    double local = 0.0, accel = 0.0, times = 0.0, cumulative = 0.0;
    for (std::size_t j = 0; j < plan.cells[i].size(); ++j) {
      const CellCost& c = plan.cells[i][j];
      const double w = static_cast<double>(j + 1);
      local += w * c.local;
      accel += w * (c.preparation_acceleration + 3.0 * c.safe_acceleration);
      times += w * (c.preparation_time + 3.0 * c.safe_time);
      if (std::isfinite(plan.cumulative[i][j])) cumulative += w * plan.cumulative[i][j];
    }
    add(fp, local);
    add(fp, accel);
    add(fp, times);
    add(fp, cumulative);
  }
}

Fingerprint fingerprint(const dpdm::DrivabilityMap& map, const std::array<SidePlan, 2>& plans) {
  Fingerprint fp;
  double pd = 0.0, pv = 0.0, pl = 0.0, corners = 0.0, lines = 0.0, occupants = 0.0;
  std::ostringstream os;
  for (std::size_t i = 0; i < map.map_cells().size(); ++i) {
    const dpdm::MapCell& c = map.map_cells()[i];
    const double w = static_cast<double>(i + 1);
    pd += w * c.probability_drivable;
    pv += w * c.probability_given_vehicles;
    pl += w * c.probability_given_lanes;
    for (int k = 0; k < 4; ++k) {
      corners += w * (c.quad.corners[k].x() + 3.0 * c.quad.corners[k].y()) * (k + 1);
      lines += w * (c.quad.lines[k].a + 3.0 * c.quad.lines[k].b + 7.0 * c.quad.lines[k].c) * (k + 1);
    }
    if (c.occupied || !c.lane_passable) os << i << (c.occupied ? "o" : "") << (c.lane_passable ? "" : "x");
    for (const dpdm::Occupant& o : c.occupants) {
      os << "#" << o.track_id;
      occupants += w * (o.position.x() + 3.0 * o.position.y() + 5.0 * o.velocity.y());
    }
    if (map.cells()[i].occupant_track_ids.size() != c.occupants.size()) os << "EXPORT-MISMATCH";
    os << " ";
  }
  double predicted = 0.0;
  os << "|lanes ";
  for (const dpdm::MapObject& o : map.objects()) {
    os << o.lane << " ";
    predicted += o.predicted.position.x() + 3.0 * o.predicted.position.y() + o.predicted.covariance.trace() +
                 o.predicted.covariance(0, 2) + o.predicted.heading;
  }
  fp.discrete = os.str() + "|";
  for (double v : {pd, pv, pl, corners, lines, occupants, predicted}) add(fp, v);
  for (const SidePlan& sp : plans) {
    fp.discrete += "side" + std::to_string(static_cast<int>(sp.kind)) + std::to_string(sp.lane_exists) +
                   std::to_string(sp.crossing_allowed) + std::to_string(sp.best.valid) +
                   std::to_string(sp.best.target_row);
    add(fp, sp.best.cost);
    add(fp, sp.best.acceleration);
    add(fp, sp.best.timing);
    add_plan(fp, sp.forward);
    add_plan(fp, sp.rearward);
  }
  return fp;
}

// One hash of the discrete part, so that the golden table stays short.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// The defaults these outputs were recorded with: session 6 turned on the IDM ego, the leader check for
// every manoeuvre, rss_passed_accel and lane_entry_time by default; the pinned sets keep the earlier
// values so the golden table still pins the code (each rule has tests of its own).
LcmParams recorded_defaults() {
  LcmParams p;
  p.rss_ego_idm = false;
  p.rss_leader_may_change = false;
  p.rss_leader_change_above = 0.0;
  p.rss_passed_accel = 0.0;
  p.lane_entry_time = 0.0;
  p.preparation_time_step = 0.0;  // session 7's quicker preparations (on by default) are not in the recording
  p.rss_distance_margin = 0.0;    // nor session 7's distance margin
  return p;
}

// Runs every scene with the recorded default params, the recommender tests' nominal ones and the ranges
// surround-eval-lcm uses, and returns the fingerprint of every frame.
std::vector<Fingerprint> run_all() {
  std::vector<Fingerprint> out;
  LcmParams nominal = recorded_defaults();
  nominal.observed_range_ahead = 1000.0;
  nominal.observed_range_behind = 1000.0;
  nominal.rss_other_accel = 0.0;
  nominal.rss_ego_change_accel = 0.0;
  nominal.rss_ego_return_decel = 0.0;
  nominal.rss_follower_may_pass = false;
  LcmParams long_range = recorded_defaults();  // as surround-eval-lcm runs it
  long_range.observed_range_ahead = 240.0;
  long_range.observed_range_behind = 240.0;
  for (const LcmParams& params : {recorded_defaults(), nominal, long_range}) {
    for (const std::vector<Frame>& scene : scenes()) {
      auto map = dpdm::DrivabilityMap::create(dpdm::DpdmParams{});
      EXPECT_TRUE(map.ok());
      TimestampNs t = 0;
      for (const Frame& f : scene) {
        EXPECT_TRUE(map->update(t, f.lanes, f.objects, f.ego_speed, f.ego_yaw_rate).ok());
        t += kStep;
        out.push_back(fingerprint(*map, plan_maneuvers(*map, f.ego_speed, params, f.context)));
      }
    }
  }
  return out;
}

struct Golden {
  std::uint64_t discrete;
  std::vector<double> values;
};

// clang-format off
const std::vector<Golden> kGolden = {
#include "pinned_outputs_golden.inc"
};
// clang-format on

TEST(PinnedOutputs, TheMapAndTheRecommenderGiveTheRecordedOutputsOnFixedScenes) {
  const std::vector<Fingerprint> now = run_all();
  if (std::getenv("SURROUND_PRINT_PINNED")) {
    for (const Fingerprint& fp : now) {
      std::printf("{%lluull, {", static_cast<unsigned long long>(fnv1a(fp.discrete)));
      for (std::size_t i = 0; i < fp.values.size(); ++i) std::printf("%s%.17g", i ? ", " : "", fp.values[i]);
      std::printf("}},\n");
    }
    GTEST_SKIP() << "printed the golden table";
  }
  ASSERT_EQ(now.size(), kGolden.size());
  for (std::size_t f = 0; f < now.size(); ++f) {
    EXPECT_EQ(fnv1a(now[f].discrete), kGolden[f].discrete) << "frame " << f << ": " << now[f].discrete;
    ASSERT_EQ(now[f].values.size(), kGolden[f].values.size()) << "frame " << f;
    for (std::size_t i = 0; i < now[f].values.size(); ++i) {
      const double g = kGolden[f].values[i];
      EXPECT_NEAR(now[f].values[i], g, 1e-9 * std::max(1.0, std::abs(g))) << "frame " << f << " value " << i;
    }
  }
}

// The scenes must exercise what they pin: valid and invalid recommendations, occupied cells.
TEST(PinnedOutputs, TheScenesHaveValidAndInvalidRecommendations) {
  int valid = 0, invalid = 0;
  for (const std::vector<Frame>& scene : scenes()) {
    auto map = dpdm::DrivabilityMap::create(dpdm::DpdmParams{});
    ASSERT_TRUE(map.ok());
    TimestampNs t = 0;
    for (const Frame& f : scene) {
      ASSERT_TRUE(map->update(t, f.lanes, f.objects, f.ego_speed, f.ego_yaw_rate).ok());
      t += kStep;
      LcmParams long_range = recorded_defaults();
      long_range.observed_range_ahead = 240.0;
      long_range.observed_range_behind = 240.0;
      for (const SidePlan& sp : plan_maneuvers(*map, f.ego_speed, long_range, f.context)) {
        (sp.best.valid ? valid : invalid)++;
      }
    }
  }
  EXPECT_GT(valid, 0);
  EXPECT_GT(invalid, 0);
}

}  // namespace
}  // namespace surround::lcm
