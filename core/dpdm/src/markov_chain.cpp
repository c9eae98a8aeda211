#include "surround/dpdm/markov_chain.hpp"

#include <algorithm>
#include <cmath>

namespace surround::dpdm {

DrivabilityMarkovChain::DrivabilityMarkovChain(double p_drivable_given_drivable, double p_drivable_given_blocked,
                                               double period)
    : lambda_(p_drivable_given_drivable - p_drivable_given_blocked),
      stationary_(p_drivable_given_blocked / (1.0 - (p_drivable_given_drivable - p_drivable_given_blocked))),
      period_(period) {}

double DrivabilityMarkovChain::decay(double dt) const {
  if (dt <= 0.0) return 1.0;
  return std::pow(lambda_, dt / period_);  // 0^x = 0 for x > 0
}

double stationary_probability(const DrivabilityMarkovChain& chain, double dt, const BinaryObservationModel& model,
                              bool y) {
  // predict(p) = q0 + c p with c = lambda^(dt/period), q0 = pi (1 - c). The fixed point of
  // p = l1 q / (l1 q + l0 (1 - q)) is a root of A p^2 + B p + C = 0:
  const double decay = chain.predict(1.0, dt) - chain.predict(0.0, dt);  // c: predict() is affine in p
  const double q0 = chain.predict(0.0, dt);
  const double l1 = model.likelihood_drivable(y);
  const double l0 = model.likelihood_blocked(y);
  const double A = (l1 - l0) * decay;
  const double B = l0 + (l1 - l0) * q0 - l1 * decay;
  const double C = -l1 * q0;
  if (std::abs(A) < 1e-15) return std::clamp(B != 0.0 ? -C / B : q0, 0.0, 1.0);
  const double disc = std::sqrt(std::max(0.0, B * B - 4.0 * A * C));
  const double r1 = (-B + disc) / (2.0 * A);
  const double r2 = (-B - disc) / (2.0 * A);
  constexpr double kSlack = 1e-12;
  if (r1 >= -kSlack && r1 <= 1.0 + kSlack) return std::clamp(r1, 0.0, 1.0);
  return std::clamp(r2, 0.0, 1.0);
}

}  // namespace surround::dpdm
