// Shared by both trackers: lifecycle bookkeeping (seed section 5.3.2) and gated greedy-best
// IoU association. Private to core/track.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/track/image_tracker.hpp"

namespace surround::track::internal {

// [px] no box is reported narrower or lower than this: a track whose coasting prediction shrinks
// below it (a vehicle leaving the image, a box collapsing) is dropped.
constexpr double kMinimumBoxSizePx = 1.0;

struct Box {
  double left_px = 0, top_px = 0, width_px = 0, height_px = 0;
  double center_u() const { return left_px + 0.5 * width_px; }
  double center_v() const { return top_px + 0.5 * height_px; }
};

struct TrackLifecycle {
  std::int32_t id = -1;
  int age_frames = 0;
  int consecutive_hits = 0;
  int total_hits = 0;
  int missed_frames = 0;
  bool confirmed = false;
  double track_score = 0;      // [-] ImageTrack::score
  double detection_score = 0;  // [-] of the last matched detection
  int part_frames = 0;             // [frames] kept alive by part observations since the last whole-box match
  int part_frames_off_border = 0;  // [frames] of those, the ones with the box off the image border since it last touched it
};

// Starts a track on the frame of its first detection (of detector score `score`).
TrackLifecycle start_lifecycle(std::int32_t id, double score, const ImageTrackerParams& params);
// A frame in which the track was matched. Confirms on the confirm_frames-th consecutive hit.
void record_hit(TrackLifecycle& track, double score, const ImageTrackerParams& params);
// A frame in which a confirmed track had no whole-box match but a part observation (of detector
// score `score`, the frame's evidence for the track score): seen, not a hit (ImageTrackerParams::part_observations).
void record_part(TrackLifecycle& track, double score, bool at_border, const ImageTrackerParams& params);
// Whether the track may take a part observation this frame: confirmed by confirm_frames hits, and
// not already part_max_frames frames in a row on parts off the border (unless at_border).
bool accepts_part(const TrackLifecycle& track, bool at_border, const ImageTrackerParams& params);
// A frame without a match. Returns false when the track must be dropped: a tentative track on
// its first miss (its hits are no longer consecutive), a confirmed one after max_missed_frames.
bool record_miss(TrackLifecycle& track, const ImageTrackerParams& params);

// Pairs (track index, detection index): greedy-best on IoU (highest first), then on centre
// distance (closest first) for pairs that pass only the distance gate. Each index used once.
struct Match {
  int track_index = -1;
  int detection_index = -1;
};
// excluded[t][d] (if given, one row per track): track t may not be paired with detection d.
std::vector<Match> associate(const std::vector<Box>& predicted_tracks, const std::vector<Box>& detections,
                             double gate_min_iou, double gate_max_center_distance_px,
                             const std::vector<std::vector<bool>>& excluded = {});

// INVALID_ARGUMENT for a non-finite timestamp / box or a non-positive size; OUT_OF_RANGE for
// a timestamp that does not increase.
Status check_frame(const std::vector<ImageDetection>& detections, double timestamp_s, bool has_previous,
                   double previous_timestamp_s);

// The trackers' frame times: check_frame on every frame, then the time since the previous one.
class FrameClock {
 public:
  // dt [s] since the previous frame (0 on the first); a frame check_frame rejects leaves the clock as it was.
  Result<double> advance(const std::vector<ImageDetection>& detections, double timestamp_s);

 private:
  std::optional<double> previous_s_;  // [s]
};

Box box_of(const ImageDetection& detection);

// The reported track: its lifecycle's id, state and scores, the box and the image velocity
// [px/s] of the tracker's estimate.
ImageTrack image_track_of(const TrackLifecycle& lifecycle, const Box& box, double velocity_u_px_per_s,
                          double velocity_v_px_per_s);

}  // namespace surround::track::internal
