// Seeded k-means (k-means++ then Lloyd) for the view clusters of the HOG-SVM mixture.
#include "surround/detect/view_clusters.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <opencv2/core/utility.hpp>
#include <random>
#include <string>

namespace surround::detect {
namespace {

double squared_distance(const float* a, const float* b, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) {
    const double d = static_cast<double>(a[i]) - b[i];
    s += d * d;
  }
  return s;
}

}  // namespace

Status validate(const KMeansOptions& o) {
  if (o.k < 1) return invalid_argument("KMeansOptions.k = " + std::to_string(o.k) + " is out of range; it must be >= 1");
  if (o.max_iterations < 1) {
    return invalid_argument("KMeansOptions.max_iterations = " + std::to_string(o.max_iterations) +
                            " is out of range; it must be >= 1");
  }
  return {};
}

int nearest_centre(const cv::Mat& centres, const float* x) {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (int c = 0; c < centres.rows; ++c) {
    const double d = squared_distance(centres.ptr<float>(c), x, centres.cols);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

Result<KMeansResult> kmeans_cluster(const cv::Mat& x, const KMeansOptions& o) {
  SURROUND_RETURN_IF_ERROR(validate(o));
  if (x.empty() || x.type() != CV_32F || x.channels() != 1) {
    return invalid_argument("kmeans_cluster: samples must be a non-empty one-channel CV_32F matrix");
  }
  if (x.rows < o.k) {
    return invalid_argument("kmeans_cluster: " + std::to_string(x.rows) + " samples for KMeansOptions.k = " +
                            std::to_string(o.k) + " clusters");
  }
  const int n = x.rows, d = x.cols, k = o.k;
  std::mt19937 rng(o.seed);
  cv::Mat centres(k, d, CV_32F);
  // k-means++: the first centre uniformly, each next with probability ~ squared distance.
  std::vector<double> d2(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  int pick = std::uniform_int_distribution<int>(0, n - 1)(rng);
  x.row(pick).copyTo(centres.row(0));
  for (int c = 1; c < k; ++c) {
    double total = 0;
    for (int i = 0; i < n; ++i) {
      d2[static_cast<std::size_t>(i)] =
          std::min(d2[static_cast<std::size_t>(i)], squared_distance(x.ptr<float>(i), centres.ptr<float>(c - 1), d));
      total += d2[static_cast<std::size_t>(i)];
    }
    if (total <= 0) {
      pick = (pick + 1) % n;  // every sample sits on a centre: any other row
    } else {
      double r = std::uniform_real_distribution<double>(0.0, total)(rng);
      pick = n - 1;
      for (int i = 0; i < n; ++i) {
        r -= d2[static_cast<std::size_t>(i)];
        if (r < 0) {
          pick = i;
          break;
        }
      }
    }
    x.row(pick).copyTo(centres.row(c));
  }

  KMeansResult out;
  out.assignment.assign(static_cast<std::size_t>(n), -1);
  std::vector<double> dist(static_cast<std::size_t>(n), 0.0);
  for (int it = 0; it < o.max_iterations; ++it) {
    std::vector<char> moved(static_cast<std::size_t>(n), 0);
    cv::parallel_for_(cv::Range(0, n), [&](const cv::Range& r) {
      for (int i = r.start; i < r.end; ++i) {
        const int c = nearest_centre(centres, x.ptr<float>(i));
        dist[static_cast<std::size_t>(i)] = squared_distance(x.ptr<float>(i), centres.ptr<float>(c), d);
        moved[static_cast<std::size_t>(i)] = c != out.assignment[static_cast<std::size_t>(i)];
        out.assignment[static_cast<std::size_t>(i)] = c;
      }
    });
    out.iterations = it + 1;
    const bool any_moved = std::any_of(moved.begin(), moved.end(), [](char m) { return m != 0; });
    // New centres: the means; an empty cluster takes the sample farthest from its own centre.
    cv::Mat sums = cv::Mat::zeros(k, d, CV_64F);
    std::vector<int> count(static_cast<std::size_t>(k), 0);
    for (int i = 0; i < n; ++i) {
      const int c = out.assignment[static_cast<std::size_t>(i)];
      const float* xi = x.ptr<float>(i);
      double* s = sums.ptr<double>(c);
      for (int j = 0; j < d; ++j) s[j] += xi[j];
      ++count[static_cast<std::size_t>(c)];
    }
    bool reseeded = false;
    for (int c = 0; c < k; ++c) {
      if (count[static_cast<std::size_t>(c)] == 0) {
        const auto far = std::max_element(dist.begin(), dist.end()) - dist.begin();
        x.row(static_cast<int>(far)).copyTo(centres.row(c));
        dist[static_cast<std::size_t>(far)] = 0;
        reseeded = true;
        continue;
      }
      const double* s = sums.ptr<double>(c);
      float* m = centres.ptr<float>(c);
      for (int j = 0; j < d; ++j) m[j] = static_cast<float>(s[j] / count[static_cast<std::size_t>(c)]);
    }
    if (!any_moved && !reseeded) break;
  }
  // Final assignment to the final centres, then renumber by size (largest first, ties by index).
  for (int i = 0; i < n; ++i) out.assignment[static_cast<std::size_t>(i)] = nearest_centre(centres, x.ptr<float>(i));
  std::vector<int> size(static_cast<std::size_t>(k), 0);
  for (int c : out.assignment) ++size[static_cast<std::size_t>(c)];
  std::vector<int> order(static_cast<std::size_t>(k));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return size[static_cast<std::size_t>(a)] > size[static_cast<std::size_t>(b)]; });
  std::vector<int> rank(static_cast<std::size_t>(k));
  for (int r = 0; r < k; ++r) rank[static_cast<std::size_t>(order[static_cast<std::size_t>(r)])] = r;
  out.centres = cv::Mat(k, d, CV_32F);
  out.sizes.assign(static_cast<std::size_t>(k), 0);
  for (int r = 0; r < k; ++r) {
    centres.row(order[static_cast<std::size_t>(r)]).copyTo(out.centres.row(r));
    out.sizes[static_cast<std::size_t>(r)] = size[static_cast<std::size_t>(order[static_cast<std::size_t>(r)])];
  }
  out.inertia = 0;
  for (int i = 0; i < n; ++i) {
    int& a = out.assignment[static_cast<std::size_t>(i)];
    a = rank[static_cast<std::size_t>(a)];
    out.inertia += squared_distance(x.ptr<float>(i), out.centres.ptr<float>(a), d);
  }
  return out;
}

}  // namespace surround::detect
