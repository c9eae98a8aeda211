// Renders the forward camera's view of a World with a calibrated PinholeCamera: sky gradient,
// grass, shoulders, asphalt with its markings in perspective, shaded 3D boxes for vehicles
// (painter's order, far to near), shadows across the road, lighting and pixel noise.
// Every polygon is clipped in front of the camera before projection.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/status.hpp"
#include "surround/drive/drive.hpp"
#include "surround/sim/world.hpp"

namespace surround::sim {

struct CameraRenderParams {
  double frame_rate_hz = 25.0;        // [Hz]
  double max_distance = 160.0;        // [m] road and vehicles beyond are not drawn
  double near_distance = 1.0;         // [m] ahead of the camera where polygons are clipped
  double brightness_jitter = 6.0;     // [grey levels] std of the per-frame offset
  double contrast_jitter = 0.04;      // [-] std of the per-frame gain around 1
  double pixel_noise = 3.0;           // [grey levels] std of the Gaussian pixel noise
  double shadow_probability = 0.15;   // [-] chance that a 60 m stretch of road has a shadow band
  double shadow_strength = 0.55;      // [-] brightness factor inside a shadow
  double asphalt_grey = 95.0;         // [grey level]
  double marking_grey = 225.0;        // [grey level]
  // Diagnostics (issue 6): how vehicles are drawn, to tell the paint they hide from the false marking
  // candidates they make. Off by default, and the default render is unchanged by them. The ground
  // truth (image boxes, visible fractions) is the same in every mode.
  bool diagnostic_occluder_vehicles = false;    // a vehicle's faces show the bare road behind them (no paint,
                                                // no body, edges or shadow patch): it only hides the paint
  bool diagnostic_paint_over_vehicles = false;  // the markings are drawn over the vehicles: nothing is hidden
  bool diagnostic_vehicle_shadow = true;        // false: no dark patch on the ground around each vehicle
};

Status validate(const CameraRenderParams& params);

// A vehicle as drawn in one frame. The box is the projection of the vehicle's 3D box (clipped in
// front of the camera) clipped to the image. visible_fraction = in_image_fraction x the share of
// its in-image silhouette pixels that nearer vehicles (and their shadow patches) do not cover,
// counted on a per-vehicle label mask drawn in the same painter's order: the part of a vehicle
// beyond the image edge counts as hidden, as in the hand-made udacity-clips/gt boxes.
struct RenderedVehicle {
  std::int32_t id = 0;
  drive::ImageBoxTruth box;
  int silhouette_pixels = 0;       // [px^2] of the unoccluded silhouette inside the image
  double in_image_fraction = 1.0;  // [-] area share of the whole projected silhouette inside the image
};

class CameraRenderer {
 public:
  static Result<CameraRenderer> create(const camera::PinholeCamera& camera, const CameraRenderParams& params,
                                       std::uint64_t seed);
  // A BGR 8-bit image of intrinsics().width_px x height_px. Advances the noise stream.
  cv::Mat render(const World& world);
  // The same image; also fills *rendered (when not null) with every vehicle whose box is at least
  // partly in the image, far to near.
  cv::Mat render(const World& world, std::vector<RenderedVehicle>* rendered);
  const camera::PinholeCamera& camera() const { return camera_; }
  const CameraRenderParams& params() const { return params_; }

 private:
  CameraRenderer(const camera::PinholeCamera& camera, const CameraRenderParams& params, std::uint64_t seed);
  camera::PinholeCamera camera_;
  CameraRenderParams params_;
  std::uint64_t shadow_seed_ = 0;
  cv::RNG noise_rng_;
  cv::Mat background_;  // sky gradient and grass, drawn once
  cv::Mat texture_;     // fixed asphalt/grass grain, CV_16SC3
  cv::Mat noise_bank_;  // pixel noise larger than the image, cropped at random per frame, CV_16SC3
};

}  // namespace surround::sim
