// The oracle that labels queried samples: one interface, answered from ground truth (for the
// experiments) or by a person (command line now; a web labelling page later implements the same
// three calls).
#pragma once

#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "surround/common/status.hpp"
#include "surround/detect/training_samples.hpp"
#include "surround/learn/interpolated_truth.hpp"
#include "surround/learn/query.hpp"
#include "surround/learn/sample_archive.hpp"

namespace surround::learn {

// Seconds a person spends per decision. The seed gives totals only (Tables 4.2, 4.5-4.7); the
// defaults below are ours, chosen so that the seed's per-sample averages come out:
//   initial corpus: 27.8 h for 10000 hand-labelled samples = 10.0 s a sample (Table 4.7);
//   query by misclassification: 7.0 h / 10000 = 2.5 s, 2.5 h / 2500 = 3.6 s a sample (Tables 4.7, 4.5):
//     mostly confirm/reject clicks (2 s) with some drawn boxes (7 s) and one look per frame (1 s);
//   query by confidence on unlabelled samples: 7.6 h / 10000 = 2.7 s, 2.8 h / 2500 = 4.0 s a sample:
//     ambiguous crops take longer to decide than a shown detection (Section 4.4.4, [227]).
struct AnnotationTimeModel {
  double corpus_label = 10.0;   // [s] one sample of the hand-labelled corpus (projected cost)
  double click = 2.0;           // [s] confirm or reject one detection shown on a frame or crop
  double draw_box = 7.0;        // [s] draw a box around a vehicle the detector missed
  double frame_look = 1.0;      // [s] look over one frame (or one page of crops) for missed vehicles
  double crop_decision = 3.0;   // [s] decide vehicle / non-vehicle on one queried (ambiguous) crop
  double mark_crop = 1.0;       // [s] tick an undetected crop on a page as a vehicle
  Status validate() const;      // every field finite and >= 0; the message names the field
};

// Query by confidence on unlabelled data: one crop to label.
struct CropQuery {
  cv::Mat crop;             // what the person sees
  Provenance provenance;    // where it was cut from (the ground-truth oracle looks its label up here)
  double confidence = 0.0;  // the model's p(y = 1 | x)
};

struct CropAnswer {
  std::optional<Label> label;  // empty: the oracle skipped the crop (cannot tell)
  double seconds = 0.0;        // [s] annotation time charged
};

// Query by misclassification on a frame: the detector's output, to be confirmed, rejected, and
// completed with the missed vehicles.
struct FrameQuery {
  cv::Mat image;                            // the frame (BGR)
  std::string file;                         // video or image file
  int frame = -1;                           // 1-based video frame, -1 for a still image
  std::vector<ImageDetection> detections;   // what the detector found
  cv::Rect search_region;                   // [px] where the detector looks (and a missed box must lie); empty = whole frame
};

struct FrameReview {
  std::vector<Verdict> verdicts;   // one per detection
  std::vector<cv::Rect2d> missed;  // [px] boxes of vehicles the detector missed
  double seconds = 0.0;            // [s] annotation time charged
};

// Query by misclassification on a page of independent crops (each crop shown with the detector's
// decision, as QUAIL shows detections): the person confirms or rejects each detected crop and
// ticks the vehicles among the undetected ones.
struct CropPageItem {
  CropQuery query;
  bool detected = false;  // the detector called it a vehicle (p >= 0.5)
};

struct CropPageReview {
  // Per item: kTruePositive / kFalsePositive for detected crops; for undetected crops
  // kTruePositive means "a missed vehicle" and kIgnored "rightly not detected" (not archived).
  std::vector<Verdict> verdicts;
  double seconds = 0.0;  // [s]
};

class Oracle {
 public:
  virtual ~Oracle() = default;
  virtual Result<CropAnswer> label_crop(const CropQuery& query) = 0;
  virtual Result<FrameReview> review_frame(const FrameQuery& query) = 0;
  virtual Result<CropPageReview> review_crop_page(const std::vector<CropPageItem>& page) = 0;
  virtual std::string name() const = 0;
};

// Answers from annotations: MOTChallenge ground truth of whole frames and labelled crop files. Time
// is charged from the model, per decision:
//   label_crop:       crop_decision;
//   review_frame:     frame_look + click per detection + draw_box per missed vehicle;
//   review_crop_page: frame_look + click per detected crop + mark_crop per missed vehicle.
// A query on a frame or crop it has no annotation for fails with kNotFound (it is unlabelled: ask a
// person).
//
// Unannotated frames of an annotated clip (add_interpolated_clip): answered by the conservative
// rules of interpolated_truth.hpp (only frames >= min_gap_frames from every annotated frame; FP far
// from every grown interpolated box, TP on a box must-detect in both neighbours, everything else
// uncertain = kIgnored / no label, not archived; defensible missed boxes only). The clip's annotated
// frames and their neighbours are refused with kFailedPrecondition. Time is charged from the same
// model: an uncertain detection costs a click like any other (the person looks at it), and every
// unmatched firm box costs draw_box, the skipped (not defensible) ones too (a person would draw them).
class GroundTruthOracle : public Oracle {
 public:
  explicit GroundTruthOracle(AnnotationTimeModel model = {}, double iou_threshold = 0.5);

  // Every box of one annotated frame (an empty list is a frame without vehicles).
  void add_frame_truth(const std::string& file, int frame, std::vector<detect::TruthBox> truth);
  // A labelled crop file: a positive crop is a vehicle filling the crop (one must-detect box of
  // its size), a negative one has no vehicle.
  void add_crop(const std::string& file, Label label, cv::Size size);
  // The frames listed in `frames` of a MOTChallenge-17 ground-truth file for `file` (flag 0 =
  // don't care); frames without lines are annotated as empty.
  Status add_motchallenge(const std::string& file, const std::string& gt_path, const std::vector<int>& frames);

  // The unannotated frames of the clip `file` (video path as in FrameQuery::file / Provenance::file),
  // from its MOTChallenge annotations (load_mot_annotations). Bad rules: kInvalidArgument.
  Status add_interpolated_clip(const std::string& file, detect::Annotations annotations, InterpolationRules rules = {});

  bool has_truth(const std::string& file, int frame) const;

  Result<CropAnswer> label_crop(const CropQuery& query) override;
  Result<FrameReview> review_frame(const FrameQuery& query) override;
  Result<CropPageReview> review_crop_page(const std::vector<CropPageItem>& page) override;
  std::string name() const override { return "ground-truth"; }

  const AnnotationTimeModel& time_model() const { return model_; }
  double charged_seconds() const { return charged_; }  // [s] total so far

 private:
  Result<const std::vector<detect::TruthBox>*> truth_for(const std::string& file, int frame) const;
  // The label of a box by the Eq. 2.2 rule; empty when it lies on a don't-care box.
  std::optional<Label> label_box(const std::vector<detect::TruthBox>& truth, const cv::Rect2d& box) const;

  AnnotationTimeModel model_;
  double iou_threshold_;
  std::map<std::pair<std::string, int>, std::vector<detect::TruthBox>> truth_;
  struct Clip {
    detect::Annotations annotations;
    InterpolationRules rules;
  };
  std::map<std::string, Clip> clips_;  // by file
  // The interpolated truth of a clip frame; nullopt when `file` is no interpolated clip.
  std::optional<Result<InterpolatedFrame>> clip_truth(const std::string& file, int frame) const;
  // The label of a window of a clip frame by the interpolation rules; empty = uncertain.
  std::optional<Label> label_clip_window(const InterpolatedFrame& truth, const InterpolationRules& rules,
                                         const cv::Rect2d& box) const;
  double charged_ = 0.0;  // [s]
};

// A person answering on a terminal (or any pair of streams: the tests script it). Every question is
// one prompt line; a bad answer prints why and asks again; the end of the input is kUnavailable.
// The time charged is the time the answer took, by `clock` ([s], monotonic).
//   label_crop:       "y" vehicle, "n" not a vehicle, "s" skip;
//   review_frame:     per detection "t" true / "f" false / "s" skip, then missed boxes as
//                     "left top width height" [px] one a line, an empty line to finish;
//   review_crop_page: per crop, as label_crop for undetected crops and t/f/s for detected ones.
class CommandLineOracle : public Oracle {
 public:
  CommandLineOracle(std::istream& in, std::ostream& out, std::function<double()> clock = {});

  Result<CropAnswer> label_crop(const CropQuery& query) override;
  Result<FrameReview> review_frame(const FrameQuery& query) override;
  Result<CropPageReview> review_crop_page(const std::vector<CropPageItem>& page) override;
  std::string name() const override { return "command-line"; }

 private:
  // Prompts until `parse` accepts a line; kUnavailable at the end of the input.
  Result<std::string> ask(const std::string& prompt, const std::function<std::string(const std::string&)>& check);

  std::istream& in_;
  std::ostream& out_;
  std::function<double()> clock_;
};

}  // namespace surround::learn
