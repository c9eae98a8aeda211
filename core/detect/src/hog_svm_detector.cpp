// HOG-SVM detector: features, the linear SVM solver, the model file and the multi-scale scan.
#include "surround/detect/hog_svm_detector.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <numeric>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

namespace surround::detect {
namespace {

constexpr const char* kFormat = "surround-hog-svm";
constexpr int kFormatVersion = 1;         // one linear model
constexpr int kMixtureFormatVersion = 2;  // a view mixture: a sequence of components
constexpr double kMinReportedProbability = 0.01;  // windows below this are never reported
// Upsampled levels (DetectOptions::upsample_region) enlarge the region at most this much.
constexpr int kMaxUpsampling = 4;

Status bad(const std::string& what, const std::string& range, double value) {
  std::ostringstream m;
  m << what << " = " << value << " is out of range; it must be " << range;
  return invalid_argument(m.str());
}

// Block-normalised HOG features of one image: blocks_y x blocks_x blocks of `dim` floats, row-major.
struct BlockMap {
  int blocks_x = 0, blocks_y = 0, dim = 0;
  std::vector<float> data;
  const float* at(int bx, int by) const { return data.data() + (static_cast<std::size_t>(by) * blocks_x + bx) * dim; }
};

cv::Mat to_grey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return grey;
}

// Buffers of one pyramid level, kept between frames of the same size so that no large allocation
// (and no page fault) happens per frame.
struct LevelScratch {
  cv::Mat level, padded, dx, dy, mag, ang;
  std::vector<float> cells;
  BlockMap blocks;
};

void compute_blocks(const cv::Mat& grey, const HogParams& p, LevelScratch& sc) {
  BlockMap& m = sc.blocks;
  m.blocks_x = m.blocks_y = 0;
  const int cell = p.cell_size_px, bins = p.orientation_bins, bc = p.block_cells;
  const int cells_x = grey.cols / cell, cells_y = grey.rows / cell;
  if (cells_x < bc || cells_y < bc) return;
  cv::Mat &dx = sc.dx, &dy = sc.dy, &mag = sc.mag, &ang = sc.ang;
  cv::Sobel(grey, dx, CV_32F, 1, 0, 1, 1.0, 0.0, cv::BORDER_REPLICATE);  // [-1 0 1]
  cv::Sobel(grey, dy, CV_32F, 0, 1, 1, 1.0, 0.0, cv::BORDER_REPLICATE);
  cv::cartToPolar(dx, dy, mag, ang);  // ang in [0, 2 pi)

  std::vector<float>& cells = sc.cells;
  cells.assign(static_cast<std::size_t>(cells_x) * cells_y * bins, 0.0f);
  // Unsigned orientation voted into the two nearest bins: u = theta * bins / pi + 0.5 in [0.5,
  // bins + 0.5) (the +1 of floor(u - 0.5) + 1 keeps it positive, so int truncation is floor);
  // bins lower[i] and upper[i] get (1 - frac) and frac of the magnitude.
  const float bins_per_rad = static_cast<float>(bins / CV_PI);
  const float pi = static_cast<float>(CV_PI);
  int lower[20], upper[20];
  for (int i = 0; i <= bins + 1; ++i) {
    lower[i] = (i - 1 + bins) % bins;
    upper[i] = i % bins;
  }
  for (int y = 0; y < cells_y * cell; ++y) {
    const float* mr = mag.ptr<float>(y);
    const float* ar = ang.ptr<float>(y);
    float* h = cells.data() + static_cast<std::size_t>(y / cell) * cells_x * bins;
    for (int cx = 0; cx < cells_x; ++cx, h += bins) {
      for (int x = cx * cell; x < (cx + 1) * cell; ++x) {
        const float theta = ar[x] >= pi ? ar[x] - pi : ar[x];
        const float u = theta * bins_per_rad + 0.5f;
        const int i = static_cast<int>(u);
        const float frac = u - static_cast<float>(i);
        h[lower[i]] += (1.0f - frac) * mr[x];
        h[upper[i]] += frac * mr[x];
      }
    }
  }

  m.blocks_x = cells_x - bc + 1;
  m.blocks_y = cells_y - bc + 1;
  m.dim = bc * bc * bins;
  m.data.resize(static_cast<std::size_t>(m.blocks_x) * m.blocks_y * m.dim);
  const float clip = static_cast<float>(p.block_clip);
  for (int by = 0; by < m.blocks_y; ++by) {
    for (int bx = 0; bx < m.blocks_x; ++bx) {
      float* v = m.data.data() + (static_cast<std::size_t>(by) * m.blocks_x + bx) * m.dim;
      int k = 0;
      for (int j = 0; j < bc; ++j) {
        const float* src = cells.data() + (static_cast<std::size_t>(by + j) * cells_x + bx) * bins;
        for (int i = 0; i < bc * bins; ++i) v[k++] = src[i];
      }
      // L2-Hys: L2 normalise, clip, renormalise.
      float ss = 0;
      for (int i = 0; i < m.dim; ++i) ss += v[i] * v[i];
      float s = 1.0f / std::sqrt(ss + 1e-6f * m.dim);
      ss = 0;
      for (int i = 0; i < m.dim; ++i) {
        v[i] = std::min(v[i] * s, clip);
        ss += v[i] * v[i];
      }
      s = 1.0f / std::sqrt(ss + 1e-6f);
      for (int i = 0; i < m.dim; ++i) v[i] *= s;
    }
  }
}

int window_blocks_x(const HogParams& p) { return p.window_px.width / p.cell_size_px - p.block_cells + 1; }
int window_blocks_y(const HogParams& p) { return p.window_px.height / p.cell_size_px - p.block_cells + 1; }

float dot(const float* a, const float* b, int n) {
  float s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, s5 = 0, s6 = 0, s7 = 0;
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
    s4 += a[i + 4] * b[i + 4];
    s5 += a[i + 5] * b[i + 5];
    s6 += a[i + 6] * b[i + 6];
    s7 += a[i + 7] * b[i + 7];
  }
  for (; i < n; ++i) s0 += a[i] * b[i];
  return ((s0 + s1) + (s2 + s3)) + ((s4 + s5) + (s6 + s7));
}

// SVM decision value of the window whose top-left block is (bx, by); weights are laid out like a
// descriptor: block rows, then blocks, then the block vector.
double window_score(const BlockMap& m, int bx, int by, const HogParams& p, const LinearSvm& svm) {
  const int wbx = window_blocks_x(p), wby = window_blocks_y(p);
  const int row_len = wbx * m.dim;
  double s = svm.bias;
  for (int j = 0; j < wby; ++j) s += dot(svm.weights.data() + static_cast<std::size_t>(j) * row_len, m.at(bx, by + j), row_len);
  return s;
}

Result<std::vector<ScoredWindow>> scan(const HogSvmModel& model, const cv::Mat& image, const DetectOptions& options,
                                       double min_probability, std::vector<LevelScratch>& scratch);

class HogSvmDetector final : public VehicleDetector {
 public:
  explicit HogSvmDetector(HogSvmModel model) : model_(std::move(model)) {}

  Result<std::vector<ImageDetection>> detect(const cv::Mat& image, const DetectOptions& options) override {
    auto windows = scan(model_, image, options, std::max(options.score_threshold, kMinReportedProbability), scratch_);
    if (!windows.ok()) return windows.status();
    std::vector<ImageDetection> out;
    out.reserve(windows->size());
    const BoxCalibration& c = model_.box;
    for (const auto& w : *windows) {
      const cv::Rect2d box = calibrated_box(w.window_px, c, image.size());
      ImageDetection d;
      d.left_px = box.x;
      d.top_px = box.y;
      d.width_px = box.width;
      d.height_px = box.height;
      if (d.width_px < 1 || d.height_px < 1) continue;
      d.score = w.probability;
      d.object_class = ObjectClass::kCar;
      d.detector = name();
      out.push_back(std::move(d));
    }
    // The ground gate before NMS: a box that cannot be a vehicle must not suppress one that can.
    out = apply_ground_gate(std::move(out), options.ground_gate, image.cols);
    return suppress_contained(non_max_suppression(std::move(out), options.nms_iou), options.max_inside_fraction);
  }
  std::string name() const override { return "hog-svm"; }
  cv::Size window_size() const override { return model_.hog.window_px; }

 private:
  HogSvmModel model_;
  std::vector<LevelScratch> scratch_;  // per pyramid level, reused between frames
};

Status check_model(const HogSvmModel& m) {
  SURROUND_RETURN_IF_ERROR(validate(m.hog));
  const int n = hog_descriptor_size(m.hog);
  if (static_cast<int>(m.svm.weights.size()) != n) {
    return invalid_argument("HogSvmModel: " + std::to_string(m.svm.weights.size()) + " weights, the HOG parameters need " +
                            std::to_string(n));
  }
  if (!std::isfinite(m.svm.bias) || !std::isfinite(m.platt.a) || !std::isfinite(m.platt.b) || m.platt.a == 0) {
    return invalid_argument("HogSvmModel: bias and Platt A, B must be finite and A non-zero");
  }
  for (float w : m.svm.weights) {
    if (!std::isfinite(w)) return invalid_argument("HogSvmModel: a weight is not finite");
  }
  for (std::size_t k = 0; k < m.extra_components.size(); ++k) {
    const HogSvmComponent& c = m.extra_components[k];
    const std::string which = "HogSvmModel: component " + std::to_string(k + 1) + ": ";
    if (static_cast<int>(c.svm.weights.size()) != n) {
      return invalid_argument(which + std::to_string(c.svm.weights.size()) + " weights, the HOG parameters need " +
                              std::to_string(n));
    }
    if (!std::isfinite(c.svm.bias) || !std::isfinite(c.platt.a) || !std::isfinite(c.platt.b) || c.platt.a == 0) {
      return invalid_argument(which + "bias and Platt A, B must be finite and A non-zero");
    }
    for (float w : c.svm.weights) {
      if (!std::isfinite(w)) return invalid_argument(which + "a weight is not finite");
    }
  }
  const BoxCalibration& b = m.box;
  if (!(b.width > 0 && b.height > 0 && std::isfinite(b.left) && std::isfinite(b.top))) {
    return invalid_argument("HogSvmModel: box calibration needs width > 0, height > 0 and finite left/top");
  }
  return {};
}

}  // namespace

cv::Rect2d calibrated_box(const cv::Rect2d& w, const BoxCalibration& c, cv::Size image_size) {
  const cv::Rect2d box(w.x + c.left * w.width, w.y + c.top * w.height, c.width * w.width, c.height * w.height);
  // Clipped to the image: the ground truth of a vehicle cut by the image edge is clipped too.
  return box & cv::Rect2d(0, 0, image_size.width, image_size.height);
}

Status validate(const HogParams& p) {
  if (p.cell_size_px < 2 || p.cell_size_px > 64) return bad("HogParams.cell_size_px", "in [2, 64]", p.cell_size_px);
  if (p.block_cells < 1 || p.block_cells > 4) return bad("HogParams.block_cells", "in [1, 4]", p.block_cells);
  if (p.orientation_bins < 2 || p.orientation_bins > 18) {
    return bad("HogParams.orientation_bins", "in [2, 18]", p.orientation_bins);
  }
  if (!(p.block_clip > 0 && p.block_clip <= 1)) return bad("HogParams.block_clip", "in (0, 1]", p.block_clip);
  if (p.window_px.width % p.cell_size_px != 0 || p.window_px.height % p.cell_size_px != 0 ||
      p.window_px.width < p.block_cells * p.cell_size_px || p.window_px.height < p.block_cells * p.cell_size_px) {
    return bad("HogParams.window_px.width", "a multiple of cell_size_px, at least block_cells cells (height too)",
               p.window_px.width);
  }
  return {};
}

int hog_descriptor_size(const HogParams& p) {
  return window_blocks_x(p) * window_blocks_y(p) * p.block_cells * p.block_cells * p.orientation_bins;
}

Result<std::vector<float>> hog_descriptor(const cv::Mat& crop, const HogParams& p) {
  SURROUND_RETURN_IF_ERROR(validate(p));
  if (crop.empty() || crop.depth() != CV_8U) return invalid_argument("hog_descriptor: the crop must be a non-empty 8-bit image");
  cv::Mat grey = to_grey(crop);
  if (grey.size() != p.window_px) {
    cv::Mat resized;
    cv::resize(grey, resized, p.window_px, 0, 0, cv::INTER_LINEAR);
    grey = resized;
  }
  LevelScratch sc;
  compute_blocks(grey, p, sc);
  const BlockMap& m = sc.blocks;
  std::vector<float> d;
  d.reserve(static_cast<std::size_t>(hog_descriptor_size(p)));
  for (int by = 0; by < window_blocks_y(p); ++by) {
    const float* row = m.at(0, by);
    d.insert(d.end(), row, row + static_cast<std::size_t>(window_blocks_x(p)) * m.dim);
  }
  return d;
}

double LinearSvm::decision_value(const float* x) const {
  return bias + dot(weights.data(), x, static_cast<int>(weights.size()));
}

int component_count(const HogSvmModel& model) { return 1 + static_cast<int>(model.extra_components.size()); }

double descriptor_probability(const HogSvmModel& model, const float* x, int* best_component) {
  double best = model.platt.probability(model.svm.decision_value(x));
  int which = 0;
  for (std::size_t k = 0; k < model.extra_components.size(); ++k) {
    const HogSvmComponent& c = model.extra_components[k];
    const double p = c.platt.probability(c.svm.decision_value(x));
    if (p > best) {
      best = p;
      which = static_cast<int>(k) + 1;
    }
  }
  if (best_component) *best_component = which;
  return best;
}

Status validate(const LinearSvmOptions& o) {
  if (!(o.c > 0 && std::isfinite(o.c))) return bad("LinearSvmOptions.c", "> 0", o.c);
  if (!(o.positive_weight > 0 && std::isfinite(o.positive_weight))) {
    return bad("LinearSvmOptions.positive_weight", "> 0", o.positive_weight);
  }
  if (o.max_epochs < 1) return bad("LinearSvmOptions.max_epochs", ">= 1", o.max_epochs);
  if (!(o.tolerance > 0)) return bad("LinearSvmOptions.tolerance", "> 0", o.tolerance);
  return {};
}

Result<LinearSvm> train_linear_svm(const cv::Mat& x, const std::vector<int>& y, const LinearSvmOptions& o) {
  SURROUND_RETURN_IF_ERROR(validate(o));
  if (x.empty() || x.type() != CV_32F) return invalid_argument("train_linear_svm: features must be a non-empty CV_32F matrix");
  if (static_cast<int>(y.size()) != x.rows) {
    return invalid_argument("train_linear_svm: " + std::to_string(x.rows) + " rows but " + std::to_string(y.size()) + " labels");
  }
  long n_pos = 0;
  for (int v : y) {
    if (v != 1 && v != -1) return invalid_argument("train_linear_svm: labels must be +1 or -1");
    n_pos += v == 1;
  }
  if (n_pos == 0 || n_pos == x.rows) return invalid_argument("train_linear_svm: needs samples of both classes");
  cv::Mat xc = x.isContinuous() ? x : x.clone();
  const int n = xc.rows, d = xc.cols;
  // Dual coordinate descent for min_w 1/2 |w|^2 + sum_i C_i max(0, 1 - y_i (w x_i + b)), with b
  // the weight of a constant feature 1 (so b is regularised, as in LIBLINEAR).
  std::vector<double> w(static_cast<std::size_t>(d), 0.0);
  double b = 0;
  std::vector<double> alpha(static_cast<std::size_t>(n), 0.0), qii(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const float* xi = xc.ptr<float>(i);
    double s = 1.0;
    for (int k = 0; k < d; ++k) s += static_cast<double>(xi[k]) * xi[k];
    qii[static_cast<std::size_t>(i)] = s;
  }
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(o.seed);
  for (int epoch = 0; epoch < o.max_epochs; ++epoch) {
    std::shuffle(order.begin(), order.end(), rng);
    double max_pg = -1e300, min_pg = 1e300;
    for (int i : order) {
      const float* xi = xc.ptr<float>(i);
      const double yi = y[static_cast<std::size_t>(i)];
      const double ci = yi > 0 ? o.c * o.positive_weight : o.c;
      double wx = b;
      for (int k = 0; k < d; ++k) wx += w[static_cast<std::size_t>(k)] * xi[k];
      const double g = yi * wx - 1.0;
      double& a = alpha[static_cast<std::size_t>(i)];
      double pg = g;
      if (a <= 0) pg = std::min(g, 0.0);
      else if (a >= ci) pg = std::max(g, 0.0);
      max_pg = std::max(max_pg, pg);
      min_pg = std::min(min_pg, pg);
      if (std::fabs(pg) > 1e-12) {
        const double old = a;
        a = std::min(std::max(a - g / qii[static_cast<std::size_t>(i)], 0.0), ci);
        const double delta = (a - old) * yi;
        if (delta != 0) {
          for (int k = 0; k < d; ++k) w[static_cast<std::size_t>(k)] += delta * xi[k];
          b += delta;
        }
      }
    }
    if (max_pg - min_pg < o.tolerance) break;
  }
  LinearSvm svm;
  svm.weights.assign(w.begin(), w.end());
  svm.bias = b;
  return svm;
}

Status save_hog_svm_model(const HogSvmModel& m, const std::string& path) {
  SURROUND_RETURN_IF_ERROR(check_model(m));
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) return data_loss("save_hog_svm_model: cannot write '" + path + "'");
    fs << "format" << kFormat;
    const bool mixture = !m.extra_components.empty();
    fs << "format_version" << (mixture ? kMixtureFormatVersion : kFormatVersion);
    fs << "window_width_px" << m.hog.window_px.width << "window_height_px" << m.hog.window_px.height;
    fs << "cell_size_px" << m.hog.cell_size_px << "block_cells" << m.hog.block_cells;
    fs << "orientation_bins" << m.hog.orientation_bins << "block_clip" << m.hog.block_clip;
    if (!mixture) {
      fs << "bias" << m.svm.bias;
      fs << "weights" << cv::Mat(m.svm.weights, false).reshape(1, 1);
      fs << "platt_a" << m.platt.a << "platt_b" << m.platt.b;
    } else {
      fs << "components" << "[";
      auto write = [&](const LinearSvm& svm, const PlattSigmoid& platt) {
        fs << "{" << "bias" << svm.bias << "weights" << cv::Mat(svm.weights, false).reshape(1, 1);
        fs << "platt_a" << platt.a << "platt_b" << platt.b << "}";
      };
      write(m.svm, m.platt);
      for (const auto& c : m.extra_components) write(c.svm, c.platt);
      fs << "]";
    }
    fs << "box_left" << m.box.left << "box_top" << m.box.top << "box_width" << m.box.width << "box_height" << m.box.height;
    fs << "provenance" << m.provenance;
    fs.release();
  } catch (const cv::Exception& e) {
    return data_loss("save_hog_svm_model: cannot write '" + path + "': " + e.what());
  }
  return {};
}

bool is_hog_svm_model_file(const std::string& path) {
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) return false;
    const cv::FileNode f = fs["format"];
    return f.isString() && static_cast<std::string>(f) == kFormat;
  } catch (const cv::Exception&) {
    return false;
  }
}

Result<HogSvmModel> load_hog_svm_model(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return not_found("no model file at '" + path + "'");
  const std::string where = "HOG-SVM model '" + path + "': ";
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) return data_loss(where + "not a YAML/XML/JSON document");
    const cv::FileNode f = fs["format"];
    if (!f.isString() || static_cast<std::string>(f) != kFormat) {
      return data_loss(where + "key 'format' must be \"" + std::string(kFormat) + "\"");
    }
    auto number = [&](const char* key, double& out) -> Status {
      const cv::FileNode n = fs[key];
      if (n.empty() || !(n.isReal() || n.isInt())) return data_loss(where + "key '" + key + "' is missing or not a number");
      out = static_cast<double>(n);
      return {};
    };
    double version = 0;
    SURROUND_RETURN_IF_ERROR(number("format_version", version));
    if (version != kFormatVersion && version != kMixtureFormatVersion) {
      return data_loss(where + "format_version " + std::to_string(static_cast<int>(version)) +
                       " is not supported (this build reads versions " + std::to_string(kFormatVersion) + " and " +
                       std::to_string(kMixtureFormatVersion) + ")");
    }
    HogSvmModel m;
    double ww = 0, wh = 0, cell = 0, bc = 0, bins = 0;
    SURROUND_RETURN_IF_ERROR(number("window_width_px", ww));
    SURROUND_RETURN_IF_ERROR(number("window_height_px", wh));
    SURROUND_RETURN_IF_ERROR(number("cell_size_px", cell));
    SURROUND_RETURN_IF_ERROR(number("block_cells", bc));
    SURROUND_RETURN_IF_ERROR(number("orientation_bins", bins));
    SURROUND_RETURN_IF_ERROR(number("block_clip", m.hog.block_clip));
    m.hog.window_px = cv::Size(static_cast<int>(ww), static_cast<int>(wh));
    m.hog.cell_size_px = static_cast<int>(cell);
    m.hog.block_cells = static_cast<int>(bc);
    m.hog.orientation_bins = static_cast<int>(bins);
    if (const Status st = validate(m.hog); !st.ok()) return data_loss(where + st.message());
    const int n = hog_descriptor_size(m.hog);
    // One linear model's keys, at the top level (version 1) or in a map of "components" (version 2,
    // prefix "components[k]."): errors name the full key.
    auto read_linear = [&](const cv::FileNode& node, const std::string& prefix, LinearSvm& svm,
                           PlattSigmoid& platt) -> Status {
      auto num = [&](const char* key, double& out) -> Status {
        const cv::FileNode v = node[key];
        if (v.empty() || !(v.isReal() || v.isInt())) {
          return data_loss(where + "key '" + prefix + key + "' is missing or not a number");
        }
        out = static_cast<double>(v);
        return {};
      };
      SURROUND_RETURN_IF_ERROR(num("bias", svm.bias));
      cv::Mat w;
      node["weights"] >> w;
      if (w.empty() || w.total() != static_cast<std::size_t>(n) || w.channels() != 1) {
        return data_loss(where + "key '" + prefix + "weights' must be a matrix of " + std::to_string(n) +
                         " numbers for these HOG parameters (got " + std::to_string(w.total()) + ")");
      }
      w.convertTo(w, CV_32F);
      w = w.reshape(1, 1);
      svm.weights.assign(w.ptr<float>(0), w.ptr<float>(0) + n);
      SURROUND_RETURN_IF_ERROR(num("platt_a", platt.a));
      SURROUND_RETURN_IF_ERROR(num("platt_b", platt.b));
      // (Version 1 leaves this to check_model below, whose message it has always given.)
      if (!prefix.empty() && (!std::isfinite(svm.bias) || !std::isfinite(platt.a) || !std::isfinite(platt.b) || platt.a == 0)) {
        return data_loss(where + "keys '" + prefix + "bias', '" + prefix + "platt_a', '" + prefix +
                         "platt_b' must be finite and platt_a non-zero");
      }
      return {};
    };
    if (version == kFormatVersion) {
      SURROUND_RETURN_IF_ERROR(read_linear(fs.root(), "", m.svm, m.platt));
    } else {
      const cv::FileNode list = fs["components"];
      if (!list.isSeq() || list.size() < 2) {
        return data_loss(where + "key 'components' must be a sequence of at least 2 maps (format_version 2)");
      }
      for (int k = 0; k < static_cast<int>(list.size()); ++k) {
        const cv::FileNode c = list[k];
        const std::string prefix = "components[" + std::to_string(k) + "].";
        if (!c.isMap()) return data_loss(where + "key 'components[" + std::to_string(k) + "]' must be a map");
        if (k == 0) {
          SURROUND_RETURN_IF_ERROR(read_linear(c, prefix, m.svm, m.platt));
        } else {
          HogSvmComponent extra;
          SURROUND_RETURN_IF_ERROR(read_linear(c, prefix, extra.svm, extra.platt));
          m.extra_components.push_back(std::move(extra));
        }
      }
    }
    SURROUND_RETURN_IF_ERROR(number("box_left", m.box.left));
    SURROUND_RETURN_IF_ERROR(number("box_top", m.box.top));
    SURROUND_RETURN_IF_ERROR(number("box_width", m.box.width));
    SURROUND_RETURN_IF_ERROR(number("box_height", m.box.height));
    if (fs["provenance"].isString()) m.provenance = static_cast<std::string>(fs["provenance"]);
    if (const Status st = check_model(m); !st.ok()) return data_loss(where + st.message());
    return m;
  } catch (const cv::Exception& e) {
    return data_loss(where + "cannot be parsed as OpenCV FileStorage YAML/XML (a YAML model starts with "
                     "'%YAML:1.0'): " + e.msg);
  }
}

namespace {
Result<std::vector<ScoredWindow>> scan(const HogSvmModel& model, const cv::Mat& image, const DetectOptions& options,
                                       double min_probability, std::vector<LevelScratch>& scratch) {
  SURROUND_RETURN_IF_ERROR(validate(options));
  SURROUND_RETURN_IF_ERROR(check_model(model));
  if (image.empty()) return invalid_argument("detect: the image is empty");
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    return invalid_argument("detect: the image must be 8-bit BGR or grey, got type " + std::to_string(image.type()));
  }
  const cv::Rect whole(0, 0, image.cols, image.rows);
  const cv::Rect region = options.search_region.area() > 0 ? (options.search_region & whole) : whole;
  std::vector<ScoredWindow> out;
  const HogParams& p = model.hog;
  // Upsampled levels (window narrower than the model's) only inside the upsample region.
  const cv::Rect up_region = options.upsample_region.area() > 0 ? (options.upsample_region & region) : cv::Rect();
  if (up_region.area() > 0 && options.min_width_px * kMaxUpsampling < p.window_px.width) {
    std::ostringstream m;
    m << "DetectOptions.min_width_px = " << options.min_width_px << " with an upsample_region needs up to "
      << static_cast<double>(p.window_px.width) / options.min_width_px << "x upsampling; it must be >= "
      << (p.window_px.width + kMaxUpsampling - 1) / kMaxUpsampling << " px for this model's " << p.window_px.width
      << " px window (at most " << kMaxUpsampling << "x)";
    return invalid_argument(m.str());
  }
  const bool fits = region.width >= p.window_px.width && region.height >= p.window_px.height;
  if (!fits && up_region.area() == 0) return out;

  // Pyramid scales: window width = window_px.width * scale, from max(min_width, window) (or from
  // min_width on the upsample region) up to max_width (or the region), step scale_factor. A level
  // with scale < 1 is an upsampled copy of the upsample region only.
  struct Level {
    double scale;
    bool upsampled;
  };
  std::vector<Level> levels;
  const double window_w = p.window_px.width;
  const double min_scale = std::max(1.0, options.min_width_px / window_w);
  const double fit_scale = std::min(region.width / window_w, static_cast<double>(region.height) / p.window_px.height);
  const double max_scale =
      options.max_width_px > 0 ? std::min(fit_scale, options.max_width_px / window_w) : fit_scale;
  if (up_region.area() > 0) {
    // Below scale 1, same geometric step, counted down from 1 so the plain levels are unchanged.
    const double up_fit = std::min(up_region.width / window_w, static_cast<double>(up_region.height) / p.window_px.height);
    const double up_min = options.min_width_px / window_w;
    const double up_max = std::min(1.0, options.max_width_px > 0 ? options.max_width_px / window_w : 1.0);
    std::vector<double> small;
    for (double s = 1.0 / options.scale_factor; s >= up_min - 1e-9; s /= options.scale_factor) {
      if (s <= up_fit + 1e-9 && s <= up_max + 1e-9) small.push_back(s);
    }
    for (auto it = small.rbegin(); it != small.rend(); ++it) levels.push_back({*it, true});
  }
  if (fits) {
    for (double s = min_scale; s <= max_scale + 1e-9; s *= options.scale_factor) levels.push_back({s, false});
  }
  if (levels.empty()) return out;
  const cv::Mat grey = fits ? to_grey(image(region)) : cv::Mat();
  const cv::Mat grey_up = up_region.area() > 0 ? to_grey(image(up_region)) : cv::Mat();

  // Decision value at min_probability: Platt is monotone, so compare f instead of p.
  const double p_min = std::clamp(min_probability, 1e-9, 1.0 - 1e-9);
  const double f_min = model.platt.decision_value_at(p_min);
  const bool larger_is_better = model.platt.a < 0;
  // The other components of a view mixture, each with its own threshold on its own f.
  struct Extra {
    const HogSvmComponent* c;
    double f_min;
    bool larger_is_better;
  };
  std::vector<Extra> extras;
  for (const auto& c : model.extra_components) extras.push_back({&c, c.platt.decision_value_at(p_min), c.platt.a < 0});

  std::vector<std::vector<ScoredWindow>> per_level(levels.size());
  if (scratch.size() < levels.size()) scratch.resize(levels.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(levels.size())), [&](const cv::Range& range) {
    for (int li = range.start; li < range.end; ++li) {
      const Level& lv = levels[static_cast<std::size_t>(li)];
      const double s = lv.scale;
      const cv::Mat& src = lv.upsampled ? grey_up : grey;
      const cv::Rect& src_rect = lv.upsampled ? up_region : region;
      LevelScratch& sc = scratch[static_cast<std::size_t>(li)];
      cv::Mat level;
      const cv::Size size(static_cast<int>(src.cols / s), static_cast<int>(src.rows / s));
      if (size.width < p.window_px.width || size.height < p.window_px.height) continue;
      if (size == src.size()) {
        level = src;
      } else {
        cv::resize(src, sc.level, size, 0, 0, cv::INTER_LINEAR);
        level = sc.level;
      }
      const double sx = static_cast<double>(src.cols) / size.width, sy = static_cast<double>(src.rows) / size.height;
      // Pad by whole cells so the cell grid stays aligned with the unpadded level.
      const int pad_px = p.cell_size_px * static_cast<int>(std::lround(options.edge_pad_fraction * p.window_px.width / p.cell_size_px));
      const int pad_left = src_rect.x == 0 ? pad_px : 0;
      const int pad_right = src_rect.x + src_rect.width == image.cols ? pad_px : 0;
      if (pad_left > 0 || pad_right > 0) {
        cv::copyMakeBorder(level, sc.padded, 0, 0, pad_left, pad_right, cv::BORDER_REPLICATE);
        level = sc.padded;
      }
      compute_blocks(level, p, sc);
      const BlockMap& m = sc.blocks;
      const int wbx = window_blocks_x(p), wby = window_blocks_y(p);
      auto& found = per_level[static_cast<std::size_t>(li)];
      for (int by = 0; by + wby <= m.blocks_y; ++by) {
        for (int bx = 0; bx + wbx <= m.blocks_x; ++bx) {
          const double f = window_score(m, bx, by, p, model.svm);
          double best_f = f, best_p = -1;
          if (!(larger_is_better ? f < f_min : f > f_min)) best_p = model.platt.probability(f);
          for (const Extra& e : extras) {
            const double fk = window_score(m, bx, by, p, e.c->svm);
            if (e.larger_is_better ? fk < e.f_min : fk > e.f_min) continue;
            const double pk = e.c->platt.probability(fk);
            if (pk > best_p) {
              best_p = pk;
              best_f = fk;
            }
          }
          if (best_p < 0) continue;
          ScoredWindow w;
          w.window_px = cv::Rect2d(src_rect.x + (bx * p.cell_size_px - pad_left) * sx, src_rect.y + by * p.cell_size_px * sy,
                                   p.window_px.width * sx, p.window_px.height * sy);
          w.decision_value = best_f;
          w.probability = best_p;
          found.push_back(w);
        }
      }
    }
  });
  for (auto& v : per_level) out.insert(out.end(), v.begin(), v.end());
  return out;
}
}  // namespace

Result<std::vector<ScoredWindow>> scan_windows(const HogSvmModel& model, const cv::Mat& image, const DetectOptions& options,
                                               double min_probability) {
  std::vector<LevelScratch> scratch;
  return scan(model, image, options, min_probability, scratch);
}

std::unique_ptr<VehicleDetector> create_hog_svm_detector(HogSvmModel model) {
  return std::make_unique<HogSvmDetector>(std::move(model));
}

}  // namespace surround::detect
