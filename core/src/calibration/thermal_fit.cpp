#include "rinscal/calibration/thermal_fit.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace rinscal {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
bool same(const ThermalVector& a, const ThermalVector& b) {
  for (int i = 0; i < kNumThermalParams; ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

// One parameter's weighted least-squares polynomial of degree `order` in d.
struct Polynomial {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();    // p_ref, c1, c2
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();  // of c, scaled by the Birge ratio where it exceeds 1
  double chi2 = 0.0;
  int dof = 0;

  double at(double d) const { return c[0] + d * (c[1] + d * c[2]); }
};

Polynomial fit_polynomial(const std::vector<double>& d, const std::vector<double>& y,
                          const std::vector<double>& sigma, int order) {
  const int n = static_cast<int>(d.size()), k = order + 1;
  // Columns in u = d / D, |u| <= 1, so that 1, u and u^2 are of one size
  // whatever the span (d^2 reaches 10^4 degC^2 otherwise).
  double span = 1.0;
  for (double di : d) span = std::max(span, std::abs(di));
  Eigen::MatrixXd a(n, k);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    const double u = d[i] / span;
    for (int j = 0; j < k; ++j) a(i, j) = std::pow(u, j) / sigma[i];
    b[i] = y[i] / sigma[i];
  }
  const Eigen::MatrixXd normal = a.transpose() * a;
  const Eigen::MatrixXd cov_u = normal.ldlt().solve(Eigen::MatrixXd::Identity(k, k));
  const Eigen::VectorXd c_u = cov_u * (a.transpose() * b);
  Polynomial p;
  for (int j = 0; j < k; ++j) {
    p.c[j] = c_u[j] / std::pow(span, j);
    for (int l = 0; l < k; ++l) p.cov(j, l) = cov_u(j, l) / std::pow(span, j + l);
  }
  for (int i = 0; i < n; ++i) p.chi2 += std::pow((y[i] - p.at(d[i])) / sigma[i], 2);
  p.dof = n - k;
  // Birge: the sessions scatter more than their sigmas say (drift between
  // sessions, an optimistic filter), so the coefficients are less certain
  // than the sigmas alone make them. Never scaled down: with a few degrees of
  // freedom chi^2 / dof falls well below 1 by chance.
  if (p.dof > 0 && p.chi2 > p.dof) p.cov *= p.chi2 / p.dof;
  return p;
}

std::vector<ThermalDirection> directions(const std::vector<ThermalSessionInput>& s) {
  std::vector<ThermalDirection> dir(s.size(), ThermalDirection::Unknown);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double rate = s[i].temperature.rate_c_per_h;
    if (std::abs(rate) > kThermalRateCPerH) {  // false for NaN
      dir[i] = rate > 0.0 ? ThermalDirection::Heating : ThermalDirection::Cooling;
    } else if (i > 0) {
      const double step = s[i].temperature.mean_c - s[i - 1].temperature.mean_c;
      dir[i] = step > kThermalPlateauC    ? ThermalDirection::Heating
               : step < -kThermalPlateauC ? ThermalDirection::Cooling
                                          : dir[i - 1];  // a second session on the plateau
    }
  }
  return dir;
}

void check(const ThermalSessionInput& s) {
  if (!s.temperature.known() || !std::isfinite(s.temperature.mean_c))
    throw ThermalFitError("session " + s.id + ": no temperature");
  const ThermalVector x = thermal_vector(s.estimate), sx = thermal_vector(s.sigma);
  for (int p = 0; p < kNumThermalParams; ++p) {
    if (!std::isfinite(x[p]))
      throw ThermalFitError("session " + s.id + ": " + thermal_param_names()[p] + " is not finite");
    if (!std::isfinite(sx[p]) || sx[p] < 0.0)
      throw ThermalFitError("session " + s.id + ": " + thermal_param_names()[p] +
                            " sigma is negative or not finite");
  }
}

}  // namespace

const char* thermal_direction_name(ThermalDirection d) {
  switch (d) {
    case ThermalDirection::Heating:
      return "heating";
    case ThermalDirection::Cooling:
      return "cooling";
    case ThermalDirection::Unknown:
      break;
  }
  return "unknown";
}

double ThermalParameterFit::birge() const { return dof > 0 ? std::sqrt(chi2 / dof) : 0.0; }

bool ThermalFit::operator==(const ThermalFit& o) const {
  if (!(model == o.model) || sessions.size() != o.sessions.size() || outliers.size() != o.outliers.size() ||
      hysteresis.size() != o.hysteresis.size() || hysteresis_tolerance_c != o.hysteresis_tolerance_c)
    return false;
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    const ThermalFitSession &a = sessions[i], &b = o.sessions[i];
    if (a.id != b.id || a.temperature_c != b.temperature_c || !same(a.rate_c_per_h, b.rate_c_per_h) ||
        a.direction != b.direction || !same(a.residual_z, b.residual_z))
      return false;
  }
  for (int p = 0; p < kNumThermalParams; ++p) {
    const ThermalParameterFit &a = parameters[p], &b = o.parameters[p];
    if (a.chi2 != b.chi2 || a.dof != b.dof || !same(a.quadratic_z, b.quadratic_z)) return false;
  }
  for (std::size_t i = 0; i < outliers.size(); ++i)
    if (outliers[i].session != o.outliers[i].session || outliers[i].parameter != o.outliers[i].parameter ||
        outliers[i].z != o.outliers[i].z)
      return false;
  for (std::size_t i = 0; i < hysteresis.size(); ++i) {
    const ThermalHysteresis &a = hysteresis[i], &b = o.hysteresis[i];
    if (a.heating != b.heating || a.cooling != b.cooling || a.difference != b.difference || !same(a.z, b.z))
      return false;
  }
  return true;
}

ThermalFit fit_thermal(const std::vector<ThermalSessionInput>& sessions, const ThermalFitOptions& options) {
  if (sessions.size() < 2)
    throw ThermalFitError("a thermal fit needs sessions at two temperatures at least, not " +
                          std::to_string(sessions.size()));
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    check(sessions[i]);
    for (std::size_t k = 0; k < i; ++k)  // the file names sessions by id
      if (sessions[k].id == sessions[i].id)
        throw ThermalFitError("session " + sessions[i].id + ": given twice");
  }
  const std::size_t n = sessions.size();
  std::vector<double> temp(n), d(n);
  for (std::size_t i = 0; i < n; ++i) {
    temp[i] = sessions[i].temperature.mean_c;
    d[i] = temp[i] - options.reference_c;
  }
  const int distinct = thermal_plateaus(sessions);
  if (distinct < 2)
    throw ThermalFitError("the sessions are all at one temperature (within " +
                          std::to_string(kThermalPlateauC) + " degC): a thermal fit needs two");
  if (options.order == ThermalOrder::Quadratic && distinct < 3)
    throw ThermalFitError("order 2 needs sessions at three temperatures, not " + std::to_string(distinct));

  ThermalFit fit;
  fit.hysteresis_tolerance_c = options.hysteresis_tolerance_c;
  ThermalModel& m = fit.model;
  m.coefficients.reference_c = options.reference_c;
  m.min_c = *std::min_element(temp.begin(), temp.end());
  m.max_c = *std::max_element(temp.begin(), temp.end());

  std::vector<ThermalVector> y(n), sy(n);
  for (std::size_t i = 0; i < n; ++i) {
    y[i] = thermal_vector(sessions[i].estimate);
    sy[i] = thermal_vector(sessions[i].sigma);
  }
  ThermalVector ref = ThermalVector::Zero(), c1 = ref, c2 = ref, s_ref = ref, s_c1 = ref, s_c2 = ref;
  std::vector<Polynomial> chosen(kNumThermalParams);
  for (int p = 0; p < kNumThermalParams; ++p) {
    std::vector<double> yp(n), sp(n);
    bool estimated = true;
    for (std::size_t i = 0; i < n; ++i) {
      yp[i] = y[i][p];
      sp[i] = sy[i][p];
      estimated = estimated && sp[i] > 0.0;
    }
    ThermalParameterFit& pf = fit.parameters[p];
    pf.quadratic_z = kNaN;
    if (!estimated) continue;  // order 0: not in the model
    Polynomial poly;
    bool quadratic_kept = false;
    if (options.order != ThermalOrder::Linear && distinct >= 3) {
      poly = fit_polynomial(d, yp, sp, 2);
      pf.quadratic_z = poly.c[2] / std::sqrt(poly.cov(2, 2));
      quadratic_kept =
          options.order == ThermalOrder::Quadratic || std::abs(pf.quadratic_z) > kThermalQuadraticZ;
    }
    if (!quadratic_kept) poly = fit_polynomial(d, yp, sp, 1);
    m.order[p] = quadratic_kept ? 2 : 1;
    pf.chi2 = poly.chi2;
    pf.dof = poly.dof;
    ref[p] = poly.c[0];
    c1[p] = poly.c[1];
    c2[p] = poly.c[2];
    const Eigen::Vector3d s = poly.cov.diagonal().cwiseMax(0.0).cwiseSqrt();
    s_ref[p] = s[0];
    s_c1[p] = s[1];
    s_c2[p] = s[2];
    const auto r = [&](int a, int b) {
      return s[a] > 0.0 && s[b] > 0.0 ? poly.cov(a, b) / (s[a] * s[b]) : 0.0;
    };
    m.correlation[p] = Vec3(r(0, 1), r(0, 2), r(1, 2));
    chosen[p] = poly;
  }
  m.at_reference = thermal_errors(ref);
  m.coefficients.per_c = thermal_errors(c1);
  m.coefficients.per_c2 = thermal_errors(c2);
  m.sigma_at_reference = thermal_errors(s_ref);
  m.sigma_per_c = thermal_errors(s_c1);
  m.sigma_per_c2 = thermal_errors(s_c2);

  const std::vector<ThermalDirection> dir = directions(sessions);
  // residual[i]: the estimate less the model at the session's temperature.
  std::vector<ThermalVector> residual(n);
  for (std::size_t i = 0; i < n; ++i) {
    ThermalFitSession s;
    s.id = sessions[i].id;
    s.temperature_c = temp[i];
    s.rate_c_per_h = sessions[i].temperature.rate_c_per_h;
    s.direction = dir[i];
    residual[i] = y[i];
    for (int p = 0; p < kNumThermalParams; ++p) {
      if (m.order[p] == 0) {
        s.residual_z[p] = kNaN;
        continue;
      }
      residual[i][p] = y[i][p] - chosen[p].at(d[i]);
      s.residual_z[p] = residual[i][p] / sy[i][p];
      if (std::abs(s.residual_z[p]) > kThermalOutlierZ)
        fit.outliers.push_back({static_cast<int>(i), p, s.residual_z[p]});
    }
    fit.sessions.push_back(std::move(s));
  }
  for (std::size_t h = 0; h < n; ++h) {
    if (dir[h] != ThermalDirection::Heating) continue;
    for (std::size_t c = 0; c < n; ++c) {
      if (dir[c] != ThermalDirection::Cooling || std::abs(temp[h] - temp[c]) > options.hysteresis_tolerance_c)
        continue;
      ThermalHysteresis pair;
      pair.heating = static_cast<int>(h);
      pair.cooling = static_cast<int>(c);
      pair.difference = residual[h] - residual[c];
      for (int p = 0; p < kNumThermalParams; ++p)
        pair.z[p] = m.order[p] == 0 ? kNaN : pair.difference[p] / std::hypot(sy[h][p], sy[c][p]);
      fit.hysteresis.push_back(pair);
    }
  }
  return fit;
}

int thermal_plateaus(const std::vector<ThermalSessionInput>& sessions) {
  std::vector<double> t;
  for (const ThermalSessionInput& s : sessions) t.push_back(s.temperature.mean_c);
  std::sort(t.begin(), t.end());
  int n = t.empty() ? 0 : 1;
  for (std::size_t i = 1; i < t.size(); ++i) n += t[i] - t[i - 1] > kThermalPlateauC;
  return n;
}

}  // namespace rinscal
