#include "rinscal/noise/allan.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "rinscal/math/units.h"

namespace rinscal {

std::vector<StaticInterval> static_intervals(const RotationPath& path, double session_s, double settle_s) {
  std::vector<StaticInterval> out;
  double still_from = 0.0;
  auto close = [&](double until_s) {
    const double t1 = std::min(until_s, session_s);
    if (t1 > still_from) out.push_back({still_from, t1});
  };
  for (const RotationStep& s : path.steps) {
    close(s.start_s - settle_s);
    still_from = std::max(still_from, s.start_s + step_duration_s(s) + settle_s);
  }
  close(session_s);
  return out;
}

namespace detail {

AllanSums::AllanSums(double sample_interval_s, std::vector<std::size_t> dwell_lengths, int points_per_octave)
    : tau0_(sample_interval_s), lengths_(std::move(dwell_lengths)) {
  const std::size_t longest = lengths_.empty() ? 0 : *std::max_element(lengths_.begin(), lengths_.end());
  const int per_octave = std::max(points_per_octave, 1);
  for (int j = 0;; ++j) {
    const double m = std::round(std::exp2(static_cast<double>(j) / per_octave));
    if (2.0 * m > static_cast<double>(longest)) break;
    if (m_.empty() || static_cast<int>(m) > m_.back()) m_.push_back(static_cast<int>(m));
  }
  sum_sq_.assign(m_.size(), {});
}

void AllanSums::add(int axis, const Eigen::VectorXd& theta) {
  const Eigen::Index n = theta.size() - 1;  // increments
  for (std::size_t j = 0; j < m_.size(); ++j) {
    const Eigen::Index m = m_[j], terms = n - 2 * m + 1;
    if (terms <= 0) break;
    sum_sq_[j][axis] +=
        (theta.segment(2 * m, terms) - 2.0 * theta.segment(m, terms) + theta.head(terms)).squaredNorm();
  }
}

AllanCurve AllanSums::curve() const {
  AllanCurve c;
  c.sample_interval_s = tau0_;
  for (std::size_t j = 0; j < m_.size(); ++j) {
    AllanPoint p;
    p.m = m_[j];
    p.tau_s = p.m * tau0_;
    double dof = 0.0;
    for (const std::size_t n : lengths_) {
      const double clusters = static_cast<double>(n) / p.m;
      if (clusters < 2.0) continue;
      p.clusters += static_cast<double>(n) - 2.0 * p.m + 1.0;
      p.independent_clusters += clusters;
      // At m = 1 neighbouring second differences share samples and the
      // formula is optimistic: simulated, the deviation scatters 1/sqrt(n)
      // for white angle noise, 0.87/sqrt(n) for white rate noise, against
      // its 0.71/sqrt(n). Half the clusters cover all three; one term is
      // always one degree of freedom.
      dof += std::max((p.m == 1 ? clusters / 2.0 : clusters) - 1.0, 1.0);
    }
    p.relative_error = 1.0 / std::sqrt(2.0 * dof);
    for (int a = 0; a < kNumNoiseAxes; ++a)
      p.adev[a] = std::sqrt(sum_sq_[j][a] / (2.0 * p.tau_s * p.tau_s * p.clusters));
    c.points.push_back(p);
  }
  return c;
}

}  // namespace detail

namespace {

// The four terms' squared coefficients c = (Q^2, N^2, B^2, K^2) and their
// shapes in sigma^2(tau) (IEEE 952 Annex C).
constexpr int kTerms = 4;
constexpr int kWhite = 1;
using Coeffs = Eigen::Matrix<double, kTerms, 1>;
using Set = std::array<bool, kTerms>;
const double kFlat = 2.0 * std::log(2.0) / units::kPi;  // sigma^2 = kFlat B^2 on the flat part

Eigen::Matrix<double, 1, kTerms> shapes(double tau_s) {
  return {3.0 / (tau_s * tau_s), 1.0 / tau_s, kFlat, tau_s / 3.0};
}

// One axis of a curve at its octaves (m a power of two) from the first-th
// on: taus, shapes F (rows: taus), Allan variances y and the deviations'
// relative errors e. Denser points share most of their data with the
// octaves and would only make the fit look more certain than it is; they
// are for plotting.
struct Curve {
  Eigen::VectorXd tau, y, e;
  Eigen::MatrixXd F;
  Curve(const AllanCurve& c, int axis, std::size_t first) {
    std::vector<const AllanPoint*> octaves;
    for (const AllanPoint& p : c.points)
      if ((p.m & (p.m - 1)) == 0) octaves.push_back(&p);
    const auto n = static_cast<Eigen::Index>(octaves.size() - std::min(first, octaves.size()));
    tau.resize(n);
    y.resize(n);
    e.resize(n);
    F.resize(n, kTerms);
    for (Eigen::Index i = 0; i < n; ++i) {
      const AllanPoint& p = *octaves[first + static_cast<std::size_t>(i)];
      tau[i] = p.tau_s;
      y[i] = p.adev[axis] * p.adev[axis];
      e[i] = p.relative_error;
      F.row(i) = shapes(p.tau_s);
    }
  }
  // 1-sigma of each Allan variance when the truth is `model`: (2 e sigma^2).
  Eigen::VectorXd sigma(const Eigen::VectorXd& model) const { return 2.0 * e.cwiseProduct(model); }
};

struct Solution {
  Coeffs c = Coeffs::Zero();
  Coeffs sigma = Coeffs::Zero();  // of c, from the normal equations
  double chi2 = 0.0;
};

// Least squares over the terms in `set`, unconstrained, each point weighted
// by 1 / sy. Columns are scaled to unit norm first: the coefficients span
// some twenty decades.
Solution solve(const Curve& k, const Eigen::VectorXd& sy, const Set& set) {
  std::vector<int> cols;
  for (int t = 0; t < kTerms; ++t)
    if (set[t]) cols.push_back(t);
  const Eigen::VectorXd w = sy.cwiseInverse();
  Eigen::MatrixXd A(k.F.rows(), static_cast<Eigen::Index>(cols.size()));
  Eigen::VectorXd scale(A.cols());
  for (Eigen::Index i = 0; i < A.cols(); ++i) {
    A.col(i) = k.F.col(cols[i]).cwiseProduct(w);
    scale[i] = A.col(i).norm();
    A.col(i) /= scale[i];
  }
  const Eigen::VectorXd yw = k.y.cwiseProduct(w);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(A.transpose() * A);
  const Eigen::VectorXd x = ldlt.solve(A.transpose() * yw);
  const Eigen::MatrixXd cov = ldlt.solve(Eigen::MatrixXd::Identity(A.cols(), A.cols()));
  Solution s;
  for (Eigen::Index i = 0; i < A.cols(); ++i) {
    s.c[cols[i]] = x[i] / scale[i];
    s.sigma[cols[i]] = std::sqrt(std::max(cov(i, i), 0.0)) / scale[i];
  }
  s.chi2 = (A * x - yw).squaredNorm();
  return s;
}

// Non-negative least squares over the terms allowed: with four unknowns,
// the best of the unconstrained solutions over every subset whose
// coefficients are all >= 0 (the NNLS optimum is one of them).
Solution nnls(const Curve& k, const Eigen::VectorXd& sy, const Set& allowed) {
  Solution best;
  bool found = false;
  for (int mask = 1; mask < (1 << kTerms); ++mask) {
    Set set{};
    bool ok = true;
    Eigen::Index columns = 0;
    for (int t = 0; t < kTerms; ++t) {
      set[t] = (mask >> t) & 1;
      ok = ok && (allowed[t] || !set[t]);
      columns += set[t];
    }
    if (!ok || columns > k.y.size()) continue;
    const Solution s = solve(k, sy, set);
    if (!s.c.allFinite() || (s.c.array() < 0.0).any()) continue;
    if (!found || s.chi2 < best.chi2) best = s, found = true;
  }
  return best;
}

// Iteratively reweighted: the weights come from the model's variances, not
// the data's, so that points that scattered low do not pull the fit down.
// sy: in, the first weights; out, the final model's point sigmas.
Solution fit(const Curve& k, const Set& allowed, Eigen::VectorXd& sy) {
  Solution s;
  for (int iteration = 0; iteration < 10; ++iteration) {
    s = nnls(k, sy, allowed);
    const Eigen::VectorXd model = k.F * s.c;
    const Eigen::VectorXd next = (model.array() > 0.0).select(k.sigma(model), sy);
    const bool converged = ((next - sy).array().abs() <= 1e-6 * sy.array()).all();
    sy = next;
    if (converged) break;
  }
  return s;
}

// 1-sigma of each term's squared coefficient, present or not (an absent term
// fitted in beside the present ones). The larger of two figures:
// - the normal equations' sigma, which knows how the terms trade off against
//   each other but takes the taus as independent, which they are not
//   (overlapping estimates one octave apart correlate about 0.5 for white
//   noise and 0.9 for rate random walk), so it is too small where many
//   taus share the same data;
// - what the independent clusters at the tau that determines the term allow:
//   min over taus of sy / shape, the smallest coefficient whose contribution
//   stands one sigma above the curve's scatter somewhere.
Coeffs term_sigmas(const Curve& k, const Eigen::VectorXd& sy, const Solution& s, const Set& present) {
  Coeffs out;
  for (int t = 0; t < kTerms; ++t) {
    Set with = present;
    with[t] = true;
    const double normal = present[t] ? s.sigma[t] : solve(k, sy, with).sigma[t];
    const double local = (sy.array() / k.F.col(t).array()).minCoeff();
    out[t] = std::max(normal, local);
  }
  // A curve the four shapes do not follow (a Gauss-Markov drift is not
  // flicker noise) scatters about the fit more than its error bars say.
  const auto dof = static_cast<double>(k.y.size() - std::count(present.begin(), present.end(), true));
  return dof > 0.0 ? out * std::sqrt(std::max(1.0, s.chi2 / dof)) : out;
}

// sqrt of a squared coefficient c with 1-sigma sc: the value, and the
// one-sided step sqrt(c + sc) - sqrt(c), which is sc / (2 sqrt(c)) for a
// well-determined term and sqrt(sc) for an absent one.
NoiseTerm term(double c, double sc) {
  const double v = std::sqrt(c);
  return {v, std::sqrt(c + sc) - v, c > 2.0 * sc};
}

struct Fit {
  Solution s;
  Set present{};
  Coeffs sigma = Coeffs::Zero();  // of each squared coefficient
  Eigen::VectorXd sy;             // the model's point sigmas
};

// Backward elimination: drop the least significant term (never the white
// noise) and refit, until every term left stands above twice its 1-sigma.
// Otherwise a white curve's scatter at long tau is read as a small bias
// instability or rate random walk, and N absorbs the difference.
Fit eliminate(const Curve& k) {
  Fit f;
  f.sy = k.sigma(k.y);
  Set allowed{true, true, true, true};
  for (;;) {
    f.s = fit(k, allowed, f.sy);
    for (int t = 0; t < kTerms; ++t) f.present[t] = allowed[t] && f.s.c[t] > 0.0;
    f.sigma = term_sigmas(k, f.sy, f.s, f.present);
    int weakest = -1;
    double weakest_z = 2.0;
    for (int t = 0; t < kTerms; ++t) {
      const double z = f.s.c[t] / f.sigma[t];
      if (allowed[t] && t != kWhite && z <= weakest_z) weakest = t, weakest_z = z;
    }
    if (weakest < 0) return f;
    allowed[weakest] = false;
  }
}

}  // namespace

NoiseTerms fit_noise_terms(const AllanCurve& curve, int axis) {
  const Curve all(curve, axis, 0);
  if (all.y.size() == 0 || !(all.y.array() > 0.0).all()) return {};  // no data, or a dead axis
  // The shortest taus may follow none of the four shapes (an anti-alias
  // filter, pulse output on a slow rate) yet carry the smallest error bars,
  // and would drag the whole fit. So the fit starts at the shortest tau that
  // the model fitted from there follows to within 4 sigma. The residual is
  // taken in log, ln(sigma^2 / model) / (2 e), which stays near Gaussian
  // where few clusters make the variance skewed.
  constexpr double kOutlier = 4.0;
  constexpr Eigen::Index kMinPoints = 5;
  Fit f;
  std::size_t first = 0;
  double chi2_per_dof = 0.0;
  for (;; ++first) {
    const Curve k(curve, axis, first);
    f = eliminate(k);
    const Eigen::VectorXd model = k.F * f.s.c;
    const Eigen::ArrayXd r = (k.y.array() / model.array()).log() / (2.0 * k.e.array());
    const auto fitted = std::count(f.present.begin(), f.present.end(), true);
    chi2_per_dof = r.square().sum() / static_cast<double>(std::max<Eigen::Index>(1, k.y.size() - fitted));
    if (std::abs(r[0]) <= kOutlier || k.y.size() <= kMinPoints) break;
  }
  NoiseTerms out;
  out.first_tau_s = Curve(curve, axis, first).tau[0];
  out.chi2_per_dof = chi2_per_dof;
  NoiseTerm* terms[kTerms] = {&out.quantization, &out.white, &out.bias_instability, &out.rate_random_walk};
  for (int t = 0; t < kTerms; ++t) {
    *terms[t] = term(f.present[t] ? f.s.c[t] : 0.0, f.sigma[t]);
    if (!terms[t]->significant && t != kWhite) terms[t]->value = 0.0;
  }
  return out;
}

std::array<NoiseTerms, kNumNoiseAxes> fit_noise_terms(const AllanCurve& curve) {
  std::array<NoiseTerms, kNumNoiseAxes> out;
  for (int a = 0; a < kNumNoiseAxes; ++a) out[a] = fit_noise_terms(curve, a);
  return out;
}

double model_deviation(const NoiseTerms& t, double tau_s) {
  const Coeffs c(t.quantization.value * t.quantization.value, t.white.value * t.white.value,
                 t.bias_instability.value * t.bias_instability.value,
                 t.rate_random_walk.value * t.rate_random_walk.value);
  return std::sqrt(shapes(tau_s).dot(c));
}

}  // namespace rinscal
