// Offline fixed-lag output of image tracks (NON-CAUSAL: for offline evaluation and labelling only;
// the server reports causally). A track is tentative on its first confirm_frames - 1 frames, so a
// causal tracker reports a vehicle only from its confirm_frames-th frame. When a track is reported
// for the first time, this returns the boxes it had on the earlier frames of its life while it
// was tentative (each of them associated with a detection: a tentative track missed once is
// dropped), so they can be written to those earlier frames. A track that never gets reported (a
// one-frame false positive, never confirmed) never produces a box.
//
//   track::TrackBackfill backfill;
//   for each frame k: tracks = tracker.update(...); reported = ids the camera path reported at k;
//     for (const BackfillBox& b : backfill.update(k, tracks, reported)) write(b.frame, b.box...);
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "surround/track/image_tracker.hpp"

namespace surround::track {

struct BackfillBox {
  std::int64_t frame = 0;  // the earlier frame the box belongs to
  std::int32_t id = -1;    // the track's id
  double left_px = 0, top_px = 0, width_px = 0, height_px = 0;  // [px] the tentative track's box on that frame
  double score = 0;        // [-] the track's score on the frame it was first reported
};

class TrackBackfill {
 public:
  // One frame, in increasing frame order: `tracks` = every live track of the tracker after this
  // frame's update (tentative and confirmed), `reported_ids` = the ids reported as vehicles on
  // this frame (confirmed tracks that passed the integration's gates). Returns, for each id
  // reported for the first time now, its tentative boxes of earlier frames (oldest first);
  // boxes of frames on which a track was confirmed but not reported are not returned.
  std::vector<BackfillBox> update(std::int64_t frame, const std::vector<ImageTrack>& tracks,
                                  const std::vector<std::int32_t>& reported_ids);

 private:
  struct History {
    std::vector<BackfillBox> tentative;  // boxes while tentative (score filled in on first report)
    bool reported = false;
  };
  std::map<std::int32_t, History> history_;
};

}  // namespace surround::track
