#include "surround/detect/cascade_xml.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace surround::detect {

namespace {

std::string f9(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  std::string s = buf;
  // OpenCV reads "2" as an integer node; a '.' keeps every real a real.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".";
  return s;
}

const char* boost_name(BoostType t) { return t == BoostType::kGentle ? "GAB" : "DAB"; }

}  // namespace

Status write_cascade_xml(const HaarCascade& c, const std::string& path) {
  for (std::size_t s = 0; s < c.stages.size(); ++s) {
    for (const Stump& st : c.stages[s].stumps) {
      if (st.feature < 0 || st.feature >= static_cast<int>(c.features.size())) {
        return invalid_argument("write_cascade_xml: stage " + std::to_string(s) + " names feature " +
                                std::to_string(st.feature) + " of " + std::to_string(c.features.size()));
      }
    }
  }
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n<opencv_storage>\n"
    << "<!-- Haar-AdaBoost cascade written by Surround (surround-train-cascade); "
       "load it with cv::CascadeClassifier -->\n"
    << "<cascade>\n"
    << "  <stageType>BOOST</stageType>\n  <featureType>HAAR</featureType>\n"
    << "  <height>" << c.window_px.height << "</height>\n  <width>" << c.window_px.width << "</width>\n"
    << "  <stageParams>\n    <boostType>" << boost_name(c.boost_type) << "</boostType>\n"
    << "    <minHitRate>" << f9(c.min_hit_rate) << "</minHitRate>\n"
    << "    <maxFalseAlarm>" << f9(c.max_false_alarm) << "</maxFalseAlarm>\n"
    << "    <weightTrimRate>" << f9(c.weight_trim_rate) << "</weightTrimRate>\n"
    << "    <maxDepth>1</maxDepth>\n    <maxWeakCount>" << c.max_weak_count << "</maxWeakCount></stageParams>\n"
    << "  <featureParams>\n    <maxCatCount>0</maxCatCount>\n    <featSize>1</featSize>\n"
    << "    <mode>CORE</mode></featureParams>\n"
    << "  <stageNum>" << c.stages.size() << "</stageNum>\n  <stages>\n";
  for (std::size_t s = 0; s < c.stages.size(); ++s) {
    const CascadeStage& st = c.stages[s];
    o << "    <!-- stage " << s << " -->\n    <_>\n      <maxWeakCount>" << st.stumps.size() << "</maxWeakCount>\n"
      << "      <stageThreshold>" << f9(st.threshold) << "</stageThreshold>\n      <weakClassifiers>\n";
    for (const Stump& w : st.stumps) {
      o << "        <_>\n          <internalNodes>\n            0 -1 " << w.feature << " " << f9(w.threshold)
        << "</internalNodes>\n          <leafValues>\n            " << f9(w.left) << " " << f9(w.right)
        << "</leafValues></_>\n";
    }
    o << "      </weakClassifiers></_>\n";
  }
  o << "  </stages>\n  <features>\n";
  for (const HaarFeature& f : c.features) {
    o << "    <_>\n      <rects>\n";
    for (int r = 0; r < f.num_rects; ++r) {
      const cv::Rect& q = f.rects[r].rect_px;
      o << "        <_>\n          " << q.x << " " << q.y << " " << q.width << " " << q.height << " "
        << f9(f.rects[r].weight) << "</_>" << (r + 1 == f.num_rects ? "</rects>\n" : "\n");
    }
    o << "      <tilted>0</tilted></_>\n";
  }
  o << "  </features>\n</cascade>\n</opencv_storage>\n";
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << o.str();
    if (!out) return {StatusCode::kUnavailable, "write_cascade_xml: cannot write '" + tmp + "'"};
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return {StatusCode::kUnavailable, "write_cascade_xml: cannot rename to '" + path + "': " + ec.message()};
  return {};
}

Result<HaarCascade> read_cascade_xml(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return not_found("read_cascade_xml: no file '" + path + "'");
  const auto bad = [&](const std::string& what) { return data_loss("read_cascade_xml: '" + path + "': " + what); };
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) return bad("not an OpenCV XML/YAML file");
    const cv::FileNode root = fs.getFirstTopLevelNode();
    if (static_cast<std::string>(root["stageType"]) != "BOOST" ||
        static_cast<std::string>(root["featureType"]) != "HAAR") {
      return bad("not a new-format BOOST/HAAR cascade (stageType, featureType)");
    }
    HaarCascade c;
    c.window_px = {static_cast<int>(root["width"]), static_cast<int>(root["height"])};
    if (c.window_px.width < 3 || c.window_px.height < 3) return bad("width/height must be >= 3");
    const cv::FileNode sp = root["stageParams"];
    if (!sp.empty()) {
      c.boost_type = static_cast<std::string>(sp["boostType"]) == "DAB" ? BoostType::kDiscrete : BoostType::kGentle;
      if (!sp["minHitRate"].empty()) c.min_hit_rate = static_cast<double>(sp["minHitRate"]);
      if (!sp["maxFalseAlarm"].empty()) c.max_false_alarm = static_cast<double>(sp["maxFalseAlarm"]);
      if (!sp["weightTrimRate"].empty()) c.weight_trim_rate = static_cast<double>(sp["weightTrimRate"]);
      if (!sp["maxWeakCount"].empty()) c.max_weak_count = static_cast<int>(sp["maxWeakCount"]);
    }
    const cv::FileNode features = root["features"];
    for (auto it = features.begin(); it != features.end(); ++it) {
      const cv::FileNode fn = *it;
      if (static_cast<int>(fn["tilted"]) != 0) return bad("tilted features are not supported");
      HaarFeature f;
      const cv::FileNode rects = fn["rects"];
      if (rects.size() < 2 || rects.size() > 3) return bad("a feature must have 2 or 3 rects");
      f.num_rects = static_cast<int>(rects.size());
      int r = 0;
      for (auto ri = rects.begin(); ri != rects.end(); ++ri, ++r) {
        const cv::FileNode q = *ri;
        if (q.size() != 5) return bad("a rect must be 'x y width height weight'");
        f.rects[r].rect_px = {static_cast<int>(q[0]), static_cast<int>(q[1]), static_cast<int>(q[2]),
                              static_cast<int>(q[3])};
        f.rects[r].weight = static_cast<float>(static_cast<double>(q[4]));
        if ((f.rects[r].rect_px & cv::Rect({0, 0}, c.window_px)) != f.rects[r].rect_px) {
          return bad("feature " + std::to_string(c.features.size()) + " leaves the window");
        }
      }
      c.features.push_back(f);
    }
    const cv::FileNode stages = root["stages"];
    if (stages.empty()) return bad("no <stages>");
    for (auto it = stages.begin(); it != stages.end(); ++it) {
      CascadeStage st;
      st.threshold = static_cast<float>(static_cast<double>((*it)["stageThreshold"]));
      const cv::FileNode weak = (*it)["weakClassifiers"];
      for (auto wi = weak.begin(); wi != weak.end(); ++wi) {
        const cv::FileNode nodes = (*wi)["internalNodes"];
        const cv::FileNode leaves = (*wi)["leafValues"];
        if (nodes.size() != 4 || leaves.size() != 2) return bad("only decision stumps (maxDepth 1) are supported");
        Stump s;
        s.feature = static_cast<int>(nodes[2]);
        s.threshold = static_cast<float>(static_cast<double>(nodes[3]));
        s.left = static_cast<float>(static_cast<double>(leaves[0]));
        s.right = static_cast<float>(static_cast<double>(leaves[1]));
        if (s.feature < 0 || s.feature >= static_cast<int>(c.features.size()))
          return bad("a stump names a missing feature");
        st.stumps.push_back(s);
      }
      if (st.stumps.empty()) return bad("a stage without weak classifiers");
      c.stages.push_back(std::move(st));
    }
    return c;
  } catch (const cv::Exception& e) {
    return bad(std::string("parse error: ") + e.what());
  }
}

CascadeEvaluator::CascadeEvaluator(HaarCascade cascade) : cascade_(std::move(cascade)) {}

CascadeEvaluator::Decision CascadeEvaluator::evaluate(const IntegralImage& ii, cv::Point o) const {
  return evaluate(ii, o, static_cast<int>(cascade_.stages.size()));
}

CascadeEvaluator::Decision CascadeEvaluator::evaluate(const IntegralImage& ii, cv::Point o, int num_stages) const {
  Decision d;
  const WindowNormalisation norm = window_normalisation(ii, o, cascade_.window_px);
  d.variance_ok = norm.accepted;
  if (!norm.accepted) return d;
  const int n = std::min<int>(num_stages, static_cast<int>(cascade_.stages.size()));
  for (int s = 0; s < n; ++s) {
    const CascadeStage& st = cascade_.stages[s];
    double sum = 0.0;
    for (const Stump& w : st.stumps) {
      const double value = haar_value(cascade_.features[w.feature], ii, o, norm);
      sum += value < w.threshold ? w.left : w.right;
    }
    d.last_sum = sum;
    d.last_margin = sum - static_cast<double>(st.effective_threshold());
    if (sum < st.effective_threshold()) return d;
    d.stages_passed = s + 1;
  }
  d.accepted = true;
  return d;
}

}  // namespace surround::detect
