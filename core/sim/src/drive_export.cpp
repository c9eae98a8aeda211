#include "surround/sim/drive_export.hpp"

#include <cmath>
#include <memory>
#include <optional>

#include "surround/drive/drive.hpp"
#include "surround/sim/camera_renderer.hpp"
#include "surround/sim/sensors.hpp"
#include "surround/sim/simulator.hpp"

namespace surround::sim {
namespace {

constexpr std::uint64_t kSensorStream = 20;
constexpr std::uint64_t kCameraStream = 21;

}  // namespace

Result<DriveSummary> write_drive(const ScenarioConfig& config, const DriveOptions& options, const std::string& out_dir,
                                 const ProgressCallback& progress) {
  if (!std::isfinite(options.duration) || options.duration <= 0.0 || options.duration > 3600.0) {
    return invalid_argument("duration = " + std::to_string(options.duration) + " s is out of range: allowed (0, 3600]");
  }
  if (!std::isfinite(options.ground_truth_rate_hz) || options.ground_truth_rate_hz < 1.0 ||
      options.ground_truth_rate_hz > 1000.0) {
    return invalid_argument("ground_truth_rate_hz must lie in [1, 1000]");
  }
  Result<Simulator> created = Simulator::create(config);
  if (!created.ok()) return created.status();
  Simulator sim = std::move(created).value();
  Result<SensorSuite> suite_result =
      SensorSuite::create(config.sensors, derive_seed(config.seed, kSensorStream), sim.now());
  if (!suite_result.ok()) return suite_result.status();
  SensorSuite suite = std::move(suite_result).value();

  Result<camera::PinholeCamera> camera = camera::PinholeCamera::create(config.camera_intrinsics, config.camera_extrinsics);
  if (!camera.ok()) return camera.status().with_context("camera calibration: ");
  std::optional<CameraRenderer> renderer;
  if (options.camera) {
    Result<CameraRenderer> r = CameraRenderer::create(*camera, config.camera_render, derive_seed(config.seed, kCameraStream));
    if (!r.ok()) return r.status();
    renderer = std::move(r).value();
  }

  drive::DriveInfo info;
  info.name = options.name.empty() ? config.preset_name + " seed " + std::to_string(config.seed) : options.name;
  info.source = "synthetic";
  info.preset = config.preset_name;
  info.seed = config.seed;
  info.duration = options.duration;
  info.lane_count = config.road.lane_count;
  Result<std::unique_ptr<drive::DriveWriter>> writer_result =
      drive::DriveWriter::create(out_dir, info, options.camera ? std::optional<camera::PinholeCamera>(*camera) : std::nullopt);
  if (!writer_result.ok()) return writer_result.status();
  drive::DriveWriter& writer = **writer_result;

  const double frame_rate = options.camera ? config.camera_render.frame_rate_hz : options.ground_truth_rate_hz;
  const TimestampNs frame_period = seconds_to_ns(1.0 / frame_rate);
  const TimestampNs start = sim.now();
  TimestampNs next_frame = start;
  const std::int64_t steps = std::llround(options.duration / config.step);
  const std::int64_t progress_every = std::max<std::int64_t>(1, std::llround(1.0 / config.step));

  DriveSummary summary;
  summary.directory = out_dir;
  summary.duration = options.duration;
  std::vector<CanSample> can;
  std::vector<ObjectScan> scans;
  std::vector<RenderedVehicle> rendered;
  for (std::int64_t i = 0; i <= steps; ++i) {
    const World& world = sim.world();
    can.clear();
    scans.clear();
    suite.sample(world, can, scans);
    for (const CanSample& c : can) SURROUND_RETURN_IF_ERROR(writer.add_can(c));
    for (const ObjectScan& s : scans) SURROUND_RETURN_IF_ERROR(writer.add_scan(s));
    summary.can_samples += static_cast<int>(can.size());
    summary.scans += static_cast<int>(scans.size());
    if (world.time_ns >= next_frame) {
      drive::GroundTruthFrame truth = ground_truth(world, options.ground_truth);
      if (renderer) {
        SURROUND_RETURN_IF_ERROR(writer.add_camera_frame(world.time_ns, renderer->render(world, &rendered)));
        attach_image_boxes(rendered, truth);
        ++summary.camera_frames;
      }
      SURROUND_RETURN_IF_ERROR(writer.add_ground_truth(truth));
      ++summary.ground_truth_frames;
      while (next_frame <= world.time_ns) next_frame += frame_period;
    }
    if (progress && i % progress_every == 0) progress(static_cast<double>(i) / static_cast<double>(steps));
    if (i < steps) sim.step();
  }
  SURROUND_RETURN_IF_ERROR(writer.close(ns_to_seconds(sim.now() - start)));
  if (progress) progress(1.0);
  return summary;
}

}  // namespace surround::sim
