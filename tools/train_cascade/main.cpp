// surround-train-cascade: trains a Haar-AdaBoost vehicle cascade (core/detect/cascade_trainer.hpp)
// from folders of crops and vehicle-free regions of annotated video frames, and writes OpenCV's
// cascade XML (load it with surround-detect --model or cv::CascadeClassifier).
//
//   surround-train-cascade --pos ../shared/data/vehicles-64/vehicles --neg ../shared/data/vehicles-64/non-vehicles
//       --window 24x18 --stages 15 --work-dir /tmp/cascade-work --out haar_vehicle.xml
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "surround/detect/cascade_trainer.hpp"
#include "surround/detect/training_samples.hpp"
#include "tool_support.hpp"

using namespace surround;
using namespace surround::detect;
using surround::tools::parse_double;
using surround::tools::parse_long;
using surround::tools::split_nonempty;

namespace {

constexpr const char* kUsage =
    "usage: surround-train-cascade --pos DIR [--pos DIR ...] (--neg DIR[:PREFIX] ... | --neg-video VIDEO --neg-gt GT)\n"
    "                              --out FILE [options]\n"
    "\n"
    "Trains a Haar-AdaBoost cascade of boosted stumps and writes OpenCV's cascade XML.\n"
    "Samples (loaded with core/detect training_samples):\n"
    "  --pos DIR              positive crops (every image under DIR, recursively); repeatable. Each crop is\n"
    "                         cut to the window's aspect around its centre and resized to the window\n"
    "  --neg DIR[:PREFIX]     negative images, scanned whole at every scale; PREFIX keeps only files whose\n"
    "                         name starts with it (e.g. uiuc-cars/TrainImages:neg-); repeatable\n"
    "  --neg-video VIDEO      a video whose vehicle-free regions give negatives (with --neg-gt); repeatable\n"
    "  --neg-gt GT            MOTChallenge ground truth of that video (boxes interpolated between annotated\n"
    "                         frames; don't-care boxes avoided too)\n"
    "  --neg-frames LIST      1-based frames of that video to use, comma-separated (default: the annotated ones)\n"
    "  --mirror               add the mirror image of every training positive\n"
    "Validation split (by folder or by blocks of file numbers, never at random):\n"
    "  --validation-groups G  comma-separated folders held out (e.g. GTI_MiddleClose)\n"
    "  --validation-block N   cut each folder into blocks of N file numbers ...\n"
    "  --validation-every K   ... and hold out every K-th block (offset --validation-offset, default 0)\n"
    "Training (defaults: Table 4.8 of the seed):\n"
    "  --window WxH           sample size [px], default 24x18\n"
    "  --stages N             default 15\n"
    "  --min-hit-rate R       per stage, default 0.995\n"
    "  --max-false-alarm R    per stage, default 0.5\n"
    "  --boost gentle|discrete  default gentle\n"
    "  --max-weak N           stumps per stage at most, default 100\n"
    "  --num-neg N            negatives per stage, default 0 = as many as positives\n"
    "  --min-neg N            stop when fewer negative windows pass the cascade, default 100\n"
    "  --max-features N       a seeded random subset of the feature pool, default 0 = all\n"
    "  --weight-trim R        AdaBoost weight trimming, default 0.95\n"
    "  --scan-stride PX       bootstrapping scan step [px], default 4\n"
    "  --scan-scale F         bootstrapping scan scale step, default 1.25\n"
    "  --threads N            default 2\n"
    "  --seed N               default 1\n"
    "  --work-dir DIR         save the cascade after every stage; rerun with the same DIR to resume\n"
    "  --out FILE             the cascade XML\n"
    "  --help                 this text\n";

int fail(const std::string& m) {
  std::cerr << "surround-train-cascade: " << m << "\n";
  return 2;
}

// The crop cut to the window's aspect around its centre, grey, resized to the window.
cv::Mat to_window(const cv::Mat& crop, cv::Size win) {
  cv::Mat grey;
  if (crop.channels() == 3) {
    cv::cvtColor(crop, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = crop;
  }
  const double aspect = static_cast<double>(win.width) / win.height;
  cv::Rect r(0, 0, grey.cols, grey.rows);
  if (static_cast<double>(grey.cols) / grey.rows > aspect) {
    r.width = static_cast<int>(std::lround(grey.rows * aspect));
    r.x = (grey.cols - r.width) / 2;
  } else {
    r.height = static_cast<int>(std::lround(grey.cols / aspect));
    r.y = (grey.rows - r.height) / 2;
  }
  cv::Mat out;
  cv::resize(grey(r), out, win, 0, 0, cv::INTER_AREA);
  return out;
}

cv::Mat to_grey(const cv::Mat& m) {
  if (m.channels() == 1) return m;
  cv::Mat g;
  cv::cvtColor(m, g, cv::COLOR_BGR2GRAY);
  return g;
}

struct NegVideo {
  std::string video, gt;
  std::vector<int> frames;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> pos_dirs, neg_dirs;
  std::vector<NegVideo> neg_videos;
  std::string out, work_dir;
  bool mirror = false;
  SplitOptions split_options;
  CascadeTrainerParams p;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (a == "--mirror") {
      mirror = true;
      continue;
    }
    if (i + 1 >= argc) return fail(a + " needs a value (see --help)");
    const std::string v = argv[++i];
    const auto whole = [&](long lo, long hi, int& dst) -> bool {
      const auto n = parse_long(v);
      if (!n || *n < lo || *n > hi) return false;
      dst = static_cast<int>(*n);
      return true;
    };
    const auto real = [&](double& dst) -> bool {
      const auto d = parse_double(v);
      if (!d) return false;
      dst = *d;
      return true;
    };
    bool ok = true;
    if (a == "--pos") {
      pos_dirs.push_back(v);
    } else if (a == "--neg") {
      neg_dirs.push_back(v);
    } else if (a == "--neg-video") {
      neg_videos.push_back({v, "", {}});
    } else if (a == "--neg-gt") {
      if (neg_videos.empty()) return fail("--neg-gt must follow a --neg-video");
      neg_videos.back().gt = v;
    } else if (a == "--neg-frames") {
      if (neg_videos.empty()) return fail("--neg-frames must follow a --neg-video");
      for (const std::string& f : split_nonempty(v, ',')) {
        const auto n = parse_long(f);
        if (!n || *n < 1) return fail("--neg-frames: '" + f + "' is not a 1-based frame number");
        neg_videos.back().frames.push_back(static_cast<int>(*n));
      }
    } else if (a == "--validation-groups") {
      split_options.validation_groups = split_nonempty(v, ',');
    } else if (a == "--validation-block") {
      ok = whole(1, 100000000, split_options.block_size);
    } else if (a == "--validation-every") {
      ok = whole(1, 100000000, split_options.validation_every);
    } else if (a == "--validation-offset") {
      ok = whole(0, 100000000, split_options.validation_offset);
    } else if (a == "--window") {
      const auto wh = split_nonempty(v, 'x');
      const auto w = wh.size() == 2 ? parse_long(wh[0]) : std::nullopt;
      const auto h = wh.size() == 2 ? parse_long(wh[1]) : std::nullopt;
      if (!w || !h) return fail("--window: '" + v + "' is not WxH, e.g. 24x18");
      p.window_px = {static_cast<int>(*w), static_cast<int>(*h)};
    } else if (a == "--stages") {
      ok = whole(1, 1000, p.num_stages);
    } else if (a == "--min-hit-rate") {
      ok = real(p.min_hit_rate);
    } else if (a == "--max-false-alarm") {
      ok = real(p.max_false_alarm);
    } else if (a == "--boost") {
      if (v == "gentle") {
        p.boost_type = BoostType::kGentle;
      } else if (v == "discrete") {
        p.boost_type = BoostType::kDiscrete;
      } else {
        return fail("--boost: '" + v + "' is not gentle or discrete");
      }
    } else if (a == "--max-weak") {
      ok = whole(1, 100000, p.max_weak_per_stage);
    } else if (a == "--num-neg") {
      ok = whole(0, 100000000, p.num_negatives);
    } else if (a == "--min-neg") {
      ok = whole(1, 100000000, p.min_negatives);
    } else if (a == "--max-features") {
      ok = whole(0, 100000000, p.max_features);
    } else if (a == "--weight-trim") {
      ok = real(p.weight_trim_rate);
    } else if (a == "--scan-stride") {
      ok = whole(1, 1000, p.scan_stride_px);
    } else if (a == "--scan-scale") {
      ok = real(p.scan_scale_step);
    } else if (a == "--threads") {
      ok = whole(1, 1000, p.num_threads);
    } else if (a == "--seed") {
      long s = 0;
      const auto n = parse_long(v);
      ok = n && *n >= 0 && *n <= 4294967295L;
      if (ok) s = *n;
      p.seed = static_cast<unsigned>(s);
    } else if (a == "--work-dir") {
      work_dir = v;
    } else if (a == "--out") {
      out = v;
    } else {
      return fail("unknown flag " + a + " (see --help)");
    }
    if (!ok) return fail(a + ": bad value '" + v + "' (see --help)");
  }
  if (pos_dirs.empty()) return fail("no --pos given (see --help)");
  if (neg_dirs.empty() && neg_videos.empty()) return fail("no --neg or --neg-video given (see --help)");
  if (out.empty()) return fail("no --out given");
  for (const NegVideo& nv : neg_videos) {
    if (nv.gt.empty()) return fail("--neg-video " + nv.video + " needs --neg-gt");
  }
  if (Status s = validate(p); !s.ok()) return fail(s.message());
  if (Status s = validate(split_options); !s.ok()) return fail(s.message());

  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  CascadeTrainingSet train;
  std::vector<cv::Mat> val_pos, val_neg;
  FolderOptions fo;
  fo.grey = true;
  for (const std::string& d : pos_dirs) {
    Result<std::vector<LabelledCrop>> crops = load_image_folder(d, +1, fo);
    if (!crops.ok()) return fail(crops.status().message());
    Result<Split> sp = split_by_group(*crops, split_options);
    if (!sp.ok()) return fail(sp.status().message());
    for (const int i : sp->train) {
      train.positives.push_back(to_window((*crops)[i].image, p.window_px));
      if (mirror) {
        cv::Mat m;
        cv::flip(train.positives.back(), m, 1);
        train.positives.push_back(m);
      }
    }
    for (const int i : sp->validation) val_pos.push_back(to_window((*crops)[i].image, p.window_px));
    std::cerr << "positives " << d << ": " << sp->train.size() << " train, " << sp->validation.size()
              << " validation\n";
  }
  for (const std::string& spec : neg_dirs) {
    FolderOptions no = fo;
    std::string dir = spec;
    if (const auto colon = spec.rfind(':'); colon != std::string::npos) {
      dir = spec.substr(0, colon);
      no.name_prefix = spec.substr(colon + 1);
    }
    Result<std::vector<LabelledCrop>> crops = load_image_folder(dir, -1, no);
    if (!crops.ok()) return fail(crops.status().message());
    Result<Split> sp = split_by_group(*crops, split_options);
    if (!sp.ok()) return fail(sp.status().message());
    for (const int i : sp->train) {
      NegativeImage n;
      n.grey = to_grey((*crops)[i].image);
      n.name = (*crops)[i].file;
      train.negatives.push_back(std::move(n));
    }
    for (const int i : sp->validation) val_neg.push_back(to_window((*crops)[i].image, p.window_px));
    std::cerr << "negative images " << spec << ": " << sp->train.size() << " train, " << sp->validation.size()
              << " validation\n";
  }
  for (const NegVideo& nv : neg_videos) {
    Result<Annotations> ann = load_mot_annotations(nv.gt);
    if (!ann.ok()) return fail(ann.status().message());
    std::vector<int> frames = nv.frames;
    if (frames.empty()) {
      for (const auto& [f, boxes] : ann->frames) frames.push_back(f);
    }
    std::sort(frames.begin(), frames.end());
    const Status st = for_each_video_frame(nv.video, frames, [&](int frame, const cv::Mat& image) -> Status {
      NegativeImage n;
      n.grey = to_grey(image).clone();
      for (const AnnotatedBox& b : boxes_at(*ann, frame)) {
        n.vehicles_px.emplace_back(static_cast<int>(std::floor(b.box_px.x)), static_cast<int>(std::floor(b.box_px.y)),
                                   static_cast<int>(std::ceil(b.box_px.width)) + 1,
                                   static_cast<int>(std::ceil(b.box_px.height)) + 1);
      }
      n.name = nv.video + ":" + std::to_string(frame);
      train.negatives.push_back(std::move(n));
      return {};
    });
    if (!st.ok()) return fail(st.message());
    std::cerr << "negative frames " << nv.video << ": " << frames.size() << " frames (vehicle boxes avoided)\n";
  }
  std::cerr << "loaded in " << std::lround(elapsed()) << " s: " << train.positives.size() << " positives, "
            << train.negatives.size() << " negative images; validation " << val_pos.size() << " positives, "
            << val_neg.size() << " negative crops\n";

  Result<CascadeTrainingResult> r = train_cascade(train, p, work_dir, [&](const std::string& line) {
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "[%7.1f s] ", elapsed());
    std::cerr << stamp << line << "\n";
  });
  if (!r.ok()) return fail(r.status().message());
  if (Status s = write_cascade_xml(r->cascade, out); !s.ok()) return fail(s.message());
  int weak = 0;
  for (const CascadeStage& s : r->cascade.stages) weak += static_cast<int>(s.stumps.size());
  std::cout << "wrote " << out << ": " << r->cascade.stages.size() << " stages, " << weak << " stumps, "
            << r->cascade.features.size() << " features, " << r->resumed_stages << " stages resumed\n";
  if (!r->stop_reason.empty()) std::cout << "stopped early: " << r->stop_reason << "\n";
  const CascadeEvaluator ev(r->cascade);
  char line[256];
  std::snprintf(line, sizeof line,
                "training positives accepted %.4f; validation: hit rate %.4f on %zu positives, false alarm %.5f on %zu "
                "negative crops\n",
                acceptance_rate(ev, train.positives), acceptance_rate(ev, val_pos), val_pos.size(),
                acceptance_rate(ev, val_neg), val_neg.size());
  std::cout << line;
  std::snprintf(line, sizeof line, "training time %.1f min (this call)\n", elapsed() / 60.0);
  std::cout << line;
  return 0;
}
