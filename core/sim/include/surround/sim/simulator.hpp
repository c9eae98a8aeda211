// The steppable traffic simulator. Value semantics: copy a Simulator to fork the world (e.g. to try
// a manoeuvre) - the copy continues bit-identically to the original unless told otherwise.
//
//   auto sim = Simulator::create(preset("dense", 7).value());
//   for (int i = 0; i < 1000; ++i) sim->step();     // 10 s at the default 0.01 s step
//   const World& w = sim->world();
#pragma once

#include <optional>

#include "surround/common/status.hpp"
#include "surround/sim/random.hpp"
#include "surround/sim/scenario.hpp"
#include "surround/sim/world.hpp"

namespace surround::sim {

enum class LaneChangeRequest { kNone = 0, kLeft = 1, kRight = 2 };

// Overrides the ego vehicle's own driver model.
struct EgoCommand {
  std::optional<double> acceleration;  // [m/s^2] replaces the IDM while set
  // Starts a lane change at the next step if the target lane exists there (markings are not checked:
  // the caller decides); consumed once started or refused.
  LaneChangeRequest lane_change = LaneChangeRequest::kNone;
};

class Simulator {
 public:
  static Result<Simulator> create(const ScenarioConfig& config);

  // Advances the world by config().step.
  void step();
  TimestampNs now() const { return world_.time_ns; }
  const World& world() const { return world_; }
  const ScenarioConfig& config() const { return config_; }
  // nullopt returns the ego vehicle to its own IDM/MOBIL driver.
  void set_ego_override(std::optional<EgoCommand> command);
  const std::optional<EgoCommand>& ego_override() const { return ego_override_; }
  // Lane changes begun so far (all vehicles, the ego vehicle's included).
  std::uint64_t lane_changes_started() const { return lane_changes_started_; }

 private:
  explicit Simulator(const ScenarioConfig& config);

  void populate();
  Vehicle make_vehicle(bool truck);
  void rebuild_lanes();
  double acceleration_of(std::size_t index) const;
  double lane_end_urgency(const Vehicle& v) const;
  std::optional<int> merge_target(const Vehicle& v) const;
  double acceleration_with_leader(const Vehicle& v, int lane, std::optional<std::size_t> leader) const;
  std::optional<std::size_t> leader_in(int lane, const Vehicle& v) const;
  std::optional<std::size_t> follower_in(int lane, const Vehicle& v) const;
  bool try_lane_change(std::size_t index, int direction, bool forced);
  void decide_lane_changes();
  void start_lane_change(Vehicle& v, int to_lane);
  void maintain_density();
  bool try_spawn(int lane, bool ahead);
  void perturb();
  void update_ego_motion(double previous_heading);

  ScenarioConfig config_;
  World world_;
  Rng traffic_rng_;
  std::optional<EgoCommand> ego_override_;
  std::int32_t next_vehicle_id_ = 1;
  std::int64_t step_count_ = 0;
  std::int64_t spawn_every_steps_ = 50;
  std::int64_t decide_every_steps_ = 50;
  std::uint64_t lane_changes_started_ = 0;
  std::vector<std::vector<std::size_t>> lanes_;  // per lane: indices into world_.vehicles by station
};

}  // namespace surround::sim
