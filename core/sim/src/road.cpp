#include "surround/sim/road.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace surround::sim {
namespace {

Status check_range(const char* name, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    return invalid_argument("road." + std::string(name) + " = " + std::to_string(value) + " is out of range: allowed [" +
                            std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return Status::ok_status();
}

Status check_order(const char* lo_name, double lo, const char* hi_name, double hi) {
  if (lo > hi) return invalid_argument("road." + std::string(lo_name) + " must not exceed road." + hi_name);
  return Status::ok_status();
}

}  // namespace

Status validate(const RoadParams& p) {
  if (p.lane_count < 1 || p.lane_count > 8) {
    return invalid_argument("road.lane_count = " + std::to_string(p.lane_count) + " is out of range: allowed [1, 8]");
  }
  SURROUND_RETURN_IF_ERROR(check_range("lane_width", p.lane_width, 2.5, 5.0));
  SURROUND_RETURN_IF_ERROR(check_range("shoulder_width", p.shoulder_width, 0.0, 10.0));
  SURROUND_RETURN_IF_ERROR(check_range("initial_straight_length", p.initial_straight_length, 0.0, 1e5));
  SURROUND_RETURN_IF_ERROR(check_range("min_straight_length", p.min_straight_length, 0.0, 1e5));
  SURROUND_RETURN_IF_ERROR(check_range("max_straight_length", p.max_straight_length, 0.0, 1e5));
  SURROUND_RETURN_IF_ERROR(check_order("min_straight_length", p.min_straight_length, "max_straight_length", p.max_straight_length));
  SURROUND_RETURN_IF_ERROR(check_range("min_curve_radius", p.min_curve_radius, 30.0, 1e6));
  SURROUND_RETURN_IF_ERROR(check_range("max_curve_radius", p.max_curve_radius, 30.0, 1e6));
  SURROUND_RETURN_IF_ERROR(check_order("min_curve_radius", p.min_curve_radius, "max_curve_radius", p.max_curve_radius));
  SURROUND_RETURN_IF_ERROR(check_range("min_arc_length", p.min_arc_length, 0.0, 1e5));
  SURROUND_RETURN_IF_ERROR(check_range("max_arc_length", p.max_arc_length, 0.0, 1e5));
  SURROUND_RETURN_IF_ERROR(check_order("min_arc_length", p.min_arc_length, "max_arc_length", p.max_arc_length));
  SURROUND_RETURN_IF_ERROR(check_range("min_transition_length", p.min_transition_length, 1.0, 1e4));
  SURROUND_RETURN_IF_ERROR(check_range("max_transition_length", p.max_transition_length, 1.0, 1e4));
  SURROUND_RETURN_IF_ERROR(check_order("min_transition_length", p.min_transition_length, "max_transition_length", p.max_transition_length));
  SURROUND_RETURN_IF_ERROR(check_range("min_marking_section", p.min_marking_section, 10.0, 1e5));
  SURROUND_RETURN_IF_ERROR(check_range("max_marking_section", p.max_marking_section, 10.0, 1e5));
  SURROUND_RETURN_IF_ERROR(check_order("min_marking_section", p.min_marking_section, "max_marking_section", p.max_marking_section));
  SURROUND_RETURN_IF_ERROR(check_range("botts_dots_probability", p.botts_dots_probability, 0.0, 1.0));
  SURROUND_RETURN_IF_ERROR(check_range("solid_section_probability", p.solid_section_probability, 0.0, 1.0));
  SURROUND_RETURN_IF_ERROR(check_range("min_solid_section", p.min_solid_section, 10.0, 1e5));
  SURROUND_RETURN_IF_ERROR(check_range("max_solid_section", p.max_solid_section, 10.0, 1e5));
  SURROUND_RETURN_IF_ERROR(check_order("min_solid_section", p.min_solid_section, "max_solid_section", p.max_solid_section));
  SURROUND_RETURN_IF_ERROR(check_range("dash_length", p.dash_length, 0.1, 50.0));
  SURROUND_RETURN_IF_ERROR(check_range("dash_gap", p.dash_gap, 0.1, 50.0));
  SURROUND_RETURN_IF_ERROR(check_range("botts_dot_spacing", p.botts_dot_spacing, 0.2, 20.0));
  SURROUND_RETURN_IF_ERROR(check_range("botts_dot_diameter", p.botts_dot_diameter, 0.02, 1.0));
  SURROUND_RETURN_IF_ERROR(check_range("marking_width", p.marking_width, 0.02, 1.0));
  if (p.on_ramp) {
    const OnRampParams& r = *p.on_ramp;
    if (!(0.0 < r.solid_end && r.solid_end < r.taper_start && r.taper_start < r.taper_end)) {
      return invalid_argument("road.on_ramp needs 0 < solid_end < taper_start < taper_end (stations in metres)");
    }
  }
  return Status::ok_status();
}

Road::Road(const RoadParams& params, std::uint64_t seed) : params_(params), geometry_rng_(derive_seed(seed, 0)) {
  for (int b = 1; b < params_.lane_count; ++b) {
    inner_rngs_.emplace_back(derive_seed(seed, 100 + static_cast<std::uint64_t>(b)));
  }
  inner_sections_.resize(inner_rngs_.size());
  add_segment(std::max(params_.initial_straight_length, kSampleSpacing), 0.0, 0.0);
  samples_.push_back(Sample{});
}

Result<Road> Road::create(const RoadParams& params, std::uint64_t seed) {
  SURROUND_RETURN_IF_ERROR(validate(params));
  Road road(params, seed);
  road.extend_to(params.initial_straight_length + 2000.0);
  return road;
}

void Road::add_segment(double length, double start_curvature, double end_curvature) {
  segments_.push_back(Segment{segments_end_, length, start_curvature, end_curvature});
  segments_end_ += length;
}

double Road::curvature_at(double s) const {
  auto it = std::upper_bound(segments_.begin(), segments_.end(), s,
                             [](double v, const Segment& seg) { return v < seg.start; });
  if (it == segments_.begin()) return 0.0;
  const Segment& seg = *(it - 1);
  const double t = std::clamp((s - seg.start) / seg.length, 0.0, 1.0);
  return seg.start_curvature + t * (seg.end_curvature - seg.start_curvature);
}

void Road::extend_to(double station) {
  const RoadParams& p = params_;
  // Geometry: straight, clothoid in, arc, clothoid out, repeated.
  while (segments_end_ < station + 100.0) {
    add_segment(geometry_rng_.uniform(p.min_straight_length, p.max_straight_length), 0.0, 0.0);
    const double radius = geometry_rng_.uniform(p.min_curve_radius, p.max_curve_radius);
    const double curvature = (geometry_rng_.bernoulli(0.5) ? 1.0 : -1.0) / radius;
    const double transition = geometry_rng_.uniform(p.min_transition_length, p.max_transition_length);
    add_segment(transition, 0.0, curvature);
    add_segment(geometry_rng_.uniform(p.min_arc_length, p.max_arc_length), curvature, curvature);
    add_segment(transition, curvature, 0.0);
  }
  // Samples of the reference line.
  while (static_cast<double>(samples_.size() - 1) * kSampleSpacing < station + 50.0) {
    const std::size_t i = samples_.size() - 1;
    const double s = static_cast<double>(i) * kSampleSpacing;
    const double next_curvature = curvature_at(s + kSampleSpacing);
    const RoadPose next = integrate_from(samples_[i], s, next_curvature, kSampleSpacing);
    samples_.push_back(Sample{next.position.x(), next.position.y(), next.heading, next_curvature});
  }
  // Inner-boundary marking sections, one independent stream per boundary.
  for (std::size_t k = 0; k < inner_sections_.size(); ++k) {
    auto& list = inner_sections_[k];
    Rng& rng = inner_rngs_[k];
    double end = list.empty() ? 0.0 : list.back().end;
    while (end < station + 100.0) {
      const double u = rng.uniform();
      MarkingSection section;
      section.start = end;
      if (u < p.solid_section_probability) {
        section.type = MarkingType::kSolid;
        section.end = end + rng.uniform(p.min_solid_section, p.max_solid_section);
      } else {
        section.type = u < p.solid_section_probability + p.botts_dots_probability ? MarkingType::kBottsDots
                                                                                   : MarkingType::kDashed;
        section.end = end + rng.uniform(p.min_marking_section, p.max_marking_section);
      }
      list.push_back(section);
      end = section.end;
    }
  }
  markings_end_ = std::max(markings_end_, station);
}

double Road::generated_length() const { return static_cast<double>(samples_.size() - 1) * kSampleSpacing; }

RoadPose Road::integrate_from(const Sample& sample, double sample_station, double next_curvature, double distance) const {
  // Curvature is linear over the sample interval: theta(u) = theta0 + k0 u + k' u^2 / 2.
  const double k0 = sample.curvature;
  const double k_rate = (next_curvature - k0) / kSampleSpacing;
  auto theta = [&](double u) { return sample.heading + k0 * u + 0.5 * k_rate * u * u; };
  // Simpson's rule over [0, distance] for the position.
  const double t0 = theta(0.0), tm = theta(0.5 * distance), t1 = theta(distance);
  RoadPose pose;
  pose.position = Eigen::Vector2d(sample.x, sample.y) +
                  distance / 6.0 *
                      Eigen::Vector2d(std::cos(t0) + 4.0 * std::cos(tm) + std::cos(t1),
                                      std::sin(t0) + 4.0 * std::sin(tm) + std::sin(t1));
  pose.heading = t1;
  pose.curvature = k0 + k_rate * distance;
  (void)sample_station;
  return pose;
}

RoadPose Road::pose(double s) const {
  if (s <= 0.0) {
    const Sample& first = samples_.front();
    RoadPose p;
    p.heading = first.heading;
    p.position = Eigen::Vector2d(first.x, first.y) + s * Eigen::Vector2d(std::cos(first.heading), std::sin(first.heading));
    return p;
  }
  const double last_station = generated_length();
  if (s >= last_station) {
    const Sample& last = samples_.back();
    RoadPose p;
    p.heading = last.heading;
    p.position = Eigen::Vector2d(last.x, last.y) +
                 (s - last_station) * Eigen::Vector2d(std::cos(last.heading), std::sin(last.heading));
    return p;
  }
  const std::size_t i = static_cast<std::size_t>(s / kSampleSpacing);
  const double si = static_cast<double>(i) * kSampleSpacing;
  return integrate_from(samples_[i], si, samples_[i + 1].curvature, s - si);
}

Eigen::Vector2d Road::point(double station, double lateral) const {
  const RoadPose p = pose(station);
  // Right normal of heading theta: (sin theta, -cos theta).
  return p.position + lateral * Eigen::Vector2d(std::sin(p.heading), -std::cos(p.heading));
}

int Road::lane_count_at(double station) const {
  if (params_.on_ramp && station < params_.on_ramp->taper_end) return params_.lane_count + 1;
  return params_.lane_count;
}

bool Road::lane_exists(int lane, double station) const { return lane >= 0 && lane < lane_count_at(station); }

std::optional<double> Road::lane_end(int lane) const {
  if (params_.on_ramp && lane == ramp_lane()) {
    return 0.5 * (params_.on_ramp->taper_start + params_.on_ramp->taper_end);
  }
  return std::nullopt;
}

double Road::lane_width(int lane, double station) const {
  if (!lane_exists(lane, station)) return 0.0;
  if (params_.on_ramp && lane == ramp_lane()) {
    const OnRampParams& r = *params_.on_ramp;
    if (station <= r.taper_start) return params_.lane_width;
    return params_.lane_width * std::clamp((r.taper_end - station) / (r.taper_end - r.taper_start), 0.0, 1.0);
  }
  return params_.lane_width;
}

double Road::lane_center(int lane, double station) const {
  if (params_.on_ramp && lane == ramp_lane()) {
    return params_.lane_count * params_.lane_width + 0.5 * lane_width(lane, station);
  }
  return (lane + 0.5) * params_.lane_width;
}

int Road::lane_at(double station, double lateral) const {
  const int n = lane_count_at(station);
  const int lane = static_cast<int>(std::floor(lateral / params_.lane_width));
  return std::clamp(lane, 0, n - 1);
}

double Road::boundary_offset(int boundary, double station) const {
  if (params_.on_ramp && boundary == ramp_lane() + 1) {
    return params_.lane_count * params_.lane_width + lane_width(ramp_lane(), station);
  }
  return boundary * params_.lane_width;
}

const std::vector<Road::MarkingSection>& Road::sections(int boundary) const {
  return inner_sections_[static_cast<std::size_t>(boundary - 1)];
}

MarkingType Road::marking(int boundary, double station) const {
  if (boundary < 0 || boundary > lane_count_at(station)) return MarkingType::kNotDetected;
  if (boundary == 0) return MarkingType::kSolid;
  if (boundary == params_.lane_count) {
    if (params_.on_ramp && station < params_.on_ramp->taper_end) {
      return station < params_.on_ramp->solid_end ? MarkingType::kSolid : MarkingType::kDashed;
    }
    return MarkingType::kSolid;
  }
  if (boundary > params_.lane_count) return MarkingType::kSolid;  // the ramp's outer edge
  const auto& list = sections(boundary);
  if (station < 0.0) return list.front().type;
  auto it = std::upper_bound(list.begin(), list.end(), station,
                             [](double v, const MarkingSection& m) { return v < m.start; });
  if (it == list.begin()) return list.front().type;
  return (it - 1)->type;
}

bool Road::crossable(int boundary, double station) const {
  const MarkingType m = marking(boundary, station);
  return m == MarkingType::kDashed || m == MarkingType::kBottsDots;
}

std::vector<PaintPiece> Road::paint(int boundary, double s0, double s1) const {
  std::vector<PaintPiece> pieces;
  if (s1 <= s0) return pieces;
  // Stations in (s0, s1) where the marking type may change.
  std::vector<double> breaks{s0};
  if (boundary >= 1 && boundary < params_.lane_count) {
    for (const MarkingSection& m : sections(boundary)) {
      if (m.start > s0 && m.start < s1) breaks.push_back(m.start);
    }
  }
  if (params_.on_ramp) {
    for (double b : {params_.on_ramp->solid_end, params_.on_ramp->taper_end}) {
      if (b > s0 && b < s1) breaks.push_back(b);
    }
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.push_back(s1);
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = breaks[i + 1];
    if (b <= a) continue;
    const MarkingType type = marking(boundary, 0.5 * (a + b));
    switch (type) {
      case MarkingType::kSolid: pieces.push_back({a, b, type}); break;
      case MarkingType::kDashed: {
        // Dashes are anchored at station 0 so they do not move when a section starts.
        const double period = params_.dash_length + params_.dash_gap;
        for (double k = std::floor(a / period); k * period < b; k += 1.0) {
          const double ds = std::max(a, k * period), de = std::min(b, k * period + params_.dash_length);
          if (de > ds) pieces.push_back({ds, de, type});
        }
        break;
      }
      case MarkingType::kBottsDots: {
        const double spacing = params_.botts_dot_spacing, half = 0.5 * params_.botts_dot_diameter;
        for (double k = std::ceil(a / spacing); k * spacing < b; k += 1.0) {
          pieces.push_back({k * spacing - half, k * spacing + half, type});
        }
        break;
      }
      case MarkingType::kNotDetected: break;
    }
  }
  return pieces;
}

}  // namespace surround::sim
