// The per-cell time filter of P(D): a two-state Markov chain (Eq. 7.8) and the Bayes update of
// Eq. 7.5 with binary observations (Eq. 7.6, 7.7).
#pragma once

namespace surround::dpdm {

// The likelihoods of one binary observation y in {0, 1} (1 = "free" / "may be crossed").
struct BinaryObservationModel {
  double p_one_given_drivable = 0.95;  // P(y = 1 | D)
  double p_one_given_blocked = 0.05;   // P(y = 1 | not D)
  double likelihood_drivable(bool y) const { return y ? p_one_given_drivable : 1.0 - p_one_given_drivable; }
  double likelihood_blocked(bool y) const { return y ? p_one_given_blocked : 1.0 - p_one_given_blocked; }
};

// Eq. 7.8 with Pi = [[a, 1 - a], [b, 1 - b]] over (D, not D), a = P(D'|D), b = P(D'|not D), given
// for one step of `period` [s]. Its second eigenvalue lambda = a - b >= 0 lets the chain run for any
// dt: Pi^(dt / period) moves P(D) toward the stationary pi = b / (1 - lambda) by lambda^(dt / period).
class DrivabilityMarkovChain {
 public:
  DrivabilityMarkovChain() = default;
  // Requires 0 <= b <= a <= 1, a - b < 1, period > 0 (validate() in DpdmParams checks this).
  DrivabilityMarkovChain(double p_drivable_given_drivable, double p_drivable_given_blocked, double period);

  // P(D) after dt [s] without observation: pi + lambda^(dt / period) (p - pi). dt = 0 keeps p.
  double predict(double p, double dt) const { return predict_with_decay(p, decay(dt)); }
  // lambda^(dt / period): 1 for dt <= 0. One pow for all cells of an update.
  double decay(double dt) const;
  double predict_with_decay(double p, double decay) const {
    const double q = stationary_ + decay * (p - stationary_);
    return q < 0.0 ? 0.0 : (q > 1.0 ? 1.0 : q);
  }
  // The stationary P(D) of the chain alone (no observations).
  double stationary() const { return stationary_; }
  double eigenvalue() const { return lambda_; }  // lambda = a - b, per period

 private:
  double lambda_ = 0.7;
  double stationary_ = 2.0 / 3.0;
  double period_ = 0.1;  // [s]
};

// Eq. 7.5: P(D | y) = P(y | D) P(D) / P(y), P(y) = P(y | D) P(D) + P(y | not D) (1 - P(D)).
inline double bayes_update(double prior, const BinaryObservationModel& model, bool y) {
  const double joint_drivable = model.likelihood_drivable(y) * prior;
  const double evidence = joint_drivable + model.likelihood_blocked(y) * (1.0 - prior);
  if (!(evidence > 0.0)) return prior;  // unreachable with likelihoods in (0, 1)
  const double posterior = joint_drivable / evidence;
  return posterior < 0.0 ? 0.0 : (posterior > 1.0 ? 1.0 : posterior);
}

// The value P(D) converges to when the same observation y arrives every dt [s] (dt > 0): the fixed
// point p = bayes_update(chain.predict(p, dt), model, y), in closed form (a quadratic in p).
double stationary_probability(const DrivabilityMarkovChain& chain, double dt, const BinaryObservationModel& model,
                              bool y);

}  // namespace surround::dpdm
