#include "surround/detect/training_samples.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

namespace surround::detect {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

Status bad(const std::string& what, const std::string& range, double value) {
  std::ostringstream m;
  m << what << " = " << value << " is out of range; it must be " << range;
  return invalid_argument(m.str());
}

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t\r\n"));
  s.erase(s.find_last_not_of(" \t\r\n") + 1);
  return s;
}

}  // namespace

long file_number(const std::string& file_name) {
  const std::string name = fs::path(file_name).filename().string();
  const auto first = name.find_first_of("0123456789");
  if (first == std::string::npos) return -1;
  const auto last = name.find_first_not_of("0123456789", first);
  const std::string digits = name.substr(first, last == std::string::npos ? std::string::npos : last - first);
  if (digits.size() > 15) return -1;
  return std::stol(digits);
}

Result<std::vector<LabelledCrop>> load_image_folder(const std::string& root, int label, const FolderOptions& o) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return not_found("load_image_folder: no folder '" + root + "'");
  if (label != 1 && label != -1) return invalid_argument("load_image_folder: label must be +1 or -1");
  const fs::path base = fs::path(root).lexically_normal();
  std::string root_name = base.filename().string();
  if (root_name.empty()) root_name = base.parent_path().filename().string();

  struct Entry {
    std::string group;
    long number;
    std::string path;
  };
  std::vector<Entry> entries;
  auto consider = [&](const fs::directory_entry& e) {
    if (!e.is_regular_file()) return;
    const std::string ext = lower(e.path().extension().string());
    if (std::find(o.extensions.begin(), o.extensions.end(), ext) == o.extensions.end()) return;
    const std::string name = e.path().filename().string();
    if (!o.name_prefix.empty() && name.rfind(o.name_prefix, 0) != 0) return;
    std::string group = e.path().parent_path().lexically_relative(base).generic_string();
    if (group.empty() || group == ".") group = root_name;
    entries.push_back({group, file_number(name), e.path().string()});
  };
  if (o.recursive) {
    for (const auto& e : fs::recursive_directory_iterator(base, ec)) consider(e);
  } else {
    for (const auto& e : fs::directory_iterator(base, ec)) consider(e);
  }
  if (ec) return data_loss("load_image_folder: cannot list '" + root + "': " + ec.message());
  if (entries.empty()) {
    return not_found("load_image_folder: no image" + (o.name_prefix.empty() ? "" : " named '" + o.name_prefix + "*'") +
                     " in '" + root + "'");
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.group, a.number, a.path) < std::tie(b.group, b.number, b.path);
  });

  std::vector<LabelledCrop> out;
  out.reserve(entries.size());
  std::map<std::string, int> per_group;
  for (const auto& e : entries) {
    if (o.max_per_group > 0 && per_group[e.group] >= o.max_per_group) continue;
    cv::Mat image = cv::imread(e.path, o.grey ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
    if (image.empty()) return data_loss("load_image_folder: cannot decode '" + e.path + "'");
    ++per_group[e.group];
    LabelledCrop c;
    c.box_px = cv::Rect(0, 0, image.cols, image.rows);
    c.image = std::move(image);
    c.label = label;
    c.file = e.path;
    c.group = e.group;
    out.push_back(std::move(c));
  }
  return out;
}

Status validate(const SplitOptions& o) {
  if (o.block_size < 0) return bad("SplitOptions.block_size", ">= 0 (0 = whole groups)", o.block_size);
  if (o.validation_every < 0) return bad("SplitOptions.validation_every", ">= 0", o.validation_every);
  if (o.validation_every > 0 && (o.validation_offset < 0 || o.validation_offset >= o.validation_every)) {
    return bad("SplitOptions.validation_offset", "in [0, validation_every)", o.validation_offset);
  }
  return {};
}

std::string split_unit(const LabelledCrop& crop, const SplitOptions& o) {
  if (o.block_size <= 0) return crop.group;
  const long n = file_number(crop.file);
  return crop.group + "#" + std::to_string(n < 0 ? -1 : n / o.block_size);
}

Result<Split> split_by_group(const std::vector<LabelledCrop>& crops, const SplitOptions& o) {
  SURROUND_RETURN_IF_ERROR(validate(o));
  const std::set<std::string> named(o.validation_groups.begin(), o.validation_groups.end());
  std::vector<std::string> units(crops.size());
  std::set<std::string> unnamed;
  for (std::size_t i = 0; i < crops.size(); ++i) {
    units[i] = split_unit(crops[i], o);
    if (!named.count(crops[i].group) && !named.count(units[i])) unnamed.insert(units[i]);
  }
  // Sort the units by (group, block number) so "#10" follows "#9".
  std::vector<std::string> ordered(unnamed.begin(), unnamed.end());
  auto key = [](const std::string& u) {
    const auto hash = u.rfind('#');
    if (hash == std::string::npos) return std::make_pair(u, -2L);
    return std::make_pair(u.substr(0, hash), std::stol(u.substr(hash + 1)));
  };
  std::sort(ordered.begin(), ordered.end(), [&](const std::string& a, const std::string& b) { return key(a) < key(b); });
  std::set<std::string> to_validation;
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    if (o.validation_every > 0 && static_cast<int>(i % o.validation_every) == o.validation_offset) {
      to_validation.insert(ordered[i]);
    }
  }
  Split s;
  for (std::size_t i = 0; i < crops.size(); ++i) {
    const bool val = named.count(crops[i].group) || named.count(units[i]) || to_validation.count(units[i]);
    (val ? s.validation : s.train).push_back(static_cast<int>(i));
  }
  return s;
}

Result<Annotations> load_mot_annotations(const std::string& gt_path, const std::string& frames_path) {
  std::ifstream in(gt_path);
  if (!in) return not_found("load_mot_annotations: cannot open '" + gt_path + "'");
  Annotations a;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    double frame = 0, id = 0, l = 0, t = 0, w = 0, h = 0, flag = 1;
    if (!(ss >> frame >> id >> l >> t >> w >> h)) {
      return data_loss(gt_path + " line " + std::to_string(n) + ": expected 'frame,id,left,top,width,height,flag,...'");
    }
    if (!(ss >> flag)) flag = 1;
    if (frame < 1 || w <= 0 || h <= 0 || !std::isfinite(l) || !std::isfinite(t)) {
      return data_loss(gt_path + " line " + std::to_string(n) + ": frame must be >= 1 and the box non-empty");
    }
    a.frames[static_cast<int>(frame)].push_back({static_cast<int>(id), cv::Rect2d(l, t, w, h), flag != 0});
  }
  std::string list = frames_path;
  if (list.empty()) {
    const fs::path beside = fs::path(gt_path).parent_path() / "frames.txt";
    if (fs::is_regular_file(beside)) list = beside.string();
  }
  if (!list.empty()) {
    std::ifstream fl(list);
    if (!fl) return not_found("load_mot_annotations: cannot open frame list '" + list + "'");
    std::map<int, std::vector<AnnotatedBox>> listed;
    int m = 0;
    while (std::getline(fl, line)) {
      ++m;
      line = trim(line);
      if (line.empty()) continue;
      char* end = nullptr;
      const long f = std::strtol(line.c_str(), &end, 10);
      if (end != line.c_str() + line.size() || f < 1) {
        return data_loss(list + " line " + std::to_string(m) + ": '" + line + "' is not a frame number >= 1");
      }
      const auto it = a.frames.find(static_cast<int>(f));
      listed[static_cast<int>(f)] = it == a.frames.end() ? std::vector<AnnotatedBox>{} : it->second;
    }
    for (const auto& [f, boxes] : a.frames) {
      if (!listed.count(f)) {
        return data_loss(gt_path + ": frame " + std::to_string(f) + " has boxes but is not in '" + list + "'");
      }
    }
    a.frames = std::move(listed);
  }
  return a;
}

std::vector<AnnotatedBox> boxes_at(const Annotations& a, int frame) {
  if (a.frames.empty()) return {};
  const auto exact = a.frames.find(frame);
  if (exact != a.frames.end()) return exact->second;
  const auto next = a.frames.upper_bound(frame);
  if (next == a.frames.begin()) return next->second;
  const auto prev = std::prev(next);
  if (next == a.frames.end()) return prev->second;
  const double s = static_cast<double>(frame - prev->first) / (next->first - prev->first);
  std::vector<AnnotatedBox> out;
  std::set<int> matched;
  for (const auto& p : prev->second) {
    const auto q = std::find_if(next->second.begin(), next->second.end(),
                                [&](const AnnotatedBox& b) { return b.id == p.id && p.id >= 0; });
    if (q == next->second.end()) {
      out.push_back(p);
      continue;
    }
    matched.insert(q->id);
    AnnotatedBox b = p;
    b.box_px = cv::Rect2d(p.box_px.x + s * (q->box_px.x - p.box_px.x), p.box_px.y + s * (q->box_px.y - p.box_px.y),
                          p.box_px.width + s * (q->box_px.width - p.box_px.width),
                          p.box_px.height + s * (q->box_px.height - p.box_px.height));
    b.must_detect = p.must_detect || q->must_detect;
    out.push_back(b);
  }
  for (const auto& q : next->second) {
    if (q.id < 0 || !matched.count(q.id)) out.push_back(q);
  }
  return out;
}

bool overlaps_any(const cv::Rect& window, const std::vector<AnnotatedBox>& boxes, double margin_px) {
  const cv::Rect2d w(window);
  return std::any_of(boxes.begin(), boxes.end(), [&](const AnnotatedBox& b) {
    const cv::Rect2d g(b.box_px.x - margin_px, b.box_px.y - margin_px, b.box_px.width + 2 * margin_px,
                       b.box_px.height + 2 * margin_px);
    return (w & g).area() > 0;
  });
}

Status validate(const NegativeWindowOptions& o) {
  if (o.window_px.width < 1 || o.window_px.height < 1) {
    return bad("NegativeWindowOptions.window_px", "width and height >= 1", std::min(o.window_px.width, o.window_px.height));
  }
  if (!(o.min_scale > 0)) return bad("NegativeWindowOptions.min_scale", "> 0", o.min_scale);
  if (!(o.max_scale >= o.min_scale)) return bad("NegativeWindowOptions.max_scale", ">= min_scale", o.max_scale);
  if (!(o.scale_step > 1.0)) return bad("NegativeWindowOptions.scale_step", "> 1", o.scale_step);
  if (!(o.stride_fraction > 0 && o.stride_fraction <= 1)) {
    return bad("NegativeWindowOptions.stride_fraction", "in (0, 1]", o.stride_fraction);
  }
  if (!(o.margin_px >= 0)) return bad("NegativeWindowOptions.margin_px", ">= 0", o.margin_px);
  return {};
}

std::vector<cv::Rect> vehicle_free_windows(cv::Size image_size, const std::vector<AnnotatedBox>& boxes,
                                           const NegativeWindowOptions& o) {
  std::vector<cv::Rect> out;
  if (!validate(o).ok()) return out;
  const cv::Rect whole(0, 0, image_size.width, image_size.height);
  const cv::Rect region = o.region_px.area() > 0 ? (o.region_px & whole) : whole;
  for (double s = o.min_scale; s <= o.max_scale * (1 + 1e-9); s *= o.scale_step) {
    const int w = static_cast<int>(std::lround(o.window_px.width * s));
    const int h = static_cast<int>(std::lround(o.window_px.height * s));
    if (w > region.width || h > region.height) break;
    const int dx = std::max(1, static_cast<int>(std::lround(w * o.stride_fraction)));
    const int dy = std::max(1, static_cast<int>(std::lround(h * o.stride_fraction)));
    for (int y = region.y; y + h <= region.y + region.height; y += dy) {
      for (int x = region.x; x + w <= region.x + region.width; x += dx) {
        const cv::Rect r(x, y, w, h);
        if (!overlaps_any(r, boxes, o.margin_px)) out.push_back(r);
      }
    }
  }
  return out;
}

Status validate(const HardNegativeOptions& o) {
  SURROUND_RETURN_IF_ERROR(validate(o.windows));
  if (o.max_per_frame < 0) return bad("HardNegativeOptions.max_per_frame", ">= 0 (0 = all)", o.max_per_frame);
  for (int f : o.frames) {
    if (f < 1) return bad("HardNegativeOptions.frames entry", ">= 1", f);
  }
  return {};
}

Status for_each_video_frame(const std::string& video_path, const std::vector<int>& frames,
                            const std::function<Status(int, const cv::Mat&)>& visit) {
  if (!fs::is_regular_file(video_path)) return not_found("no video file '" + video_path + "'");
  cv::VideoCapture cap(video_path);
  if (!cap.isOpened()) return data_loss("cannot decode video '" + video_path + "'");
  std::vector<int> wanted(frames);
  std::sort(wanted.begin(), wanted.end());
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
  cv::Mat image;
  int index = 0;
  std::size_t next = 0;
  while (wanted.empty() || next < wanted.size()) {
    if (!cap.grab()) break;
    ++index;
    if (!wanted.empty() && wanted[next] != index) continue;
    if (!cap.retrieve(image) || image.empty()) {
      return data_loss("cannot decode frame " + std::to_string(index) + " of '" + video_path + "'");
    }
    SURROUND_RETURN_IF_ERROR(visit(index, image));
    ++next;
  }
  if (!wanted.empty() && next < wanted.size()) {
    return out_of_range("frame " + std::to_string(wanted[next]) + " is beyond the end of '" + video_path + "' (" +
                        std::to_string(index) + " frames)");
  }
  return {};
}

Result<std::vector<LabelledCrop>> hard_negative_crops(const std::string& video_path, const Annotations& annotations,
                                                      const HardNegativeOptions& o) {
  SURROUND_RETURN_IF_ERROR(validate(o));
  std::vector<int> frames = o.frames;
  if (frames.empty()) {
    for (const auto& [f, boxes] : annotations.frames) frames.push_back(f);
  }
  if (frames.empty()) return invalid_argument("hard_negative_crops: no frames given and no annotated frames");
  std::mt19937 rng(o.seed);
  std::vector<LabelledCrop> out;
  const std::string name = fs::path(video_path).filename().string();
  const Status st = for_each_video_frame(video_path, frames, [&](int frame, const cv::Mat& image) -> Status {
    std::vector<cv::Rect> windows = vehicle_free_windows(image.size(), boxes_at(annotations, frame), o.windows);
    if (o.max_per_frame > 0 && static_cast<int>(windows.size()) > o.max_per_frame) {
      std::shuffle(windows.begin(), windows.end(), rng);
      windows.resize(static_cast<std::size_t>(o.max_per_frame));
    }
    for (const auto& r : windows) {
      LabelledCrop c;
      c.image = image(r).clone();
      c.label = -1;
      c.file = video_path;
      c.frame = frame;
      c.box_px = r;
      c.group = name + ":" + std::to_string(frame);
      out.push_back(std::move(c));
    }
    return {};
  });
  SURROUND_RETURN_IF_ERROR(st);
  return out;
}

Status validate(const PositiveCropOptions& o) {
  if (o.window_px.width <= 0 || o.window_px.height <= 0) {
    return bad("PositiveCropOptions.window_px.width", "> 0 (height too)", o.window_px.width);
  }
  if (!(o.context >= 0.0 && o.context < 1.0)) return bad("PositiveCropOptions.context", "in [0, 1)", o.context);
  if (!(o.min_height_px >= 1.0)) return bad("PositiveCropOptions.min_height_px", ">= 1", o.min_height_px);
  if (!(o.edge_margin_px >= 0.0)) return bad("PositiveCropOptions.edge_margin_px", ">= 0", o.edge_margin_px);
  return {};
}

cv::Rect2d positive_window(const cv::Rect2d& box, cv::Size window_px, double context) {
  const double aspect = static_cast<double>(window_px.width) / window_px.height;  // width : height
  double w = box.width, h = box.height;
  if (w < aspect * h) {
    w = aspect * h;
  } else {
    h = w / aspect;
  }
  w *= 1.0 + 2.0 * context;
  h *= 1.0 + 2.0 * context;
  const double cx = box.x + 0.5 * box.width, cy = box.y + 0.5 * box.height;
  return {cx - 0.5 * w, cy - 0.5 * h, w, h};
}

cv::Rect2d window_holding_box(const cv::Rect2d& box, cv::Size window_px, double left, double top, double width) {
  const double ww = box.width / width;
  const double wh = ww * window_px.height / window_px.width;
  return {box.x - left * ww, box.y - top * wh, ww, wh};
}

bool cut_by_side_edge(const cv::Rect2d& b, cv::Size image, double margin_px) {
  if (b.width <= 0 || b.height <= 0 || b.y < 0 || b.y + b.height > image.height) return false;
  if (b.x + b.width <= 0 || b.x >= image.width) return false;  // outside the image
  return b.x <= margin_px || b.x + b.width >= image.width - margin_px;
}

cv::Mat side_part_crop(const cv::Mat& image, cv::Size window_px, bool right_end, double cut_share) {
  if (image.empty() || window_px.width <= 0 || window_px.height <= 0 || !(cut_share > 0 && cut_share <= 1)) return {};
  const int w = static_cast<int>(std::lround(static_cast<double>(image.rows) * window_px.width / window_px.height));
  if (w < 2 || w > image.cols) return {};
  cv::Mat crop = image(cv::Rect(right_end ? image.cols - w : 0, 0, w, image.rows)).clone();
  if (right_end) cv::flip(crop, crop, 1);
  const int keep = std::clamp(static_cast<int>(std::lround(cut_share * w)), 1, w);  // first replaced column
  for (int x = keep; x < w; ++x) crop.col(keep - 1).copyTo(crop.col(x));
  return crop;
}

Annotations with_interpolated_frames(const Annotations& a) {
  Annotations out = a;
  for (auto it = a.frames.begin(); it != a.frames.end() && std::next(it) != a.frames.end(); ++it) {
    const auto next = std::next(it);
    const int f0 = it->first, f1 = next->first;
    for (int f = f0 + 1; f < f1; ++f) {
      const double s = static_cast<double>(f - f0) / (f1 - f0);
      std::vector<AnnotatedBox> boxes;
      for (const AnnotatedBox& p : it->second) {
        for (const AnnotatedBox& q : next->second) {
          if (p.id < 0 || q.id != p.id || !p.must_detect || !q.must_detect) continue;
          AnnotatedBox b = p;
          b.box_px = cv::Rect2d(p.box_px.x + s * (q.box_px.x - p.box_px.x), p.box_px.y + s * (q.box_px.y - p.box_px.y),
                                p.box_px.width + s * (q.box_px.width - p.box_px.width),
                                p.box_px.height + s * (q.box_px.height - p.box_px.height));
          boxes.push_back(b);
        }
      }
      if (!boxes.empty()) out.frames[f] = std::move(boxes);
    }
  }
  return out;
}

std::vector<LabelledCrop> positive_crops(const cv::Mat& image, const std::vector<AnnotatedBox>& boxes,
                                         const PositiveCropOptions& o, const std::string& file, int frame,
                                         const std::string& group) {
  std::vector<LabelledCrop> out;
  if (image.empty() || !validate(o).ok()) return out;
  const cv::Rect whole(0, 0, image.cols, image.rows);
  for (const AnnotatedBox& b : boxes) {
    const cv::Rect2d& box = b.box_px;
    if (!b.must_detect || box.height < o.min_height_px) continue;
    if (box.x < o.edge_margin_px || box.y < o.edge_margin_px || box.x + box.width > image.cols - o.edge_margin_px ||
        box.y + box.height > image.rows - o.edge_margin_px) {
      continue;
    }
    const cv::Rect2d w = positive_window(box, o.window_px, o.context);
    const cv::Rect r(cvRound(w.x), cvRound(w.y), std::max(1, cvRound(w.width)), std::max(1, cvRound(w.height)));
    if ((r & whole) != r) continue;
    LabelledCrop c;
    c.image = image(r).clone();
    c.label = 1;
    c.file = file;
    c.frame = frame;
    c.box_px = r;
    c.group = group;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace surround::detect
