#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "surround/lcm_eval/evaluation.hpp"

namespace surround::lcm_eval {

namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

double pct(std::int64_t part, std::int64_t whole) { return whole > 0 ? 100.0 * part / whole : 0.0; }

void drive_json(std::ostringstream& o, const DriveStats& d, const std::string& in) {
  const double n = static_cast<double>(std::max<std::int64_t>(d.samples, 1));
  const double sm = d.speed_sum / n, am = d.accel_sum / n;
  o << in << "\"segments\": " << d.segments << ",\n"
    << in << "\"segment_length_m_total\": " << num(d.length_total) << ",\n"
    << in << "\"segment_length_m_mean\": " << num(d.segments ? d.length_total / d.segments : 0.0) << ",\n"
    << in << "\"ego_speed_mean\": " << num(sm) << ",\n"
    << in << "\"ego_speed_std\": " << num(std::sqrt(std::max(0.0, d.speed_sq / n - sm * sm))) << ",\n"
    << in << "\"ego_accel_mean\": " << num(am) << ",\n"
    << in << "\"ego_accel_std\": " << num(std::sqrt(std::max(0.0, d.accel_sq / n - am * am))) << ",\n"
    << in << "\"skipped_steps\": " << d.skipped_steps << ",\n"
    << in << "\"map_errors\": " << d.map_errors << ",\n";
}

void system_json(std::ostringstream& o, const SystemStats& s, double band, const std::string& in) {
  double sum_abs = 0.0;
  std::int64_t acc = 0, dec = 0;
  for (double a : s.accelerations) {
    sum_abs += std::abs(a);
    if (a > band) ++acc;
    else if (a < -band) ++dec;
  }
  const auto n = static_cast<std::int64_t>(s.accelerations.size());
  o << in << "\"decisions\": " << s.decisions << ",\n"
    << in << "\"recommendations\": " << s.recommendations << ",\n"
    << in << "\"unsafe\": " << s.unsafe << ",\n"
    << in << "\"collisions\": " << s.collisions << ",\n"
    << in << "\"rss_violations\": " << s.rss_violations << ",\n"
    << in << "\"illegal\": " << s.illegal << ",\n"
    << in << "\"not_executed\": " << s.not_executed << ",\n"
    << in << "\"opportunities\": " << s.opportunities << ",\n"
    << in << "\"missed\": " << s.missed << ",\n"
    << in << "\"missed_pct\": " << num(pct(s.missed, s.opportunities)) << ",\n"
    << in << "\"robust_opportunities\": " << s.robust_opportunities << ",\n"
    << in << "\"robust_missed\": " << s.robust_missed << ",\n"
    << in << "\"robust_missed_pct\": " << num(pct(s.robust_missed, s.robust_opportunities)) << ",\n"
    << in << "\"unsafe_entering\": " << s.unsafe_entering << ",\n"
    << in << "\"unsafe_entering_later\": " << s.unsafe_entering_later << ",\n"
    << in << "\"mean_abs_accel\": " << num(n ? sum_abs / n : 0.0) << ",\n"
    << in << "\"pct_accel\": " << num(pct(acc, n)) << ",\n"
    << in << "\"pct_decel\": " << num(pct(dec, n)) << ",\n"
    << in << "\"pct_constant\": " << num(pct(n - acc - dec, n));
}

void counts_json(std::ostringstream& o, const MissCounts& c, const std::string& in) {
  auto keys = [&](const std::map<std::string, std::int64_t>& m) {
    std::string out = "{";
    bool first = true;
    for (const auto& [k, n] : m) {
      out += (first ? "" : ", ") + std::string("\"") + k + "\": " + std::to_string(n);
      first = false;
    }
    return out + "}";
  };
  o << "{\n" << in << "  \"missed\": " << c.missed << ",\n" << in << "  \"by_key\": " << keys(c.by_key) << ",\n"
    << in << "  \"by_single_check\": {";
  for (int i = 0; i < lcm::kCheckCount; ++i) {
    o << (i ? ", " : "") << "\"" << lcm::check_name(static_cast<lcm::Check>(1u << i)) << "\": " << c.by_single_check[i];
  }
  o << "},\n"
    << in << "  \"valid_with_truth_objects\": " << c.valid_with_truth_objects << ",\n"
    << in << "  \"truth_by_key\": " << keys(c.truth_by_key) << ",\n"
    << in << "  \"valid_if\": " << keys(c.valid_if) << ",\n"
    << in << "  \"by_oracle_margin_m\": {";
  const auto& edges = MissCounts::kMarginBinEdges;
  auto num = [](double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  };
  for (std::size_t i = 0; i < c.by_oracle_margin.size(); ++i) {
    const std::string label = i == 0 ? "below_" + num(edges[0])
                              : i == edges.size() ? num(edges[i - 1]) + "_up"
                                                  : num(edges[i - 1]) + "_" + num(edges[i]);
    o << (i ? ", " : "") << "\"" << label << "\": " << c.by_oracle_margin[i];
  }
  o << "}\n"
    << in << "}";
}

}  // namespace

std::string miss_attribution_json(const MissAttribution& misses, const std::string& in) {
  std::ostringstream o;
  o << "{\n" << in << "  \"missed\": ";
  counts_json(o, misses.missed, in + "  ");
  o << ",\n" << in << "  \"robust_missed\": ";
  counts_json(o, misses.robust_missed, in + "  ");
  o << "\n" << in << "}";
  return o.str();
}

std::string to_json(const std::vector<ClassResult>& classes, int scenarios, std::uint64_t seed, const EvalParams& p) {
  std::ostringstream o;
  o << "{\n  \"tool\": \"surround-eval-lcm\",\n  \"scenarios\": " << scenarios << ",\n  \"seed\": " << seed
    << ",\n  \"duration_per_scenario\": " << num(p.duration) << ",\n  \"warmup\": " << num(p.warmup)
    << ",\n  \"decision_period\": " << num(p.decision_period) << ",\n  \"oracle_period\": " << num(p.oracle_period)
    << ",\n  \"lanes\": \"ground_truth\",\n  \"objects\": \"sensor_models_tracker\""
    << ",\n  \"judge_lanes\": \"" << to_string(p.safety.lanes) << "\""
    << ",\n  \"rss\": {\"response_time\": " << num(p.safety.rss.response_time)
    << ", \"max_acceleration\": " << num(p.safety.rss.max_acceleration)
    << ", \"min_braking\": " << num(p.safety.rss.min_braking) << ", \"max_braking\": " << num(p.safety.rss.max_braking)
    << "},\n  \"lcm_params\": {\"safe_time_gap\": " << num(p.lcm.safe_time_gap) << ", \"min_gap\": " << num(p.lcm.min_gap)
    << ", \"max_valid_cost\": " << num(p.lcm.max_valid_cost) << ", \"ttc_threshold\": " << num(p.lcm.ttc_threshold)
    << ", \"preparation_time\": " << num(p.lcm.preparation_time) << "},\n  \"classes\": {\n";
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const ClassResult& c = classes[i];
    o << "    \"" << c.name << "\": {\n";
    drive_json(o, c.drive, "      ");
    system_json(o, c.lcm, p.constant_band, "      ");
    if (p.explain_misses) {
      o << ",\n      \"miss_attribution\": " << miss_attribution_json(c.misses, "      ");
      const PredictionErrors& e = c.prediction_errors;
      o << ",\n      \"prediction_errors\": {\"tau_s\": [";
      for (int t = 1; t <= PredictionErrors::kHorizons; ++t) o << (t > 1 ? ", " : "") << t;
      o << "], \"samples\": [";
      for (int t = 1; t <= PredictionErrors::kHorizons; ++t) o << (t > 1 ? ", " : "") << e.samples[t - 1];
      for (const auto& [name, q] : {std::pair<const char*, double>{"p99", 0.99}, {"p999", 0.999}, {"max", 1.0}}) {
        o << "], \"speed_" << name << "\": [";
        for (int t = 1; t <= PredictionErrors::kHorizons; ++t) o << (t > 1 ? ", " : "") << num(e.speed_quantile(t, q));
        o << "], \"travel_" << name << "\": [";
        for (int t = 1; t <= PredictionErrors::kHorizons; ++t) o << (t > 1 ? ", " : "") << num(e.travel_quantile(t, q));
        o << "], \"speed_known_accel_" << name << "\": [";
        for (int t = 1; t <= PredictionErrors::kHorizons; ++t) {
          o << (t > 1 ? ", " : "") << num(e.speed_known_accel_quantile(t, q));
        }
        o << "], \"travel_known_accel_" << name << "\": [";
        for (int t = 1; t <= PredictionErrors::kHorizons; ++t) {
          o << (t > 1 ? ", " : "") << num(e.travel_known_accel_quantile(t, q));
        }
      }
      o << "]}";
    }
    o << ",\n      \"baselines\": {\n        \"mobil\": {\n";
    drive_json(o, c.drive, "          ");
    system_json(o, c.mobil, p.constant_band, "          ");
    o << "\n        },\n        \"time_gap\": {\n";
    drive_json(o, c.drive, "          ");
    system_json(o, c.time_gap, p.constant_band, "          ");
    o << "\n        }\n      }\n    }" << (i + 1 < classes.size() ? "," : "") << "\n";
  }
  o << "  }\n}\n";
  return o.str();
}

Status write_histogram(const std::vector<ClassResult>& classes, const std::string& path) {
  constexpr double kMin = -3.0, kMax = 3.0, kBin = 0.25;  // [m/s^2]
  const int bins = static_cast<int>(std::lround((kMax - kMin) / kBin));
  const int panel_w = 420, panel_h = 300, margin = 40;
  const int n = std::max<int>(1, static_cast<int>(classes.size()));
  cv::Mat img(panel_h, panel_w * n, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int c = 0; c < static_cast<int>(classes.size()); ++c) {
    std::vector<int> h(bins, 0);
    for (double a : classes[c].lcm.accelerations) {
      const int b = std::clamp(static_cast<int>(std::floor((a - kMin) / kBin)), 0, bins - 1);
      ++h[b];
    }
    const int peak = std::max(1, *std::max_element(h.begin(), h.end()));
    const int x0 = c * panel_w + margin, y0 = panel_h - margin, w = panel_w - 2 * margin, hh = panel_h - 2 * margin - 10;
    for (int b = 0; b < bins; ++b) {
      const int bh = static_cast<int>(std::lround(static_cast<double>(h[b]) / peak * hh));
      const int bx = x0 + b * w / bins;
      cv::rectangle(img, cv::Point(bx, y0 - bh), cv::Point(x0 + (b + 1) * w / bins - 1, y0), cv::Scalar(180, 110, 40),
                    cv::FILLED);
    }
    cv::line(img, cv::Point(x0, y0), cv::Point(x0 + w, y0), cv::Scalar(0, 0, 0));
    const int zero_x = x0 + static_cast<int>((0.0 - kMin) / (kMax - kMin) * w);
    cv::line(img, cv::Point(zero_x, y0), cv::Point(zero_x, y0 + 5), cv::Scalar(0, 0, 0));
    cv::putText(img, "-3", cv::Point(x0 - 8, y0 + 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0));
    cv::putText(img, "0", cv::Point(zero_x - 4, y0 + 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0));
    cv::putText(img, "3 m/s^2", cv::Point(x0 + w - 10, y0 + 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0));
    cv::putText(img, classes[c].name + " (n=" + std::to_string(classes[c].lcm.accelerations.size()) +
                         ", peak " + std::to_string(peak) + ")",
                cv::Point(x0, margin - 10), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0));
  }
  try {
    if (!cv::imwrite(path, img)) return invalid_argument("cannot write histogram '" + path + "': check the folder exists");
  } catch (const cv::Exception& e) {
    return invalid_argument("cannot write histogram '" + path + "': " + e.what());
  }
  return Status::ok_status();
}

}  // namespace surround::lcm_eval
