#include "surround/detect/ground_gate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "surround/common/param_check.hpp"

namespace surround::detect {
namespace {

// The keys and ranges once, for both validate() and the loader (surround/common/param_check.hpp).
void visit(GroundGateParams& p, ParamCheck& c) {
  c.flag("enabled", p.enabled);
  c.real("horizon_row_px", p.horizon_row_px, -100000.0, 100000.0);
  c.real("horizon_tolerance_px", p.horizon_tolerance_px, 0.0, 1000.0);
  c.real("min_width_per_row", p.min_width_per_row, 0.0, 100.0);
  if (!(p.min_width_per_row > 0.0)) c.fail("min_width_per_row", "must be > 0");
  c.real("max_width_per_row", p.max_width_per_row, 0.0, 100.0);
  if (!(p.max_width_per_row > p.min_width_per_row)) {
    std::ostringstream m;
    m << "= " << p.max_width_per_row << " must be greater than min_width_per_row = " << p.min_width_per_row;
    c.fail("max_width_per_row", m.str());
  }
  c.real("min_height_per_row", p.min_height_per_row, 0.0, 100.0);
  c.real("border_margin_px", p.border_margin_px, 0.0, 1000.0);
  c.flag("horizon_only", p.horizon_only);
}

}  // namespace

Status validate(const GroundGateParams& params) { return validate_with_visit(params, "ground_gate", visit); }

Result<GroundGateParams> load_ground_gate_params(ConfigReader section) {
  return load_with_visit<GroundGateParams>(section, visit);
}

bool passes_ground_gate(const ImageDetection& d, const GroundGateParams& p, int image_width_px) {
  if (!p.enabled) return true;
  const double bottom = d.top_px + d.height_px;                          // [px] v_b
  const double below = bottom - p.horizon_row_px;                        // [px] v_b - v_h
  const double far = below + p.horizon_tolerance_px;                     // [px] largest v_b - v_h allowed
  const double near = below - p.horizon_tolerance_px;                    // [px] smallest v_b - v_h allowed
  if (far <= 0.0) return false;                                          // bottom above the horizon
  if (p.horizon_only) return true;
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
