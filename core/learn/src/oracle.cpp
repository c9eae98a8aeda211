#include "surround/learn/oracle.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <ostream>
#include <sstream>

#include "surround/eval/motchallenge.hpp"

namespace surround::learn {

Status AnnotationTimeModel::validate() const {
  const std::pair<const char*, double> fields[] = {
      {"corpus_label", corpus_label}, {"click", click},           {"draw_box", draw_box},
      {"frame_look", frame_look},     {"crop_decision", crop_decision}, {"mark_crop", mark_crop},
  };
  for (const auto& [key, v] : fields) {
    if (!(std::isfinite(v) && v >= 0.0)) {
      std::ostringstream m;
      m << "time_model." << key << " = " << v << " is out of range; it must be a finite number of seconds >= 0";
      return invalid_argument(m.str());
    }
  }
  return {};
}

// ---------------------------------------------------------------- ground truth

GroundTruthOracle::GroundTruthOracle(AnnotationTimeModel model, double iou_threshold)
    : model_(model), iou_threshold_(iou_threshold) {}

void GroundTruthOracle::add_frame_truth(const std::string& file, int frame, std::vector<detect::TruthBox> truth) {
  truth_[{file, frame}] = std::move(truth);
}

void GroundTruthOracle::add_crop(const std::string& file, Label label, cv::Size size) {
  std::vector<detect::TruthBox> truth;
  if (label == Label::kPositive) truth.push_back({0, 0, double(size.width), double(size.height), true});
  truth_[{file, -1}] = std::move(truth);
}

Status GroundTruthOracle::add_motchallenge(const std::string& file, const std::string& gt_path,
                                           const std::vector<int>& frames) {
  auto records = eval::read_motchallenge_file(gt_path);
  if (!records.ok()) return records.status();
  for (const int f : frames) truth_[{file, f}];
  for (const auto& r : *records) {
    const auto it = truth_.find({file, r.frame});
    if (it == truth_.end()) continue;  // a line of a frame not listed as annotated
    it->second.push_back({r.bb_left, r.bb_top, r.bb_width, r.bb_height, r.confidence != 0});
  }
  return {};
}

Status GroundTruthOracle::add_interpolated_clip(const std::string& file, detect::Annotations annotations,
                                                InterpolationRules rules) {
  SURROUND_RETURN_IF_ERROR(rules.validate());
  if (annotations.frames.empty()) return invalid_argument("add_interpolated_clip: '" + file + "' has no annotated frame");
  clips_[file] = Clip{std::move(annotations), rules};
  return {};
}

bool GroundTruthOracle::has_truth(const std::string& file, int frame) const {
  if (const auto clip = clip_truth(file, frame)) return clip->ok();
  return truth_.count({file, frame}) > 0;
}

std::optional<Result<InterpolatedFrame>> GroundTruthOracle::clip_truth(const std::string& file, int frame) const {
  const auto it = clips_.find(file);
  if (it == clips_.end()) return std::nullopt;
  auto truth = interpolate_frame(it->second.annotations, frame, it->second.rules);
  if (!truth.ok()) return Result<InterpolatedFrame>(truth.status().with_context("'" + file + "'"));
  return truth;
}

std::optional<Label> GroundTruthOracle::label_clip_window(const InterpolatedFrame& truth, const InterpolationRules& rules,
                                                          const cv::Rect2d& box) const {
  switch (label_interpolated_window(box, truth, rules)) {
    case Verdict::kTruePositive: return Label::kPositive;
    case Verdict::kFalsePositive: return Label::kNegative;
    case Verdict::kIgnored: return std::nullopt;
  }
  return std::nullopt;
}

Result<const std::vector<detect::TruthBox>*> GroundTruthOracle::truth_for(const std::string& file, int frame) const {
  const auto it = truth_.find({file, frame});
  if (it == truth_.end()) {
    return not_found("no annotation for '" + file + "'" + (frame >= 0 ? " frame " + std::to_string(frame) : "") +
                     ": it is unlabelled, so only a person can answer (use the command-line oracle)");
  }
  return &it->second;
}

std::optional<Label> GroundTruthOracle::label_box(const std::vector<detect::TruthBox>& truth,
                                                  const cv::Rect2d& box) const {
  ImageDetection d;
  d.left_px = box.x;
  d.top_px = box.y;
  d.width_px = box.width;
  d.height_px = box.height;
  d.score = 1.0;
  const auto review = review_detections({d}, truth, iou_threshold_);
  switch (review.verdicts[0]) {
    case Verdict::kTruePositive: return Label::kPositive;
    case Verdict::kFalsePositive: return Label::kNegative;
    case Verdict::kIgnored: return std::nullopt;
  }
  return std::nullopt;
}

Result<CropAnswer> GroundTruthOracle::label_crop(const CropQuery& query) {
  if (auto clip = clip_truth(query.provenance.file, query.provenance.frame)) {
    if (!clip->ok()) return clip->status();
    CropAnswer a;
    a.label = label_clip_window(**clip, clips_.at(query.provenance.file).rules, query.provenance.box);
    a.seconds = model_.crop_decision;
    charged_ += a.seconds;
    return a;
  }
  auto truth = truth_for(query.provenance.file, query.provenance.frame);
  if (!truth.ok()) return truth.status();
  CropAnswer a;
  a.label = label_box(**truth, query.provenance.box);
  a.seconds = model_.crop_decision;
  charged_ += a.seconds;
  return a;
}

Result<FrameReview> GroundTruthOracle::review_frame(const FrameQuery& query) {
  if (auto clip = clip_truth(query.file, query.frame)) {
    if (!clip->ok()) return clip->status();
    const auto review = review_interpolated(query.detections, **clip, clips_.at(query.file).rules, query.image.size(),
                                            query.search_region);
    FrameReview r;
    r.verdicts = review.verdicts;
    r.missed = review.missed;
    r.seconds = model_.frame_look + model_.click * double(query.detections.size()) +
                model_.draw_box * double(review.missed.size() + review.skipped_missed);
    charged_ += r.seconds;
    return r;
  }
  auto truth = truth_for(query.file, query.frame);
  if (!truth.ok()) return truth.status();
  const auto review = review_detections(query.detections, **truth, iou_threshold_);
  FrameReview r;
  r.verdicts = review.verdicts;
  for (const std::size_t t : review.missed) {
    const auto& b = (**truth)[t];
    r.missed.emplace_back(b.left_px, b.top_px, b.width_px, b.height_px);
  }
  r.seconds = model_.frame_look + model_.click * double(query.detections.size()) +
              model_.draw_box * double(r.missed.size());
  charged_ += r.seconds;
  return r;
}

Result<CropPageReview> GroundTruthOracle::review_crop_page(const std::vector<CropPageItem>& page) {
  CropPageReview r;
  r.seconds = page.empty() ? 0.0 : model_.frame_look;
  for (const auto& item : page) {
    std::optional<Label> label;
    const Provenance& p = item.query.provenance;
    if (auto clip = clip_truth(p.file, p.frame)) {
      if (!clip->ok()) return clip->status();
      label = label_clip_window(**clip, clips_.at(p.file).rules, p.box);
    } else {
      auto truth = truth_for(p.file, p.frame);
      if (!truth.ok()) return truth.status();
      label = label_box(**truth, p.box);
    }
    if (item.detected) {
      r.seconds += model_.click;
      r.verdicts.push_back(!label ? Verdict::kIgnored
                                  : (*label == Label::kPositive ? Verdict::kTruePositive : Verdict::kFalsePositive));
    } else if (label && *label == Label::kPositive) {
      r.seconds += model_.mark_crop;
      r.verdicts.push_back(Verdict::kTruePositive);
    } else {
      r.verdicts.push_back(Verdict::kIgnored);
    }
  }
  charged_ += r.seconds;
  return r;
}

// ---------------------------------------------------------------- command line

namespace {

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t\r"));
  s.erase(s.find_last_not_of(" \t\r") + 1);
  return s;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::string describe(const Provenance& p) {
  std::ostringstream m;
  m << p.file;
  if (p.frame >= 0) m << " frame " << p.frame;
  m << " box " << p.box.x << ',' << p.box.y << ' ' << p.box.width << 'x' << p.box.height;
  return m.str();
}

// "" when ok, else why not.
std::string check_choice(const std::string& line, const std::string& allowed) {
  const std::string a = lower(trim(line));
  if (a.size() == 1 && allowed.find(a[0]) != std::string::npos) return "";
  std::string list;
  for (const char c : allowed) list += std::string(list.empty() ? "" : ", ") + c;
  return "please answer one of " + list;
}

// Parses "left top width height" with width, height > 0.
std::optional<cv::Rect2d> parse_box(const std::string& line) {
  std::istringstream in(line);
  double v[4];
  for (double& x : v) {
    if (!(in >> x) || !std::isfinite(x)) return std::nullopt;
  }
  std::string rest;
  if (in >> rest) return std::nullopt;
  if (v[2] <= 0 || v[3] <= 0) return std::nullopt;
  return cv::Rect2d(v[0], v[1], v[2], v[3]);
}

}  // namespace

CommandLineOracle::CommandLineOracle(std::istream& in, std::ostream& out, std::function<double()> clock)
    : in_(in), out_(out), clock_(std::move(clock)) {
  if (!clock_) {
    clock_ = [] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    };
  }
}

Result<std::string> CommandLineOracle::ask(const std::string& prompt,
                                           const std::function<std::string(const std::string&)>& check) {
  while (true) {
    out_ << prompt << std::flush;
    std::string line;
    if (!std::getline(in_, line)) return Status(StatusCode::kUnavailable, "the oracle's input ended before an answer to: " + prompt);
    const std::string why = check(line);
    if (why.empty()) return trim(line);
    out_ << why << '\n';
  }
}

Result<CropAnswer> CommandLineOracle::label_crop(const CropQuery& q) {
  const double t0 = clock_();
  std::ostringstream prompt;
  prompt << "crop " << describe(q.provenance) << " (confidence " << q.confidence << "): vehicle? [y]es / [n]o / [s]kip: ";
  auto answer = ask(prompt.str(), [](const std::string& l) { return check_choice(l, "yns"); });
  if (!answer.ok()) return answer.status();
  CropAnswer a;
  const char c = lower(*answer)[0];
  if (c == 'y') a.label = Label::kPositive;
  if (c == 'n') a.label = Label::kNegative;
  a.seconds = std::max(0.0, clock_() - t0);
  return a;
}

Result<FrameReview> CommandLineOracle::review_frame(const FrameQuery& q) {
  const double t0 = clock_();
  FrameReview r;
  out_ << "frame " << q.file << (q.frame >= 0 ? " #" + std::to_string(q.frame) : "") << ": " << q.detections.size()
       << " detection(s)\n";
  for (std::size_t i = 0; i < q.detections.size(); ++i) {
    const auto& d = q.detections[i];
    std::ostringstream prompt;
    prompt << "  detection " << i + 1 << " box " << d.left_px << ',' << d.top_px << ' ' << d.width_px << 'x'
           << d.height_px << " score " << d.score << ": [t]rue vehicle / [f]alse positive / [s]kip: ";
    auto answer = ask(prompt.str(), [](const std::string& l) { return check_choice(l, "tfs"); });
    if (!answer.ok()) return answer.status();
    const char c = lower(*answer)[0];
    r.verdicts.push_back(c == 't' ? Verdict::kTruePositive : c == 'f' ? Verdict::kFalsePositive : Verdict::kIgnored);
  }
  while (true) {
    auto answer = ask("  missed vehicle as 'left top width height' [px], empty line when done: ",
                      [](const std::string& l) -> std::string {
                        if (trim(l).empty() || parse_box(l)) return "";
                        return "please give four numbers 'left top width height' (width, height > 0) or an empty line";
                      });
    if (!answer.ok()) return answer.status();
    if (answer->empty()) break;
    r.missed.push_back(*parse_box(*answer));
  }
  r.seconds = std::max(0.0, clock_() - t0);
  return r;
}

Result<CropPageReview> CommandLineOracle::review_crop_page(const std::vector<CropPageItem>& page) {
  const double t0 = clock_();
  CropPageReview r;
  for (const auto& item : page) {
    std::ostringstream prompt;
    prompt << "crop " << describe(item.query.provenance) << " (confidence " << item.query.confidence << ") ";
    if (item.detected) {
      prompt << "detected: [t]rue vehicle / [f]alse positive / [s]kip: ";
      auto answer = ask(prompt.str(), [](const std::string& l) { return check_choice(l, "tfs"); });
      if (!answer.ok()) return answer.status();
      const char c = lower(*answer)[0];
      r.verdicts.push_back(c == 't' ? Verdict::kTruePositive : c == 'f' ? Verdict::kFalsePositive : Verdict::kIgnored);
    } else {
      prompt << "not detected: missed vehicle? [y]es / [n]o: ";
      auto answer = ask(prompt.str(), [](const std::string& l) { return check_choice(l, "yn"); });
      if (!answer.ok()) return answer.status();
      r.verdicts.push_back(lower(*answer)[0] == 'y' ? Verdict::kTruePositive : Verdict::kIgnored);
    }
  }
  r.seconds = std::max(0.0, clock_() - t0);
  return r;
}

}  // namespace surround::learn
