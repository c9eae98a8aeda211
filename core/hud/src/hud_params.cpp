#include <cmath>
#include <sstream>

#include "surround/hud/hud_renderer.hpp"

namespace surround::hud {

namespace {
std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
}  // namespace

Status HudParams::validate() const {
  auto check = [](const char* key, double v, double min, double max) -> Status {
    if (!std::isfinite(v) || v < min || v > max) {
      return invalid_argument(std::string("hud.") + key + " = " + format_number(v) + " is out of range: allowed [" +
                              format_number(min) + ", " + format_number(max) + "]");
    }
    return Status::ok_status();
  };
  SURROUND_RETURN_IF_ERROR(check("panel_width_px", panel_width_px, 16, 10000));
  SURROUND_RETURN_IF_ERROR(check("panel_range_ahead", panel_range_ahead, 1, 1000));
  SURROUND_RETURN_IF_ERROR(check("panel_range_behind", panel_range_behind, 0, 1000));
  SURROUND_RETURN_IF_ERROR(check("panel_half_width", panel_half_width, 1, 500));
  SURROUND_RETURN_IF_ERROR(check("grid_spacing", grid_spacing, 0.5, 1000));
  SURROUND_RETURN_IF_ERROR(check("placeholder_width_px", placeholder_width_px, 16, 10000));
  SURROUND_RETURN_IF_ERROR(check("placeholder_height_px", placeholder_height_px, 16, 10000));
  SURROUND_RETURN_IF_ERROR(check("box_height", box_height, 0, 10));
  SURROUND_RETURN_IF_ERROR(check("lane_near", lane_near, 0.1, 1000));
  SURROUND_RETURN_IF_ERROR(check("lane_far", lane_far, 0.1, 1000));
  if (lane_far <= lane_near) return invalid_argument("hud.lane_far must be greater than hud.lane_near");
  SURROUND_RETURN_IF_ERROR(check("ego_width", ego_width, 0.1, 10));
  SURROUND_RETURN_IF_ERROR(check("ego_length", ego_length, 0.1, 30));
  SURROUND_RETURN_IF_ERROR(check("ego_rear_overhang", ego_rear_overhang, 0, 30));
  SURROUND_RETURN_IF_ERROR(check("velocity_arrow_time", velocity_arrow_time, 0, 10));
  SURROUND_RETURN_IF_ERROR(check("box_fill_alpha", box_fill_alpha, 0, 1));
  SURROUND_RETURN_IF_ERROR(check("cell_alpha", cell_alpha, 0, 1));
  return Status::ok_status();
}

void read_hud_params(ConfigReader& section, HudParams& p) {
  section.read("panel_width_px", p.panel_width_px, 16, 10000);
  section.read("panel_range_ahead", p.panel_range_ahead, 1.0, 1000.0);
  section.read("panel_range_behind", p.panel_range_behind, 0.0, 1000.0);
  section.read("panel_half_width", p.panel_half_width, 1.0, 500.0);
  section.read("grid_spacing", p.grid_spacing, 0.5, 1000.0);
  section.read("placeholder_width_px", p.placeholder_width_px, 16, 10000);
  section.read("placeholder_height_px", p.placeholder_height_px, 16, 10000);
  section.read("draw_boxes_3d", p.draw_boxes_3d);
  section.read("box_height", p.box_height, 0.0, 10.0);
  section.read("lane_near", p.lane_near, 0.1, 1000.0);
  section.read("lane_far", p.lane_far, 0.1, 1000.0);
  if (p.lane_far <= p.lane_near) section.fail("lane_far", "must be greater than lane_near");
  section.read("ego_width", p.ego_width, 0.1, 10.0);
  section.read("ego_length", p.ego_length, 0.1, 30.0);
  section.read("ego_rear_overhang", p.ego_rear_overhang, 0.0, 30.0);
  section.read("velocity_arrow_time", p.velocity_arrow_time, 0.0, 10.0);
  section.read("box_fill_alpha", p.box_fill_alpha, 0.0, 1.0);
  section.read("cell_alpha", p.cell_alpha, 0.0, 1.0);
}

}  // namespace surround::hud
