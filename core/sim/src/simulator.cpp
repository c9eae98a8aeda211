#include "surround/sim/simulator.hpp"

#include <algorithm>
#include <cmath>

namespace surround::sim {
namespace {

// Streams of the scenario seed.
constexpr std::uint64_t kRoadStream = 1;
constexpr std::uint64_t kTrafficStream = 2;

constexpr double kRoadLookahead = 3000.0;  // [m] the road is extended when the ego vehicle gets this close to its end
constexpr double kRoadChunk = 8000.0;      // [m] generated ahead of the ego vehicle at each extension
constexpr double kSpawnNeighbourRange = 300.0;  // [m] a spawned vehicle matches the speed of neighbours this close

double gap_between(const Vehicle& follower, const Vehicle& leader) {
  return leader.station - follower.station - 0.5 * (leader.length + follower.length);
}

// Order in a lane: by station, ties by id.
bool ahead_of(const Vehicle& a, const Vehicle& b) {
  return a.station != b.station ? a.station > b.station : a.id > b.id;
}

}  // namespace

Simulator::Simulator(const ScenarioConfig& config)
    : config_(config), traffic_rng_(derive_seed(config.seed, kTrafficStream)) {}

Result<Simulator> Simulator::create(const ScenarioConfig& config) {
  SURROUND_RETURN_IF_ERROR(validate(config));
  Result<Road> road = Road::create(config.road, derive_seed(config.seed, kRoadStream));
  if (!road.ok()) return road.status();
  road->extend_to(config.ego.start_station + kRoadChunk);
  Simulator sim(config);
  sim.world_.road = std::make_shared<const Road>(std::move(road).value());
  sim.world_.time_ns = config.start_time_ns;
  sim.world_.ego_rear_axle_to_center = config.ego.rear_axle_to_center;
  sim.spawn_every_steps_ = std::max<std::int64_t>(1, std::llround(config.traffic.spawn_interval / config.step));
  sim.decide_every_steps_ = std::max<std::int64_t>(1, std::llround(config.traffic.decision_interval / config.step));
  sim.populate();
  sim.rebuild_lanes();
  sim.update_ego_motion(std::numeric_limits<double>::quiet_NaN());
  return sim;
}

void Simulator::set_ego_override(std::optional<EgoCommand> command) { ego_override_ = std::move(command); }

Vehicle Simulator::make_vehicle(bool truck) {
  const TrafficParams& t = config_.traffic;
  Vehicle v;
  v.id = next_vehicle_id_++;
  v.object_class = truck ? ObjectClass::kTruck : ObjectClass::kCar;
  if (truck) {
    v.length = traffic_rng_.uniform(t.truck_min_length, t.truck_max_length);
    v.width = t.truck_width;
    v.height = 3.8;
    v.idm = t.truck_idm;
    v.idm.desired_speed = traffic_rng_.uniform(t.truck_min_desired_speed, t.truck_max_desired_speed);
    v.idm.time_headway = traffic_rng_.uniform(t.min_time_headway, t.max_time_headway) + 0.2;
  } else {
    v.length = traffic_rng_.uniform(t.car_min_length, t.car_max_length);
    v.width = traffic_rng_.uniform(t.car_min_width, t.car_max_width);
    v.height = traffic_rng_.uniform(1.4, 1.8);
    v.idm = t.car_idm;
    v.idm.desired_speed = traffic_rng_.uniform(t.car_min_desired_speed, t.car_max_desired_speed);
    v.idm.time_headway = traffic_rng_.uniform(t.min_time_headway, t.max_time_headway);
  }
  v.mobil = t.mobil;
  v.mobil.politeness = traffic_rng_.uniform(t.min_politeness, t.max_politeness);
  // Stagger the first decisions so not every vehicle is eligible at once.
  v.time_since_lane_change = traffic_rng_.uniform(0.0, v.mobil.cooldown);
  return v;
}

void Simulator::populate() {
  const Road& road = *world_.road;
  const TrafficParams& t = config_.traffic;
  const EgoParams& e = config_.ego;

  Vehicle ego;
  ego.id = 0;
  ego.is_ego = true;
  ego.object_class = ObjectClass::kCar;
  ego.length = e.length;
  ego.width = e.width;
  ego.height = e.height;
  ego.idm = e.idm;
  ego.mobil = e.mobil;
  ego.station = e.start_station;
  ego.lane = e.start_lane >= 0 ? e.start_lane : traffic_rng_.uniform_int(0, road.lane_count() - 1);
  ego.lateral = road.lane_center(ego.lane, ego.station);
  ego.speed = e.start_speed >= 0 ? e.start_speed : e.idm.desired_speed;
  ego.time_since_lane_change = 0.0;
  world_.vehicles.reserve(static_cast<std::size_t>(
      2 + 1.5 * std::max(0.0, t.density) * (t.window_ahead + t.window_behind) / 1000.0 * road.lane_count()));
  world_.vehicles.push_back(ego);

  if (t.density <= 0.0) return;
  const double spacing = 1000.0 / t.density;  // [m] mean centre-to-centre distance
  for (int lane = 0; lane < road.lane_count(); ++lane) {
    // Walk from the front of the window backwards, each vehicle at a speed it can hold behind its leader.
    const Vehicle* leader = nullptr;
    std::size_t leader_index = 0;
    double s = ego.station + t.window_ahead - traffic_rng_.uniform(0.0, spacing);
    bool ego_placed = lane != ego.lane;
    while (s > ego.station - t.window_behind) {
      Vehicle v = make_vehicle(traffic_rng_.bernoulli(t.truck_fraction));
      double speed = v.idm.desired_speed;
      if (leader) {
        const double gap_mean = std::max(spacing - 0.5 * (v.length + leader->length), v.idm.minimum_gap + 3.0);
        const double gap = std::max(v.idm.minimum_gap + 3.0, gap_mean * traffic_rng_.uniform(0.6, 1.4));
        s = leader->station - 0.5 * (v.length + leader->length) - gap;
        speed = std::min({speed, idm_equilibrium_speed(v.idm, gap), leader->speed + 1.0});
      }
      v.station = s;
      v.speed = speed;
      if (!ego_placed && v.station < ego.station + 0.5 * (ego.length + v.length) + ego.idm.minimum_gap +
                                         ego.idm.time_headway * ego.speed) {
        // The ego vehicle takes this place in its lane; continue behind it.
        ego_placed = true;
        leader = &world_.vehicles.front();
        --next_vehicle_id_;
        continue;
      }
      v.lane = lane;
      v.lateral = road.lane_center(lane, v.station);
      if (v.station < ego.station - t.window_behind) break;
      world_.vehicles.push_back(v);
      leader_index = world_.vehicles.size() - 1;
      leader = &world_.vehicles[leader_index];
    }
  }
}

void Simulator::rebuild_lanes() {
  const int lane_slots = world_.road->lane_count() + (world_.road->has_on_ramp() ? 1 : 0);
  lanes_.assign(static_cast<std::size_t>(lane_slots), {});
  for (std::size_t i = 0; i < world_.vehicles.size(); ++i) {
    for (int lane = 0; lane < lane_slots; ++lane) {
      if (world_.vehicles[i].occupies(lane)) lanes_[static_cast<std::size_t>(lane)].push_back(i);
    }
  }
  for (auto& list : lanes_) {
    std::sort(list.begin(), list.end(),
              [&](std::size_t a, std::size_t b) { return ahead_of(world_.vehicles[b], world_.vehicles[a]); });
  }
}

std::optional<std::size_t> Simulator::leader_in(int lane, const Vehicle& v) const {
  if (lane < 0 || lane >= static_cast<int>(lanes_.size())) return std::nullopt;
  const auto& list = lanes_[static_cast<std::size_t>(lane)];
  auto it = std::upper_bound(list.begin(), list.end(), &v, [&](const Vehicle* key, std::size_t idx) {
    return ahead_of(world_.vehicles[idx], *key);
  });
  if (it == list.end()) return std::nullopt;
  return *it;
}

std::optional<std::size_t> Simulator::follower_in(int lane, const Vehicle& v) const {
  if (lane < 0 || lane >= static_cast<int>(lanes_.size())) return std::nullopt;
  const auto& list = lanes_[static_cast<std::size_t>(lane)];
  auto it = std::lower_bound(list.begin(), list.end(), &v, [&](std::size_t idx, const Vehicle* key) {
    return ahead_of(*key, world_.vehicles[idx]);
  });
  if (it == list.begin()) return std::nullopt;
  return *(it - 1);
}

double Simulator::acceleration_with_leader(const Vehicle& v, int lane, std::optional<std::size_t> leader) const {
  IdmParams p = v.idm;
  if (v.slowdown_remaining > 0.0) p.desired_speed = std::max(0.5, v.slowdown_speed);
  double a = kNoLeaderGap;
  if (leader) {
    const Vehicle& l = world_.vehicles[*leader];
    a = idm_acceleration(p, v.speed, gap_between(v, l), l.speed);
  } else {
    a = idm_acceleration(p, v.speed, kNoLeaderGap, 0.0);
  }
  if (lane == v.lane) {
    // A lane that ends is a standing obstacle at its end.
    if (const auto end = world_.road->lane_end(lane); end && *end > v.station) {
      a = std::min(a, idm_acceleration(p, v.speed, *end - v.station - 0.5 * v.length, 0.0));
    }
  }
  return a;
}

double Simulator::lane_end_urgency(const Vehicle& v) const {
  // lane_end_urgency at the lookahead distance, growing as 1 / distance to ten times that near the
  // end, so that in the end any safe gap is taken.
  const TrafficParams& t = config_.traffic;
  const auto end = world_.road->lane_end(v.lane);
  if (!end || *end - v.station >= t.lane_end_lookahead) return 0.0;
  const double distance = std::max(*end - v.station, 0.1 * t.lane_end_lookahead);
  return t.lane_end_urgency * t.lane_end_lookahead / distance;
}

std::optional<int> Simulator::merge_target(const Vehicle& v) const {
  const Road& road = *world_.road;
  for (int direction : {-1, +1}) {
    const int target = v.lane + direction;
    if (!road.lane_exists(target, v.station) || road.lane_end(target)) continue;
    if (road.crossable(direction < 0 ? v.lane : v.lane + 1, v.station)) return target;
  }
  return std::nullopt;
}

double Simulator::acceleration_of(std::size_t index) const {
  const Vehicle& v = world_.vehicles[index];
  if (v.is_ego && ego_override_ && ego_override_->acceleration) return *ego_override_->acceleration;
  double a = std::numeric_limits<double>::infinity();
  for (int lane = 0; lane < static_cast<int>(lanes_.size()); ++lane) {
    if (v.occupies(lane)) a = std::min(a, acceleration_with_leader(v, lane, leader_in(lane, v)));
  }
  // Gap seeking before a lane end: the vehicle alongside or just ahead in the target lane acts as a
  // soft leader (braking at most b), so the merging vehicle falls in behind it instead of riding
  // next to it until the lane ends.
  if (!v.lane_change && lane_end_urgency(v) > 0.0) {
    if (const auto target = merge_target(v)) {
      std::optional<std::size_t> other = follower_in(*target, v);
      if (!other || gap_between(world_.vehicles[*other], v) >= 0.0) other = leader_in(*target, v);
      if (other) {
        const Vehicle& o = world_.vehicles[*other];
        const double gap = std::max(gap_between(v, o), 0.5);
        a = std::min(a, std::max(idm_acceleration(v.idm, v.speed, gap, o.speed), -v.idm.comfortable_deceleration));
      }
    }
  }
  // Courtesy (zip merging): a merging vehicle just ahead in an adjacent ending lane is a soft leader too.
  for (int direction : {-1, +1}) {
    const int side = v.lane + direction;
    if (side < 0 || side >= static_cast<int>(lanes_.size()) || !world_.road->lane_end(side)) continue;
    const auto other = leader_in(side, v);
    if (!other) continue;
    const Vehicle& o = world_.vehicles[*other];
    if (o.lane_change || lane_end_urgency(o) <= 0.0 || merge_target(o) != v.lane) continue;
    const double gap = gap_between(v, o);
    if (gap <= 0.0) continue;
    a = std::min(a, std::max(idm_acceleration(v.idm, v.speed, gap, o.speed), -v.idm.comfortable_deceleration));
  }
  return std::max(a, -config_.traffic.max_deceleration);
}

void Simulator::start_lane_change(Vehicle& v, int to_lane) {
  LaneChange change;
  change.from_lane = v.lane;
  change.to_lane = to_lane;
  change.start_lateral = v.lateral;
  change.duration = traffic_rng_.uniform(v.mobil.min_duration, v.mobil.max_duration);
  v.lane_change = change;
  v.lane = to_lane;
  ++lane_changes_started_;
}

bool Simulator::try_lane_change(std::size_t index, int direction, bool forced) {
  Vehicle& v = world_.vehicles[index];
  const Road& road = *world_.road;
  const int target = v.lane + direction;
  if (v.lane_change || !road.lane_exists(target, v.station)) return false;
  if (forced) {
    start_lane_change(v, target);
    return true;
  }
  return false;
}

void Simulator::decide_lane_changes() {
  const Road& road = *world_.road;
  for (std::size_t i = 0; i < world_.vehicles.size(); ++i) {
    const Vehicle& v = world_.vehicles[i];
    if (v.lane_change || v.time_since_lane_change < v.mobil.cooldown) continue;
    if (v.is_ego && (!config_.ego.autonomous_lane_changes || ego_override_)) continue;
    const double urgency = lane_end_urgency(v);
    if (v.speed < config_.traffic.min_lane_change_speed && urgency == 0.0) continue;  // discretionary changes need some speed
    const double a_current = acceleration_of(i);
    const auto old_follower = follower_in(v.lane, v);
    const auto old_leader = leader_in(v.lane, v);

    int best_direction = 0;
    double best_incentive = 0.0;
    for (int direction : {-1, +1}) {
      const int target = v.lane + direction;
      if (!road.lane_exists(target, v.station) || !road.lane_exists(target, v.station + 50.0)) continue;
      if (road.lane_end(target)) continue;  // never enter a lane that ends
      const int boundary = direction < 0 ? v.lane : v.lane + 1;
      if (!road.crossable(boundary, v.station)) continue;  // Eq. 7.6: solid lines are not crossed

      const auto new_leader = leader_in(target, v);
      const auto new_follower = follower_in(target, v);
      // Safety: gaps of at least s0 on both sides, and MOBIL's b_safe for the new follower.
      if (new_leader && gap_between(v, world_.vehicles[*new_leader]) < v.idm.minimum_gap) continue;
      double a_new_follower_before = 0.0, a_new_follower_after = 0.0;
      if (new_follower) {
        const Vehicle& f = world_.vehicles[*new_follower];
        if (gap_between(f, v) < f.idm.minimum_gap) continue;
        a_new_follower_after = acceleration_with_leader(f, target, i);
        if (a_new_follower_after < -v.mobil.safe_deceleration) continue;
        a_new_follower_before = acceleration_with_leader(f, target, new_leader);
      }
      double a_old_follower_before = 0.0, a_old_follower_after = 0.0;
      if (old_follower) {
        const Vehicle& f = world_.vehicles[*old_follower];
        a_old_follower_before = acceleration_with_leader(f, v.lane, i);
        a_old_follower_after = acceleration_with_leader(f, v.lane, old_leader);
      }
      const double a_after = acceleration_with_leader(v, target, new_leader);
      // MOBIL (Kesting et al. 2007), with a keep-right bias and the lane-end urgency.
      double incentive = a_after - a_current +
                         v.mobil.politeness * (a_new_follower_after - a_new_follower_before + a_old_follower_after -
                                               a_old_follower_before) -
                         v.mobil.threshold;
      incentive += direction > 0 ? v.mobil.keep_right_bias : -v.mobil.keep_right_bias;
      incentive += urgency;
      if (incentive > best_incentive) {
        best_incentive = incentive;
        best_direction = direction;
      }
    }
    if (best_direction != 0) {
      start_lane_change(world_.vehicles[i], v.lane + best_direction);
      rebuild_lanes();  // later decisions in this pass see the new occupancy
    }
  }
}

bool Simulator::try_spawn(int lane, bool ahead) {
  const TrafficParams& t = config_.traffic;
  const Vehicle& ego = world_.ego();
  const double station = ahead ? ego.station + t.window_ahead : ego.station - t.window_behind;
  // Nearest vehicles in the lane on either side of the spawn point.
  const Vehicle* behind = nullptr;
  const Vehicle* front = nullptr;
  for (std::size_t idx : lanes_[static_cast<std::size_t>(lane)]) {
    const Vehicle& o = world_.vehicles[idx];
    if (o.station <= station) {
      behind = &o;
    } else if (!front) {
      front = &o;
    }
  }
  Vehicle v = make_vehicle(traffic_rng_.bernoulli(t.truck_fraction));
  v.station = station;
  v.lane = lane;
  v.lateral = world_.road->lane_center(lane, station);
  v.speed = v.idm.desired_speed;
  if (ahead && behind && station - behind->station < kSpawnNeighbourRange) v.speed = std::min(v.speed, behind->speed);
  if (!ahead && front && front->station - station < kSpawnNeighbourRange) v.speed = std::min(v.speed, front->speed);
  bool ok = true;
  if (front) {
    ok = ok && gap_between(v, *front) >= v.idm.minimum_gap + v.idm.time_headway * v.speed + 5.0;
  }
  if (behind) {
    const double closing = std::max(0.0, behind->speed - v.speed);
    ok = ok && gap_between(*behind, v) >= behind->idm.minimum_gap + behind->idm.time_headway * behind->speed + 5.0 +
                                              closing * closing / (2.0 * behind->idm.comfortable_deceleration);
  }
  if (!ok) {
    --next_vehicle_id_;  // the id was not used
    return false;
  }
  world_.vehicles.push_back(v);
  rebuild_lanes();
  return true;
}

void Simulator::maintain_density() {
  const TrafficParams& t = config_.traffic;
  const double ego_station = world_.ego().station;
  const Road& road = *world_.road;
  std::erase_if(world_.vehicles, [&](const Vehicle& v) {
    if (v.is_ego) return false;
    return v.station < ego_station - t.window_behind - 50.0 || v.station > ego_station + t.window_ahead + 50.0 ||
           !road.lane_exists(v.lane, v.station);
  });
  rebuild_lanes();
  if (t.density <= 0.0) return;
  const double desired = t.density * (t.window_behind + t.window_ahead) / 1000.0;
  for (int lane = 0; lane < road.lane_count(); ++lane) {
    const double count = static_cast<double>(lanes_[static_cast<std::size_t>(lane)].size());
    if (count >= desired - 0.5) continue;
    const bool ahead = traffic_rng_.bernoulli(0.5);
    if (!try_spawn(lane, ahead)) (void)try_spawn(lane, !ahead);
  }
}

void Simulator::perturb() {
  const TrafficParams& t = config_.traffic;
  if (t.slowdown_rate <= 0.0 || !traffic_rng_.bernoulli(t.slowdown_rate * config_.step)) return;
  const double ego_station = world_.ego().station;
  std::vector<std::size_t> candidates;
  for (std::size_t i = 1; i < world_.vehicles.size(); ++i) {
    const double ds = world_.vehicles[i].station - ego_station;
    if (ds > 30.0 && ds < 300.0) candidates.push_back(i);
  }
  if (candidates.empty()) return;
  Vehicle& v = world_.vehicles[candidates[static_cast<std::size_t>(
      traffic_rng_.uniform_int(0, static_cast<int>(candidates.size()) - 1))]];
  v.slowdown_remaining = traffic_rng_.uniform(t.slowdown_min_duration, t.slowdown_max_duration);
  v.slowdown_speed = t.slowdown_speed;
}

void Simulator::step() {
  const double dt = config_.step;
  const double previous_heading = world_.ego_motion.heading;
  if (world_.ego().station + kRoadLookahead > world_.road->generated_length()) {
    auto extended = std::make_shared<Road>(*world_.road);  // copy-on-write: forks keep sharing the old one
    extended->extend_to(world_.ego().station + kRoadChunk);
    world_.road = std::move(extended);
  }
  rebuild_lanes();

  if (ego_override_ && ego_override_->lane_change != LaneChangeRequest::kNone) {
    (void)try_lane_change(0, ego_override_->lane_change == LaneChangeRequest::kLeft ? -1 : +1, /*forced=*/true);
    ego_override_->lane_change = LaneChangeRequest::kNone;
    rebuild_lanes();
  }
  if (step_count_ % decide_every_steps_ == 0) decide_lane_changes();

  std::vector<double> accelerations(world_.vehicles.size());
  for (std::size_t i = 0; i < world_.vehicles.size(); ++i) accelerations[i] = acceleration_of(i);

  const Road& road = *world_.road;
  for (std::size_t i = 0; i < world_.vehicles.size(); ++i) {
    Vehicle& v = world_.vehicles[i];
    const double a = accelerations[i];
    // Ballistic update (Treiber & Kanagaraj 2015), stopping exactly at v = 0.
    const double new_speed = v.speed + a * dt;
    if (new_speed < 0.0) {
      v.station += a < 0.0 ? -0.5 * v.speed * v.speed / a : 0.0;
      v.speed = 0.0;
    } else {
      v.station += v.speed * dt + 0.5 * a * dt * dt;
      v.speed = new_speed;
    }
    v.acceleration = a;
    const double old_lateral = v.lateral;
    if (v.lane_change) {
      LaneChange& c = *v.lane_change;
      const double target = road.lane_center(c.to_lane, v.station);
      // A slow vehicle stretches the manoeuvre so its heading stays below max_lane_change_heading
      // (the profile's peak lateral speed is 1.875 offset / duration).
      const double peak_lateral_speed = 1.875 * std::abs(target - c.start_lateral) / c.duration;
      const double allowed = std::tan(config_.traffic.max_lane_change_heading) * v.speed;
      const double rate = peak_lateral_speed > allowed ? allowed / peak_lateral_speed : 1.0;
      c.elapsed += dt * rate;
      const double tau = c.elapsed / c.duration;
      v.lateral = c.start_lateral + (target - c.start_lateral) * lane_change_profile(tau);
      v.lateral_speed = (target - c.start_lateral) / c.duration * lane_change_profile_rate(tau) * rate;
      if (tau >= 1.0) {
        v.lane_change.reset();
        v.lateral = target;
        v.lateral_speed = 0.0;
        v.time_since_lane_change = 0.0;
      }
    } else {
      v.lateral = road.lane_center(v.lane, v.station);
      v.lateral_speed = (v.lateral - old_lateral) / dt;
    }
    v.time_since_lane_change += dt;
    if (v.slowdown_remaining > 0.0) v.slowdown_remaining = std::max(0.0, v.slowdown_remaining - dt);
  }
  world_.time_ns += seconds_to_ns(dt);
  ++step_count_;
  if (step_count_ % spawn_every_steps_ == 0) maintain_density();
  perturb();
  update_ego_motion(previous_heading);
}

void Simulator::update_ego_motion(double previous_heading) {
  const Vehicle& ego = world_.ego();
  const VehiclePose pose = world_.pose_of(ego);
  EgoMotion& m = world_.ego_motion;
  m.heading = pose.heading;
  m.origin = pose.position - config_.ego.rear_axle_to_center * Eigen::Vector2d(std::cos(pose.heading), std::sin(pose.heading));
  m.speed = pose.velocity.norm();
  if (std::isnan(previous_heading)) {
    m.yaw_rate = m.speed * world_.road->pose(ego.station).curvature;
  } else {
    m.yaw_rate = std::remainder(pose.heading - previous_heading, 2.0 * M_PI) / config_.step;
  }
  m.acceleration = ego.acceleration;
  m.steering_angle = std::atan(config_.ego.wheelbase * m.yaw_rate / std::max(m.speed, 0.5));
  m.turn_signal = TurnSignal::kOff;
  if (ego.lane_change) {
    m.turn_signal = ego.lane_change->to_lane < ego.lane_change->from_lane ? TurnSignal::kLeft : TurnSignal::kRight;
  }
}

}  // namespace surround::sim
