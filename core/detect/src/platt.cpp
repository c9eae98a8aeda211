#include "surround/detect/platt.hpp"

#include <cmath>
#include <string>

namespace surround::detect {
namespace {

bool positive_label(int y) { return y == 1; }

// log(1 + exp(z)) without overflow.
double log1p_exp(double z) { return z > 0 ? z + std::log1p(std::exp(-z)) : std::log1p(std::exp(z)); }

struct Targets {
  std::vector<double> t;
  long n_pos = 0, n_neg = 0;
};

Targets smoothed_targets(const std::vector<int>& labels) {
  Targets r;
  for (int y : labels) (positive_label(y) ? r.n_pos : r.n_neg)++;
  const double hi = (r.n_pos + 1.0) / (r.n_pos + 2.0);
  const double lo = 1.0 / (r.n_neg + 2.0);
  r.t.reserve(labels.size());
  for (int y : labels) r.t.push_back(positive_label(y) ? hi : lo);
  return r;
}

// Negative log-likelihood sum_i -[t_i log p_i + (1 - t_i) log(1 - p_i)], p_i = 1 / (1 + exp(a f_i + b)),
// written as t_i z_i + log(1 + exp(-z_i)) with z_i = a f_i + b.
double nll(double a, double b, const std::vector<double>& f, const std::vector<double>& t) {
  double sum = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double z = a * f[i] + b;
    sum += t[i] * z + log1p_exp(-z);
  }
  return sum;
}

}  // namespace

double PlattSigmoid::probability(double f) const {
  const double z = a * f + b;
  if (z >= 0) {
    const double e = std::exp(-z);
    return e / (1.0 + e);
  }
  return 1.0 / (1.0 + std::exp(z));
}

double PlattSigmoid::decision_value_at(double p) const {
  // 1 / (1 + exp(a f + b)) = p  <=>  a f + b = log((1 - p) / p)
  return (std::log((1.0 - p) / p) - b) / a;
}

double platt_negative_log_likelihood(const PlattSigmoid& s, const std::vector<double>& f, const std::vector<int>& labels) {
  return nll(s.a, s.b, f, smoothed_targets(labels).t);
}

Result<PlattSigmoid> fit_platt(const std::vector<double>& f, const std::vector<int>& labels, const PlattFitOptions& o) {
  if (f.size() != labels.size()) {
    return invalid_argument("fit_platt: " + std::to_string(f.size()) + " decision values but " +
                            std::to_string(labels.size()) + " labels");
  }
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!std::isfinite(f[i])) return invalid_argument("fit_platt: decision value " + std::to_string(i) + " is not finite");
    if (labels[i] != 1 && labels[i] != -1 && labels[i] != 0) {
      return invalid_argument("fit_platt: label " + std::to_string(i) + " is " + std::to_string(labels[i]) +
                              "; labels must be +1 (vehicle) or -1/0 (not)");
    }
  }
  if (o.max_iterations < 1) return invalid_argument("PlattFitOptions.max_iterations must be >= 1");
  const Targets tg = smoothed_targets(labels);
  if (tg.n_pos == 0 || tg.n_neg == 0) {
    return invalid_argument("fit_platt: needs samples of both classes (got " + std::to_string(tg.n_pos) +
                            " positive, " + std::to_string(tg.n_neg) + " negative)");
  }
  const std::vector<double>& t = tg.t;
  // Platt's start: A = 0, B = log((N- + 1) / (N+ + 1)).
  double a = 0.0;
  double b = std::log((tg.n_neg + 1.0) / (tg.n_pos + 1.0));
  double value = nll(a, b, f, t);
  for (int it = 0; it < o.max_iterations; ++it) {
    // Gradient g and Hessian H of the NLL in (a, b); p_i = P(y=1|f_i), d/dz NLL_i = t_i - p_i.
    double h11 = o.sigma, h22 = o.sigma, h21 = 0, g1 = 0, g2 = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double z = a * f[i] + b;
      double p, q;  // p = 1 / (1 + e^z), q = 1 - p, computed stably
      if (z >= 0) {
        const double e = std::exp(-z);
        p = e / (1.0 + e);
        q = 1.0 / (1.0 + e);
      } else {
        const double e = std::exp(z);
        p = 1.0 / (1.0 + e);
        q = e / (1.0 + e);
      }
      const double d2 = p * q;
      h11 += f[i] * f[i] * d2;
      h22 += d2;
      h21 += f[i] * d2;
      const double d1 = t[i] - p;
      g1 += f[i] * d1;
      g2 += d1;
    }
    if (std::fabs(g1) < o.gradient_tol && std::fabs(g2) < o.gradient_tol) break;
    // Newton direction: -H^{-1} g.
    const double det = h11 * h22 - h21 * h21;
    const double da = -(h22 * g1 - h21 * g2) / det;
    const double db = -(-h21 * g1 + h11 * g2) / det;
    const double gd = g1 * da + g2 * db;
    double step = 1.0;
    bool moved = false;
    while (step >= o.min_step) {
      const double na = a + step * da, nb = b + step * db;
      const double nv = nll(na, nb, f, t);
      if (nv < value + 1e-4 * step * gd) {  // Armijo sufficient decrease
        a = na;
        b = nb;
        value = nv;
        moved = true;
        break;
      }
      step /= 2.0;
    }
    if (!moved) break;  // line search failed: at the numerical optimum
  }
  return PlattSigmoid{a, b};
}

}  // namespace surround::detect
