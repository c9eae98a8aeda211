// Boosted decision stumps (Discrete or Gentle AdaBoost) on feature values precomputed for every
// training sample. Each feature's values are sorted (on a subsample) into at most 256 quantile
// bins; a stump's threshold is a bin edge, so the search per round is one pass over the samples per
// feature, split over std::thread workers, and its decisions on the training samples are exact
// (value < threshold goes left, as in OpenCV).
//
// Eq. 4.2: H(x) = sum_n h_n(x), each h_n a stump's leaf value (Discrete: +-alpha_n; Gentle: the
// weighted mean label of the leaf); Eq. 4.1: y = sgn H(x); Eq. 4.3 maps H to a confidence.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "surround/common/status.hpp"

namespace surround::detect {

enum class BoostType { kDiscrete, kGentle };

// value < threshold -> left, else right (OpenCV's stump). Leaves are floats, as stored in the XML.
struct Stump {
  int feature = -1;        // index into the feature pool
  float threshold = 0.0f;  // in the feature's (normalised) unit
  float left = 0.0f;       // output when value < threshold
  float right = 0.0f;      // output otherwise
  float output(float value) const { return value < threshold ? left : right; }
};

// Feature values of N samples, quantised per feature to bins between quantile edges:
// bin(v) = number of edges <= v, so v < edges[k] exactly when bin(v) <= k.
class BinnedFeatures {
 public:
  // Fills values[(f - first) * num_samples + i] for features first .. first + count - 1.
  using BlockFiller = std::function<void(int first, int count, float* values)>;

  // Builds the bins block by block (features split over num_threads workers; the filler is called
  // concurrently on disjoint blocks). Edges come from up to edge_sample_size samples, evenly spaced.
  static BinnedFeatures build(int num_features, int num_samples, const BlockFiller& fill, int num_threads,
                              int edge_sample_size = 2048);

  int num_features() const { return num_features_; }
  int num_samples() const { return num_samples_; }
  const uint8_t* bins(int feature) const { return bins_.data() + static_cast<std::size_t>(feature) * num_samples_; }
  const std::vector<float>& edges(int feature) const { return edges_[feature]; }

 private:
  int num_features_ = 0;
  int num_samples_ = 0;
  std::vector<uint8_t> bins_;              // feature-major
  std::vector<std::vector<float>> edges_;  // strictly increasing, at most 255 per feature
};

struct BoostParams {
  BoostType type = BoostType::kGentle;
  double weight_trim_rate =
      0.95;             // search each round over the heaviest samples holding this share of the weight; 1 = all
  int num_threads = 2;  // workers for the stump search
};

Status validate(const BoostParams& params);

// One boosted classifier grown a stump at a time. Labels are +1 / -1.
class AdaBoost {
 public:
  // Initial weights 1 / (2 N+) for positives and 1 / (2 N-) for negatives.
  AdaBoost(const BinnedFeatures& features, std::vector<int> labels, BoostParams params);

  // One round: the best stump on the current weights, then the weight update and the scores.
  // kFailedPrecondition when no feature splits the (trimmed) samples.
  Result<Stump> add_stump();

  const std::vector<Stump>& stumps() const { return stumps_; }
  // H(x_i) of Eq. 4.2 for every sample: the float leaves summed in double, in stump order (as OpenCV).
  const std::vector<double>& scores() const { return scores_; }
  // Share of samples with sgn H(x_i) != y_i (H >= 0 counts as +1).
  double training_error() const;

 private:
  const BinnedFeatures& x_;
  std::vector<int> y_;
  BoostParams params_;
  std::vector<double> w_;
  std::vector<double> scores_;
  std::vector<Stump> stumps_;
};

}  // namespace surround::detect
