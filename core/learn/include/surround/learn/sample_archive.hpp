// The sample archive: every labelled crop the learner trains on, with where it came from, how it was
// queried and what its label cost (the QUAIL archive of Section 3.4.2). On disk: a directory with
// crops/NNNNNNNN.png and index.jsonl, one JSON object a line, append-only.
#pragma once

#include <cstddef>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "surround/common/status.hpp"

namespace surround::learn {

enum class Label { kNegative = 0, kPositive = 1 };

// How a sample entered the training data (Table 4.1 of the seed, plus passive sampling).
enum class QueryMethod {
  kPassive,               // random labelled samples (Section 3.3.1)
  kConfidenceLabelled,    // Eq. 4.5 with the overlap rule Eq. 4.6-4.7 on the labelled corpus
  kConfidenceUnlabelled,  // Eq. 4.5 on independent samples, labelled by an oracle
  kMisclassification,     // detector run on independent data, oracle marks TP / FP / missed (Section 3.4.2)
};

// "passive", "confidence-labelled", "confidence-unlabelled", "misclassification".
const char* query_method_name(QueryMethod method);
Result<QueryMethod> parse_query_method(const std::string& name);

// What the oracle did to produce the label.
enum class Decision {
  kCorpusLabel,    // the label came with the labelled corpus
  kCropLabel,      // the oracle labelled a queried crop
  kTruePositive,   // the oracle confirmed a detection
  kFalsePositive,  // the oracle rejected a detection
  kMissed,         // the oracle marked a vehicle the detector missed
};
const char* decision_name(Decision decision);  // "corpus", "crop", "tp", "fp", "missed"

// Where a crop was cut from.
struct Provenance {
  std::string file;  // image, video or crop file
  int frame = -1;    // 1-based video frame; -1 for a still image or a crop file
  cv::Rect2d box;    // [px] the crop's box in that image or frame
};

struct Sample {
  cv::Mat crop;  // 8-bit BGR or grey
  Label label = Label::kNegative;
  Provenance provenance;
  QueryMethod method = QueryMethod::kPassive;
  Decision decision = Decision::kCorpusLabel;
  double annotation_time = 0.0;  // [s] oracle time charged for this sample (projected for corpus labels)
  int round = 0;                 // retraining round that queried it; 0 = initial / passive set
};

// One archived sample: its metadata (crop left empty) and the crop's file.
struct ArchiveEntry {
  Sample sample;          // crop is empty; load() reads it
  std::string crop_file;  // path relative to the archive directory
};

class SampleArchive {
 public:
  // Opens the archive in `dir`, creating the directory and an empty index when missing, and reads
  // the index. A line that is not a valid record fails with kDataLoss naming the file and line.
  static Result<SampleArchive> open(const std::string& dir);

  // Writes the crop as PNG, then appends one index line (flushed). A sample without a crop is an
  // invalid argument.
  Status append(const Sample& sample);
  Status append(const std::vector<Sample>& samples);

  const std::vector<ArchiveEntry>& entries() const { return entries_; }
  std::size_t size() const { return entries_.size(); }
  const std::string& directory() const { return dir_; }

  // The i-th sample with its crop read back (kDataLoss if the PNG is missing or unreadable).
  Result<Sample> load(std::size_t i) const;
  Result<std::vector<Sample>> load_all() const;

 private:
  std::string dir_;
  std::vector<ArchiveEntry> entries_;
};

// One index line (no trailing newline) and its inverse; exposed for the tests and tools.
std::string archive_index_line(const ArchiveEntry& entry);
Result<ArchiveEntry> parse_archive_index_line(const std::string& line);

}  // namespace surround::learn
