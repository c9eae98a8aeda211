#include "surround/detect/adaboost.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

namespace surround::detect {

namespace {

// Runs body(begin, end) on num_threads contiguous chunks of [0, n).
void parallel_chunks(int n, int num_threads, const std::function<void(int, int, int)>& body) {
  const int t = std::max(1, std::min(num_threads, n));
  if (t == 1) {
    body(0, 0, n);
    return;
  }
  std::vector<std::thread> workers;
  workers.reserve(t);
  for (int k = 0; k < t; ++k) {
    const int b = static_cast<int>(static_cast<long>(n) * k / t);
    const int e = static_cast<int>(static_cast<long>(n) * (k + 1) / t);
    workers.emplace_back(body, k, b, e);
  }
  for (auto& w : workers) w.join();
}

// Index of the first edge > v (= number of edges <= v), branch-free over a padded table.
inline int bin_of(const float* padded, int pow2, float v) {
  int i = 0;
  for (int step = pow2 / 2; step > 0; step /= 2) i += (padded[i + step - 1] <= v) ? step : 0;
  return i;
}

struct Candidate {
  double score = -1.0;  // larger is better
  int feature = -1;
  int edge = -1;
  float left = 0.0f, right = 0.0f;
};

}  // namespace

BinnedFeatures BinnedFeatures::build(int num_features, int num_samples, const BlockFiller& fill, int num_threads,
                                     int edge_sample_size) {
  BinnedFeatures b;
  b.num_features_ = num_features;
  b.num_samples_ = num_samples;
  b.bins_.assign(static_cast<std::size_t>(num_features) * num_samples, 0);
  b.edges_.assign(num_features, {});
  const int n_sub = std::max(1, std::min(num_samples, edge_sample_size));
  constexpr int kBlock = 256;
  const int num_blocks = (num_features + kBlock - 1) / kBlock;
  parallel_chunks(num_blocks, num_threads, [&](int, int block_begin, int block_end) {
    std::vector<float> values;
    std::vector<float> sub(n_sub);
    std::vector<float> padded(256);
    for (int blk = block_begin; blk < block_end; ++blk) {
      const int first = blk * kBlock;
      const int count = std::min(kBlock, num_features - first);
      values.resize(static_cast<std::size_t>(count) * num_samples);
      fill(first, count, values.data());
      for (int j = 0; j < count; ++j) {
        const float* v = values.data() + static_cast<std::size_t>(j) * num_samples;
        for (int s = 0; s < n_sub; ++s) sub[s] = v[static_cast<long>(s) * num_samples / n_sub];
        std::sort(sub.begin(), sub.end());
        // Up to 255 edges at quantiles, each midway between two distinct neighbouring values.
        std::vector<float>& e = b.edges_[first + j];
        const int distinct_gaps = n_sub - 1;
        const int max_edges = 255;
        for (int q = 1; q <= std::min(max_edges, distinct_gaps); ++q) {
          const int pos =
              distinct_gaps <= max_edges ? q : static_cast<int>(static_cast<long>(q) * n_sub / (max_edges + 1));
          if (pos <= 0 || pos >= n_sub || !(sub[pos - 1] < sub[pos])) continue;
          float mid = 0.5f * (sub[pos - 1] + sub[pos]);
          if (!(mid > sub[pos - 1])) mid = sub[pos];
          if (e.empty() || mid > e.back()) e.push_back(mid);
        }
        std::fill(padded.begin(), padded.end(), std::numeric_limits<float>::infinity());
        std::copy(e.begin(), e.end(), padded.begin());
        uint8_t* out = b.bins_.data() + static_cast<std::size_t>(first + j) * num_samples;
        for (int i = 0; i < num_samples; ++i) out[i] = static_cast<uint8_t>(bin_of(padded.data(), 256, v[i]));
      }
    }
  });
  return b;
}

Status validate(const BoostParams& p) {
  if (!(p.weight_trim_rate > 0.0 && p.weight_trim_rate <= 1.0)) {
    return invalid_argument("boost.weight_trim_rate = " + std::to_string(p.weight_trim_rate) +
                            " is out of range: allowed (0, 1]");
  }
  if (p.num_threads < 1 || p.num_threads > 256) {
    return invalid_argument("boost.num_threads = " + std::to_string(p.num_threads) +
                            " is out of range: allowed [1, 256]");
  }
  return {};
}

AdaBoost::AdaBoost(const BinnedFeatures& features, std::vector<int> labels, BoostParams params)
    : x_(features), y_(std::move(labels)), params_(params), w_(y_.size()), scores_(y_.size(), 0.0) {
  const auto n_pos = std::count(y_.begin(), y_.end(), 1);
  const auto n_neg = static_cast<long>(y_.size()) - n_pos;
  for (std::size_t i = 0; i < y_.size(); ++i) {
    w_[i] = y_[i] > 0 ? 0.5 / std::max<long>(1, n_pos) : 0.5 / std::max<long>(1, n_neg);
  }
}

double AdaBoost::training_error() const {
  if (y_.empty()) return 0.0;
  long wrong = 0;
  for (std::size_t i = 0; i < y_.size(); ++i) wrong += ((scores_[i] >= 0.0) != (y_[i] > 0)) ? 1 : 0;
  return static_cast<double>(wrong) / static_cast<double>(y_.size());
}

Result<Stump> AdaBoost::add_stump() {
  const int n = static_cast<int>(y_.size());
  // Weight trimming: the heaviest samples that hold weight_trim_rate of the total.
  std::vector<int> active(n);
  std::iota(active.begin(), active.end(), 0);
  if (params_.weight_trim_rate < 1.0) {
    std::vector<int> order = active;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return w_[a] > w_[b] || (w_[a] == w_[b] && a < b); });
    const double total = std::accumulate(w_.begin(), w_.end(), 0.0);
    double acc = 0.0;
    int keep = 0;
    while (keep < n && acc < params_.weight_trim_rate * total) acc += w_[order[keep++]];
    keep = std::max(keep, std::min(n, 1));
    active.assign(order.begin(), order.begin() + keep);
    std::sort(active.begin(), active.end());
  }
  std::vector<float> wpos(n), wneg(n);
  for (int i = 0; i < n; ++i) {
    wpos[i] = y_[i] > 0 ? static_cast<float>(w_[i]) : 0.0f;
    wneg[i] = y_[i] > 0 ? 0.0f : static_cast<float>(w_[i]);
  }
  const bool gentle = params_.type == BoostType::kGentle;
  const int nf = x_.num_features();
  const int t = std::max(1, std::min(params_.num_threads, nf));
  std::vector<Candidate> best(t);
  parallel_chunks(nf, t, [&](int worker, int fb, int fe) {
    double hp[257], hn[257];
    Candidate c;
    for (int f = fb; f < fe; ++f) {
      const int m = static_cast<int>(x_.edges(f).size());
      if (m == 0) continue;
      std::fill(hp, hp + m + 1, 0.0);
      std::fill(hn, hn + m + 1, 0.0);
      const uint8_t* bins = x_.bins(f);
      for (const int i : active) {
        const int b = bins[i];
        hp[b] += wpos[i];
        hn[b] += wneg[i];
      }
      double tp = 0.0, tn = 0.0;
      for (int b = 0; b <= m; ++b) {
        tp += hp[b];
        tn += hn[b];
      }
      double lp = 0.0, ln = 0.0;
      for (int k = 0; k < m; ++k) {  // split at edge k: bins 0..k left
        lp += hp[k];
        ln += hn[k];
        const double rp = tp - lp, rn = tn - ln;
        const double wl = lp + ln, wr = rp + rn;
        if (wl <= 0.0 || wr <= 0.0) continue;
        double score;
        float left, right;
        if (gentle) {
          // Least squares: maximise S_L^2 / W_L + S_R^2 / W_R with S = sum w y.
          const double sl = lp - ln, sr = rp - rn;
          score = sl * sl / wl + sr * sr / wr;
          left = static_cast<float>(sl / wl);
          right = static_cast<float>(sr / wr);
        } else {
          // Weighted error of "left is negative" vs "left is positive"; score = 1 - error.
          const double err_a = lp + rn, err_b = ln + rp;
          const double total = tp + tn;
          const double err = std::min(err_a, err_b) / total;
          score = 1.0 - err;
          const double e = std::clamp(err, 1e-10, 1.0 - 1e-10);
          const float alpha = static_cast<float>(0.5 * std::log((1.0 - e) / e));
          left = err_a <= err_b ? -alpha : alpha;
          right = -left;
        }
        if (score > c.score) c = Candidate{score, f, k, left, right};
      }
    }
    best[worker] = c;
  });
  Candidate c;
  for (const Candidate& b : best) {
    if (b.score > c.score) c = b;  // workers hold ascending feature ranges: ties keep the lowest index
  }
  if (c.feature < 0) return failed_precondition("adaboost: no feature splits the training samples");
  Stump s{c.feature, x_.edges(c.feature)[c.edge], c.left, c.right};
  const uint8_t* bins = x_.bins(c.feature);
  double total = 0.0;
  for (int i = 0; i < n; ++i) {
    const float h = bins[i] <= c.edge ? s.left : s.right;
    scores_[i] += static_cast<double>(h);
    w_[i] *= std::exp(-static_cast<double>(y_[i]) * h);
    total += w_[i];
  }
  if (total > 0.0) {
    for (double& w : w_) w /= total;
  }
  stumps_.push_back(s);
  return s;
}

}  // namespace surround::detect
