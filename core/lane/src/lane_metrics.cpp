#include "surround/lane/lane_metrics.hpp"

#include <algorithm>
#include <array>
#include <tuple>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace surround::lane {

Result<std::vector<ImageLane>> read_culane_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) return not_found("cannot open '" + path + "'");
  std::vector<ImageLane> lanes;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::istringstream ss(line);
    std::vector<double> v;
    std::string tok;
    while (ss >> tok) {
      char* end = nullptr;
      const double d = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || !std::isfinite(d)) {
        return data_loss(path + " line " + std::to_string(n) + ": '" + tok + "' is not a number");
      }
      v.push_back(d);
    }
    if (v.empty()) continue;
    if (v.size() % 2 != 0) return data_loss(path + " line " + std::to_string(n) + ": odd number of coordinates");
    ImageLane lane;
    for (std::size_t i = 0; i < v.size(); i += 2) lane.emplace_back(v[i], v[i + 1]);
    lanes.push_back(std::move(lane));
  }
  return lanes;
}

Status write_culane_lines(const std::string& path, const std::vector<ImageLane>& lanes) {
  std::ofstream out(path);
  if (!out) return not_found("cannot write '" + path + "'");
  char buf[64];
  for (const auto& lane : lanes) {
    for (const auto& p : lane) {
      std::snprintf(buf, sizeof buf, "%.2f %.2f ", p.x(), p.y());
      out << buf;
    }
    out << "\n";
  }
  return out ? Status::ok_status() : data_loss("writing '" + path + "' failed");
}

namespace {
cv::Mat draw_lane(const ImageLane& lane, int width, int height, int width_px) {
  cv::Mat m = cv::Mat::zeros(height, width, CV_8U);
  std::vector<cv::Point> pts;
  for (const auto& p : lane) pts.emplace_back(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
  if (pts.size() >= 2) cv::polylines(m, pts, false, cv::Scalar(1), width_px);
  return m;
}

double iou_of_masks(const cv::Mat& a, const cv::Mat& b) {
  const double inter = cv::countNonZero(a & b);
  const double uni = cv::countNonZero(a | b);
  return uni > 0 ? inter / uni : 0.0;
}
}  // namespace

double culane_iou(const ImageLane& a, const ImageLane& b, int width, int height, int width_px) {
  return iou_of_masks(draw_lane(a, width, height, width_px), draw_lane(b, width, height, width_px));
}

double DetectionCounts::precision() const {
  const int d = true_positives + false_positives;
  return d > 0 ? static_cast<double>(true_positives) / d : 0.0;
}
double DetectionCounts::recall() const {
  const int d = true_positives + false_negatives;
  return d > 0 ? static_cast<double>(true_positives) / d : 0.0;
}
double DetectionCounts::f1() const {
  const double p = precision(), r = recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}
DetectionCounts& DetectionCounts::operator+=(const DetectionCounts& o) {
  true_positives += o.true_positives;
  false_positives += o.false_positives;
  false_negatives += o.false_negatives;
  return *this;
}

DetectionCounts culane_match(const std::vector<ImageLane>& pred, const std::vector<ImageLane>& truth, int width,
                             int height, int width_px, double iou_threshold) {
  std::vector<cv::Mat> pm, tm;
  for (const auto& l : pred) pm.push_back(draw_lane(l, width, height, width_px));
  for (const auto& l : truth) tm.push_back(draw_lane(l, width, height, width_px));
  const int np = static_cast<int>(pred.size()), nt = static_cast<int>(truth.size());
  std::vector<std::vector<double>> iou(np, std::vector<double>(nt));
  for (int i = 0; i < np; ++i)
    for (int j = 0; j < nt; ++j) iou[i][j] = iou_of_masks(pm[i], tm[j]);
  // Exhaustive assignment (a handful of lanes per image): most matches, then largest IoU sum.
  int best_count = 0;
  double best_sum = 0;
  std::vector<char> used(nt, 0);
  std::function<void(int, int, double)> search = [&](int i, int count, double sum) {
    if (count + (np - i) < best_count) return;
    if (i == np) {
      if (count > best_count || (count == best_count && sum > best_sum)) {
        best_count = count;
        best_sum = sum;
      }
      return;
    }
    search(i + 1, count, sum);
    for (int j = 0; j < nt; ++j) {
      if (used[j] || iou[i][j] <= iou_threshold) continue;
      used[j] = 1;
      search(i + 1, count + 1, sum + iou[i][j]);
      used[j] = 0;
    }
  };
  search(0, 0, 0.0);
  DetectionCounts c;
  c.true_positives = best_count;
  c.false_positives = np - best_count;
  c.false_negatives = nt - best_count;
  return c;
}

double lane_x_at_row(const ImageLane& lane, double y) {
  if (lane.empty()) return NAN;
  if (lane.size() == 1) return lane[0].x();
  std::vector<Eigen::Vector2d> s = lane;
  std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.y() < b.y(); });
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (y >= s[i].y() && y <= s[i + 1].y() && s[i + 1].y() > s[i].y()) {
      const double t = (y - s[i].y()) / (s[i + 1].y() - s[i].y());
      return s[i].x() + t * (s[i + 1].x() - s[i].x());
    }
  }
  // Extrapolate from the end nearest to y over the last few points.
  const bool below = y > s.back().y();
  const std::size_t n = s.size();
  const Eigen::Vector2d a = below ? s[std::max<std::size_t>(0, n >= 4 ? n - 4 : 0)] : s[0];
  const Eigen::Vector2d b = below ? s[n - 1] : s[std::min<std::size_t>(n - 1, 3)];
  if (std::abs(b.y() - a.y()) < 1e-9) return below ? s.back().x() : s.front().x();
  return a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
}

namespace {
// Index of the ego lane on each side (-1 when none): the lane crossing the bottom row nearest the
// image centre on its left, and on its right.
std::array<int, 2> ego_indices(const std::vector<ImageLane>& lanes, int width, int height) {
  const double centre = 0.5 * width, bottom = height - 1.0;
  std::array<int, 2> idx = {-1, -1};
  double lx = -1e18, rx = 1e18;
  for (int i = 0; i < static_cast<int>(lanes.size()); ++i) {
    const double x = lane_x_at_row(lanes[i], bottom);
    if (!std::isfinite(x)) continue;
    if (x < centre && x > lx) {
      lx = x;
      idx[0] = i;
    }
    if (x >= centre && x < rx) {
      rx = x;
      idx[1] = i;
    }
  }
  return idx;
}
}  // namespace

std::vector<ImageLane> ego_lanes(const std::vector<ImageLane>& lanes, int width, int height) {
  std::vector<ImageLane> out;
  for (const int i : ego_indices(lanes, width, height)) {
    if (i >= 0) out.push_back(lanes[static_cast<std::size_t>(i)]);
  }
  return out;
}

const char* ego_loss_cause_name(EgoLossCause c) {
  switch (c) {
    case EgoLossCause::kMatched: return "matched";
    case EgoLossCause::kNoPrediction: return "no_prediction";
    case EgoLossCause::kWrongSide: return "wrong_side";
    case EgoLossCause::kExtent: return "extent";
    case EgoLossCause::kLateralOffset: return "lateral_offset";
    case EgoLossCause::kFarShape: return "far_shape";
    case EgoLossCause::kWrongMarking: return "wrong_marking";
    case EgoLossCause::kSpurious: return "spurious";
  }
  return "?";
}

namespace {

std::pair<double, double> row_range(const ImageLane& l) {
  double lo = 1e18, hi = -1e18;
  for (const auto& p : l) {
    lo = std::min(lo, p.y());
    hi = std::max(hi, p.y());
  }
  return {lo, hi};
}
}  // namespace

std::vector<EgoLaneDiagnosis> diagnose_ego_lanes(const std::vector<ImageLane>& pred, const std::vector<ImageLane>& truth,
                                                 int width, int height, int width_px, double iou_threshold,
                                                 double near_tolerance_px) {
  const auto pi = ego_indices(pred, width, height), ti = ego_indices(truth, width, height);
  std::vector<EgoLaneDiagnosis> out;
  for (int side = 0; side < 2; ++side) {
    EgoLaneDiagnosis d;
    d.side = side;
    d.has_truth = ti[side] >= 0;
    d.has_prediction = pi[side] >= 0;
    if (!d.has_truth && !d.has_prediction) continue;
    if (d.has_prediction) std::tie(d.pred_top_y, d.pred_bottom_y) = row_range(pred[pi[side]]);
    if (!d.has_truth) {
      d.cause = EgoLossCause::kSpurious;
      out.push_back(d);
      continue;
    }
    const ImageLane& t = truth[ti[side]];
    std::tie(d.truth_top_y, d.truth_bottom_y) = row_range(t);
    for (const auto& q : pred) d.best_iou_any = std::max(d.best_iou_any, culane_iou(q, t, width, height, width_px));
    if (d.has_prediction) {
      const ImageLane& p = pred[pi[side]];
      d.iou = culane_iou(p, t, width, height, width_px);
      // Offsets over the rows both lanes cover, every 5 px.
      const double top = std::max(d.pred_top_y, d.truth_top_y), bottom = std::min(d.pred_bottom_y, d.truth_bottom_y);
      std::vector<double> dx;
      for (double y = bottom; y >= top; y -= 5.0) dx.push_back(lane_x_at_row(p, y) - lane_x_at_row(t, y));
      if (!dx.empty()) {
        std::vector<double> s = dx;
        std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
        d.median_dx = s[s.size() / 2];
        const std::size_t half = (dx.size() + 1) / 2;  // dx[0] is the bottom row
        double near = 0, far = 0;
        for (std::size_t i = 0; i < dx.size(); ++i) (i < half ? near : far) += std::abs(dx[i]);
        d.near_dx = near / static_cast<double>(half);
        d.far_dx = dx.size() > half ? far / static_cast<double>(dx.size() - half) : d.near_dx;
      }
      ImageLane resampled, shifted;
      for (const auto& tp : t) resampled.emplace_back(lane_x_at_row(p, tp.y()), tp.y());
      d.iou_resampled = culane_iou(resampled, t, width, height, width_px);
      const double shift = std::isfinite(d.median_dx) ? d.median_dx : 0.0;
      for (const auto& rp : resampled) shifted.emplace_back(rp.x() - shift, rp.y());
      d.iou_shifted = culane_iou(shifted, t, width, height, width_px);
    }
    if (d.has_prediction && d.iou > iou_threshold) {
      d.cause = EgoLossCause::kMatched;
    } else if (d.best_iou_any > iou_threshold) {
      d.cause = EgoLossCause::kWrongSide;
    } else if (!d.has_prediction) {
      d.cause = EgoLossCause::kNoPrediction;
    } else if (d.iou_resampled > iou_threshold) {
      d.cause = EgoLossCause::kExtent;
    } else if (d.iou_shifted > iou_threshold && std::abs(d.median_dx) <= width_px) {
      d.cause = EgoLossCause::kLateralOffset;
    } else if (d.near_dx <= near_tolerance_px && d.far_dx > near_tolerance_px) {
      d.cause = EgoLossCause::kFarShape;
    } else {
      d.cause = EgoLossCause::kWrongMarking;
    }
    out.push_back(d);
  }
  return out;
}

Result<std::vector<TusimpleFrame>> read_tusimple_json_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) return not_found("cannot open '" + path + "'");
  std::vector<TusimpleFrame> frames;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      const auto j = nlohmann::json::parse(line);
      TusimpleFrame f;
      f.raw_file = j.at("raw_file").get<std::string>();
      f.h_samples = j.at("h_samples").get<std::vector<double>>();
      f.lanes = j.at("lanes").get<std::vector<std::vector<double>>>();
      if (j.contains("run_time")) f.run_time_ms = j.at("run_time").get<double>();
      for (const auto& l : f.lanes) {
        if (l.size() != f.h_samples.size()) {
          return data_loss(path + " line " + std::to_string(n) + ": a lane has " + std::to_string(l.size()) +
                           " x values but there are " + std::to_string(f.h_samples.size()) + " h_samples");
        }
      }
      frames.push_back(std::move(f));
    } catch (const std::exception& e) {
      return data_loss(path + " line " + std::to_string(n) + ": " + e.what());
    }
  }
  return frames;
}

std::string tusimple_json_line(const TusimpleFrame& f) {
  nlohmann::json j;
  j["raw_file"] = f.raw_file;
  j["h_samples"] = f.h_samples;
  j["lanes"] = f.lanes;
  j["run_time"] = f.run_time_ms;
  return j.dump();
}

TusimpleScore tusimple_frame_score(const std::vector<std::vector<double>>& pred,
                                   const std::vector<std::vector<double>>& gt, const std::vector<double>& ys,
                                   double pixel_threshold, double point_threshold) {
  TusimpleScore s;
  if (gt.size() + 2 < pred.size()) {  // as LaneEval: too many predictions score (0, 0, 1)
    s.fn = 1.0;
    return s;
  }
  double matched = 0, fn = 0;
  std::vector<double> accs;
  for (const auto& g : gt) {
    // Angle of the ground-truth lane: least squares x = k y + c over its valid points.
    double sy = 0, sx = 0, syy = 0, sxy = 0;
    int n = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (g[i] < 0) continue;
      sy += ys[i];
      sx += g[i];
      syy += ys[i] * ys[i];
      sxy += ys[i] * g[i];
      ++n;
    }
    double angle = 0;
    if (n > 1) {
      const double den = n * syy - sy * sy;
      if (std::abs(den) > 1e-12) angle = std::atan((n * sxy - sy * sx) / den);
    }
    const double thr = pixel_threshold / std::cos(angle);
    double best = 0;
    for (const auto& p : pred) {
      double hit = 0;
      for (std::size_t i = 0; i < g.size(); ++i) {
        const double pv = p[i] >= 0 ? p[i] : -100, gv = g[i] >= 0 ? g[i] : -100;
        if (std::abs(pv - gv) < thr) hit += 1;
      }
      best = std::max(best, g.empty() ? 0.0 : hit / static_cast<double>(g.size()));
    }
    if (best < point_threshold) fn += 1;
    else matched += 1;
    accs.push_back(best);
  }
  double fp = static_cast<double>(pred.size()) - matched;
  if (gt.size() > 4 && fn > 0) fn -= 1;
  double sum = 0;
  for (double a : accs) sum += a;
  if (gt.size() > 4) sum -= *std::min_element(accs.begin(), accs.end());
  const double ng = static_cast<double>(gt.size());
  s.accuracy = sum / std::max(std::min(4.0, ng), 1.0);
  s.fp = pred.empty() ? 0.0 : fp / static_cast<double>(pred.size());
  s.fn = fn / std::max(std::min(ng, 4.0), 1.0);
  return s;
}

Result<TusimpleScore> tusimple_score(const std::vector<TusimpleFrame>& pred, const std::vector<TusimpleFrame>& truth) {
  std::map<std::string, const TusimpleFrame*> by_name;
  for (const auto& p : pred) by_name[p.raw_file] = &p;
  TusimpleScore total;
  if (truth.empty()) return invalid_argument("TuSimple: the ground truth has no frames");
  for (const auto& g : truth) {
    auto it = by_name.find(g.raw_file);
    TusimpleScore s;
    if (it == by_name.end()) {
      // A frame without a prediction scores as all lanes missed (LaneEval refuses; we count it).
      s.fn = g.lanes.empty() ? 0.0 : 1.0;
    } else {
      if (it->second->h_samples != g.h_samples) {
        return invalid_argument("TuSimple: h_samples of '" + g.raw_file + "' differ between prediction and truth");
      }
      s = tusimple_frame_score(it->second->lanes, g.lanes, g.h_samples);
    }
    total.accuracy += s.accuracy;
    total.fp += s.fp;
    total.fn += s.fn;
  }
  const double n = static_cast<double>(truth.size());
  total.accuracy /= n;
  total.fp /= n;
  total.fn /= n;
  return total;
}

std::vector<double> sample_lane_at_rows(const ImageLane& lane, const std::vector<double>& rows) {
  std::vector<double> xs(rows.size(), -2.0);
  if (lane.size() < 2) return xs;
  std::vector<Eigen::Vector2d> s = lane;
  std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.y() < b.y(); });
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double y = rows[k];
    if (y < s.front().y() || y > s.back().y()) continue;
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      if (y >= s[i].y() && y <= s[i + 1].y()) {
        const double dy = s[i + 1].y() - s[i].y();
        const double t = dy > 1e-9 ? (y - s[i].y()) / dy : 0.0;
        xs[k] = s[i].x() + t * (s[i + 1].x() - s[i].x());
        break;
      }
    }
  }
  return xs;
}

}  // namespace surround::lane
