// View mixture of HOG-SVM components (issue 5, session 6): the seeded k-means that splits the
// positives into view clusters, the max-of-components window score, the format_version 2 model
// file and that version-1 files still load and score as before. Hermetic: everything made here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "surround/detect/hog_svm_detector.hpp"
#include "surround/detect/view_clusters.hpp"

namespace surround::detect {
namespace {

namespace fs = std::filesystem;

fs::path temp_path(const std::string& name) {
  return fs::temp_directory_path() / ("surround_view_mixture_test_" + std::to_string(::getpid()) + "_" + name);
}

// Two groups of 5-D points around (+3, 0, ...) and (-3, 0, ...), sd 0.5: separable. Group of row i = i % 3 == 0.
cv::Mat two_groups(std::vector<int>& group, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.5f);
  const int n = 150;
  cv::Mat x(n, 5, CV_32F);
  group.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    group[i] = i % 3 == 0 ? 1 : 0;
    for (int j = 0; j < 5; ++j) x.at<float>(i, j) = noise(rng);
    x.at<float>(i, 0) += group[i] == 1 ? -3.0f : 3.0f;
  }
  return x;
}

TEST(KMeansCluster, SeparatesTwoSeparableGroupsLargestFirst) {
  std::vector<int> group;
  const cv::Mat x = two_groups(group, 7);
  KMeansOptions o;
  o.k = 2;
  o.seed = 3;
  auto r = kmeans_cluster(x, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ASSERT_EQ(r->centres.rows, 2);
  // Clusters renumbered by size: the 100-point group (0) is cluster 0, the 50-point group cluster 1.
  EXPECT_EQ(r->sizes, (std::vector<int>{100, 50}));
  for (int i = 0; i < x.rows; ++i) {
    EXPECT_EQ(r->assignment[static_cast<std::size_t>(i)], group[static_cast<std::size_t>(i)]) << "row " << i;
    EXPECT_EQ(nearest_centre(r->centres, x.ptr<float>(i)), r->assignment[static_cast<std::size_t>(i)]);
  }
  EXPECT_NEAR(r->centres.at<float>(0, 0), 3.0f, 0.3f);
  EXPECT_NEAR(r->centres.at<float>(1, 0), -3.0f, 0.3f);
  // Seeded: the same seed gives the same clusters; every seed finds these two groups.
  for (unsigned seed : {1u, 2u, 3u, 11u}) {
    o.seed = seed;
    auto again = kmeans_cluster(x, o);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->assignment, r->assignment) << "seed " << seed;
  }
}

TEST(KMeansCluster, OneClusterIsTheMeanAndBadOptionsNameTheField) {
  std::vector<int> group;
  const cv::Mat x = two_groups(group, 8);
  KMeansOptions o;
  o.k = 1;
  auto r = kmeans_cluster(x, o);
  ASSERT_TRUE(r.ok());
  cv::Mat mean;
  cv::reduce(x, mean, 0, cv::REDUCE_AVG);
  EXPECT_NEAR(r->centres.at<float>(0, 0), mean.at<float>(0, 0), 1e-4);
  o.k = 0;
  const Status zero = kmeans_cluster(x, o).status();
  EXPECT_EQ(zero.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(zero.message().find("KMeansOptions.k"), std::string::npos) << zero.message();
  o.k = 200;  // more clusters than the 150 samples
  const Status many = kmeans_cluster(x, o).status();
  EXPECT_EQ(many.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(many.message().find("150 samples"), std::string::npos) << many.message();
}

// A model on the default 96x72 HOG with seeded random weights (any weights serve: the test is
// about how the components combine, not about vehicles).
LinearSvm random_svm(unsigned seed, double bias) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> w(0.0f, 0.05f);
  LinearSvm s;
  s.weights.resize(static_cast<std::size_t>(hog_descriptor_size(HogParams{})));
  for (float& v : s.weights) v = w(rng);
  s.bias = bias;
  return s;
}

HogSvmModel two_component_model() {
  HogSvmModel m;
  m.svm = random_svm(1, -0.5);
  m.platt = {-2.0, 0.3};
  m.extra_components.push_back({random_svm(2, -0.2), {-1.5, -0.4}});
  m.provenance = "view_mixture_test";
  return m;
}

cv::Mat textured_scene(unsigned seed) {
  std::mt19937 rng(seed);
  cv::Mat image(200, 260, CV_8UC3);
  cv::randu(image, 0, 255);
  cv::GaussianBlur(image, image, {5, 5}, 1.5);
  std::uniform_int_distribution<int> ux(0, 259), uy(0, 199), uc(0, 255);
  for (int i = 0; i < 12; ++i) cv::rectangle(image, {ux(rng), uy(rng)}, {ux(rng), uy(rng)}, cv::Scalar::all(uc(rng)), 2);
  return image;
}

TEST(HogSvmMixture, WindowScoreIsTheMaxOfTheComponentsProbabilities) {
  const HogSvmModel mix = two_component_model();
  HogSvmModel only0 = mix;
  only0.extra_components.clear();
  HogSvmModel only1 = mix;
  only1.extra_components.clear();
  only1.svm = mix.extra_components[0].svm;
  only1.platt = mix.extra_components[0].platt;
  ASSERT_EQ(component_count(mix), 2);
  const cv::Mat scene = textured_scene(4);
  DetectOptions o;
  // The lowest threshold: every window is reported by all three scans, in the same order.
  auto a = scan_windows(mix, scene, o, 1e-12);
  auto b0 = scan_windows(only0, scene, o, 1e-12);
  auto b1 = scan_windows(only1, scene, o, 1e-12);
  ASSERT_TRUE(a.ok() && b0.ok() && b1.ok()) << a.status().message();
  ASSERT_GT(a->size(), 50u);
  ASSERT_EQ(a->size(), b0->size());
  ASSERT_EQ(a->size(), b1->size());
  int from_second = 0;
  for (std::size_t i = 0; i < a->size(); ++i) {
    ASSERT_EQ((*a)[i].window_px, (*b0)[i].window_px);
    const double p0 = (*b0)[i].probability, p1 = (*b1)[i].probability;
    EXPECT_DOUBLE_EQ((*a)[i].probability, std::max(p0, p1)) << "window " << i;
    EXPECT_DOUBLE_EQ((*a)[i].decision_value, p1 > p0 ? (*b1)[i].decision_value : (*b0)[i].decision_value);
    from_second += p1 > p0;
  }
  // Both components win somewhere, so the max is really taken over two.
  EXPECT_GT(from_second, 0);
  EXPECT_LT(from_second, static_cast<int>(a->size()));
  // A threshold keeps exactly the windows whose max passes it.
  auto kept = scan_windows(mix, scene, o, 0.4);
  ASSERT_TRUE(kept.ok());
  const auto expected = std::count_if(a->begin(), a->end(), [](const ScoredWindow& w) { return w.probability >= 0.4; });
  EXPECT_EQ(static_cast<long>(kept->size()), static_cast<long>(expected));

  // descriptor_probability: the same max on one crop's descriptor.
  auto d = hog_descriptor(scene(cv::Rect(10, 20, 96, 72)), mix.hog);
  ASSERT_TRUE(d.ok());
  const double q0 = mix.platt.probability(mix.svm.decision_value(d->data()));
  const double q1 = mix.extra_components[0].platt.probability(mix.extra_components[0].svm.decision_value(d->data()));
  int best = -1;
  EXPECT_DOUBLE_EQ(descriptor_probability(mix, d->data(), &best), std::max(q0, q1));
  EXPECT_EQ(best, q1 > q0 ? 1 : 0);
  EXPECT_DOUBLE_EQ(descriptor_probability(only0, d->data()), q0);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(HogSvmMixture, FileRoundTripIsVersionTwoWithIdenticalScores) {
  const HogSvmModel mix = two_component_model();
  const fs::path p = temp_path("mix.yml");
  ASSERT_TRUE(save_hog_svm_model(mix, p.string()).ok());
  const std::string text = read_text(p);
  EXPECT_NE(text.find("format_version: 2"), std::string::npos);
  EXPECT_NE(text.find("components:"), std::string::npos);
  auto loaded = load_detector(p.string());
  auto model = load_hog_svm_model(p.string());
  fs::remove(p);
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  ASSERT_TRUE(model.ok()) << model.status().message();
  ASSERT_EQ(component_count(*model), 2);
  EXPECT_EQ(model->extra_components[0].svm.weights, mix.extra_components[0].svm.weights);
  EXPECT_EQ(model->extra_components[0].platt.b, mix.extra_components[0].platt.b);
  const cv::Mat scene = textured_scene(5);
  DetectOptions o;
  o.score_threshold = 0.3;
  auto a = create_hog_svm_detector(mix)->detect(scene, o);
  auto b = (*loaded)->detect(scene, o);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_GT(a->size(), 0u);
  ASSERT_EQ(a->size(), b->size());
  for (std::size_t i = 0; i < a->size(); ++i) EXPECT_EQ((*a)[i].score, (*b)[i].score);
}

// A version-1 file as the trainer has always written it (window 16x16, 8 px cells: one block of 16
// weights), by hand, so the test does not depend on this build's writer.
constexpr const char* kVersionOneFile =
    "%YAML:1.0\n---\nformat: surround-hog-svm\nformat_version: 1\nwindow_width_px: 16\nwindow_height_px: 16\n"
    "cell_size_px: 8\nblock_cells: 2\norientation_bins: 4\nblock_clip: 0.2\nbias: -0.25\n"
    "weights: !!opencv-matrix\n   rows: 1\n   cols: 16\n   dt: f\n"
    "   data: [ 0.5, -0.25, 0.125, 1., -1., 0.75, 0., 0.25, -0.5, 0.5, 0.0625, -0.125, 2., -2., 0.375, 1.5 ]\n"
    "platt_a: -1.75\nplatt_b: 0.5\nbox_left: 0.\nbox_top: 0.\nbox_width: 1.\nbox_height: 1.\nprovenance: hand-written\n";

TEST(HogSvmModelFile, VersionOneFileLoadsAndScoresAsBefore) {
  const fs::path p = temp_path("v1.yml");
  std::ofstream(p) << kVersionOneFile;
  auto m = load_hog_svm_model(p.string());
  fs::remove(p);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(component_count(*m), 1);
  EXPECT_TRUE(m->extra_components.empty());
  ASSERT_EQ(m->svm.weights.size(), 16u);
  EXPECT_EQ(m->svm.weights[3], 1.0f);
  EXPECT_EQ(m->svm.weights[15], 1.5f);
  EXPECT_EQ(m->svm.bias, -0.25);
  EXPECT_EQ(m->platt.a, -1.75);
  EXPECT_EQ(m->platt.b, 0.5);
  // Scores: Platt(bias + w . x) of the crop's descriptor, exactly.
  cv::Mat crop(16, 16, CV_8UC1);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) crop.at<unsigned char>(y, x) = static_cast<unsigned char>((x * 13 + y * 7) % 256);
  auto d = hog_descriptor(crop, m->hog);
  ASSERT_TRUE(d.ok());
  double f = -0.25;
  for (int i = 0; i < 16; ++i) f += static_cast<double>(m->svm.weights[static_cast<std::size_t>(i)]) * (*d)[static_cast<std::size_t>(i)];
  EXPECT_NEAR(descriptor_probability(*m, d->data()), 1.0 / (1.0 + std::exp(-1.75 * f + 0.5)), 1e-6);
  DetectOptions o;
  o.min_width_px = 16;
  auto w = scan_windows(*m, crop, o, 1e-12);
  ASSERT_TRUE(w.ok()) << w.status().message();
  const auto at_origin = std::find_if(w->begin(), w->end(), [](const ScoredWindow& s) { return s.window_px == cv::Rect2d(0, 0, 16, 16); });
  ASSERT_NE(at_origin, w->end());
  EXPECT_NEAR(at_origin->probability, 1.0 / (1.0 + std::exp(-1.75 * f + 0.5)), 1e-6);
  // A one-component model is still written as version 1 with the top-level keys.
  const fs::path q = temp_path("v1_again.yml");
  ASSERT_TRUE(save_hog_svm_model(*m, q.string()).ok());
  const std::string text = read_text(q);
  fs::remove(q);
  EXPECT_NE(text.find("format_version: 1\n"), std::string::npos);
  EXPECT_NE(text.find("\nbias: "), std::string::npos);
  EXPECT_EQ(text.find("components"), std::string::npos);
}

// Saves the two-component model, applies `edit` to the text and loads it.
Status load_edited_mixture(const std::function<std::string(std::string)>& edit) {
  const fs::path p = temp_path("mix_edited.yml");
  EXPECT_TRUE(save_hog_svm_model(two_component_model(), p.string()).ok());
  const std::string text = edit(read_text(p));
  std::ofstream(p) << text;
  const Status st = load_detector(p.string()).status();
  fs::remove(p);
  return st;
}

// Removes the n-th (0-based) line starting with `key` (after indentation).
std::string drop_nth(std::string text, const std::string& key, int n) {
  std::size_t at = 0;
  for (int seen = 0;; ++seen) {
    at = text.find(key, at);
    if (at == std::string::npos) return text;
    if (seen == n) break;
    at += key.size();
  }
  const std::size_t start = text.rfind('\n', at) + 1;
  const std::size_t end = text.find('\n', at);
  return text.erase(start, end - start + 1);
}

TEST(HogSvmModelFile, MalformedMixtureIsDataLossNamingTheKey) {
  const Status no_platt = load_edited_mixture([](std::string t) { return drop_nth(t, "platt_a:", 1); });
  EXPECT_EQ(no_platt.code(), StatusCode::kDataLoss);
  EXPECT_NE(no_platt.message().find("'components[1].platt_a'"), std::string::npos) << no_platt.message();

  const Status no_bias = load_edited_mixture([](std::string t) { return drop_nth(t, "bias:", 0); });
  EXPECT_EQ(no_bias.code(), StatusCode::kDataLoss);
  EXPECT_NE(no_bias.message().find("'components[0].bias'"), std::string::npos) << no_bias.message();

  // Weights of component 1 missing: the key and the expected count are named.
  const Status short_w = load_edited_mixture([](std::string t) {
    const std::size_t second = t.find("weights:", t.find("weights:") + 1);
    return second == std::string::npos ? t : t.replace(second, 8, "weightz:");
  });
  EXPECT_EQ(short_w.code(), StatusCode::kDataLoss);
  EXPECT_NE(short_w.message().find("components[1].weights"), std::string::npos) << short_w.message();

  const Status no_list = load_edited_mixture([](std::string t) {
    const std::size_t at = t.find("components:");
    return at == std::string::npos ? t : t.replace(at, 11, "parts:");
  });
  EXPECT_EQ(no_list.code(), StatusCode::kDataLoss);
  EXPECT_NE(no_list.message().find("'components'"), std::string::npos) << no_list.message();

  const Status zero_a = load_edited_mixture([](std::string t) {
    std::size_t at = t.find("platt_a:", t.find("platt_a:") + 1);
    const std::size_t end = t.find('\n', at);
    return t.replace(at, end - at, "platt_a: 0.");
  });
  EXPECT_EQ(zero_a.code(), StatusCode::kDataLoss);
  EXPECT_NE(zero_a.message().find("components[1].platt_a"), std::string::npos) << zero_a.message();
}

}  // namespace
}  // namespace surround::detect
