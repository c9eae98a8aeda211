#include "surround/detect/cascade_trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <queue>
#include <random>
#include <sstream>
#include <thread>

#include "surround/common/param_check.hpp"

namespace surround::detect {

namespace fs = std::filesystem;

namespace {

void visit(CascadeTrainerParams& p, ParamCheck& c) {
  c.whole("window_width", p.window_px.width, 6, 128);
  c.whole("window_height", p.window_px.height, 6, 128);
  c.whole("num_stages", p.num_stages, 1, 100);
  c.real("min_hit_rate", p.min_hit_rate, 0.5, 1.0);
  c.real("max_false_alarm", p.max_false_alarm, 0.01, 0.99);
  c.real("weight_trim_rate", p.weight_trim_rate, 0.5, 1.0);
  c.whole("max_weak_per_stage", p.max_weak_per_stage, 1, 10000);
  c.whole("num_negatives", p.num_negatives, 0, 10000000);
  c.whole("min_negatives", p.min_negatives, 1, 10000000);
  c.whole("max_features", p.max_features, 0, 100000000);
  c.whole("num_threads", p.num_threads, 1, 256);
  c.real("scan_scale_step", p.scan_scale_step, 1.01, 4.0);
  c.whole("scan_stride_px", p.scan_stride_px, 1, 64);
  c.real("vehicle_margin_px", p.vehicle_margin_px, 0.0, 1000.0);
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

uint64_t mix64(uint64_t x) {  // splitmix64 finaliser
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

bool same_geometry(const HaarFeature& a, const HaarFeature& b) {
  if (a.num_rects != b.num_rects) return false;
  for (int r = 0; r < a.num_rects; ++r) {
    if (a.rects[r].rect_px != b.rects[r].rect_px || a.rects[r].weight != b.rects[r].weight) return false;
  }
  return true;
}

// Window-sized samples as integral images, ready for feature evaluation.
struct Samples {
  cv::Size window;
  int per = 0;  // entries per sample
  std::vector<int32_t> sums;
  std::vector<float> factor;
  std::vector<uint8_t> variance_ok;
  int size() const { return static_cast<int>(factor.size()); }
  const int32_t* sum(int i) const { return sums.data() + static_cast<std::size_t>(i) * per; }
  void reserve(int n) {
    sums.reserve(static_cast<std::size_t>(n) * per);
    factor.reserve(n);
    variance_ok.reserve(n);
  }
  void add(const cv::Mat& patch) {
    const Result<IntegralImage> ii = IntegralImage::compute(patch);
    const IntegralImage& v = ii.value();
    sums.insert(sums.end(), v.sum_data(), v.sum_data() + per);
    const WindowNormalisation n = window_normalisation(v, {0, 0}, window);
    factor.push_back(n.factor);
    variance_ok.push_back(n.accepted ? 1 : 0);
  }
};

// A cascade compiled for one integral-image stride.
class FastCascade {
 public:
  FastCascade(const HaarCascade& c, int stride) : c_(c) {
    feats_.reserve(c.features.size());
    for (const HaarFeature& f : c.features) feats_.push_back(compile_haar_feature(f, stride));
  }
  bool accepts(const int32_t* window_sum, float factor) const {
    for (const CascadeStage& st : c_.stages) {
      double sum = 0.0;
      for (const Stump& w : st.stumps) {
        const double value = feats_[w.feature].raw(window_sum) * factor;
        sum += value < w.threshold ? w.left : w.right;
      }
      if (sum < st.effective_threshold()) return false;
    }
    return true;
  }

 private:
  const HaarCascade& c_;
  std::vector<CompiledHaarFeature> feats_;
};

struct NegWindow {
  uint64_t priority = 0;
  uint64_t id = 0;
  std::vector<uint8_t> patch;
  bool operator<(const NegWindow& o) const { return priority < o.priority || (priority == o.priority && id < o.id); }
};

struct ScanResult {
  std::vector<NegWindow> selected;  // ascending priority
  long scanned = 0;
  long accepted = 0;
};

ScanResult scan_negatives(const std::vector<NegativeImage>& images, const HaarCascade& cascade,
                          const CascadeTrainerParams& p, int wanted) {
  const cv::Size W = p.window_px;
  const int t = std::max(1, std::min<int>(p.num_threads, static_cast<int>(images.size())));
  std::vector<std::priority_queue<NegWindow>> heaps(t);
  std::vector<long> scanned(t, 0), accepted(t, 0);
  const auto worker = [&](int k) {
    auto& heap = heaps[k];
    for (std::size_t img = k; img < images.size(); img += t) {
      const NegativeImage& ni = images[img];
      if (ni.grey.empty() || ni.grey.type() != CV_8UC1) continue;
      std::vector<cv::Rect> avoid;
      for (const cv::Rect& r : ni.vehicles_px) {
        const int m = static_cast<int>(std::ceil(p.vehicle_margin_px));
        avoid.emplace_back(r.x - m, r.y - m, r.width + 2 * m, r.height + 2 * m);
      }
      double s = 1.0;
      for (int level = 0; level < 64; ++level, s *= p.scan_scale_step) {
        const cv::Size sz(static_cast<int>(std::lround(ni.grey.cols / s)),
                          static_cast<int>(std::lround(ni.grey.rows / s)));
        if (sz.width < W.width || sz.height < W.height) break;
        cv::Mat scaled;
        if (level == 0) {
          scaled = ni.grey;
        } else {
          cv::resize(ni.grey, scaled, sz, 0, 0, cv::INTER_LINEAR);
        }
        const Result<IntegralImage> ii = IntegralImage::compute(scaled);
        if (!ii.ok()) continue;
        const FastCascade fc(cascade, ii->stride());
        for (int y = 0; y + W.height <= sz.height; y += p.scan_stride_px) {
          for (int x = 0; x + W.width <= sz.width; x += p.scan_stride_px) {
            if (!avoid.empty()) {
              const cv::Rect orig(static_cast<int>(std::lround(x * s)), static_cast<int>(std::lround(y * s)),
                                  static_cast<int>(std::lround(W.width * s)),
                                  static_cast<int>(std::lround(W.height * s)));
              bool hit = false;
              for (const cv::Rect& a : avoid) hit = hit || (orig & a).area() > 0;
              if (hit) continue;
            }
            ++scanned[k];
            const WindowNormalisation n = window_normalisation(*ii, {x, y}, W);
            if (!n.accepted) continue;
            if (!fc.accepts(ii->sum_data() + y * ii->stride() + x, n.factor)) continue;
            ++accepted[k];
            const uint64_t id = (static_cast<uint64_t>(img) << 38) | (static_cast<uint64_t>(level) << 32) |
                                (static_cast<uint64_t>(y) << 16) | static_cast<uint64_t>(x);
            const uint64_t pr = mix64(id ^ mix64(p.seed));
            if (static_cast<int>(heap.size()) >= wanted && !(NegWindow{pr, id, {}} < heap.top())) continue;
            NegWindow nw{pr, id, std::vector<uint8_t>(static_cast<std::size_t>(W.area()))};
            for (int r = 0; r < W.height; ++r) {
              std::copy_n(scaled.ptr<uint8_t>(y + r) + x, W.width,
                          nw.patch.data() + static_cast<std::size_t>(r) * W.width);
            }
            heap.push(std::move(nw));
            if (static_cast<int>(heap.size()) > wanted) heap.pop();
          }
        }
      }
    }
  };
  std::vector<std::thread> threads;
  for (int k = 1; k < t; ++k) threads.emplace_back(worker, k);
  worker(0);
  for (auto& th : threads) th.join();
  ScanResult r;
  for (int k = 0; k < t; ++k) {
    r.scanned += scanned[k];
    r.accepted += accepted[k];
    while (!heaps[k].empty()) {
      r.selected.push_back(std::move(const_cast<NegWindow&>(heaps[k].top())));
      heaps[k].pop();
    }
  }
  std::sort(r.selected.begin(), r.selected.end());
  if (static_cast<int>(r.selected.size()) > wanted) r.selected.resize(wanted);
  return r;
}

// ---- work directory: params.yml + cascade.xml ----

struct KeyValue {
  std::string key;
  std::string value;
};

// The params that define the result (num_stages and num_threads do not).
std::vector<KeyValue> defining_params(const CascadeTrainerParams& p) {
  return {{"window_width", std::to_string(p.window_px.width)},
          {"window_height", std::to_string(p.window_px.height)},
          {"min_hit_rate", fmt("%.17g", p.min_hit_rate)},
          {"max_false_alarm", fmt("%.17g", p.max_false_alarm)},
          {"boost_type", p.boost_type == BoostType::kGentle ? "gentle" : "discrete"},
          {"weight_trim_rate", fmt("%.17g", p.weight_trim_rate)},
          {"max_weak_per_stage", std::to_string(p.max_weak_per_stage)},
          {"num_negatives", std::to_string(p.num_negatives)},
          {"min_negatives", std::to_string(p.min_negatives)},
          {"max_features", std::to_string(p.max_features)},
          {"seed", std::to_string(p.seed)},
          {"scan_scale_step", fmt("%.17g", p.scan_scale_step)},
          {"scan_stride_px", std::to_string(p.scan_stride_px)},
          {"vehicle_margin_px", fmt("%.17g", p.vehicle_margin_px)}};
}

Status write_params(const fs::path& file, const CascadeTrainerParams& p, std::size_t num_positives,
                    std::size_t num_negative_images) {
  try {
    cv::FileStorage out(file.string() + ".tmp.yml", cv::FileStorage::WRITE);
    if (!out.isOpened()) return {StatusCode::kUnavailable, "cannot write " + file.string()};
    for (const KeyValue& kv : defining_params(p)) out << kv.key << kv.value;
    out << "num_positive_samples" << std::to_string(num_positives);
    out << "num_negative_images" << std::to_string(num_negative_images);
    out.release();
  } catch (const cv::Exception& e) {
    return {StatusCode::kUnavailable, "cannot write " + file.string() + ": " + e.what()};
  }
  std::error_code ec;
  fs::rename(file.string() + ".tmp.yml", file, ec);
  if (ec) return {StatusCode::kUnavailable, "cannot write " + file.string() + ": " + ec.message()};
  return {};
}

Status check_params(const fs::path& file, const CascadeTrainerParams& p, std::size_t num_positives,
                    std::size_t num_negative_images) {
  try {
    cv::FileStorage in(file.string(), cv::FileStorage::READ);
    if (!in.isOpened()) return data_loss("cannot read " + file.string());
    std::vector<KeyValue> want = defining_params(p);
    want.push_back({"num_positive_samples", std::to_string(num_positives)});
    want.push_back({"num_negative_images", std::to_string(num_negative_images)});
    for (const KeyValue& kv : want) {
      const std::string was = static_cast<std::string>(in[kv.key]);
      if (was != kv.value) {
        return failed_precondition("cascade_trainer." + kv.key + ": the work directory " + file.parent_path().string() +
                                   " was trained with " + (was.empty() ? "(none)" : was) + ", now " + kv.value +
                                   "; use the same value or a new work directory");
      }
    }
  } catch (const cv::Exception& e) {
    return data_loss("cannot read " + file.string() + ": " + e.what());
  }
  return {};
}

}  // namespace

Status validate(const CascadeTrainerParams& params) { return validate_with_visit(params, "cascade_trainer", visit); }

double acceptance_rate(const CascadeEvaluator& evaluator, const std::vector<cv::Mat>& windows) {
  if (windows.empty()) return 0.0;
  long n = 0;
  for (const cv::Mat& w : windows) {
    const Result<IntegralImage> ii = IntegralImage::compute(w);
    if (ii.ok() && evaluator.evaluate(*ii, {0, 0}).accepted) ++n;
  }
  return static_cast<double>(n) / static_cast<double>(windows.size());
}

Result<CascadeTrainingResult> train_cascade(const CascadeTrainingSet& data, const CascadeTrainerParams& p,
                                            const std::string& work_dir, const ProgressFn& progress) {
  SURROUND_RETURN_IF_ERROR(validate(p));
  const auto say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  const cv::Size W = p.window_px;
  if (data.positives.empty()) return invalid_argument("train_cascade: no positive samples");
  if (data.negatives.empty()) return invalid_argument("train_cascade: no negative images");
  for (std::size_t i = 0; i < data.positives.size(); ++i) {
    const cv::Mat& m = data.positives[i];
    if (m.type() != CV_8UC1 || m.size() != W) {
      return invalid_argument("train_cascade: positive " + std::to_string(i) + " must be 8-bit grey " +
                              std::to_string(W.width) + "x" + std::to_string(W.height));
    }
  }
  for (const NegativeImage& n : data.negatives) {
    if (n.grey.type() != CV_8UC1)
      return invalid_argument("train_cascade: negative image '" + n.name + "' is not 8-bit grey");
  }

  CascadeTrainingResult result;
  HaarCascade& cascade = result.cascade;
  cascade.window_px = W;
  cascade.boost_type = p.boost_type;
  cascade.min_hit_rate = p.min_hit_rate;
  cascade.max_false_alarm = p.max_false_alarm;
  cascade.weight_trim_rate = p.weight_trim_rate;
  cascade.max_weak_count = p.max_weak_per_stage;

  const fs::path dir = work_dir;
  if (!work_dir.empty()) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return Status(StatusCode::kUnavailable, "train_cascade: cannot create work directory '" + work_dir + "'");
    if (fs::exists(dir / "cascade.xml")) {
      SURROUND_RETURN_IF_ERROR(check_params(dir / "params.yml", p, data.positives.size(), data.negatives.size()));
      Result<HaarCascade> saved = read_cascade_xml((dir / "cascade.xml").string());
      if (!saved.ok()) return saved.status().with_context("train_cascade: resuming");
      cascade = std::move(saved).value();
      result.resumed_stages = static_cast<int>(cascade.stages.size());
      say("resuming from " + work_dir + " after " + std::to_string(result.resumed_stages) + " stages");
    } else {
      SURROUND_RETURN_IF_ERROR(write_params(dir / "params.yml", p, data.positives.size(), data.negatives.size()));
    }
  }

  // Feature pool (optionally a seeded subset).
  const std::vector<HaarFeature> pool_all = haar_feature_pool(W);
  std::vector<int> pool_idx(pool_all.size());
  std::iota(pool_idx.begin(), pool_idx.end(), 0);
  if (p.max_features > 0 && p.max_features < static_cast<int>(pool_idx.size())) {
    std::mt19937_64 rng(mix64(p.seed ^ 0xFEA7u));
    for (std::size_t i = 0; i + 1 < pool_idx.size(); ++i) {  // Fisher-Yates, portable
      const std::size_t j = i + static_cast<std::size_t>(rng() % (pool_idx.size() - i));
      std::swap(pool_idx[i], pool_idx[j]);
    }
    pool_idx.resize(p.max_features);
    std::sort(pool_idx.begin(), pool_idx.end());
  }
  const int stride = W.width + 1;
  std::vector<CompiledHaarFeature> compiled;
  compiled.reserve(pool_idx.size());
  for (const int i : pool_idx) compiled.push_back(compile_haar_feature(pool_all[i], stride));
  const int num_features = static_cast<int>(compiled.size());

  Samples pos;
  pos.window = W;
  pos.per = (W.width + 1) * (W.height + 1);
  pos.reserve(static_cast<int>(data.positives.size()));
  for (const cv::Mat& m : data.positives) pos.add(m);
  for (int i = 0; i < pos.size(); ++i) result.positives_rejected_by_variance += pos.variance_ok[i] ? 0 : 1;
  say("window " + std::to_string(W.width) + "x" + std::to_string(W.height) + ", " + std::to_string(num_features) +
      " features, " + std::to_string(pos.size()) + " positives (" +
      std::to_string(result.positives_rejected_by_variance) + " too flat for OpenCV's std-dev > 10 test), " +
      std::to_string(data.negatives.size()) + " negative images");

  BoostParams bp;
  bp.type = p.boost_type;
  bp.weight_trim_rate = p.weight_trim_rate;
  bp.num_threads = p.num_threads;

  for (int stage = static_cast<int>(cascade.stages.size()); stage < p.num_stages; ++stage) {
    const auto t0 = std::chrono::steady_clock::now();
    StageReport rep;
    rep.stage = stage;
    // Positives the cascade so far accepts.
    std::vector<int> pos_keep;
    {
      const FastCascade fc(cascade, stride);
      for (int i = 0; i < pos.size(); ++i) {
        if (pos.variance_ok[i] && fc.accepts(pos.sum(i), pos.factor[i])) pos_keep.push_back(i);
      }
    }
    if (pos_keep.empty()) {
      result.stop_reason = "no positive passes the cascade after " + std::to_string(stage) + " stages";
      break;
    }
    const int wanted = p.num_negatives > 0 ? p.num_negatives : static_cast<int>(pos_keep.size());
    ScanResult neg = scan_negatives(data.negatives, cascade, p, wanted);
    rep.windows_scanned = neg.scanned;
    rep.windows_accepted = neg.accepted;
    const double far = neg.scanned > 0 ? static_cast<double>(neg.accepted) / neg.scanned : 0.0;
    say("stage " + std::to_string(stage + 1) + "/" + std::to_string(p.num_stages) + ": " +
        std::to_string(pos_keep.size()) + " positives, " + std::to_string(neg.selected.size()) +
        " negatives (the cascade so far accepts " + std::to_string(neg.accepted) + " of " +
        std::to_string(neg.scanned) + " negative windows, " + fmt("%.3g", far) + ")");
    if (static_cast<int>(neg.selected.size()) < p.min_negatives) {
      result.stop_reason = "negatives exhausted: only " + std::to_string(neg.accepted) + " negative windows pass the " +
                           std::to_string(stage) + "-stage cascade (min_negatives " + std::to_string(p.min_negatives) +
                           ")";
      say(result.stop_reason);
      break;
    }
    // Stage training samples: positives then negatives.
    Samples set;
    set.window = W;
    set.per = pos.per;
    const int n_pos = static_cast<int>(pos_keep.size());
    const int n_neg = static_cast<int>(neg.selected.size());
    set.reserve(n_pos + n_neg);
    for (const int i : pos_keep) {
      set.sums.insert(set.sums.end(), pos.sum(i), pos.sum(i) + pos.per);
      set.factor.push_back(pos.factor[i]);
      set.variance_ok.push_back(1);
    }
    for (const NegWindow& nw : neg.selected) {
      set.add(cv::Mat(W, CV_8UC1, const_cast<uint8_t*>(nw.patch.data())));
    }
    neg.selected.clear();
    const int n = set.size();
    std::vector<int> labels(n, -1);
    std::fill(labels.begin(), labels.begin() + n_pos, 1);
    const BinnedFeatures binned = BinnedFeatures::build(
        num_features, n,
        [&](int first, int count, float* values) {
          for (int i = 0; i < n; ++i) {
            const int32_t* s = set.sum(i);
            const float f = set.factor[i];
            for (int j = 0; j < count; ++j)
              values[static_cast<std::size_t>(j) * n + i] = compiled[first + j].raw(s) * f;
          }
        },
        p.num_threads);
    AdaBoost boost(binned, labels, bp);
    CascadeStage st;
    std::vector<double> pos_scores(n_pos);
    double hit = 0.0, fa = 1.0;
    for (int w = 0; w < p.max_weak_per_stage; ++w) {
      Result<Stump> s = boost.add_stump();
      if (!s.ok()) break;
      const std::vector<double>& sc = boost.scores();
      std::copy(sc.begin(), sc.begin() + n_pos, pos_scores.begin());
      const int k = std::clamp(static_cast<int>(std::floor((1.0 - p.min_hit_rate) * n_pos)), 0, n_pos - 1);
      std::nth_element(pos_scores.begin(), pos_scores.begin() + k, pos_scores.end());
      const double cand = pos_scores[k];
      float thr = static_cast<float>(cand);
      while (static_cast<double>(thr - 1e-5f) > cand)
        thr = std::nextafter(thr, -std::numeric_limits<float>::infinity());
      const double eff = static_cast<double>(thr - 1e-5f);
      long hp = 0, fp = 0;
      for (int i = 0; i < n_pos; ++i) hp += sc[i] >= eff ? 1 : 0;
      for (int i = n_pos; i < n; ++i) fp += sc[i] >= eff ? 1 : 0;
      hit = static_cast<double>(hp) / n_pos;
      fa = static_cast<double>(fp) / n_neg;
      st.threshold = thr;
      const bool done = fa <= p.max_false_alarm;
      if (done || w % 5 == 4 || w + 1 == p.max_weak_per_stage) {
        say("  stage " + std::to_string(stage + 1) + " weak " + std::to_string(w + 1) + ": hit rate " +
            fmt("%.4f", hit) + ", false alarm " + fmt("%.4f", fa));
      }
      if (done) break;
    }
    if (boost.stumps().empty()) {
      result.stop_reason = "stage " + std::to_string(stage + 1) + ": no feature separates the samples";
      say(result.stop_reason);
      break;
    }
    // Stumps name the cascade's own feature list (features in order of first use).
    for (Stump s : boost.stumps()) {
      const HaarFeature& f = pool_all[pool_idx[s.feature]];
      int idx = -1;
      for (std::size_t j = 0; j < cascade.features.size() && idx < 0; ++j) {
        if (same_geometry(cascade.features[j], f)) idx = static_cast<int>(j);
      }
      if (idx < 0) {
        idx = static_cast<int>(cascade.features.size());
        cascade.features.push_back(f);
      }
      s.feature = idx;
      st.stumps.push_back(s);
    }
    cascade.stages.push_back(std::move(st));
    rep.num_weak = static_cast<int>(cascade.stages.back().stumps.size());
    rep.num_positives = n_pos;
    rep.num_negatives = n_neg;
    rep.hit_rate = hit;
    rep.false_alarm = fa;
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.stages.push_back(rep);
    say("stage " + std::to_string(stage + 1) + " done: " + std::to_string(rep.num_weak) + " stumps, hit rate " +
        fmt("%.4f", hit) + ", false alarm " + fmt("%.4f", fa) + ", " + fmt("%.1f", rep.seconds) + " s");
    if (!work_dir.empty()) {
      SURROUND_RETURN_IF_ERROR(write_cascade_xml(cascade, (dir / "cascade.xml").string()));
    }
  }
  return result;
}

}  // namespace surround::detect
