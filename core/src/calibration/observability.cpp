#include "rinscal/calibration/observability.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "rinscal/gimbal/gimbal.h"

namespace rinscal {
namespace {

// The error-free motion of the IMU at t: what F and H are linearised about.
// In reverse time the mechanisation is fed the negated rate (Eq. 18-20).
LinearisationPoint nominal_point(const GimbalTrajectory& g, const Site& site, const Mat3& C_n_b, double t,
                                 TimeDirection direction = TimeDirection::Forward,
                                 double temperature_offset_c = 0.0) {
  const GimbalMotion m = g.at(t);
  LinearisationPoint p;
  p.C_n_I = C_n_b * m.C_b_I;
  p.v_n.setZero();
  p.position = site;
  p.w_I = p.C_n_I.transpose() * earth_rate_n(site.latitude_rad) + m.w_I_bI;
  p.f_I = p.C_n_I.transpose() * -gravity_n(site.latitude_rad, site.height_m);
  p.w2_I = p.w_I.cwiseProduct(p.w_I);
  if (direction == TimeDirection::Reverse) p.w_I = -p.w_I;
  p.direction = direction;
  p.temperature_offset_c = temperature_offset_c;
  return p;
}

bool moving(const GimbalTrajectory& g, double t) {
  return g.axis_at(GimbalAxis::Outer, t).rate_rad_s != 0.0 ||
         g.axis_at(GimbalAxis::Inner, t).rate_rad_s != 0.0;
}

}  // namespace

ObservabilityResult analyse_observability(const RotationPath& path, const Site& site,
                                          const ObservabilitySettings& st) {
  const GimbalTrajectory g(path, st.initial_outer_rad, st.initial_inner_rad);
  const FilterSettings& fs = st.filter;
  const double L = site.latitude_rad;
  const double rm = meridian_radius(L) + site.height_m, rn = prime_vertical_radius(L) + site.height_m;

  // Prior sigmas: the filter's, with a generic alignment (1 mrad level, 5 mrad heading).
  StateVector prior;
  prior.segment<3>(idx::ATT) << 1e-3, 1e-3, 5e-3;
  prior.segment<3>(idx::VEL).setConstant(fs.initial_velocity_sigma_m_s);
  prior.segment<3>(idx::POS) << fs.initial_position_sigma_m / rm,
      fs.initial_position_sigma_m / (rn * std::cos(L)), fs.initial_position_sigma_m;
  prior.segment<kNumCalibParams>(idx::CALIB) = fs.prior_sigma.to_vector().cwiseAbs();
  // The delay is studied even where the filter leaves it out: whether the
  // path could tell it is what decides to estimate it.
  prior[idx::ACCEL_DELAY] = fs.prior_sigma.accel_delay_s > 0.0
                                ? fs.prior_sigma.accel_delay_s
                                : default_filter_settings().prior_sigma.accel_delay_s;
  // The bias-temperature coefficients are studied where the temperature is
  // said to change over the path (settings.temperature_span_c), with the
  // filter's priors or the defaults.
  const int studied = st.temperature_span_c > 0.0 ? kNumStates : kStatesWithoutTemperature;
  const FilterSettings defaults = default_filter_settings();
  prior.segment<3>(idx::GYRO_BIAS_TEMP)
      .setConstant(fs.gyro_bias_per_c_prior_rad_s > 0.0 ? fs.gyro_bias_per_c_prior_rad_s
                                                        : defaults.gyro_bias_per_c_prior_rad_s);
  prior.segment<3>(idx::ACCEL_BIAS_TEMP)
      .setConstant(fs.accel_bias_per_c_prior_m_s2 > 0.0 ? fs.accel_bias_per_c_prior_m_s2
                                                        : defaults.accel_bias_per_c_prior_m_s2);
  const Eigen::Matrix<double, 6, 1> r = measurement_noise(fs, site);
  const StateMatrix S = prior.asDiagonal();

  ObservabilityResult res;
  res.temperature_studied = studied == kNumStates;
  // One walk along the path in piecewise-constant steps (PWCS: F frozen at
  // the step's midpoint), finer while the gimbal turns. Two studies share it:
  // - SVD of the total observability matrix Q = R^-1/2 [H_1 Phi_1; H_2 Phi_2; ...] S,
  //   states scaled by their prior sigma S and measurement rows weighted by the
  //   number of filter measurements each step stands for; its right singular
  //   vectors come from the Gram matrix Q^T Q. A singular value of 1 means the
  //   path tells as much about that direction as the prior did.
  // - the filter's own covariance equations, noise-only.
  StateMatrix gram = StateMatrix::Zero();
  StateMatrix phi_total = StateMatrix::Identity();
  StateMatrix P = prior.cwiseAbs2().asDiagonal();
  const double qa = fs.gyro_arw_rad_sqrt_s * fs.gyro_arw_rad_sqrt_s;
  const double qv = fs.accel_vrw_m_s_sqrt_s * fs.accel_vrw_m_s_sqrt_s;
  for (double t = 0.0; t < path.end_s;) {
    const double dt = std::min(moving(g, t) ? st.moving_step_s : st.static_step_s, path.end_s - t);
    // A steady warm-up over the path: the offset from its mean, linear in time.
    const double mid = t + 0.5 * dt;
    const LinearisationPoint p = nominal_point(g, site, st.C_n_b, mid, TimeDirection::Forward,
                                               st.temperature_span_c * (mid / path.end_s - 0.5));
    const StateMatrix FT = error_dynamics(p) * dt;
    // Fourth order: the model's chains are at most four integrations deep and
    // |F dt| stays below 0.1 apart from the nilpotent couplings.
    const StateMatrix FT2 = FT * FT;
    const StateMatrix Phi = StateMatrix::Identity() + FT + FT2 / 2.0 + FT2 * FT / 6.0 + FT2 * FT2 / 24.0;
    phi_total = (Phi * phi_total).eval();
    P = Phi * P * Phi.transpose();
    P.diagonal().segment<3>(idx::ATT).array() += qa * dt;
    P.diagonal().segment<3>(idx::VEL).array() += qv * dt;
    t += dt;

    // The filter's measurements over this step, lumped into one with R / n.
    const double n_meas = dt * fs.measurement_rate_hz;
    const MeasurementMatrix H = centre_measurement(p, Vec3::Zero()).H;
    const MeasurementMatrix rows = (r / n_meas).cwiseSqrt().cwiseInverse().asDiagonal() * H * phi_total * S;
    gram.noalias() += rows.transpose() * rows;
    GainMatrix K;
    Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt;
    update_covariance(P, H, r / n_meas, false, K, ldlt);
  }
  const Eigen::SelfAdjointEigenSolver<StateMatrix> eig(gram);
  const StateVector sv = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  for (int k = 0; k < kNumStates; ++k) {
    Eigen::Index i;
    eig.eigenvectors().row(k).cwiseAbs().maxCoeff(&i);
    res.degree[k] = sv[i];
  }
  for (int i = 0; i < kNumStates; ++i) {
    if (sv[i] >= st.unobservable_below) continue;
    Eigen::Index dominant;
    eig.eigenvectors().col(i).cwiseAbs().maxCoeff(&dominant);
    if (dominant >= studied) continue;  // a coefficient not studied
    std::vector<std::pair<int, double>> dir;
    for (int k = 0; k < kNumStates; ++k)
      if (std::abs(eig.eigenvectors()(k, i)) > 0.2) dir.emplace_back(k, eig.eigenvectors()(k, i));
    res.unobservable.push_back(dir);
  }
  const StateVector sigma = P.diagonal().cwiseMax(0.0).cwiseSqrt();
  res.sigma_ratio = sigma.cwiseQuotient(prior);
  res.correlation = sigma.cwiseInverse().asDiagonal() * P * sigma.cwiseInverse().asDiagonal();
  for (int i = idx::CALIB; i < studied; ++i) {
    if (res.sigma_ratio[i] > 0.5) res.not_excited.push_back(i);
    for (int j = i + 1; j < studied; ++j)
      if (std::abs(res.correlation(i, j)) > 0.99 && res.sigma_ratio[i] > 0.1 && res.sigma_ratio[j] > 0.1)
        res.coupled.emplace_back(i, j);
  }
  SigmaPredictionSettings prediction;
  prediction.calibration.filter = fs;
  prediction.C_n_b = st.C_n_b;
  res.predicted_sigma = predict_calibration_sigma(path, site, prediction);
  return res;
}

ImuErrors predict_calibration_sigma(const RotationPath& path, const Site& site,
                                    const SigmaPredictionSettings& st) {
  const CalibrationSettings& cs = st.calibration;
  const FilterSettings& fs = cs.filter;
  const GimbalTrajectory g(path);
  const bool reverse = cs.scheme == Scheme::Backtracking;
  const TimeDirection direction = reverse ? TimeDirection::Reverse : TimeDirection::Forward;
  const double end = path.end_s;
  // The gimbal's motion, [start, end) per step: outside them F is constant.
  std::vector<std::pair<double, double>> motion;
  for (const RotationStep& s : path.steps) motion.emplace_back(s.start_s, s.start_s + step_duration_s(s));
  // Whether the data time interval [a, b] is free of motion.
  const auto still = [&motion](double a, double b) {
    return std::none_of(motion.begin(), motion.end(),
                        [a, b](const std::pair<double, double>& m) { return m.first < b && m.second > a; });
  };

  // The filter starts from the alignment on the dwell of the pass's first
  // data: the last dwell for backtracking, the first for the traditional
  // scheme. The calibrator finds the dwell in the data with a 0.1 s window and
  // a window of margin; 0.15 s is that on average (the alignment sigma hardly
  // depends on it: the a-priori biases dominate).
  const double dwell = motion.empty() ? end : reverse ? end - motion.back().second : motion.front().first;
  double level_sigma = 0.0, heading_sigma = 0.0;
  alignment_sigmas(fs, site, std::max(dwell - 0.15, 0.1), level_sigma, heading_sigma);
  NavState nav;
  nav.position = site;
  StateMatrix P = CalibrationFilter(fs, site, nav, cs.initial_estimate, level_sigma, heading_sigma, direction)
                      .covariance();
  const Eigen::Matrix<double, 6, 1> r = measurement_noise(fs, site);
  const double qa = fs.gyro_arw_rad_sqrt_s * fs.gyro_arw_rad_sqrt_s;
  const double qv = fs.accel_vrw_m_s_sqrt_s * fs.accel_vrw_m_s_sqrt_s;
  const Vec3& l_I = cs.initial_estimate.outer_lever_arm;
  // As the filter does: the time updates up to a measurement composed and
  // applied together (CovarianceInterval), or dense steps for the reference.
  CovarianceInterval interval;
  const double qbg = fs.drifts() ? std::pow(fs.gyro_bias_drift_rad_s_sqrt_s, 2) : 0.0;
  const double qba = fs.drifts() ? std::pow(fs.accel_bias_drift_m_s2_sqrt_s, 2) : 0.0;
  const auto time_update = [&](const LinearisationPoint& p, double T) {
    if (!fs.dense_reference) {
      interval.add_step(error_dynamics_blocks(p), T, qa * T, qv * T);
      interval.add_bias_drift(qbg * T, qba * T);
      return;
    }
    propagate_covariance(P, error_dynamics(p), T, true);
    P.diagonal().segment<3>(idx::ATT).array() += qa * T;
    P.diagonal().segment<3>(idx::VEL).array() += qv * T;
    P.diagonal().segment<3>(idx::GYRO_BIAS).array() += qbg * T;
    P.diagonal().segment<3>(idx::ACCEL_BIAS).array() += qba * T;
  };
  GainMatrix K;
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt;
  const auto measure = [&](const LinearisationPoint& p, double n) {
    interval.apply(P);
    update_covariance(P, centre_measurement(p, l_I).H, r / n, fs.dense_reference, K, ldlt);
  };

  // u: time along the pass from its start; the data time is end - u in reverse.
  const double Tf = 1.0 / fs.filter_rate_hz, Tm = 1.0 / fs.measurement_rate_hz;
  const auto data_time = [&](double u) { return reverse ? end - u : u; };
  for (double u = 0.0; u < end - 1e-9;) {
    // A dwell: as many whole measurement intervals as fit in dwell_step_s,
    // one time update over them and their measurements lumped into one.
    const int n = std::max(1, static_cast<int>(std::floor(st.dwell_step_s / Tm + 1e-9)));
    double span = std::min(n * Tm, end - u);
    while (span > Tm &&
           !still(std::min(data_time(u), data_time(u + span)), std::max(data_time(u), data_time(u + span))))
      span = std::max(Tm, span - Tm);
    const double a = std::min(data_time(u), data_time(u + span)),
                 b = std::max(data_time(u), data_time(u + span));
    if (still(a, b)) {
      const LinearisationPoint p = nominal_point(g, site, st.C_n_b, 0.5 * (a + b), direction);
      time_update(p, span);
      measure(p, std::max(1.0, std::round(span / Tm)));
      u += span;
      continue;
    }
    // Motion: the calibrator's cadence, a time update per filter interval
    // linearised about the attitude at its end (in processing order) and the
    // mean rate over it, then the measurement with that rate.
    LinearisationPoint last;
    for (double v = 0.0; v < span - 1e-9;) {
      const double T = std::min(Tf, span - v);
      const double t0 = data_time(u + v), t1 = data_time(u + v + T);
      last = nominal_point(g, site, st.C_n_b, 0.5 * (t0 + t1), direction);
      last.C_n_I = st.C_n_b * g.at(t1).C_b_I;
      time_update(last, T);
      v += T;
    }
    measure(last, 1.0);
    u += span;
  }
  const StateVector sigma = P.diagonal().cwiseMax(0.0).cwiseSqrt();
  ImuErrors e = ImuErrors::from_vector(sigma.segment<kNumCalibParams>(idx::CALIB));
  e.accel_delay_s = sigma[idx::ACCEL_DELAY];
  return e;
}

}  // namespace rinscal
