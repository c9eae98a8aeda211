#include "surround/learn/sample_archive.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

namespace surround::learn {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kIndexFile = "index.jsonl";

struct MethodName {
  QueryMethod method;
  const char* name;
};
constexpr MethodName kMethods[] = {
    {QueryMethod::kPassive, "passive"},
    {QueryMethod::kConfidenceLabelled, "confidence-labelled"},
    {QueryMethod::kConfidenceUnlabelled, "confidence-unlabelled"},
    {QueryMethod::kMisclassification, "misclassification"},
};

struct DecisionName {
  Decision decision;
  const char* name;
};
constexpr DecisionName kDecisions[] = {
    {Decision::kCorpusLabel, "corpus"}, {Decision::kCropLabel, "crop"},       {Decision::kTruePositive, "tp"},
    {Decision::kFalsePositive, "fp"},   {Decision::kMissed, "missed"},
};

}  // namespace

const char* query_method_name(QueryMethod method) {
  for (const auto& m : kMethods) {
    if (m.method == method) return m.name;
  }
  return "?";
}

Result<QueryMethod> parse_query_method(const std::string& name) {
  for (const auto& m : kMethods) {
    if (name == m.name) return m.method;
  }
  return invalid_argument("unknown query method '" + name +
                          "' (passive, confidence-labelled, confidence-unlabelled, misclassification)");
}

const char* decision_name(Decision decision) {
  for (const auto& d : kDecisions) {
    if (d.decision == decision) return d.name;
  }
  return "?";
}

std::string archive_index_line(const ArchiveEntry& e) {
  const Sample& s = e.sample;
  json j;
  j["crop"] = e.crop_file;
  j["label"] = s.label == Label::kPositive ? 1 : 0;
  j["file"] = s.provenance.file;
  j["frame"] = s.provenance.frame;
  j["box"] = {s.provenance.box.x, s.provenance.box.y, s.provenance.box.width, s.provenance.box.height};
  j["method"] = query_method_name(s.method);
  j["decision"] = decision_name(s.decision);
  j["annotation_time_s"] = s.annotation_time;
  j["round"] = s.round;
  return j.dump();
}

Result<ArchiveEntry> parse_archive_index_line(const std::string& line) {
  json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return data_loss("not valid JSON");
  if (!j.is_object()) return data_loss("not a JSON object");
  auto field = [&](const char* key) -> const json* {
    const auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  };
  ArchiveEntry e;
  const json* crop = field("crop");
  if (!crop || !crop->is_string() || crop->get<std::string>().empty()) return data_loss("'crop' must be a file name");
  e.crop_file = crop->get<std::string>();
  const json* label = field("label");
  if (!label || !label->is_number_integer() || (label->get<int>() != 0 && label->get<int>() != 1)) {
    return data_loss("'label' must be 0 or 1");
  }
  e.sample.label = label->get<int>() == 1 ? Label::kPositive : Label::kNegative;
  const json* file = field("file");
  if (!file || !file->is_string()) return data_loss("'file' must be a string");
  e.sample.provenance.file = file->get<std::string>();
  const json* frame = field("frame");
  if (!frame || !frame->is_number_integer() || frame->get<long>() < -1) return data_loss("'frame' must be an integer >= -1");
  e.sample.provenance.frame = frame->get<int>();
  const json* box = field("box");
  if (!box || !box->is_array() || box->size() != 4) return data_loss("'box' must be [left, top, width, height]");
  double b[4];
  for (int i = 0; i < 4; ++i) {
    if (!(*box)[i].is_number() || !std::isfinite((*box)[i].get<double>())) return data_loss("'box' must hold 4 numbers");
    b[i] = (*box)[i].get<double>();
  }
  if (b[2] < 0 || b[3] < 0) return data_loss("'box' width and height must be >= 0");
  e.sample.provenance.box = cv::Rect2d(b[0], b[1], b[2], b[3]);
  const json* method = field("method");
  if (!method || !method->is_string()) return data_loss("'method' must be a string");
  auto m = parse_query_method(method->get<std::string>());
  if (!m.ok()) return data_loss("'method': " + m.status().message());
  e.sample.method = *m;
  const json* decision = field("decision");
  if (!decision || !decision->is_string()) return data_loss("'decision' must be a string");
  bool known = false;
  for (const auto& d : kDecisions) {
    if (decision->get<std::string>() == d.name) {
      e.sample.decision = d.decision;
      known = true;
    }
  }
  if (!known) return data_loss("'decision' must be one of corpus, crop, tp, fp, missed");
  const json* t = field("annotation_time_s");
  if (!t || !t->is_number() || !(t->get<double>() >= 0) || !std::isfinite(t->get<double>())) {
    return data_loss("'annotation_time_s' must be a number >= 0");
  }
  e.sample.annotation_time = t->get<double>();
  const json* round = field("round");
  if (!round || !round->is_number_integer() || round->get<long>() < 0) return data_loss("'round' must be an integer >= 0");
  e.sample.round = round->get<int>();
  return e;
}

Result<SampleArchive> SampleArchive::open(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "crops", ec);
  if (ec) return failed_precondition("cannot create archive directory '" + dir + "': " + ec.message());
  SampleArchive a;
  a.dir_ = dir;
  const fs::path index = fs::path(dir) / kIndexFile;
  if (!fs::exists(index)) {
    std::ofstream create(index);
    if (!create) return failed_precondition("cannot create '" + index.string() + "'");
    return a;
  }
  std::ifstream in(index);
  if (!in) return not_found("cannot read '" + index.string() + "'");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto e = parse_archive_index_line(line);
    if (!e.ok()) {
      return data_loss(index.string() + " line " + std::to_string(n) + ": " + e.status().message());
    }
    a.entries_.push_back(std::move(*e));
  }
  return a;
}

Status SampleArchive::append(const Sample& sample) {
  if (sample.crop.empty()) return invalid_argument("sample to archive has no crop");
  if (sample.crop.depth() != CV_8U) return invalid_argument("sample crop must be 8-bit");
  char name[32];
  std::snprintf(name, sizeof name, "crops/%08zu.png", entries_.size());
  const fs::path png = fs::path(dir_) / name;
  if (!cv::imwrite(png.string(), sample.crop)) return failed_precondition("cannot write '" + png.string() + "'");
  ArchiveEntry e;
  e.sample = sample;
  e.sample.crop = cv::Mat();
  e.crop_file = name;
  std::ofstream out(fs::path(dir_) / kIndexFile, std::ios::app);
  out << archive_index_line(e) << '\n';
  out.flush();
  if (!out) return failed_precondition("cannot append to '" + (fs::path(dir_) / kIndexFile).string() + "'");
  entries_.push_back(std::move(e));
  return {};
}

Status SampleArchive::append(const std::vector<Sample>& samples) {
  for (const auto& s : samples) SURROUND_RETURN_IF_ERROR(append(s));
  return {};
}

Result<Sample> SampleArchive::load(std::size_t i) const {
  if (i >= entries_.size()) return out_of_range("archive has " + std::to_string(entries_.size()) + " samples, no " + std::to_string(i));
  Sample s = entries_[i].sample;
  const fs::path png = fs::path(dir_) / entries_[i].crop_file;
  s.crop = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  if (s.crop.empty()) return data_loss("archived crop '" + png.string() + "' is missing or unreadable");
  return s;
}

Result<std::vector<Sample>> SampleArchive::load_all() const {
  std::vector<Sample> all;
  all.reserve(entries_.size());
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    auto s = load(i);
    if (!s.ok()) return s.status();
    all.push_back(std::move(*s));
  }
  return all;
}

}  // namespace surround::learn
