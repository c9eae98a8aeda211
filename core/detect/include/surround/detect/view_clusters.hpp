// View clusters of positive training crops (issue 5, session 6): seeded k-means on their HOG
// descriptors, so that a view mixture (HogSvmModel::extra_components) can train one linear
// template per cluster, as the deformable-parts-model "components" do per viewpoint.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "surround/common/status.hpp"

namespace surround::detect {

struct KMeansOptions {
  int k = 2;                // clusters, >= 1
  int max_iterations = 50;  // Lloyd iterations after the k-means++ seeding, >= 1
  unsigned seed = 1;        // k-means++ seeding
};

Status validate(const KMeansOptions& options);

struct KMeansResult {
  cv::Mat centres;              // k rows, CV_32F, one per cluster
  std::vector<int> assignment;  // cluster of every sample row, in [0, k)
  std::vector<int> sizes;       // samples per cluster
  double inertia = 0;           // sum of squared distances to the assigned centre
  int iterations = 0;           // Lloyd iterations run (stops early when no sample moves)
};

// k-means++ seeding (mt19937 with the seed) and Lloyd iterations on the rows of a CV_32F matrix.
// Deterministic for a given seed (ties go to the lower cluster index); an emptied cluster is
// re-seeded with the sample farthest from its centre. Clusters are then renumbered by size,
// largest first. Errors (kInvalidArgument): bad options, not CV_32F, fewer rows than k.
Result<KMeansResult> kmeans_cluster(const cv::Mat& samples, const KMeansOptions& options = {});

// The index of the centre (a row of centres) nearest to x (centres.cols floats), ties to the lower.
int nearest_centre(const cv::Mat& centres, const float* x);

}  // namespace surround::detect
