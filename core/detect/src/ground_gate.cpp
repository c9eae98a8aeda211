#include "surround/detect/ground_gate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace surround::detect {
namespace {

Status out_of_range(const std::string& key, const std::string& range, double value) {
  std::ostringstream m;
  m << "ground_gate." << key << " = " << value << " is out of range; it must be " << range;
  return invalid_argument(m.str());
}

}  // namespace

Status validate(const GroundGateParams& p) {
  if (!(std::isfinite(p.horizon_row_px) && std::fabs(p.horizon_row_px) <= 100000.0)) {
    return out_of_range("horizon_row_px", "a finite row in [-100000, 100000] px", p.horizon_row_px);
  }
  if (!(p.horizon_tolerance_px >= 0.0 && p.horizon_tolerance_px <= 1000.0)) {
    return out_of_range("horizon_tolerance_px", "in [0, 1000] px", p.horizon_tolerance_px);
  }
  if (!(p.min_width_per_row > 0.0 && p.min_width_per_row <= 100.0)) {
    return out_of_range("min_width_per_row", "in (0, 100]", p.min_width_per_row);
  }
  if (!(p.max_width_per_row > p.min_width_per_row && p.max_width_per_row <= 100.0)) {
    std::ostringstream r;
    r << "in (min_width_per_row = " << p.min_width_per_row << ", 100]";
    return out_of_range("max_width_per_row", r.str(), p.max_width_per_row);
  }
  if (!(p.min_height_per_row >= 0.0 && p.min_height_per_row <= 100.0)) {
    return out_of_range("min_height_per_row", "in [0, 100]", p.min_height_per_row);
  }
  if (!(p.border_margin_px >= 0.0 && p.border_margin_px <= 1000.0)) {
    return out_of_range("border_margin_px", "in [0, 1000] px", p.border_margin_px);
  }
  return {};
}

Result<GroundGateParams> load_ground_gate_params(ConfigReader section) {
  GroundGateParams p;
  // Wide read ranges (types and finiteness); validate() holds the exact ranges and the cross-key one.
  constexpr double kAny = 1e12;
  section.read("enabled", p.enabled);
  section.read("horizon_row_px", p.horizon_row_px, -kAny, kAny);
  section.read("horizon_tolerance_px", p.horizon_tolerance_px, -kAny, kAny);
  section.read("min_width_per_row", p.min_width_per_row, -kAny, kAny);
  section.read("max_width_per_row", p.max_width_per_row, -kAny, kAny);
  section.read("min_height_per_row", p.min_height_per_row, -kAny, kAny);
  section.read("border_margin_px", p.border_margin_px, -kAny, kAny);
  SURROUND_RETURN_IF_ERROR(section.status());
  if (const Status s = validate(p); !s.ok()) {
    // validate() names "ground_gate.<key>"; put the section's own prefix in front of the key.
    std::string message = s.message();
    const std::string own = "ground_gate.";
    if (message.rfind(own, 0) == 0) message = message.substr(own.size());
    return invalid_argument(section.full_key("") + message);
  }
  return p;
}

bool passes_ground_gate(const ImageDetection& d, const GroundGateParams& p, int image_width_px) {
  if (!p.enabled) return true;
  const double bottom = d.top_px + d.height_px;                          // [px] v_b
  const double below = bottom - p.horizon_row_px;                        // [px] v_b - v_h
  const double far = below + p.horizon_tolerance_px;                     // [px] largest v_b - v_h allowed
  const double near = below - p.horizon_tolerance_px;                    // [px] smallest v_b - v_h allowed
  if (far <= 0.0) return false;                                          // bottom above the horizon
  if (d.width_px > p.max_width_per_row * far) return false;              // too wide even if truncated
  const bool cut = d.left_px <= p.border_margin_px || d.left_px + d.width_px >= image_width_px - p.border_margin_px;
  if (cut) return d.height_px >= p.min_height_per_row * near;
  return d.width_px >= p.min_width_per_row * near;
}

std::vector<ImageDetection> apply_ground_gate(std::vector<ImageDetection> detections, const GroundGateParams& p,
                                              int image_width_px) {
  if (!p.enabled) return detections;
  detections.erase(std::remove_if(detections.begin(), detections.end(),
                                  [&](const ImageDetection& d) { return !passes_ground_gate(d, p, image_width_px); }),
                   detections.end());
  return detections;
}

}  // namespace surround::detect
