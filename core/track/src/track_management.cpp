#include "track_management.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace surround::track {

namespace {

// [px^2] the area two boxes share; 0 if disjoint.
double intersection_area(double left_a, double top_a, double width_a, double height_a, double left_b, double top_b,
                         double width_b, double height_b) {
  const double overlap_w = std::min(left_a + width_a, left_b + width_b) - std::max(left_a, left_b);
  const double overlap_h = std::min(top_a + height_a, top_b + height_b) - std::max(top_a, top_b);
  return overlap_w > 0 && overlap_h > 0 ? overlap_w * overlap_h : 0.0;
}

}  // namespace

double box_iou(double left_a, double top_a, double width_a, double height_a, double left_b, double top_b,
               double width_b, double height_b) {
  const double intersection = intersection_area(left_a, top_a, width_a, height_a, left_b, top_b, width_b, height_b);
  if (intersection <= 0) return 0.0;
  const double union_area = width_a * height_a + width_b * height_b - intersection;
  return union_area > 0 ? intersection / union_area : 0.0;
}

double box_inside_fraction(double left_a, double top_a, double width_a, double height_a, double left_b, double top_b,
                           double width_b, double height_b) {
  const double intersection = intersection_area(left_a, top_a, width_a, height_a, left_b, top_b, width_b, height_b);
  return intersection > 0 ? intersection / (width_a * height_a) : 0.0;
}

namespace internal {

namespace {

// One frame of evidence e into the track score (ImageTrackerParams::track_score_gain).
void accumulate(TrackLifecycle& track, double evidence, const ImageTrackerParams& params) {
  track.track_score += params.track_score_gain * (std::clamp(evidence, 0.0, 1.0) - track.track_score);
}

}  // namespace

TrackLifecycle start_lifecycle(std::int32_t id, double score, const ImageTrackerParams& params) {
  TrackLifecycle track;
  track.id = id;
  track.age_frames = 1;
  track.consecutive_hits = 1;
  track.total_hits = 1;
  track.detection_score = score;
  accumulate(track, score, params);  // from no evidence (0)
  track.confirmed = params.confirm_frames <= 1 ||
                    (params.instant_confirm_score > 0 && score >= params.instant_confirm_score);
  return track;
}

void record_hit(TrackLifecycle& track, double score, const ImageTrackerParams& params) {
  track.part_frames = 0;
  track.part_frames_off_border = 0;
  ++track.age_frames;
  ++track.consecutive_hits;
  ++track.total_hits;
  track.missed_frames = 0;
  track.detection_score = score;
  accumulate(track, score, params);
  if (track.consecutive_hits >= params.confirm_frames) track.confirmed = true;
}

bool accepts_part(const TrackLifecycle& track, bool at_border, const ImageTrackerParams& params) {
  if (!track.confirmed || track.total_hits < params.confirm_frames) return false;
  return at_border || track.part_frames_off_border < params.part_max_frames;
}

void record_part(TrackLifecycle& track, double score, bool at_border, const ImageTrackerParams& params) {
  ++track.age_frames;
  ++track.part_frames;
  track.part_frames_off_border = at_border ? 0 : track.part_frames_off_border + 1;
  track.consecutive_hits = 0;
  track.missed_frames = 0;
  accumulate(track, score, params);
}

bool record_miss(TrackLifecycle& track, const ImageTrackerParams& params) {
  // The part counters run on through misses (a track alternating parts and misses is still limited).
  ++track.age_frames;
  track.consecutive_hits = 0;
  ++track.missed_frames;
  accumulate(track, params.track_score_miss_evidence, params);
  // Tentative, or confirmed at once (instant_confirm_score) but not yet seen confirm_frames times.
  if (!track.confirmed || track.total_hits < params.confirm_frames) return false;
  return track.missed_frames < params.max_missed_frames;
}

std::vector<Match> associate(const std::vector<Box>& predicted_tracks, const std::vector<Box>& detections,
                             double gate_min_iou, double gate_max_center_distance_px,
                             const std::vector<std::vector<bool>>& excluded) {
  struct Candidate {
    int track_index;
    int detection_index;
    double iou;
    double center_distance_px;
  };
  std::vector<Candidate> candidates;
  for (int t = 0; t < static_cast<int>(predicted_tracks.size()); ++t) {
    const Box& a = predicted_tracks[t];
    for (int d = 0; d < static_cast<int>(detections.size()); ++d) {
      if (!excluded.empty() && excluded[t][d]) continue;
      const Box& b = detections[d];
      const double iou = box_iou(a.left_px, a.top_px, a.width_px, a.height_px, b.left_px, b.top_px, b.width_px,
                                 b.height_px);
      const double distance = std::hypot(a.center_u() - b.center_u(), a.center_v() - b.center_v());
      if (iou >= gate_min_iou || distance <= gate_max_center_distance_px) {
        // Pairs that pass only the distance gate rank below every pair that passes the IoU gate.
        candidates.push_back({t, d, iou >= gate_min_iou ? iou : -1.0, distance});
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    if (x.iou != y.iou) return x.iou > y.iou;
    if (x.center_distance_px != y.center_distance_px) return x.center_distance_px < y.center_distance_px;
    if (x.track_index != y.track_index) return x.track_index < y.track_index;
    return x.detection_index < y.detection_index;
  });
  std::vector<bool> track_used(predicted_tracks.size(), false), detection_used(detections.size(), false);
  std::vector<Match> matches;
  for (const Candidate& c : candidates) {
    if (track_used[c.track_index] || detection_used[c.detection_index]) continue;
    track_used[c.track_index] = true;
    detection_used[c.detection_index] = true;
    matches.push_back({c.track_index, c.detection_index});
  }
  return matches;
}

Status check_frame(const std::vector<ImageDetection>& detections, double timestamp_s, bool has_previous,
                   double previous_timestamp_s) {
  if (!std::isfinite(timestamp_s)) return invalid_argument("timestamp_s must be finite");
  if (has_previous && !(timestamp_s > previous_timestamp_s)) {
    return out_of_range("timestamp_s " + std::to_string(timestamp_s) + " must be greater than the previous " +
                        std::to_string(previous_timestamp_s));
  }
  for (std::size_t i = 0; i < detections.size(); ++i) {
    const ImageDetection& d = detections[i];
    if (!std::isfinite(d.left_px) || !std::isfinite(d.top_px) || !std::isfinite(d.width_px) ||
        !std::isfinite(d.height_px) || !std::isfinite(d.score)) {
      return invalid_argument("detection " + std::to_string(i) + " has a non-finite value");
    }
    if (d.width_px <= 0 || d.height_px <= 0) {
      return invalid_argument("detection " + std::to_string(i) + " width_px and height_px must be > 0");
    }
  }
  return Status::ok_status();
}

Result<double> FrameClock::advance(const std::vector<ImageDetection>& detections, double timestamp_s) {
  SURROUND_RETURN_IF_ERROR(check_frame(detections, timestamp_s, previous_s_.has_value(), previous_s_.value_or(0.0)));
  const double dt_s = previous_s_ ? timestamp_s - *previous_s_ : 0.0;
  previous_s_ = timestamp_s;
  return dt_s;
}

Box box_of(const ImageDetection& detection) {
  return {detection.left_px, detection.top_px, detection.width_px, detection.height_px};
}

ImageTrack image_track_of(const TrackLifecycle& lifecycle, const Box& box, double velocity_u_px_per_s,
                          double velocity_v_px_per_s) {
  ImageTrack out;
  out.id = lifecycle.id;
  out.left_px = box.left_px;
  out.top_px = box.top_px;
  out.width_px = box.width_px;
  out.height_px = box.height_px;
  out.velocity_u_px_per_s = velocity_u_px_per_s;
  out.velocity_v_px_per_s = velocity_v_px_per_s;
  out.confirmed = lifecycle.confirmed;
  out.age_frames = lifecycle.age_frames;
  out.missed_frames = lifecycle.missed_frames;
  out.score = lifecycle.track_score;
  out.detection_score = lifecycle.detection_score;
  out.part_frames = lifecycle.part_frames;
  return out;
}

}  // namespace internal
}  // namespace surround::track
