// Platt scaling: a class probability from a classifier's decision value f (Eq. 4.4 of the seed).
//   P(y = 1 | f) = 1 / (1 + exp(A f + B))
// The seed writes 1 / (1 + exp(-(A' H + B'))); the two are the same with A' = -A, B' = -B. A < 0
// for a classifier whose larger values mean "vehicle".
#pragma once

#include <vector>

#include "surround/common/status.hpp"

namespace surround::detect {

struct PlattSigmoid {
  double a = -1.0;  // slope on the decision value (negative: larger f, higher probability)
  double b = 0.0;   // offset
  // P(y = 1 | f), computed without overflow for any finite f.
  double probability(double decision_value) const;
  // The decision value at which probability() == p, p in (0, 1).
  double decision_value_at(double p) const;
};

struct PlattFitOptions {
  int max_iterations = 100;   // Newton iterations
  double min_step = 1e-10;    // smallest backtracking step before giving up
  double sigma = 1e-12;       // Hessian regulariser (keeps it positive definite)
  double gradient_tol = 1e-5; // stop when both gradient components are below this
};

// Fits A, B by maximum likelihood on decision values and labels (+1 / -1, or 1 / 0), with Platt's
// smoothed targets t+ = (N+ + 1) / (N+ + 2), t- = 1 / (N- + 2), by Newton's method with
// backtracking line search (Lin, Lin and Weng 2007, "A note on Platt's probabilistic outputs").
// Errors: sizes differ, a non-finite value, a label that is not +1/-1/0/1, or no sample of a class.
Result<PlattSigmoid> fit_platt(const std::vector<double>& decision_values, const std::vector<int>& labels,
                               const PlattFitOptions& options = {});

// The negative log-likelihood of the smoothed targets under (a, b); what fit_platt minimises.
double platt_negative_log_likelihood(const PlattSigmoid& s, const std::vector<double>& decision_values,
                                     const std::vector<int>& labels);

}  // namespace surround::detect
