#include "surround/lcm_eval/evaluation.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "surround/dpdm/drivability_map.hpp"
#include "surround/ego/ego_motion_estimator.hpp"
#include "surround/lcm/recommender.hpp"
#include "surround/sim/ground_truth.hpp"
#include "surround/sim/random.hpp"
#include "surround/sim/sensors.hpp"
#include "surround/tracking/multi_object_tracker.hpp"

namespace surround::lcm_eval {

Status validate(const EvalParams& p) {
  auto range = [](const char* name, double v, double lo, double hi) -> Status {
    if (!(v >= lo && v <= hi)) {
      return invalid_argument(std::string(name) + " = " + std::to_string(v) + " is outside [" + std::to_string(lo) +
                              ", " + std::to_string(hi) + "]");
    }
    return Status::ok_status();
  };
  SURROUND_RETURN_IF_ERROR(range("duration", p.duration, 1.0, 3600.0));
  SURROUND_RETURN_IF_ERROR(range("warmup", p.warmup, 0.0, p.duration));
  SURROUND_RETURN_IF_ERROR(range("decision_period", p.decision_period, 0.01, 10.0));
  SURROUND_RETURN_IF_ERROR(range("oracle_period", p.oracle_period, p.decision_period, 60.0));
  SURROUND_RETURN_IF_ERROR(range("threads", p.threads, 1, 256));
  SURROUND_RETURN_IF_ERROR(range("density_scale", p.density_scale, 0.0, 3.0));
  if (p.long_range_radar_range != 0.0) {
    SURROUND_RETURN_IF_ERROR(range("long_range_radar_range", p.long_range_radar_range, 20.0, 500.0));
    SURROUND_RETURN_IF_ERROR(range("long_range_radar_margin", p.long_range_radar_margin, 0.0,
                                   p.long_range_radar_range - 10.0));
  }
  SURROUND_RETURN_IF_ERROR(range("safety.rss.response_time", p.safety.rss.response_time, 0.0, 5.0));
  SURROUND_RETURN_IF_ERROR(range("safety.rss.max_acceleration", p.safety.rss.max_acceleration, 0.0, 10.0));
  SURROUND_RETURN_IF_ERROR(range("safety.rss.min_braking", p.safety.rss.min_braking, 0.1, 15.0));
  SURROUND_RETURN_IF_ERROR(range("safety.rss.max_braking", p.safety.rss.max_braking, p.safety.rss.min_braking, 15.0));
  for (double a : p.oracle_accelerations) SURROUND_RETURN_IF_ERROR(range("oracle_accelerations[]", a, -2.0, 2.0));
  for (double t : p.oracle_timings) SURROUND_RETURN_IF_ERROR(range("oracle_timings[]", t, 0.0, 5.0));
  return lcm::validate(p.lcm);
}

void SystemStats::add(const SystemStats& o) {
  decisions += o.decisions;
  recommendations += o.recommendations;
  unsafe += o.unsafe;
  collisions += o.collisions;
  rss_violations += o.rss_violations;
  illegal += o.illegal;
  not_executed += o.not_executed;
  opportunities += o.opportunities;
  missed += o.missed;
  robust_opportunities += o.robust_opportunities;
  robust_missed += o.robust_missed;
  unsafe_entering += o.unsafe_entering;
  unsafe_entering_later += o.unsafe_entering_later;
  accelerations.insert(accelerations.end(), o.accelerations.begin(), o.accelerations.end());
}

void DriveStats::add(const DriveStats& o) {
  segments += o.segments;
  length_total += o.length_total;
  speed_sum += o.speed_sum;
  speed_sq += o.speed_sq;
  accel_sum += o.accel_sum;
  accel_sq += o.accel_sq;
  samples += o.samples;
  skipped_steps += o.skipped_steps;
  map_errors += o.map_errors;
}

const std::vector<MissWhatIf>& miss_what_ifs() {
  static const std::vector<MissWhatIf> kWhatIfs{
      {"rss_other_accel_0", [](lcm::LcmParams& p) { p.rss_other_accel = 0.0; }},
      {"rss_passed_accel_off", [](lcm::LcmParams& p) { p.rss_passed_accel = 0.0; }},
      {"rss_ego_model_error_0", [](lcm::LcmParams& p) { p.rss_ego_model_error = 0.0; }},
      {"no_drift", [](lcm::LcmParams& p) {
         p.rss_other_accel = 0.0;
         p.rss_passed_accel = 0.0;
         p.rss_ego_model_error = 0.0;
       }},
      {"lane_change_4s", [](lcm::LcmParams& p) { p.rss_lane_change_duration = 4.0; }},
      {"lane_order_margin_0", [](lcm::LcmParams& p) { p.lane_order_margin = 0.0; }},
      {"search_cells_10", [](lcm::LcmParams& p) { p.search_cells = 10; }},
      {"preparation_time_2.5", [](lcm::LcmParams& p) { p.preparation_time = 2.5; }},
      {"max_wait_8s", [](lcm::LcmParams& p) { p.max_wait_time = 8.0; }},
  };
  return kWhatIfs;
}

void MissCounts::record(const lcm::InvalidExplanation& tracked, const lcm::InvalidExplanation& truth,
                        const std::vector<std::string>& valid_if_names, double oracle_margin) {
  ++missed;
  if (std::isfinite(oracle_margin)) {
    int bin = 0;
    while (bin < static_cast<int>(kMarginBinEdges.size()) && oracle_margin >= kMarginBinEdges[bin]) ++bin;
    ++by_oracle_margin[bin];
  }
  for (const std::string& name : valid_if_names) ++valid_if[name];
  ++by_key[lcm::explanation_key(tracked)];
  for (int i = 0; i < lcm::kCheckCount; ++i) {
    if (tracked.single & (1u << i)) ++by_single_check[i];
  }
  if (truth.valid) {
    ++valid_with_truth_objects;
  } else {
    ++truth_by_key[lcm::explanation_key(truth)];
  }
}

void MissCounts::add(const MissCounts& o) {
  missed += o.missed;
  for (const auto& [k, n] : o.by_key) by_key[k] += n;
  for (int i = 0; i < lcm::kCheckCount; ++i) by_single_check[i] += o.by_single_check[i];
  valid_with_truth_objects += o.valid_with_truth_objects;
  for (const auto& [k, n] : o.truth_by_key) truth_by_key[k] += n;
  for (const auto& [k, n] : o.valid_if) valid_if[k] += n;
  for (std::size_t i = 0; i < by_oracle_margin.size(); ++i) by_oracle_margin[i] += o.by_oracle_margin[i];
}

void MissAttribution::add(const MissAttribution& o) {
  missed.add(o.missed);
  robust_missed.add(o.robust_missed);
}

namespace {
double histogram_quantile(const std::array<std::int64_t, PredictionErrors::kBins>& h, std::int64_t n, double q,
                          double bin) {
  if (n <= 0) return 0.0;
  const double target = q * static_cast<double>(n);
  std::int64_t cumulative = 0;
  for (int i = 0; i < PredictionErrors::kBins; ++i) {
    cumulative += h[i];
    if (static_cast<double>(cumulative) >= target - 1e-9) return (i + 1) * bin;
  }
  return PredictionErrors::kBins * bin;
}
}  // namespace

double PredictionErrors::speed_quantile(int tau, double q) const {
  return histogram_quantile(speed[tau - 1], samples[tau - 1], q, kSpeedBin);
}
double PredictionErrors::travel_quantile(int tau, double q) const {
  return histogram_quantile(travel[tau - 1], samples[tau - 1], q, kTravelBin);
}
double PredictionErrors::speed_known_accel_quantile(int tau, double q) const {
  return histogram_quantile(speed_known_accel[tau - 1], samples[tau - 1], q, kSpeedBin);
}
double PredictionErrors::travel_known_accel_quantile(int tau, double q) const {
  return histogram_quantile(travel_known_accel[tau - 1], samples[tau - 1], q, kTravelBin);
}
void PredictionErrors::add(const PredictionErrors& o) {
  for (int k = 0; k < kHorizons; ++k) {
    samples[k] += o.samples[k];
    for (int i = 0; i < kBins; ++i) {
      speed[k][i] += o.speed[k][i];
      travel[k][i] += o.travel[k][i];
      speed_known_accel[k][i] += o.speed_known_accel[k][i];
      travel_known_accel[k][i] += o.travel_known_accel[k][i];
    }
  }
}

void ClassResult::add(const ClassResult& o) {
  prediction_errors.add(o.prediction_errors);
  misses.add(o.misses);
  drive.add(o.drive);
  lcm.add(o.lcm);
  mobil.add(o.mobil);
  time_gap.add(o.time_gap);
}

namespace {

struct CachedOutcome {
  Manoeuvre manoeuvre;
  ManoeuvreOutcome outcome;
};

// Executes each distinct manoeuvre of one decision step once (the baselines and a constant-speed
// recommendation often ask for the same one).
class OutcomeCache {
 public:
  OutcomeCache(const sim::Simulator& sim, const SafetyParams& params) : sim_(sim), params_(params) {}
  const ManoeuvreOutcome& get(const Manoeuvre& m) {
    for (const auto& c : cache_) {
      if (c.manoeuvre.side == m.side && c.manoeuvre.acceleration == m.acceleration && c.manoeuvre.timing == m.timing) {
        return c.outcome;
      }
    }
    sim::Simulator fork = sim_;
    cache_.push_back({m, execute_manoeuvre(fork, m, params_)});
    return cache_.back().outcome;
  }

 private:
  const sim::Simulator& sim_;
  const SafetyParams& params_;
  std::vector<CachedOutcome> cache_;
};

void count(SystemStats& s, const Manoeuvre& m, const ManoeuvreOutcome& o) {
  ++s.recommendations;
  s.accelerations.push_back(m.acceleration);
  if (!o.executed) ++s.not_executed;
  if (o.executed && !o.legal) ++s.illegal;
  if (o.unsafe()) ++s.unsafe;
  if (o.collision) ++s.collisions;
  if (o.rss_violation) ++s.rss_violations;
}

// A narrow-beam long-range radar on the bumper: forward (backward = false) or backward.
sim::ObjectSensorParams long_range_radar(bool backward, double range) {
  sim::ObjectSensorParams p = sim::default_radar_rear_left();
  p.sensor_id = backward ? "radar_rear_long" : "radar_front_long";
  p.mount_position = backward ? Eigen::Vector2d{0.0, -1.0} : Eigen::Vector2d{0.0, 3.8};
  p.boresight = backward ? M_PI : 0.0;
  p.field_of_view = 20.0 * M_PI / 180.0;
  p.max_range = range;
  p.lateral_noise = 0.4;
  p.longitudinal_noise = 0.3;
  p.clutter_rate = 0.1;
  p.models_occlusion = true;
  return p;
}

// A corner radar at the front bumper, looking sideways-forward: with the rear-side radars it closes
// the default suite's blind spot beside the front half of the ego.
sim::ObjectSensorParams front_corner_radar(bool left) {
  sim::ObjectSensorParams p = sim::default_radar_rear_left();
  p.sensor_id = left ? "radar_front_left" : "radar_front_right";
  p.mount_position = {left ? -0.85 : 0.85, 3.6};
  p.boresight = (left ? 60.0 : -60.0) * M_PI / 180.0;
  return p;
}

struct OracleVerdict {
  bool safe = false;    // the issue's oracle: some grid manoeuvre legal and safe
  bool robust = false;  // ... and robust_safe (ego-lane leader and follower judged in the target lane)
  // [m] with full_search: the largest min RSS margin (gap - d_min over the change) of the safe
  // (robust safe) grid manoeuvres; -inf: none.
  double best_margin = -std::numeric_limits<double>::infinity();
  double best_robust_margin = -std::numeric_limits<double>::infinity();
  Manoeuvre best;  // the one with best_margin
};

// Oracle: some grid manoeuvre, legal and safe on ground truth. Forks share the preparation of
// each acceleration across the timings. The search goes on past a safe manoeuvre until a robust
// one is found (robust implies safe, so robust <= safe).
// full_search: every grid manoeuvre is tried (for the margins), not only until a robust one.
OracleVerdict oracle_finds_safe(const sim::Simulator& sim, Side side, const EvalParams& params,
                                bool full_search = false) {
  OracleVerdict verdict;
  // Only where a change may be started now (the target lane exists, does not end, and the boundary
  // is dashed here): the issue's rule that a solid boundary blocks until it turns dashed holds for
  // the oracle as for the system and the baselines.
  if (!target_lane_open(sim.world(), side)) return verdict;
  const std::vector<std::int32_t> neighbours = ego_lane_neighbours(sim.world(), params.safety.lanes);
  std::vector<double> timings = params.oracle_timings;
  std::sort(timings.begin(), timings.end());
  for (double a : params.oracle_accelerations) {
    sim::Simulator prep = sim;
    prep.set_ego_override(sim::EgoCommand{a, sim::LaneChangeRequest::kNone});
    double t_done = 0.0;
    bool collision = false;
    for (double t : timings) {
      const int steps = static_cast<int>(std::lround((t - t_done) / sim.config().step));
      for (int k = 0; k < steps && !collision; ++k) {
        prep.step();
        collision = ego_collides(prep.world());
      }
      t_done = t;
      if (collision) break;
      sim::Simulator change = prep;
      const ManoeuvreOutcome o = execute_lane_change(change, side, params.safety, false, neighbours);
      if (o.safe() && o.legal) {
        verdict.safe = true;
        if (o.min_rss_margin > verdict.best_margin) {
          verdict.best_margin = o.min_rss_margin;
          verdict.best = Manoeuvre{side, a, t};
        }
      }
      if (o.robust_safe() && o.legal) {
        verdict.robust = true;
        verdict.best_robust_margin = std::max(verdict.best_robust_margin, o.min_rss_margin);
        if (!full_search) return verdict;
      }
    }
  }
  return verdict;
}

// Where the vehicle that gave an unsafe recommendation its worst RSS margin was at the decision,
// by the judge's lane rule (safety.lanes): 0 in the target lane; 1 in it and changing into it (the
// index rule counts a changing vehicle in its target lane from the change's first step, while its
// side is still in its old lane); 2 not in it, and it entered it after the decision (found by
// replaying the manoeuvre in a fork as execute_manoeuvre runs it); 3 not in it, and it did not
// enter (not expected).
int entry_of_worst_vehicle(const sim::Simulator& sim, const Manoeuvre& m, const ManoeuvreOutcome& o,
                           const SafetyParams& safety) {
  const sim::World& w = sim.world();
  const int target = w.ego().lane + (m.side == Side::kLeft ? -1 : 1);
  auto find = [&](const sim::World& world) -> const sim::Vehicle* {
    for (const sim::Vehicle& v : world.vehicles) {
      if (v.id == o.worst_vehicle) return &v;
    }
    return nullptr;
  };
  const sim::Vehicle* now = find(w);
  if (!now) return 3;
  if (in_lane(w, *now, target, safety.lanes)) return now->lane_change && now->lane_change->to_lane == target ? 1 : 0;
  sim::Simulator fork = sim;
  fork.set_ego_override(sim::EgoCommand{m.acceleration, sim::LaneChangeRequest::kNone});
  const int prep = static_cast<int>(std::lround(m.timing / sim.config().step));
  const int change = static_cast<int>(std::ceil(safety.max_change_time / sim.config().step)) + 1;
  for (int k = 0; k < prep + change; ++k) {
    if (k == prep) {
      fork.set_ego_override(sim::EgoCommand{std::nullopt, m.side == Side::kLeft ? sim::LaneChangeRequest::kLeft
                                                                                : sim::LaneChangeRequest::kRight});
    }
    fork.step();
    const sim::Vehicle* v = find(fork.world());
    if (v && in_lane(fork.world(), *v, target, safety.lanes)) return 2;
  }
  return 3;
}

// Diagnostics (SURROUND_LCM_EVAL_LOG_UNSAFE set): one unsafe recommendation with the ground truth
// of the vehicle that violated RSS and of the target lane, and what the tracker gave the map.
void log_unsafe_case(const std::string& preset, std::uint64_t seed, const sim::Simulator& sim, const Manoeuvre& m,
                     const ManoeuvreOutcome& o, const std::vector<TrackedObject>& tracks,
                     const dpdm::DrivabilityMap& map, JudgeLanes lanes) {
  const sim::World& w = sim.world();
  const sim::Vehicle& ego = w.ego();
  const int target = ego.lane + (m.side == Side::kLeft ? -1 : 1);
  std::ostringstream os;
  os << "UNSAFE " << preset << " seed " << seed << " t " << ns_to_seconds(sim.now()) << " side "
     << (m.side == Side::kLeft ? "L" : "R") << " a " << m.acceleration << " timing " << m.timing << " collision "
     << o.collision << " margin " << o.min_rss_margin << " worst " << o.worst_vehicle << " at " << o.worst_time
     << " ego v " << ego.speed << " v0 " << ego.idm.desired_speed << " judge " << to_string(lanes) << "\n";
  for (std::size_t i = 1; i < w.vehicles.size(); ++i) {
    const sim::Vehicle& v = w.vehicles[i];
    const double ds = v.station - ego.station;
    if (std::abs(ds) > 260.0 || (!v.occupies(target) && !v.occupies(ego.lane) && v.id != o.worst_vehicle)) continue;
    os << "  truth id " << v.id << (v.id == o.worst_vehicle ? "*" : "") << " lane " << v.lane
       << (v.lane_change ? " changing" : "") << (v.occupies(target) ? " in-target" : "")
       << (in_lane(w, v, target, JudgeLanes::kOverlap) ? " overlaps-target" : "") << " lat_v " << v.lateral_speed;
    if (v.lane_change) {
      os << " (" << v.lane_change->from_lane << "->" << v.lane_change->to_lane << " elapsed " << v.lane_change->elapsed
         << " of " << v.lane_change->duration << " s, moved " << v.lateral - v.lane_change->start_lateral << " m)";
    }
    if (v.slowdown_remaining > 0.0) os << " (slowdown to " << v.slowdown_speed << " m/s for " << v.slowdown_remaining << " s)";
    os << " ds " << ds << " v "
       << v.speed << " a " << v.acceleration << "\n";
  }
  for (const dpdm::MapObject& mo : map.objects()) {
    if (mo.lane != target - ego.lane && mo.lane != 0) continue;
    std::array<double, dpdm::kMaxBoundaries> xs{};
    map.geometry().boundaries_x(mo.object.position.y(), xs.data());
    const int k = mo.lane + map.geometry().lanes_per_side();  // its lane's left boundary
    os << "  track " << mo.object.track_id << " lane " << mo.lane << " z " << mo.object.position.y() << " x "
       << mo.object.position.x() << " vz " << mo.object.velocity.y() << " vx " << mo.object.velocity.x()
       << " w " << mo.object.width << " sz " << std::sqrt(mo.object.covariance(2, 2)) << " svz "
       << std::sqrt(mo.object.covariance(3, 3)) << " edges " << xs[k] << " " << xs[k + 1] << "\n";
  }
  (void)tracks;
  std::fprintf(stderr, "%s", os.str().c_str());
}

}  // namespace

Result<ClassResult> run_scenario(const std::string& preset_name, std::uint64_t seed, const EvalParams& params) {
  SURROUND_RETURN_IF_ERROR(validate(params));
  auto config = sim::preset(preset_name, seed);
  if (!config.ok()) return config.status();
  config->traffic.density *= params.density_scale;
  lcm::LcmParams lcm_params = params.lcm;
  if (params.long_range_radar_range > 0.0) {
    config->sensors.object_sensors.push_back(long_range_radar(false, params.long_range_radar_range));
    config->sensors.object_sensors.push_back(long_range_radar(true, params.long_range_radar_range));
    config->sensors.object_sensors.push_back(front_corner_radar(true));
    config->sensors.object_sensors.push_back(front_corner_radar(false));
    const double reach = params.long_range_radar_range - params.long_range_radar_margin;  // [m]
    lcm_params.observed_range_ahead = std::max(lcm_params.observed_range_ahead, reach);
    lcm_params.observed_range_behind = std::max(lcm_params.observed_range_behind, reach);
  }
  auto created = sim::Simulator::create(*config);
  if (!created.ok()) return created.status();
  sim::Simulator sim = std::move(created).value();
  auto suite = sim::SensorSuite::create(config->sensors, sim::derive_seed(seed, 0x5E45), sim.now());
  if (!suite.ok()) return suite.status();
  tracking::MultiObjectTracker tracker{tracking::TrackerParams{}};
  ego::EgoMotionEstimator ego;
  auto map = dpdm::DrivabilityMap::create(dpdm::DpdmParams{});
  if (!map.ok()) return map.status();
  // explain_misses: the same map fed the ground-truth vehicles (perfect tracking and ego motion).
  auto truth_map = dpdm::DrivabilityMap::create(dpdm::DpdmParams{});
  if (!truth_map.ok()) return truth_map.status();
  std::vector<TrackedObject> truth_objects;
  lcm::TrackAccelerations track_accelerations;  // for LcmParams::rss_track_acceleration
  struct MotionSample {
    std::int32_t id = 0;
    std::int64_t step = 0;
    double station = 0.0;  // [m]
    double speed = 0.0;    // [m/s]
    double accel = 0.0;    // [m/s^2]
  };
  std::vector<MotionSample> motion;  // explain_misses: the others' motion at the oracle steps

  ClassResult result;
  result.name = preset_name;
  result.drive.segments = 1;
  const double step = config->step;
  const auto total_steps = static_cast<std::int64_t>(std::lround(params.duration / step));
  const auto decision_every = std::max<std::int64_t>(1, std::lround(params.decision_period / step));
  const auto oracle_every = std::max<std::int64_t>(decision_every, std::lround(params.oracle_period / step));
  const auto warmup_steps = static_cast<std::int64_t>(std::lround(params.warmup / step));
  const double start_station = sim.world().ego().station;

  const bool log_unsafe = std::getenv("SURROUND_LCM_EVAL_LOG_UNSAFE") != nullptr;
  // With explain_misses: one line per missed opportunity (SURROUND_LCM_EVAL_LOG_MISSES set).
  const bool log_misses = params.explain_misses && std::getenv("SURROUND_LCM_EVAL_LOG_MISSES") != nullptr;
  std::vector<CanSample> can;
  std::vector<ObjectScan> scans;
  for (std::int64_t k = 1; k <= total_steps; ++k) {
    sim.step();
    can.clear();
    scans.clear();
    suite->sample(sim.world(), can, scans);
    for (const CanSample& c : can) SURROUND_RETURN_IF_ERROR(ego.add(c));
    for (const ObjectScan& s : scans) SURROUND_RETURN_IF_ERROR(tracker.process_scan(s, ego));
    if (k % decision_every != 0 || k < warmup_steps) continue;

    const sim::World& w = sim.world();
    const TimestampNs now = sim.now();
    const auto state = ego.state_at(now);
    const double speed = state ? state->speed : 0.0;
    const double yaw_rate = state ? state->yaw_rate : 0.0;
    const std::vector<TrackedObject> tracks = tracker.tracks_at(now, ego);
    track_accelerations.update(now, tracks);
    const std::vector<LaneBoundary> boundaries = sim::lane_boundaries(w);
    if (!map->update(now, boundaries, tracks, speed, yaw_rate).ok()) {
      ++result.drive.map_errors;
      continue;
    }
    bool truth_map_ok = false;
    if (params.explain_misses) {
      truth_objects.clear();
      // [m] what the sensors could see (beyond it the recommender assumes an unseen vehicle anyway)
      const double truth_range = std::max(lcm_params.observed_range_ahead, lcm_params.observed_range_behind) +
                                 params.long_range_radar_margin;
      for (const sim::EgoFrameVehicle& v : w.vehicles_in_ego_frame(truth_range)) {
        TrackedObject t;
        t.track_id = static_cast<std::uint32_t>(v.id);
        t.position = v.position;
        t.velocity = v.velocity;
        t.width = v.width;
        t.length = v.length;
        t.heading = v.heading;
        t.object_class = v.object_class;
        t.confirmed = true;
        t.lane_index = v.lane_index;
        truth_objects.push_back(t);
      }
      truth_map_ok = truth_map->update(now, boundaries, truth_objects, w.ego().speed, w.ego_motion.yaw_rate).ok();
    }
    lcm::ManeuverContext context;
    const sim::Vehicle& ego_vehicle = w.ego();
    // The speed the ego's driver returns to (an ACC's set speed; LcmParams::rss_ego_idm).
    context.ego_cruise_speed = ego_vehicle.idm.desired_speed;
    context.track_accelerations = &track_accelerations;
    if (const auto end = w.road->lane_end(ego_vehicle.lane)) {
      context.merge_side = Side::kLeft;  // the on-ramp joins the main road on its left
      context.ego_lane_end = *end - ego_vehicle.station + w.ego_rear_axle_to_center;
    }
    // The lanes beside the ego that end (the on-ramp, once the ego has merged): known from the map.
    if (const auto end = w.road->lane_end(ego_vehicle.lane - 1)) {
      context.left_lane_end = *end - ego_vehicle.station + w.ego_rear_axle_to_center;
    }
    if (const auto end = w.road->lane_end(ego_vehicle.lane + 1)) {
      context.right_lane_end = *end - ego_vehicle.station + w.ego_rear_axle_to_center;
    }
    const std::vector<Recommendation> recs = lcm::recommend(*map, speed, lcm_params, context);

    result.drive.speed_sum += ego_vehicle.speed;
    result.drive.speed_sq += ego_vehicle.speed * ego_vehicle.speed;
    result.drive.accel_sum += ego_vehicle.acceleration;
    result.drive.accel_sq += ego_vehicle.acceleration * ego_vehicle.acceleration;
    ++result.drive.samples;
    if (ego_vehicle.lane_change) {  // the ego's own driver is changing lanes: nothing to judge
      ++result.drive.skipped_steps;
      continue;
    }

    std::array<std::optional<lcm::InvalidExplanation>, 2> explained;  // per side, on a miss
    auto explain = [&](Side side) -> const lcm::InvalidExplanation& {
      auto& e = explained[side == Side::kLeft ? 0 : 1];
      if (!e) e = lcm::explain_invalid(*map, speed, lcm_params, context, side);
      return *e;
    };
    std::array<std::optional<std::vector<std::string>>, 2> what_if;  // per side: the variants valid
    auto valid_if = [&](Side side) -> const std::vector<std::string>& {
      auto& names = what_if[side == Side::kLeft ? 0 : 1];
      if (!names) {
        names.emplace();
        for (const MissWhatIf& v : miss_what_ifs()) {
          lcm::LcmParams changed = lcm_params;
          v.apply(changed);
          for (const Recommendation& r : lcm::recommend(*map, speed, changed, context)) {
            if (r.side == side && r.valid) names->push_back(v.name);
          }
        }
      }
      return *names;
    };
    std::array<std::optional<lcm::InvalidExplanation>, 2> explained_truth;
    auto explain_truth = [&](Side side) -> const lcm::InvalidExplanation& {
      auto& e = explained_truth[side == Side::kLeft ? 0 : 1];
      if (!e) {
        if (truth_map_ok) {
          lcm::ManeuverContext truth_context = context;
          truth_context.track_accelerations = nullptr;  // keyed by track ids, not by the truth's
          e = lcm::explain_invalid(*truth_map, w.ego().speed, lcm_params, truth_context, side);
        } else {
          e = lcm::InvalidExplanation{};
          e->structural = "truth_map_error";
        }
      }
      return *e;
    };

    OutcomeCache cache(sim, params.safety);
    const bool oracle_step = k % oracle_every == 0;
    if (params.explain_misses && oracle_step) {
      for (std::size_t i = 1; i < w.vehicles.size(); ++i) {
        const sim::Vehicle& v = w.vehicles[i];
        if (std::abs(v.station - ego_vehicle.station) <= 150.0) motion.push_back({v.id, k, v.station, v.speed, v.acceleration});
      }
    }
    for (const Side side : {Side::kLeft, Side::kRight}) {
      Recommendation rec;
      for (const Recommendation& r : recs) {
        if (r.side == side) rec = r;
      }
      const bool lcm_valid = rec.valid;
      const bool mobil_valid = mobil_accepts(w, side, params.mobil, params.safety.lanes);
      const bool gap_valid = time_gap_accepts(w, side, params.time_gap, params.safety.lanes);
      ++result.lcm.decisions;
      ++result.mobil.decisions;
      ++result.time_gap.decisions;
      if (lcm_valid) {
        const Manoeuvre m{side, rec.acceleration, rec.timing};
        const ManoeuvreOutcome& o = cache.get(m);
        count(result.lcm, m, o);
        if (o.unsafe() && o.worst_vehicle >= 0) {
          const int entry = entry_of_worst_vehicle(sim, m, o, params.safety);
          if (entry == 1 || entry == 2) ++result.lcm.unsafe_entering;
          if (entry == 2) ++result.lcm.unsafe_entering_later;
          if (log_unsafe) {
            std::fprintf(stderr, "UNSAFE-ENTRY %d (0 in the target lane, 1 changing into it, 2 changed in later, 3 other)\n",
                         entry);
          }
        }
        if (o.unsafe() && log_unsafe) log_unsafe_case(preset_name, seed, sim, m, o, tracks, *map, params.safety.lanes);
      }
      const Manoeuvre now_change{side, 0.0, 0.0};
      if (mobil_valid) count(result.mobil, now_change, cache.get(now_change));
      if (gap_valid) count(result.time_gap, now_change, cache.get(now_change));
      const OracleVerdict oracle =
          oracle_step ? oracle_finds_safe(sim, side, params, params.explain_misses && !lcm_valid) : OracleVerdict{};
      if (oracle.safe) {
        ++result.lcm.opportunities;
        ++result.mobil.opportunities;
        ++result.time_gap.opportunities;
        if (!lcm_valid) ++result.lcm.missed;
        if (!lcm_valid && params.explain_misses) result.misses.missed.record(explain(side), explain_truth(side), valid_if(side), oracle.best_margin);
        if (!lcm_valid && log_misses) {
          std::fprintf(stderr, "MISS %s seed %llu t %.1f side %s key %s truth_key %s oracle a %.1f timing %.1f margin %.2f robust %d rec cost %.1f a %.2f timing %.1f ego v %.2f\n",
                       preset_name.c_str(), static_cast<unsigned long long>(seed), ns_to_seconds(now),
                       side == Side::kLeft ? "L" : "R", lcm::explanation_key(explain(side)).c_str(),
                       lcm::explanation_key(explain_truth(side)).c_str(), oracle.best.acceleration, oracle.best.timing,
                       oracle.best_margin, oracle.robust ? 1 : 0, rec.cost, rec.acceleration, rec.timing, speed);
        }
        if (!mobil_valid) ++result.mobil.missed;
        if (!gap_valid) ++result.time_gap.missed;
      }
      if (oracle.robust) {
        ++result.lcm.robust_opportunities;
        ++result.mobil.robust_opportunities;
        ++result.time_gap.robust_opportunities;
        if (!lcm_valid) ++result.lcm.robust_missed;
        if (!lcm_valid && params.explain_misses) {
          result.misses.robust_missed.record(explain(side), explain_truth(side), valid_if(side),
                                             oracle.best_robust_margin);
        }
        if (!mobil_valid) ++result.mobil.robust_missed;
        if (!gap_valid) ++result.time_gap.robust_missed;
      }
    }
  }
  result.drive.length_total = sim.world().ego().station - start_station;
  if (params.explain_misses) {
    // Pairs (t, t + tau) of the same vehicle; both samples exist only while it stayed within 150 m.
    std::sort(motion.begin(), motion.end(), [](const MotionSample& a, const MotionSample& b) {
      return a.id != b.id ? a.id < b.id : a.step < b.step;
    });
    PredictionErrors& e = result.prediction_errors;
    for (std::size_t i = 0; i < motion.size(); ++i) {
      for (std::size_t j = i + 1; j < motion.size() && motion[j].id == motion[i].id; ++j) {
        const double tau = static_cast<double>(motion[j].step - motion[i].step) * step;  // [s]
        const int t = static_cast<int>(std::lround(tau));
        if (t < 1 || t > PredictionErrors::kHorizons || std::abs(tau - t) > 1e-6) continue;
        const double dv = std::abs(motion[j].speed - motion[i].speed);
        const double dx = std::abs(motion[j].station - motion[i].station - motion[i].speed * tau);
        // Known acceleration, speed floored at 0 (a braking car stops).
        const MotionSample& m = motion[i];
        const double t_stop = m.accel < 0.0 ? m.speed / -m.accel : std::numeric_limits<double>::infinity();
        const double horizon = std::min(tau, t_stop);  // [s]
        const double v_pred = std::max(0.0, m.speed + m.accel * tau);
        const double s_pred = m.station + m.speed * horizon + 0.5 * m.accel * horizon * horizon;
        const double dv_a = std::abs(motion[j].speed - v_pred);
        const double dx_a = std::abs(motion[j].station - s_pred);
        auto bin = [](double x, double width) { return std::min(PredictionErrors::kBins - 1, static_cast<int>(x / width)); };
        ++e.speed_known_accel[t - 1][bin(dv_a, PredictionErrors::kSpeedBin)];
        ++e.travel_known_accel[t - 1][bin(dx_a, PredictionErrors::kTravelBin)];
        ++e.samples[t - 1];
        ++e.speed[t - 1][std::min(PredictionErrors::kBins - 1, static_cast<int>(dv / PredictionErrors::kSpeedBin))];
        ++e.travel[t - 1][std::min(PredictionErrors::kBins - 1, static_cast<int>(dx / PredictionErrors::kTravelBin))];
      }
    }
  }
  return result;
}

Result<std::vector<ClassResult>> run_classes(const std::vector<std::string>& presets, int count, std::uint64_t seed,
                                             const EvalParams& params) {
  SURROUND_RETURN_IF_ERROR(validate(params));
  if (count < 1) return invalid_argument("scenarios must be at least 1");
  const std::size_t jobs = presets.size() * static_cast<std::size_t>(count);
  std::vector<std::optional<Result<ClassResult>>> out(jobs);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t j = next++; j < jobs; j = next++) {
      out[j] = run_scenario(presets[j / count], seed + j % count, params);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < std::min<int>(params.threads, static_cast<int>(jobs)); ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  std::vector<ClassResult> classes;
  for (std::size_t c = 0; c < presets.size(); ++c) {
    ClassResult total;
    total.name = presets[c];
    for (int i = 0; i < count; ++i) {
      auto& r = *out[c * count + i];
      if (!r.ok()) return r.status().with_context(presets[c] + " seed " + std::to_string(seed + i));
      total.add(*r);
    }
    classes.push_back(std::move(total));
  }
  return classes;
}

}  // namespace surround::lcm_eval
