#include "surround/lane/marking_accumulator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace surround::lane {
namespace {

std::int64_t bin_key(double s, double bin) { return static_cast<std::int64_t>(std::floor(s / bin)); }

// Bins of the voted window: accumulate_length / accumulate_bin, at least one.
std::int64_t window_bins(const MarkingParams& p) {
  return std::max<std::int64_t>(1, std::llround(p.accumulate_length / p.accumulate_bin));
}

std::size_t ring_index(std::int64_t key, std::int64_t capacity) {
  return static_cast<std::size_t>(((key % capacity) + capacity) % capacity);
}

}  // namespace

Status check_accumulate_params(const MarkingParams& p, double view_z_min) {
  if (!(p.accumulate_bin > 0.0) || p.accumulate_bin > 1.0) {
    return invalid_argument("lane.marking.accumulate_bin: must lie in (0, 1] m");
  }
  const double view = p.z_max - view_z_min;
  if (!(p.accumulate_length >= view) || p.accumulate_length > 1000.0) {
    return invalid_argument("lane.marking.accumulate_length: must lie in [marking.z_max - ipm.z_min, 1000] m (" +
                            std::to_string(view) + " m here): the buffer holds at least one frame's view");
  }
  return Status::ok_status();
}

void MarkingAccumulator::add(double odometer, const MarkingProfile& frame, const MarkingParams& p, int guard) {
  const std::size_t n = frame.responses.size();
  if (n == 0 || frame.step == 0.0) return;
  const double bin = p.accumulate_bin;
  if (ring_.empty()) ring_.resize(static_cast<std::size_t>(window_bins(p) + 2));
  const auto cap = static_cast<std::int64_t>(ring_.size());
  // Observed, clean, and more than `guard` samples from any unobserved one (the profile's ends are no occlusion).
  writable_.assign(n, 1);
  for (std::size_t i = 0; i < n && i < frame.clean.size(); ++i) writable_[i] = frame.clean[i];
  const std::size_t g = static_cast<std::size_t>(std::max(0, guard));
  for (std::size_t i = 0; i < n; ++i) {
    if (i < frame.observed.size() && frame.observed[i] == 0) {
      for (std::size_t j = i >= g ? i - g : 0; j <= std::min(n - 1, i + g); ++j) writable_[j] = 0;
    }
  }
  const double z_last = frame.z_first + static_cast<double>(n - 1) * frame.step;
  const double half = 0.5 * std::abs(frame.step);
  const double s_lo = odometer + std::min(frame.z_first, z_last) - half;
  const double s_hi = odometer + std::max(frame.z_first, z_last) + half;
  // Every bin whose centre lies in the frame's span takes the nearest sample (no holes for any bin size).
  for (std::int64_t k = bin_key(s_lo, bin); (static_cast<double>(k) + 0.5) * bin < s_hi; ++k) {
    const double s = (static_cast<double>(k) + 0.5) * bin;
    if (s < s_lo) continue;
    const long i = std::lround((s - odometer - frame.z_first) / frame.step);
    if (i < 0 || i >= static_cast<long>(n)) continue;
    const auto u = static_cast<std::size_t>(i);
    if (!writable_[u]) continue;  // unknown (or next to it): keep what the bin holds
    Bin& b = ring_[ring_index(k, cap)];
    b.key = k;
    b.response = frame.responses[u];  // the newest observation wins (see the header)
  }
}

void MarkingAccumulator::profile(double odometer, double z_far, const MarkingParams& p, MarkingProfile& out) const {
  const double bin = p.accumulate_bin;
  const std::int64_t nw = window_bins(p);
  const std::int64_t k_hi = bin_key(odometer + z_far, bin), k_lo = k_hi - nw + 1;
  out.z_first = (static_cast<double>(k_lo) + 0.5) * bin - odometer;
  out.step = bin;
  out.responses.assign(static_cast<std::size_t>(nw), 0.0f);
  out.observed.assign(static_cast<std::size_t>(nw), 0);
  out.clean.clear();
  if (ring_.empty()) return;
  const auto cap = static_cast<std::int64_t>(ring_.size());
  for (std::int64_t k = k_lo; k <= k_hi; ++k) {
    const Bin& b = ring_[ring_index(k, cap)];
    if (b.key != k) continue;
    const auto i = static_cast<std::size_t>(k - k_lo);
    out.responses[i] = b.response;
    out.observed[i] = 1;
  }
}

void MarkingEvidence::advance(std::optional<double> travelled) {
  if (!travelled || !std::isfinite(*travelled)) {
    if (accumulating_) clear_all();
    accumulating_ = false;
    odometer_ = 0;
    return;
  }
  accumulating_ = true;
  odometer_ += *travelled;
}

void MarkingEvidence::clear_all() {
  for (auto& s : slots_) s.clear();
}

void MarkingEvidence::shift(int lane_change) {
  if (lane_change > 0) {  // into the right lane: every boundary moves one slot to the left
    for (int k = 0; k + 1 < kSlots; ++k) slots_[k] = std::move(slots_[k + 1]);
    slots_[kSlots - 1] = MarkingAccumulator{};
  } else if (lane_change < 0) {
    for (int k = kSlots - 1; k > 0; --k) slots_[k] = std::move(slots_[k - 1]);
    slots_[0] = MarkingAccumulator{};
  }
}

const MarkingProfile& MarkingEvidence::vote_profile(int slot, const MarkingProfile& frame, const MarkingParams& p,
                                                    int guard) {
  if (!accumulating_ || frame.responses.empty()) return frame;
  MarkingAccumulator& acc = slots_.at(static_cast<std::size_t>(slot));
  acc.add(odometer_, frame, p, guard);
  const double z_last = frame.z_first + static_cast<double>(frame.responses.size() - 1) * frame.step;
  acc.profile(odometer_, std::max(frame.z_first, z_last), p, scratch_);
  return scratch_;
}

MarkingProfileFeatures profile_features(const MarkingProfile& profile, const MarkingParams& p, double min_response) {
  return marking_features(profile.responses, profile.observed, std::abs(profile.step), p, min_response,
                          p.weak_threshold);
}

}  // namespace surround::lane
