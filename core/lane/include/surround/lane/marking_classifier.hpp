// The marking type of a boundary from the pattern of filter responses along it, filtered over time.
//
// Occlusion (issue 4): a sample along the boundary may be unobservable — outside the image or the IPM,
// or under a vehicle box given to the tracker. Such a sample is "unknown", neither paint nor gap: a painted
// run that ends at an unknown stretch is censored (its true length is at least the seen length), and only
// bare road that is actually seen counts as a gap between dashes.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "surround/common/types.hpp"
#include "surround/lane/lane_params.hpp"

namespace surround::lane {

// Features of one boundary's response profile, sampled every `step` metres along z.
struct MarkingProfileFeatures {
  double coverage = 0;          // painted share of the observed samples
  double mean_run_length = 0;   // [m] mean length of painted runs (censored runs at their seen length)
  int runs = 0;                 // painted runs
  double mean_gap_length = 0;   // [m] mean length of the seen gaps between two painted runs (0 without one)
  int seen_gaps = 0;            // gaps between two painted runs that are bare road all through (no unknown sample)
  double peak_response = 0;     // 90th percentile of the observed responses (grey levels)
  double longest_run = 0;       // [m] longest painted run; a censored run counts its seen length (a lower bound)
  double longest_bare = 0;      // [m] longest stretch of seen bare road (unknown samples end a stretch)
  double observed_length = 0;   // [m] observed samples times step
  int censored_runs = 0;        // painted runs ending at an unknown sample (not at bare road or the profile's end)
};

// Every sample observed (the profile of a boundary nothing hides).
MarkingProfileFeatures marking_features(const std::vector<float>& responses, double step, const MarkingParams& p,
                                        double min_response);
// `observed[i]` == 0: sample i is unknown (outside the image / IPM, under a vehicle box). Sizes must match
// (a shorter mask leaves the rest observed).
// weak_share > 0: hysteresis (marking.weak_threshold): a sample above weak_share of the 90th percentile (and above
// min_response) is paint when it joins a painted sample through observed samples above that level.
MarkingProfileFeatures marking_features(const std::vector<float>& responses, const std::vector<std::uint8_t>& observed,
                                        double step, const MarkingParams& p, double min_response,
                                        double weak_share = 0.0);

// One frame's vote: solid (mostly painted, or one painted run longer than any dash: a solid line partly
// hidden), Botts' dots (short runs or short gaps), dashed (bare road seen for at least marking.min_gap_length
// next to paint), not detected (too little paint or too weak). nullopt: the evidence cannot tell — less than
// marking.min_observed_length observed, or paint below the solid share with no run long enough for solid and
// no bare stretch long enough for a dash gap (e.g. dashes whose gaps are all hidden).
std::optional<MarkingType> vote_marking(const MarkingProfileFeatures& f, const MarkingParams& p, double min_response);

// The same, forced to a type (no abstaining): where vote_marking abstains, dashed if any paint is seen.
MarkingType classify_marking(const MarkingProfileFeatures& f, const MarkingParams& p, double min_response);

// Exponential vote filter over frames with the first vote taken as is.
class MarkingTypeFilter {
 public:
  MarkingType update(MarkingType vote, double smoothing);
  MarkingType current() const { return current_; }
  bool started() const { return started_; }
  void reset() { started_ = false; current_ = MarkingType::kNotDetected; }

 private:
  std::array<double, 4> score_{};
  bool started_ = false;
  MarkingType current_ = MarkingType::kNotDetected;
};

}  // namespace surround::lane
