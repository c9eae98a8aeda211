// A multi-lane road in the world frame (east, north) [m].
//
// Geometry: a reference line whose curvature is piecewise linear in arc length (straights, clothoid
// transitions and constant-radius arcs), i.e. the road model behind Eq. 7.1. Positions on the road
// are (station s along the reference line [m], lateral offset d [m], positive to the RIGHT, as the
// ego frame's x). The reference line is the road's left edge: main lane i (0 = leftmost) spans
// d in [i w, (i + 1) w]; boundary b lies at d = b w (b = 0 left edge ... lane_count right edge).
// An optional on-ramp adds lane `lane_count` on the right, from station 0 to its taper end.
//
// Markings are sections along the station per boundary (Eq. 7.6 types): outer edges solid; inner
// boundaries dashed (3 m paint / 9 m gap), Botts' dots (every 1.8 m) or solid in some sections.
//
// The road is generated lazily from its own random stream: extend_to() appends segments, and the
// result is the same whatever the order of extend_to() calls.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/common/types.hpp"
#include "surround/sim/random.hpp"

namespace surround::sim {

// An on-ramp lane on the right that joins the main road (the `merge` preset).
struct OnRampParams {
  double solid_end = 1000.0;    // [m] station where the ramp/main boundary turns from solid to dashed
  double taper_start = 1300.0;  // [m] station where the ramp lane starts to narrow
  double taper_end = 1420.0;    // [m] station where the ramp lane has width 0 and ends
};

struct RoadParams {
  int lane_count = 3;                     // main-road lanes
  double lane_width = 3.6;                // [m]
  double shoulder_width = 2.5;            // [m] paved shoulder beyond each outer edge (rendering)
  double initial_straight_length = 1500;  // [m] straight road from station 0
  double min_straight_length = 300.0;     // [m]
  double max_straight_length = 1200.0;    // [m]
  double min_curve_radius = 600.0;        // [m]
  double max_curve_radius = 2500.0;       // [m]
  double min_arc_length = 200.0;          // [m] constant-curvature part of a curve
  double max_arc_length = 700.0;          // [m]
  double min_transition_length = 80.0;    // [m] clothoid from straight to the arc
  double max_transition_length = 160.0;   // [m]
  double min_marking_section = 300.0;     // [m] length of one marking section of an inner boundary
  double max_marking_section = 1200.0;    // [m]
  double botts_dots_probability = 0.2;    // share of inner-boundary sections with Botts' dots
  double solid_section_probability = 0.1; // share of short solid sections (e.g. before an exit)
  double min_solid_section = 150.0;       // [m]
  double max_solid_section = 300.0;       // [m]
  double dash_length = 3.0;               // [m] painted part of a dashed line
  double dash_gap = 9.0;                  // [m] unpainted part
  double botts_dot_spacing = 1.8;         // [m]
  double botts_dot_diameter = 0.12;       // [m]
  double marking_width = 0.15;            // [m] painted line width
  std::optional<OnRampParams> on_ramp;
};

// Validates ranges; the message names the field.
Status validate(const RoadParams& params);

struct RoadPose {
  Eigen::Vector2d position{0, 0};  // [m] world (east, north)
  double heading = 0.0;            // [rad] CCW from the world x axis
  double curvature = 0.0;          // [1/m] positive = turning left (CCW)
};

// One painted stretch of a boundary.
struct PaintPiece {
  double start = 0.0;  // [m] station
  double end = 0.0;    // [m] station
  MarkingType type = MarkingType::kSolid;
};

class Road {
 public:
  static Result<Road> create(const RoadParams& params, std::uint64_t seed);

  // Generates geometry and markings at least up to `station` [m].
  void extend_to(double station);
  double generated_length() const;  // [m]

  const RoadParams& params() const { return params_; }
  int lane_count() const { return params_.lane_count; }  // main lanes
  bool has_on_ramp() const { return params_.on_ramp.has_value(); }
  int ramp_lane() const { return params_.lane_count; }  // valid when has_on_ramp()

  // Reference line (the left road edge) at station s; straight extrapolation beyond the ends.
  RoadPose pose(double station) const;
  // World point at (station, lateral) [m].
  Eigen::Vector2d point(double station, double lateral) const;

  // Lanes present at s (main lanes plus the ramp lane before its taper end).
  int lane_count_at(double station) const;
  bool lane_exists(int lane, double station) const;
  // Station [m] where a lane stops being drivable (the ramp: middle of its taper); nullopt = never.
  std::optional<double> lane_end(int lane) const;
  double lane_width(int lane, double station) const;   // [m]
  double lane_center(int lane, double station) const;  // [m] lateral
  // The lane whose span contains `lateral` at s, clamped to the lanes present.
  int lane_at(double station, double lateral) const;

  // Boundaries present at s are 0 ... lane_count_at(s).
  double boundary_offset(int boundary, double station) const;  // [m] lateral
  MarkingType marking(int boundary, double station) const;     // kNotDetected when absent
  // Eq. 7.6: dashed and Botts' dots may be crossed; solid and missing may not.
  bool crossable(int boundary, double station) const;
  // The painted pieces of a boundary that overlap [s0, s1] (dashes, dots, clipped solid lines).
  std::vector<PaintPiece> paint(int boundary, double s0, double s1) const;

 private:
  struct Segment {
    double start = 0, length = 0;              // [m]
    double start_curvature = 0, end_curvature = 0;  // [1/m]
  };
  struct MarkingSection {
    double start = 0, end = 0;  // [m]
    MarkingType type = MarkingType::kDashed;
  };
  struct Sample {
    double x = 0, y = 0, heading = 0, curvature = 0;
  };

  Road(const RoadParams& params, std::uint64_t seed);
  void add_segment(double length, double start_curvature, double end_curvature);
  double curvature_at(double station) const;
  RoadPose integrate_from(const Sample& sample, double sample_station, double next_curvature, double distance) const;
  const std::vector<MarkingSection>& sections(int boundary) const;

  static constexpr double kSampleSpacing = 2.0;  // [m]

  RoadParams params_;
  Rng geometry_rng_;
  std::vector<Segment> segments_;
  double segments_end_ = 0.0;           // [m]
  std::vector<Sample> samples_;         // every kSampleSpacing from station 0
  std::vector<std::vector<MarkingSection>> inner_sections_;  // per inner boundary 1 .. lane_count-1
  std::vector<Rng> inner_rngs_;                              // one stream per inner boundary
  double markings_end_ = 0.0;           // [m]
};

}  // namespace surround::sim
