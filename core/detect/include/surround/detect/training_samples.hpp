// Labelled image crops for training any window classifier (the HOG-SVM trainer, the Haar-AdaBoost
// cascade trainer, active learning): image folders of pre-cut crops (vehicles-64 vehicles/ and
// non-vehicles/, uiuc-cars neg-*.pgm), a train/validation split by folder or by blocks of file
// numbers (GTI folders are consecutive frames, so a random split leaks near-duplicates), and
// hard-negative windows cut from the vehicle-free parts of frames annotated in MOTChallenge form
// (udacity-clips/gt/: gt.txt + frames.txt; don't-care boxes count as vehicles here).
//
// Positives can also be cut from frames with exact vehicle boxes (synthetic drives rendered by
// core/sim, whose ground truth gives each vehicle's image box and visible fraction): the caller
// turns the boxes into AnnotatedBox lists (must_detect = good enough to learn from) and
// positive_crops() cuts each box with the same convention as the pre-cut crops: the vehicle fills
// the window.
//
// Every crop keeps its provenance (file, frame, box), so a trainer can report where a sample came
// from and a test can prove that no window touches a labelled vehicle. Crops are returned at their
// native size; the consumer resizes to its window.
#pragma once

#include <functional>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "surround/common/status.hpp"

namespace surround::detect {

// One labelled crop and where it came from.
struct LabelledCrop {
  cv::Mat image;       // 8-bit BGR or grey crop, native size (a deep copy, not a view of a frame)
  int label = 0;       // +1 vehicle, -1 not a vehicle
  std::string file;    // the image or video it was cut from
  int frame = -1;      // 1-based video frame, -1 for a still image
  cv::Rect box_px;     // [px] the crop's rectangle in `file` (the whole image for a pre-cut crop)
  std::string group;   // split unit: the folder relative to the loaded root (e.g. "GTI_Far"), or "video:frame"
};

struct FolderOptions {
  // Only files whose name starts with this (e.g. "neg-" for uiuc-cars/TrainImages); empty = all.
  std::string name_prefix;
  // File extensions loaded (lower case, with the dot).
  std::vector<std::string> extensions = {".png", ".jpg", ".jpeg", ".pgm", ".ppm", ".bmp"};
  bool recursive = true;  // descend into subfolders (vehicles-64/vehicles/GTI_Far/...)
  bool grey = false;      // load as 8-bit grey instead of BGR
  int max_per_group = 0;  // keep at most this many files per group (first in name order); 0 = all
};

// Loads every image under `root` with `label`. group = the file's folder relative to root ("" for
// files directly in root is replaced by root's own name). Files are sorted by (group, file number,
// name), so the order is deterministic. Errors: kNotFound when root is not a folder or holds no
// image, kDataLoss for an image that cannot be decoded (named).
Result<std::vector<LabelledCrop>> load_image_folder(const std::string& root, int label,
                                                    const FolderOptions& options = {});

// The first run of digits in a file name ("image0123.png" -> 123, "neg-7.pgm" -> 7), -1 if none.
long file_number(const std::string& file_name);

struct SplitOptions {
  // Groups sent to validation by name (exact match of LabelledCrop::group). Takes precedence.
  std::vector<std::string> validation_groups;
  // When > 0, every group is cut into blocks of this many consecutive file numbers ("GTI_Far#3"),
  // and those blocks are the split units; 0 = whole groups.
  int block_size = 0;
  // Units not named in validation_groups: the unit with sorted index i goes to validation when
  // i % validation_every == validation_offset (0 = none go to validation this way).
  int validation_every = 0;
  int validation_offset = 0;
};

Status validate(const SplitOptions& options);

// The split unit of a crop under `options` (its group, or "group#block").
std::string split_unit(const LabelledCrop& crop, const SplitOptions& options);

struct Split {
  std::vector<int> train;       // indices into the input, input order
  std::vector<int> validation;  // indices into the input, input order
};

// Splits by unit: every unit lands entirely on one side. Deterministic (no randomness).
Result<Split> split_by_group(const std::vector<LabelledCrop>& crops, const SplitOptions& options);

// One annotated box of a MOTChallenge-17 ground-truth line.
struct AnnotatedBox {
  int id = -1;               // track id
  cv::Rect2d box_px;         // [px]
  bool must_detect = true;   // flag 1; false = don't care (flag 0)
};

// Ground truth by 1-based frame; frames listed in frames.txt appear even when they hold no box.
struct Annotations {
  std::map<int, std::vector<AnnotatedBox>> frames;
};

// Reads gt.txt ("frame,id,left,top,width,height,flag,class,visibility") and the annotated-frame
// list (one frame number a line; "" = the frames.txt beside gt_path if it exists, else the frames
// that have lines). Errors name the file and line.
Result<Annotations> load_mot_annotations(const std::string& gt_path, const std::string& frames_path = "");

// The boxes of frame `frame` when it is annotated; otherwise, for a frame between two annotated
// ones, every id seen in either neighbour (linear interpolation when in both, the box as is when in
// one); frames outside the annotated range get the nearest annotated frame's boxes. Use with a
// generous margin: this is an estimate.
std::vector<AnnotatedBox> boxes_at(const Annotations& annotations, int frame);

// True when `window` intersects any box (don't-care included), each box grown by margin_px on
// every side.
bool overlaps_any(const cv::Rect& window, const std::vector<AnnotatedBox>& boxes, double margin_px = 0.0);

struct NegativeWindowOptions {
  cv::Size window_px{96, 72};   // [px] base window (width, height)
  double min_scale = 1.0;       // smallest window = window_px * min_scale
  double max_scale = 4.0;       // largest window = window_px * max_scale
  double scale_step = 1.25;     // ratio between successive window sizes, > 1
  double stride_fraction = 0.5; // step between windows as a share of the window width/height, in (0, 1]
  double margin_px = 8.0;       // [px] every box is grown by this much before the overlap test
  cv::Rect region_px;           // [px] only windows inside this region; empty = whole image
};

Status validate(const NegativeWindowOptions& options);

// Every window of the grid of `options` inside the image (and region) that overlaps no box.
std::vector<cv::Rect> vehicle_free_windows(cv::Size image_size, const std::vector<AnnotatedBox>& boxes,
                                           const NegativeWindowOptions& options);

struct HardNegativeOptions {
  NegativeWindowOptions windows;
  int max_per_frame = 50;   // windows kept per frame (a seeded random subset); 0 = all
  unsigned seed = 1;        // seed of that subset
  std::vector<int> frames;  // 1-based frames to cut from; empty = the annotated frames
};

Status validate(const HardNegativeOptions& options);

// Negative crops (label -1, group "video:frame") from the vehicle-free windows of the frames of a
// video, boxes from boxes_at(annotations, frame). Errors: kNotFound (video), kDataLoss (decode).
Result<std::vector<LabelledCrop>> hard_negative_crops(const std::string& video_path, const Annotations& annotations,
                                                      const HardNegativeOptions& options);

struct PositiveCropOptions {
  cv::Size window_px{96, 72};  // [px] the classifier's window; only its aspect ratio is used here
  double context = 0.0;        // [-] share of the window's size added on every side, in [0, 1)
  double min_height_px = 24.0; // [px] boxes less tall are left out
  double edge_margin_px = 1.0; // [px] boxes closer than this to an image edge (cut by it) are left out
};

Status validate(const PositiveCropOptions& options);

// The window a positive is cut with for a vehicle box: centred on the box, the smallest rectangle
// of window_px's aspect ratio that holds the box, then grown by `context` of its size on every side.
// The real crops (vehicles-64) show the vehicle filling the crop, so a model trained on either has a
// box calibration near the identity.
cv::Rect2d positive_window(const cv::Rect2d& box_px, cv::Size window_px, double context = 0.0);

// The window of window_px's aspect ratio that holds `box_px` the way a box calibration places a
// box in its window: box left = window left + left * window width, box top = window top + top *
// window height, box width = width * window width (the window's height follows from its aspect
// ratio, so only the box's left, top and width are matched). `width` must be > 0.
cv::Rect2d window_holding_box(const cv::Rect2d& box_px, cv::Size window_px, double left, double top, double width);

// Whether a box is cut by the left or right image edge (within margin_px of it) while its rows lie
// inside the image: the boxes `surround-train-hog --extra-edge-cut` keeps as positives although
// positive_crops() leaves them out (their window is filled past the edge with the edge pixels).
bool cut_by_side_edge(const cv::Rect2d& box_px, cv::Size image_size, double margin_px = 1.0);

// A near vehicle seen from the side and cut by the image edge, as a window at its scale sees it,
// made from a side-view image the vehicle fills (e.g. uiuc-cars pos-*.pgm, 100x40): the window of
// the image's full height and window_px's aspect ratio at the image's left end (right_end = false),
// or at its right end mirrored, so the vehicle always continues past the window's right side; then
// the columns from cut_share of the crop's width on are replaced by the column there, as the scan
// repeats the edge pixels of a window reaching past the image edge (cut_share 1 = no column
// replaced: the window ends at the edge). cut_share in (0, 1]; empty when the image is narrower than
// that window.
cv::Mat side_part_crop(const cv::Mat& image, cv::Size window_px, bool right_end, double cut_share);

// The annotations plus every frame strictly between two consecutive annotated frames that has an
// id with a must-detect box in both: those boxes, interpolated linearly (ids in one frame only, or
// don't care in either, are left out there). Annotated frames are returned unchanged.
Annotations with_interpolated_frames(const Annotations& annotations);

// Positive crops (label +1, group `group`) of the must_detect boxes of one frame that are at least
// min_height_px tall, away from the image edges, and whose window lies inside the image. box_px of
// each crop is its window (rounded to pixels).
std::vector<LabelledCrop> positive_crops(const cv::Mat& image, const std::vector<AnnotatedBox>& boxes,
                                         const PositiveCropOptions& options, const std::string& file, int frame,
                                         const std::string& group);

// Calls visit(frame, image) for the listed 1-based frames of a video in ascending order (all frames
// when `frames` is empty), decoding only those. A listed frame beyond the end is kOutOfRange; an
// error returned by visit stops the walk and is returned.
Status for_each_video_frame(const std::string& video_path, const std::vector<int>& frames,
                            const std::function<Status(int frame, const cv::Mat& image)>& visit);

}  // namespace surround::detect
