#include "surround/fusion/fusion_params.hpp"

#include <sstream>
#include <string>

#include "surround/common/param_check.hpp"

namespace surround::fusion {
namespace {

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void visit(FusionParams& p, ParamCheck& c) {
  c.real("horizon_margin_px", p.horizon_margin_px, 0.0, 200.0);
  c.flag("enable_size_gate", p.enable_size_gate);
  c.real("min_vehicle_width", p.min_vehicle_width, 0.1, 10.0);
  c.real("max_vehicle_width", p.max_vehicle_width, 0.1, 10.0);
  c.whole("max_coasting_frames", p.max_coasting_frames, 0, 1000);
  c.real("duplicate_max_iou", p.duplicate_max_iou, 0.0, 1.0);
  c.real("duplicate_max_inside_fraction", p.duplicate_max_inside_fraction, 0.0, 1.0);
  c.flag("duplicate_sticky", p.duplicate_sticky);
  c.flag("duplicate_containing", p.duplicate_containing);
  c.real("nominal_lane_width", p.nominal_lane_width, 2.0, 6.0);
  c.whole("max_extrapolated_lanes", p.max_extrapolated_lanes, 0, 2);
  c.real("max_lane_range", p.max_lane_range, 1.0, 300.0);
  c.real("min_lane_width", p.min_lane_width, 0.5, 10.0);
  c.real("max_lane_width", p.max_lane_width, 0.5, 20.0);
  c.whole("lane_hold_frames", p.lane_hold_frames, 1, 100);
  c.real("lane_switch_margin", p.lane_switch_margin, 0.0, 5.0);
  c.flag("enable_fusion", p.enable_fusion);
  c.real("gate_lateral", p.gate_lateral, 0.1, 10.0);
  c.real("gate_longitudinal", p.gate_longitudinal, 0.1, 50.0);
  c.real("gate_longitudinal_per_m", p.gate_longitudinal_per_m, 0.0, 1.0);
  c.real("bottom_edge_error_px", p.bottom_edge_error_px, 0.0, 20.0);
  c.flag("fused_track_takes_camera_lane", p.fused_track_takes_camera_lane);
  c.flag("publish_camera_tracks", p.publish_camera_tracks);
  c.real("camera_track_length", p.camera_track_length, 0.5, 30.0);
  c.real("camera_track_width", p.camera_track_width, 0.3, 5.0);
  c.real("camera_track_min_position_sigma", p.camera_track_min_position_sigma, 0.01, 10.0);
  c.real("camera_track_velocity_sigma", p.camera_track_velocity_sigma, 0.01, 50.0);
  c.real("velocity_smoothing", p.velocity_smoothing, 1e-3, 1.0);
  if (!c.status().ok()) return;
  if (p.max_vehicle_width < p.min_vehicle_width) {
    c.fail("max_vehicle_width", "= " + fmt(p.max_vehicle_width) + " must not be below min_vehicle_width = " +
                                    fmt(p.min_vehicle_width));
  }
  if (p.max_lane_width <= p.min_lane_width) {
    c.fail("max_lane_width",
           "= " + fmt(p.max_lane_width) + " must be above min_lane_width = " + fmt(p.min_lane_width));
  }
}

}  // namespace

Status validate(const FusionParams& params) { return validate_with_visit(params, "fusion", visit); }

Result<FusionParams> load_fusion_params(ConfigReader section) { return load_with_visit<FusionParams>(section, visit); }

}  // namespace surround::fusion
