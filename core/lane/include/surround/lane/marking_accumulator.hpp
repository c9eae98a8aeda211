// Marking evidence along the road, accumulated over frames (issue 4, fifth round; the seed's "filtered over
// time", Section 5.3.1).
//
// One frame may see too little of a boundary to tell a dash from a solid line (the rest behind vehicles or
// outside the image), but the ego vehicle moves, so successive frames see different stretches of the same
// painted line. Each tracked boundary keeps a road-fixed 1-D buffer of its ridge response profile, indexed by
// road position s = odometer + z (the odometer integrates the measured ego speed, v dt). Each frame writes its
// observed samples there; unobserved samples do not overwrite observed ones. The type is voted on the
// accumulated profile of the last marking.accumulate_length metres up to the far end of the view, with the
// same rules as one frame's profile (marking_classifier.hpp: threshold, features, censoring, abstaining).
//
// Old against new: a bin observed again takes the newest observation. Driving forward, a road point's newest
// observation is also its nearest one, where the IPM resolves paint best (far dashes and dots smear along z),
// and a marking that changes (dashed -> solid at a merge) is read as it is now where it is now: the change
// point is a position on the road, and the bins on either side of it hold what is painted there. The window
// reaches accumulate_length - (marking.z_max - ipm.z_min) metres behind the near end of the view (6 m by
// default): road already passed would otherwise keep an old type in the vote after a change (the evaluation's
// truth reads the type 5 m ahead). Keeping the brightest observation instead would fill Botts' dots' gaps with
// far smear; a majority over the frames that saw a bin was measured worse (docs/lanes.md).
//
// A sample next to an unobserved stretch (within the ridge filter's radius) or whose filter support leaves the
// IPM's valid area is not written: its response is truncated or raised by the image border's step, and as the
// ego moves such edge samples would leave a trail of false paint or holes through the buffer.
//
// Curvature: the samples are taken along the fitted boundary at each z, so the buffer's coordinate is z, not
// arc length. On a bend of |C| <= 0.003 1/m (Eq. 5.5; radius >= 167 m) the arc length to 40 m exceeds z by
// (2C)^2 z^3 / 6 < 0.4 m (1 %), and the ego drives along its lane, so its travel moves a road point's z by the
// travel times the cosine of its heading in the lane (> 0.998 for |b| < 0.06): z ~ arc length over 40 m.
//
// Without odometry (no measured ego speed, e.g. independent images, or dt <= 0) a frame votes on its own
// profile and the buffers are emptied: nothing can place the old evidence relative to the new.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/lane/lane_params.hpp"
#include "surround/lane/marking_classifier.hpp"

namespace surround::lane {

// Samples along a boundary at z = z_first + i * step [m] (step < 0: far to near, as the IPM rows run).
struct MarkingProfile {
  double z_first = 0;                   // [m] distance ahead of sample 0
  double step = 0.1;                    // [m] spacing along z, non-zero
  std::vector<float> responses;         // ridge response (grey levels)
  std::vector<std::uint8_t> observed;   // 0: unknown (outside the image / IPM, under a vehicle box)
  std::vector<std::uint8_t> clean;      // frames only: 0 where the ridge filter's support leaves the IPM's valid
                                        // area, so the sample is not written into a buffer; empty: all clean
};

// marking_features of a frame's or an accumulated profile, with marking.weak_threshold's hysteresis (the tracker
// calls it on accumulated profiles only: their samples were seen at different distances).
MarkingProfileFeatures profile_features(const MarkingProfile& profile, const MarkingParams& p, double min_response);

// marking.accumulate_length must cover the view of one frame (marking.z_max - view_z_min) and
// marking.accumulate_bin lie in (0, 1] m; errors name the key.
Status check_accumulate_params(const MarkingParams& p, double view_z_min);

// One boundary's road-fixed buffer: a ring of marking.accumulate_bin bins over accumulate_length metres.
class MarkingAccumulator {
 public:
  void clear() { ring_.clear(); }
  bool empty() const { return ring_.empty(); }
  // Writes `frame`'s observed samples at road positions odometer + z (each bin whose centre lies within the
  // frame's z span takes its nearest sample; an unobserved one leaves the bin as it was). Not written either:
  // a sample within `guard` samples of an unobserved one, or not clean (see the header).
  void add(double odometer, const MarkingProfile& frame, const MarkingParams& p, int guard = 0);
  // The accumulated profile over road positions (odometer + z_far - accumulate_length, odometer + z_far],
  // near to far, step accumulate_bin; bins never observed (or only longer ago than the buffer) are unknown.
  void profile(double odometer, double z_far, const MarkingParams& p, MarkingProfile& out) const;

 private:
  static constexpr std::int64_t kEmpty = std::numeric_limits<std::int64_t>::min();
  struct Bin {
    std::int64_t key = kEmpty;  // floor(s / bin) of the observation it holds; another key (or kEmpty): unknown
    float response = 0;         // grey levels, the newest observation
  };
  std::vector<Bin> ring_;  // allocated by the first add(): accumulate_length / accumulate_bin + 2 bins
  std::vector<std::uint8_t> writable_;  // scratch of add()
};

// The tracker's evidence: one buffer per boundary slot (left of left, ego left, ego right, right of right)
// and the odometer they are indexed by.
class MarkingEvidence {
 public:
  static constexpr int kSlots = 4;

  // Starts a frame. travelled [m]: the ego's travel since the previous frame (speed x dt); nullopt without
  // odometry (no measured speed, dt <= 0, or marking.accumulate off): the buffers are emptied and this frame's
  // profiles are voted on alone.
  void advance(std::optional<double> travelled);
  bool accumulating() const { return accumulating_; }
  double odometer() const { return odometer_; }  // [m]
  // A boundary lost or found afresh: its old evidence belongs to another line.
  void clear(int slot) { slots_.at(static_cast<std::size_t>(slot)).clear(); }
  void clear_all();
  // An ego lane change re-indexes the boundaries (LaneFrameOutput::lane_change): +1 into the right lane
  // (slot k takes slot k+1's buffer, the rightmost starts empty), -1 into the left lane (the reverse).
  void shift(int lane_change);
  // The profile to vote on for `slot`: `frame` written into its buffer (guard: see MarkingAccumulator::add) and
  // the accumulated profile up to the frame's far end when accumulating, else `frame` itself.
  const MarkingProfile& vote_profile(int slot, const MarkingProfile& frame, const MarkingParams& p, int guard = 0);

 private:
  std::array<MarkingAccumulator, kSlots> slots_;
  double odometer_ = 0;  // [m] road travelled since the buffers were last emptied
  bool accumulating_ = false;
  MarkingProfile scratch_;
};

}  // namespace surround::lane
