// The marking type of a boundary from the pattern of filter responses along it, filtered over time.
#pragma once

#include <array>
#include <vector>

#include "surround/common/types.hpp"
#include "surround/lane/lane_params.hpp"

namespace surround::lane {

// Features of one boundary's response profile, sampled every `step` metres along z.
struct MarkingProfileFeatures {
  double coverage = 0;         // painted share of the samples
  double mean_run_length = 0;  // [m] mean length of painted runs
  int runs = 0;                // painted runs
  double mean_gap_length = 0;  // [m] mean length of the unpainted gaps between painted runs (0 with < 2 runs)
  double peak_response = 0;    // 90th percentile of the responses (grey levels)
  double longest_run = 0;      // [m] longest painted run
};

MarkingProfileFeatures marking_features(const std::vector<float>& responses, double step, const MarkingParams& p,
                                        double min_response);

// One frame's decision: solid (mostly painted, or one painted run longer than any dash: a solid line
// partly hidden by a vehicle), dashed (long runs and gaps), Botts' dots (short runs or short gaps),
// not detected (too little paint or too weak).
MarkingType classify_marking(const MarkingProfileFeatures& f, const MarkingParams& p, double min_response);

// Exponential vote filter over frames with the first vote taken as is.
class MarkingTypeFilter {
 public:
  MarkingType update(MarkingType vote, double smoothing);
  MarkingType current() const { return current_; }
  void reset() { started_ = false; current_ = MarkingType::kNotDetected; }

 private:
  std::array<double, 4> score_{};
  bool started_ = false;
  MarkingType current_ = MarkingType::kNotDetected;
};

}  // namespace surround::lane
