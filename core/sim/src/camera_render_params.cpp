#include <cmath>
#include <string>

#include "surround/sim/camera_renderer.hpp"

namespace surround::sim {
namespace {

Status check(const char* name, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    return invalid_argument(std::string("camera_render.") + name + " = " + std::to_string(value) +
                            " is out of range: allowed [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return Status::ok_status();
}

}  // namespace

Status validate(const CameraRenderParams& p) {
  SURROUND_RETURN_IF_ERROR(check("frame_rate_hz", p.frame_rate_hz, 1.0, 120.0));
  SURROUND_RETURN_IF_ERROR(check("max_distance", p.max_distance, 10.0, 1000.0));
  SURROUND_RETURN_IF_ERROR(check("near_distance", p.near_distance, 0.2, 10.0));
  SURROUND_RETURN_IF_ERROR(check("brightness_jitter", p.brightness_jitter, 0.0, 50.0));
  SURROUND_RETURN_IF_ERROR(check("contrast_jitter", p.contrast_jitter, 0.0, 0.5));
  SURROUND_RETURN_IF_ERROR(check("pixel_noise", p.pixel_noise, 0.0, 50.0));
  SURROUND_RETURN_IF_ERROR(check("shadow_probability", p.shadow_probability, 0.0, 1.0));
  SURROUND_RETURN_IF_ERROR(check("shadow_strength", p.shadow_strength, 0.0, 1.0));
  SURROUND_RETURN_IF_ERROR(check("asphalt_grey", p.asphalt_grey, 0.0, 255.0));
  SURROUND_RETURN_IF_ERROR(check("marking_grey", p.marking_grey, 0.0, 255.0));
  return Status::ok_status();
}

}  // namespace surround::sim
