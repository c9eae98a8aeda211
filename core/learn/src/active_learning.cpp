#include "surround/learn/active_learning.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <ostream>
#include <random>
#include <set>
#include <sstream>

namespace surround::learn {

Result<double> window_confidence(detect::VehicleDetector& detector, const cv::Mat& window) {
  if (window.empty()) return invalid_argument("window_confidence: empty window");
  if (const auto* scorer = dynamic_cast<const WindowScorer*>(&detector)) return scorer->window_confidence(window);
  const cv::Size model = detector.window_size();
  if (model.width <= 0 || model.height <= 0) return internal_error("detector '" + detector.name() + "' has no window size");
  cv::Mat resized;
  cv::resize(window, resized, model, 0, 0, cv::INTER_AREA);
  detect::DetectOptions one;  // exactly one window: the whole resized crop
  one.min_width_px = model.width;
  one.max_width_px = model.width;
  one.min_neighbors = 0;
  one.nms_iou = 1.0;
  auto found = detector.detect(resized, one);
  if (!found.ok()) return found.status();
  double best = 0.0;
  for (const auto& d : *found) best = std::max(best, d.score);
  return best;
}

const char* surplus_rule_name(SurplusRule rule) {
  switch (rule) {
    case SurplusRule::kFirst: return "first";
    case SurplusRule::kRandom: return "random";
    case SurplusRule::kHardest: return "hardest";
  }
  return "?";
}

Result<SurplusRule> parse_surplus_rule(const std::string& name) {
  for (const SurplusRule r : {SurplusRule::kFirst, SurplusRule::kRandom, SurplusRule::kHardest}) {
    if (name == surplus_rule_name(r)) return r;
  }
  return invalid_argument("unknown surplus rule '" + name + "' (use first, random, hardest)");
}

Status ActiveLearningParams::validate() const {
  auto bad = [](const std::string& key, const std::string& range, double v) {
    std::ostringstream m;
    m << key << " = " << v << " is out of range; it must be " << range;
    return invalid_argument(m.str());
  };
  if (samples < 2) return bad("samples", ">= 2", double(samples));
  if (method != QueryMethod::kPassive && initial_size < 2) return bad("initial_size", ">= 2", double(initial_size));
  if (rounds < 1 || rounds > 1000) return bad("rounds", "in [1, 1000]", rounds);
  SURROUND_RETURN_IF_ERROR(confidence.validate());
  if (windows_per_crop < 1 || windows_per_crop > 1000) return bad("windows_per_crop", "in [1, 1000]", windows_per_crop);
  if (windows_per_frame < 0 || windows_per_frame > 100000) return bad("windows_per_frame", "in [0, 100000]", windows_per_frame);
  if (page_size < 1) return bad("page_size", ">= 1", double(page_size));
  if (!(review_min_score >= 0.0 && review_min_score <= 1.0)) return bad("review_min_score", "in [0, 1]", review_min_score);
  if (!(std::isfinite(corpus_label_time) && corpus_label_time >= 0)) return bad("corpus_label_time", ">= 0 [s]", corpus_label_time);
  return detect::validate(detect);
}

namespace {

// The box of an image, padded by replicating the border where it leaves the image.
cv::Mat cut(const cv::Mat& image, const cv::Rect2d& box) {
  const cv::Rect r(int(std::lround(box.x)), int(std::lround(box.y)), std::max(1, int(std::lround(box.width))),
                   std::max(1, int(std::lround(box.height))));
  const cv::Rect inside = r & cv::Rect(0, 0, image.cols, image.rows);
  if (inside.area() <= 0) return {};
  cv::Mat out;
  cv::copyMakeBorder(image(inside), out, inside.y - r.y, r.br().y - inside.br().y, inside.x - r.x,
                     r.br().x - inside.br().x, cv::BORDER_REPLICATE);
  return out;
}

detect::TruthBox whole(const cv::Mat& crop) { return {0, 0, double(crop.cols), double(crop.rows), true}; }

// Windows jittered around a labelled crop: the crop itself, then scale 0.8-1.2 and shifts of up to
// 15 % of the size (so every window overlaps the crop by more than the negative bound).
std::vector<cv::Rect2d> jittered_windows(cv::Size size, int count, std::mt19937_64& rng) {
  std::vector<cv::Rect2d> w{cv::Rect2d(0, 0, size.width, size.height)};
  std::uniform_real_distribution<double> scale(0.8, 1.2), shift(-0.15, 0.15);
  while (int(w.size()) < count) {
    const double s = scale(rng);
    const double bw = size.width * s, bh = size.height * s;
    w.emplace_back((size.width - bw) / 2 + shift(rng) * size.width, (size.height - bh) / 2 + shift(rng) * size.height,
                   bw, bh);
  }
  return w;
}

// Random windows of the model's aspect ratio inside a frame (and its search region).
std::vector<cv::Rect2d> random_windows(const cv::Mat& frame, cv::Size model, const detect::DetectOptions& o, int count,
                                       std::mt19937_64& rng) {
  std::vector<cv::Rect2d> w;
  cv::Rect region(0, 0, frame.cols, frame.rows);
  if (o.search_region.area() > 0) region &= o.search_region;
  const double aspect = double(model.height) / model.width;
  const double min_w = std::max(o.min_width_px, model.width);
  const double max_w = std::min(o.max_width_px > 0 ? double(o.max_width_px) : 1e9,
                                std::min(double(region.width), region.height / aspect));
  if (region.area() <= 0 || max_w < min_w) return w;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    const double bw = min_w * std::pow(max_w / min_w, unit(rng));  // log-uniform widths, as a pyramid
    const double bh = bw * aspect;
    w.emplace_back(region.x + unit(rng) * (region.width - bw), region.y + unit(rng) * (region.height - bh), bw, bh);
  }
  return w;
}

struct Candidate {
  Sample sample;
  double distance = 0;  // |p - 0.5|
};

class Runner {
 public:
  Runner(DetectorTrainer& trainer, const Corpus& corpus, Oracle& oracle, const ActiveLearningParams& p,
         SampleArchive* archive, std::ostream* progress)
      : trainer_(trainer), corpus_(corpus), oracle_(oracle), p_(p), archive_(archive), progress_(progress),
        rng_(p.seed) {}

  Result<ActiveLearningResult> run() {
    SURROUND_RETURN_IF_ERROR(p_.validate());
    for (std::size_t i = 0; i < corpus_.labelled.size(); ++i) {
      if (corpus_.labelled[i].crop.empty()) return invalid_argument("labelled corpus sample " + std::to_string(i) + " has no crop");
      (corpus_.labelled[i].label == Label::kPositive ? pos_pool_ : neg_pool_).push_back(i);
    }
    if (pos_pool_.empty() || neg_pool_.empty()) {
      return invalid_argument("the labelled corpus needs positives and negatives (has " + std::to_string(pos_pool_.size()) +
                              " and " + std::to_string(neg_pool_.size()) + ")");
    }
    // Shuffled once: the passive draw, the initial set and the top-ups all take from the front.
    shuffle(pos_pool_);
    shuffle(neg_pool_);
    target_pos_ = (p_.samples + 1) / 2;
    target_neg_ = p_.samples / 2;

    ActiveLearningResult result;
    if (p_.method == QueryMethod::kPassive) {
      std::vector<Sample> set = take_corpus(target_pos_, target_neg_, 0);
      result.corpus_labelling_time = double(set.size()) * p_.corpus_label_time;
      log("passive: training on " + std::to_string(set.size()) + " random labelled samples");
      return finish(std::move(result), std::move(set));
    }

    std::vector<Sample> initial = take_corpus((p_.initial_size + 1) / 2, p_.initial_size / 2, 0);
    result.initial_size = initial.size();
    result.corpus_labelling_time = double(initial.size()) * p_.corpus_label_time;
    log("initial: training on " + std::to_string(initial.size()) + " random labelled samples");
    auto detector = trainer_.train(initial);
    if (!detector.ok()) return detector.status().with_context("training the initial detector: ");
    detector_ = std::move(*detector);
    if (archive_) SURROUND_RETURN_IF_ERROR(archive_->append(initial));
    // Top-ups use the initial set first (already labelled), then further corpus samples.
    topup_pos_.clear();
    topup_neg_.clear();
    for (auto& s : initial) (s.label == Label::kPositive ? topup_pos_ : topup_neg_).push_back(std::move(s));

    std::vector<Sample> set;
    for (int r = 1; r <= p_.rounds; ++r) {
      RoundReport report;
      report.round = r;
      const std::size_t want_pos = target_pos_ * r / p_.rounds, want_neg = target_neg_ * r / p_.rounds;
      std::vector<Sample> queried;
      SURROUND_RETURN_IF_ERROR(query_round(r, want_pos - std::min(want_pos, queried_pos_.size()),
                                           want_neg - std::min(want_neg, queried_neg_.size()), report, queried));
      if (archive_) SURROUND_RETURN_IF_ERROR(archive_->append(queried));
      if (p_.method == QueryMethod::kMisclassification && p_.surplus != SurplusRule::kFirst &&
          query_scores_.size() == queried.size()) {
        std::vector<std::size_t> order(queried.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        if (p_.surplus == SurplusRule::kRandom) {
          std::shuffle(order.begin(), order.end(), rng_);  // every reviewed sample equally likely kept
        } else {
          // Hardness: a negative's score, a positive's 1 - score; hardest first (ties: review order).
          const auto hardness = [&](std::size_t i) {
            return queried[i].label == Label::kNegative ? query_scores_[i] : 1.0 - query_scores_[i];
          };
          std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return hardness(a) > hardness(b); });
        }
        std::vector<Sample> reordered;
        reordered.reserve(queried.size());
        for (const std::size_t i : order) reordered.push_back(std::move(queried[i]));
        queried = std::move(reordered);
      }
      for (auto& s : queried) {
        auto& bucket = s.label == Label::kPositive ? queried_pos_ : queried_neg_;
        const std::size_t want = s.label == Label::kPositive ? want_pos : want_neg;
        if (bucket.size() < want) {
          (s.label == Label::kPositive ? report.positives : report.negatives)++;
          bucket.push_back(std::move(s));
        }
      }
      // Training set: the queried samples, topped up to the class sizes.
      set.assign(queried_pos_.begin(), queried_pos_.end());
      set.insert(set.end(), queried_neg_.begin(), queried_neg_.end());
      std::vector<Sample> fresh;
      SURROUND_RETURN_IF_ERROR(top_up(want_pos, queried_pos_.size(), topup_pos_, pos_pool_, Label::kPositive, set, fresh, report));
      SURROUND_RETURN_IF_ERROR(top_up(want_neg, queried_neg_.size(), topup_neg_, neg_pool_, Label::kNegative, set, fresh, report));
      result.corpus_labelling_time += double(fresh.size()) * p_.corpus_label_time;
      if (archive_) SURROUND_RETURN_IF_ERROR(archive_->append(fresh));
      result.query_labelling_time += report.labelling_time;
      std::ostringstream m;
      m << "round " << r << ": " << report.candidates << " candidates, kept " << report.positives << " positives and "
        << report.negatives << " negatives, topped up " << report.topped_up;
      if (p_.method == QueryMethod::kMisclassification) {
        m << " (TP " << report.true_positives << ", FP " << report.false_positives << ", missed " << report.missed << ")";
      }
      m << ", labelling " << report.labelling_time << " s; retraining on " << set.size();
      log(m.str());
      result.rounds.push_back(report);
      if (r < p_.rounds) {
        auto retrained = trainer_.train(set);
        if (!retrained.ok()) return retrained.status().with_context("retraining in round " + std::to_string(r) + ": ");
        detector_ = std::move(*retrained);
      }
    }
    return finish(std::move(result), std::move(set));
  }

 private:
  void log(const std::string& line) {
    if (progress_) *progress_ << "  [" << trainer_.family() << ' ' << query_method_name(p_.method) << ' ' << p_.samples
                              << "] " << line << '\n';
  }

  void shuffle(std::vector<std::size_t>& v) { std::shuffle(v.begin(), v.end(), rng_); }

  // The detect options on an independent frame: its own search region when it has one.
  detect::DetectOptions options_for(const FrameQuery& f) const {
    detect::DetectOptions o = p_.detect;
    if (f.search_region.area() > 0) o.search_region = f.search_region;
    return o;
  }

  Sample corpus_sample(std::size_t i, int round) const {
    Sample s = corpus_.labelled[i];
    s.method = QueryMethod::kPassive;
    s.decision = Decision::kCorpusLabel;
    s.annotation_time = p_.corpus_label_time;
    s.round = round;
    return s;
  }

  // The next corpus samples of each class (shuffled order).
  std::vector<Sample> take_corpus(std::size_t npos, std::size_t nneg, int round) {
    std::vector<Sample> set;
    for (std::size_t k = 0; k < npos && next_pos_ < pos_pool_.size(); ++k) set.push_back(corpus_sample(pos_pool_[next_pos_++], round));
    for (std::size_t k = 0; k < nneg && next_neg_ < neg_pool_.size(); ++k) set.push_back(corpus_sample(neg_pool_[next_neg_++], round));
    return set;
  }

  Status top_up(std::size_t want, std::size_t have, const std::vector<Sample>& initial, const std::vector<std::size_t>& pool,
                Label label, std::vector<Sample>& set, std::vector<Sample>& fresh, RoundReport& report) {
    std::size_t used_initial = 0;
    std::size_t& next = label == Label::kPositive ? next_pos_ : next_neg_;
    std::size_t& taken_so_far = label == Label::kPositive ? extra_pos_ : extra_neg_;
    std::size_t extra = 0;
    while (have < want) {
      if (used_initial < initial.size()) {
        set.push_back(initial[used_initial++]);
      } else if (extra < taken_so_far) {
        set.push_back(extra_samples_[label == Label::kPositive][extra++]);
      } else if (next < pool.size()) {
        Sample s = corpus_sample(pool[next++], report.round);
        extra_samples_[label == Label::kPositive].push_back(s);
        fresh.push_back(s);
        set.push_back(std::move(s));
        ++extra;
        ++taken_so_far;
      } else {
        break;  // the corpus has no more samples of this class: the set stays smaller
      }
      ++have;
      ++report.topped_up;
    }
    return {};
  }

  Status query_round(int round, std::size_t need_pos, std::size_t need_neg, RoundReport& report, std::vector<Sample>& out) {
    switch (p_.method) {
      case QueryMethod::kConfidenceLabelled: return query_labelled(round, need_pos, need_neg, report, out);
      case QueryMethod::kConfidenceUnlabelled: return query_unlabelled(round, need_pos, need_neg, report, out);
      case QueryMethod::kMisclassification: return query_misclassified(round, need_pos, need_neg, report, out);
      case QueryMethod::kPassive: break;
    }
    return internal_error("query_round called for passive learning");
  }

  // Eq. 4.5-4.7 on the labelled corpus; no oracle time.
  Status query_labelled(int round, std::size_t need_pos, std::size_t need_neg, RoundReport& report, std::vector<Sample>& out) {
    if (crop_windows_.empty()) {  // the same jittered windows in every round
      for (const auto& src : corpus_.labelled) crop_windows_.push_back(jittered_windows(src.crop.size(), p_.windows_per_crop, rng_));
    }
    std::vector<Candidate> candidates;
    std::vector<std::pair<std::size_t, std::size_t>> keys;  // (corpus index, window index) per candidate
    for (std::size_t i = 0; i < corpus_.labelled.size(); ++i) {
      const Sample& src = corpus_.labelled[i];
      std::vector<ScoredWindow> windows;
      std::vector<cv::Mat> crops;
      std::vector<std::size_t> window_of;
      for (std::size_t w = 0; w < crop_windows_[i].size(); ++w) {
        if (used_windows_.count({i, w})) continue;
        cv::Mat crop = cut(src.crop, crop_windows_[i][w]);
        if (crop.empty()) continue;
        auto p = window_confidence(*detector_, crop);
        if (!p.ok()) return p.status();
        windows.push_back({crop_windows_[i][w], *p});
        crops.push_back(crop);
        window_of.push_back(w);
      }
      std::vector<detect::TruthBox> annotations;
      if (src.label == Label::kPositive) annotations.push_back(whole(src.crop));
      for (const auto& lw : query_labelled_by_confidence(windows, annotations, p_.confidence)) {
        Candidate c;
        c.sample.crop = crops[lw.window];
        c.sample.label = lw.label;
        c.sample.provenance = src.provenance;
        c.sample.provenance.box = windows[lw.window].box;  // in the crop file's pixels
        c.sample.method = QueryMethod::kConfidenceLabelled;
        c.sample.decision = Decision::kCorpusLabel;
        c.sample.annotation_time = 0.0;
        c.sample.round = round;
        c.distance = std::abs(windows[lw.window].confidence - 0.5);
        candidates.push_back(std::move(c));
        keys.push_back({i, window_of[lw.window]});
      }
    }
    report.candidates = candidates.size();
    std::vector<std::size_t> order(candidates.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return candidates[a].distance < candidates[b].distance; });
    for (const std::size_t k : order) {
      auto& c = candidates[k];
      std::size_t& need = c.sample.label == Label::kPositive ? need_pos : need_neg;
      if (need == 0) continue;
      --need;
      report.effective_epsilon = std::max(report.effective_epsilon, c.distance);
      used_windows_.insert(keys[k]);
      out.push_back(std::move(c.sample));
    }
    return {};
  }

  // Eq. 4.5 on independent crops and frame windows, labelled by the oracle nearest-the-boundary first.
  Status query_unlabelled(int round, std::size_t need_pos, std::size_t need_neg, RoundReport& report, std::vector<Sample>& out) {
    if (frame_windows_.empty()) {
      for (std::size_t f = 0; f < corpus_.independent_frames.size(); ++f) {
        for (const auto& b : random_windows(corpus_.independent_frames[f].image, detector_->window_size(),
                                            options_for(corpus_.independent_frames[f]), p_.windows_per_frame, rng_)) {
          frame_windows_.push_back({f, b});
        }
      }
    }
    struct Item {
      CropQuery query;
      std::size_t key;
    };
    std::vector<Item> items;
    std::vector<double> confidences;
    const std::size_t n_crops = corpus_.independent_crops.size();
    for (std::size_t i = 0; i < n_crops + frame_windows_.size(); ++i) {
      if (used_unlabelled_.count(i)) continue;
      Item it;
      it.key = i;
      if (i < n_crops) {
        it.query = corpus_.independent_crops[i];
      } else {
        const auto& [f, box] = frame_windows_[i - n_crops];
        const FrameQuery& frame = corpus_.independent_frames[f];
        it.query.crop = cut(frame.image, box);
        it.query.provenance = {frame.file, frame.frame, box};
      }
      if (it.query.crop.empty()) continue;
      auto p = window_confidence(*detector_, it.query.crop);
      if (!p.ok()) return p.status();
      it.query.confidence = *p;
      confidences.push_back(*p);
      items.push_back(std::move(it));
    }
    const auto picked = query_by_confidence(confidences, p_.confidence.epsilon);  // Eq. 4.5
    report.candidates = picked.size();
    for (const std::size_t k : picked) {
      if (need_pos == 0 && need_neg == 0) break;
      const Item& it = items[k];
      used_unlabelled_.insert(it.key);
      auto answer = oracle_.label_crop(it.query);
      if (!answer.ok()) return answer.status();
      report.labelling_time += answer->seconds;
      if (!answer->label) continue;
      Sample s;
      s.crop = it.query.crop;
      s.label = *answer->label;
      s.provenance = it.query.provenance;
      s.method = QueryMethod::kConfidenceUnlabelled;
      s.decision = Decision::kCropLabel;
      s.annotation_time = answer->seconds;
      s.round = round;
      std::size_t& need = s.label == Label::kPositive ? need_pos : need_neg;
      if (need > 0) --need;
      report.effective_epsilon = std::max(report.effective_epsilon, std::abs(it.query.confidence - 0.5));
      out.push_back(std::move(s));
    }
    return {};
  }

  Sample reviewed(const cv::Mat& image, const std::string& file, int frame, const cv::Rect2d& box, Label label,
                  Decision decision, int round) const {
    Sample s;
    s.crop = cut(image, box);
    s.label = label;
    s.provenance = {file, frame, box};
    s.method = QueryMethod::kMisclassification;
    s.decision = decision;
    s.round = round;
    return s;
  }

  // Detector on independent frames, then pages of independent crops; the oracle marks TP / FP /
  // missed and every marked sample is kept (Section 3.4.2: true positives too).
  Status query_misclassified(int round, std::size_t need_pos, std::size_t need_neg, RoundReport& report,
                             std::vector<Sample>& out) {
    if (frame_order_.empty() && crop_order_.empty()) {
      frame_order_.resize(corpus_.independent_frames.size());
      std::iota(frame_order_.begin(), frame_order_.end(), std::size_t{0});
      shuffle(frame_order_);
      crop_order_.resize(corpus_.independent_crops.size());
      std::iota(crop_order_.begin(), crop_order_.end(), std::size_t{0});
      shuffle(crop_order_);
    }
    std::size_t got_pos = 0, got_neg = 0;
    query_scores_.clear();
    // batch_scores: the detector's p(y = 1 | x) of each sample of the batch (0 for a missed vehicle).
    auto keep = [&](std::vector<Sample> batch, const std::vector<double>& batch_scores, double seconds) {
      if (batch.empty()) return;
      const double share = seconds / double(batch.size());  // the page's time, spread over its samples
      for (std::size_t k = 0; k < batch.size(); ++k) {
        Sample& s = batch[k];
        if (s.crop.empty()) continue;
        s.annotation_time = share;
        (s.label == Label::kPositive ? got_pos : got_neg)++;
        out.push_back(std::move(s));
        query_scores_.push_back(k < batch_scores.size() ? batch_scores[k] : 0.0);
      }
    };
    while (next_frame_ < frame_order_.size() && (got_pos < need_pos || got_neg < need_neg)) {
      const FrameQuery& f = corpus_.independent_frames[frame_order_[next_frame_++]];
      FrameQuery q = f;
      detect::DetectOptions opt = options_for(f);
      opt.score_threshold = std::max(opt.score_threshold, p_.review_min_score);
      auto dets = detector_->detect(f.image, opt);
      if (!dets.ok()) return dets.status().with_context(f.file + ": ");
      q.detections = *dets;
      auto review = oracle_.review_frame(q);
      if (!review.ok()) return review.status();
      report.labelling_time += review->seconds;
      report.candidates += q.detections.size() + review->missed.size();
      std::vector<Sample> batch;
      std::vector<double> scores;
      for (std::size_t d = 0; d < q.detections.size() && d < review->verdicts.size(); ++d) {
        const auto& det = q.detections[d];
        const cv::Rect2d box(det.left_px, det.top_px, det.width_px, det.height_px);
        if (review->verdicts[d] == Verdict::kTruePositive) {
          ++report.true_positives;
          batch.push_back(reviewed(f.image, f.file, f.frame, box, Label::kPositive, Decision::kTruePositive, round));
          scores.push_back(det.score);
        } else if (review->verdicts[d] == Verdict::kFalsePositive) {
          ++report.false_positives;
          batch.push_back(reviewed(f.image, f.file, f.frame, box, Label::kNegative, Decision::kFalsePositive, round));
          scores.push_back(det.score);
        }
      }
      for (const auto& box : review->missed) {
        ++report.missed;
        batch.push_back(reviewed(f.image, f.file, f.frame, box, Label::kPositive, Decision::kMissed, round));
        scores.push_back(0.0);
      }
      keep(std::move(batch), scores, review->seconds);
    }
    while (next_crop_ < crop_order_.size() && (got_pos < need_pos || got_neg < need_neg)) {
      std::vector<CropPageItem> page;
      while (page.size() < p_.page_size && next_crop_ < crop_order_.size()) {
        CropPageItem item;
        item.query = corpus_.independent_crops[crop_order_[next_crop_++]];
        auto p = window_confidence(*detector_, item.query.crop);
        if (!p.ok()) return p.status();
        item.query.confidence = *p;
        item.detected = *p >= 0.5;
        page.push_back(std::move(item));
      }
      auto review = oracle_.review_crop_page(page);
      if (!review.ok()) return review.status();
      report.labelling_time += review->seconds;
      std::vector<Sample> batch;
      std::vector<double> scores;
      for (std::size_t k = 0; k < page.size() && k < review->verdicts.size(); ++k) {
        const CropQuery& q = page[k].query;
        const cv::Rect2d box = q.provenance.box.area() > 0 ? q.provenance.box : cv::Rect2d(0, 0, q.crop.cols, q.crop.rows);
        Sample s;
        s.crop = q.crop;
        s.provenance = q.provenance;
        s.provenance.box = box;
        s.method = QueryMethod::kMisclassification;
        s.round = round;
        const Verdict v = review->verdicts[k];
        if (v == Verdict::kIgnored) continue;
        if (page[k].detected) {
          s.label = v == Verdict::kTruePositive ? Label::kPositive : Label::kNegative;
          s.decision = v == Verdict::kTruePositive ? Decision::kTruePositive : Decision::kFalsePositive;
          ++(v == Verdict::kTruePositive ? report.true_positives : report.false_positives);
        } else {
          s.label = Label::kPositive;
          s.decision = Decision::kMissed;
          ++report.missed;
        }
        ++report.candidates;
        batch.push_back(std::move(s));
        scores.push_back(q.confidence);
      }
      keep(std::move(batch), scores, review->seconds);
    }
    return {};
  }

  Result<ActiveLearningResult> finish(ActiveLearningResult result, std::vector<Sample> set) {
    if (p_.method == QueryMethod::kPassive && archive_) SURROUND_RETURN_IF_ERROR(archive_->append(set));
    auto trained = trainer_.train(set);
    if (!trained.ok()) return trained.status().with_context("training the final detector: ");
    result.detector = std::move(*trained);
    for (const auto& s : set) (s.label == Label::kPositive ? result.positives : result.negatives)++;
    result.training_set = std::move(set);
    return result;
  }

  DetectorTrainer& trainer_;
  const Corpus& corpus_;
  Oracle& oracle_;
  const ActiveLearningParams& p_;
  SampleArchive* archive_;
  std::ostream* progress_;
  std::mt19937_64 rng_;

  std::vector<std::size_t> pos_pool_, neg_pool_;  // corpus indices per class, shuffled
  std::size_t next_pos_ = 0, next_neg_ = 0;       // next unused entry of each pool
  std::size_t target_pos_ = 0, target_neg_ = 0;
  std::unique_ptr<detect::VehicleDetector> detector_;
  std::vector<Sample> topup_pos_, topup_neg_;     // the initial set, per class
  std::vector<Sample> extra_samples_[2];          // corpus top-ups beyond the initial set, [label]
  std::size_t extra_pos_ = 0, extra_neg_ = 0;
  std::vector<Sample> queried_pos_, queried_neg_;
  // Query state across rounds, so no sample is queried twice.
  std::set<std::pair<std::size_t, std::size_t>> used_windows_;  // (corpus index, window index)
  std::vector<std::vector<cv::Rect2d>> crop_windows_;           // jittered windows per corpus crop
  std::vector<std::pair<std::size_t, cv::Rect2d>> frame_windows_;  // (frame, box) for the unlabelled query
  std::set<std::size_t> used_unlabelled_;
  std::vector<double> query_scores_;  // query by misclassification: detector score per queried sample
  std::vector<std::size_t> frame_order_, crop_order_;
  std::size_t next_frame_ = 0, next_crop_ = 0;
};

}  // namespace

Result<ActiveLearningResult> run_active_learning(DetectorTrainer& trainer, const Corpus& corpus, Oracle& oracle,
                                                 const ActiveLearningParams& params, SampleArchive* archive,
                                                 std::ostream* progress) {
  Runner runner(trainer, corpus, oracle, params, archive, progress);
  return runner.run();
}

}  // namespace surround::learn
