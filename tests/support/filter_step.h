#pragma once
// One covariance step of the calibration filter to compare and time the dense
// and structured updates on: a covariance with the filter's scales and random
// correlations, F and H of a turning gimbal, and the measurement noise.

#include <random>

#include "rinscal/calibration/calibration_filter.h"
#include "rinscal/simulation/scenario.h"

namespace rinscal::testing {

struct FilterStep {
  StateMatrix P;
  LinearisationPoint lp;
  StateMatrix F;
  MeasurementMatrix H;
  Eigen::Matrix<double, 6, 1> r;

  // With `temperature`, the bias-temperature coefficients are estimated
  // (their covariance non-zero); without, as the default filter has them.
  explicit FilterStep(bool temperature = false) {
    const FilterSettings fs = default_filter_settings();
    StateVector sig;
    const double kg = temperature ? fs.gyro_bias_per_c_prior_rad_s : 0.0,
                 ka = temperature ? fs.accel_bias_per_c_prior_m_s2 : 0.0;
    sig << 1e-3, 1e-3, 5e-3, 0.01, 0.01, 0.01, 1.6e-8, 2e-8, 0.1, fs.prior_sigma.to_vector(),
        fs.prior_sigma.accel_delay_s, kg, kg, kg, ka, ka, ka;
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g;
    StateMatrix L = StateMatrix::Identity();
    for (int i = 0; i < kNumStates; ++i)
      for (int j = 0; j < i; ++j) L(i, j) = 0.3 * g(rng);
    P = sig.asDiagonal() * (L * L.transpose()) * sig.asDiagonal();
    lp.C_n_I = dcm_from_rotvec(Vec3(0.3, -1.1, 0.7));
    lp.v_n = Vec3(0.01, -0.02, 0.005);
    lp.position = default_scenario().site;
    lp.w_I = Vec3(0.35, 0.01, -0.002);
    lp.f_I = lp.C_n_I.transpose() * Vec3(0, 0, 9.80);
    lp.w2_I = lp.w_I.cwiseAbs2();
    lp.temperature_offset_c = temperature ? 3.5 : 0.0;
    F = error_dynamics(lp);
    H = centre_measurement(lp, Vec3(0.03, -0.05, 0.07)).H;
    r = measurement_noise(fs, lp.position);
  }

  // The time updates of one measurement interval of the default filter:
  // 10 steps of 10 ms with this F, dense or composed in `interval`.
  void interval_time_updates(StateMatrix& cov, bool dense, CovarianceInterval& interval) const {
    const ErrorDynamics blocks = error_dynamics_blocks(F);
    for (int k = 0; k < 10; ++k)
      if (dense)
        propagate_covariance(cov, F, 0.01, true);
      else
        interval.add_step(blocks, 0.01, 1e-14, 1e-8);
    interval.apply(cov);
  }

  // Largest difference of two covariances, relative to sqrt(P_ii P_jj).
  static double difference(const StateMatrix& a, const StateMatrix& b) {
    // States left out (zero variance) compare exactly.
    const StateVector d = a.diagonal().cwiseSqrt();
    const StateMatrix scale = (d * d.transpose()).unaryExpr([](double x) { return x > 0.0 ? x : 1.0; });
    return ((a - b).cwiseQuotient(scale)).cwiseAbs().maxCoeff();
  }
};

}  // namespace rinscal::testing
