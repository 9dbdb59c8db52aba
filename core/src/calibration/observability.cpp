#include "rinscal/calibration/observability.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "rinscal/gimbal/gimbal.h"

namespace rinscal {
namespace {

// The error-free motion of the IMU at t: what F and H are linearised about.
LinearisationPoint nominal_point(const GimbalTrajectory& g, const Site& site, const Mat3& C_n_b, double t) {
  const GimbalMotion m = g.at(t);
  LinearisationPoint p;
  p.C_n_I = C_n_b * m.C_b_I;
  p.v_n.setZero();
  p.position = site;
  p.w_I = p.C_n_I.transpose() * earth_rate_n(site.latitude_rad) + m.w_I_bI;
  p.f_I = p.C_n_I.transpose() * -gravity_n(site.latitude_rad, site.height_m);
  p.w2_I = p.w_I.cwiseProduct(p.w_I);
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
  prior.tail<kNumCalibParams>() = fs.prior_sigma.to_vector().cwiseAbs();
  const Eigen::Matrix<double, 6, 1> r = measurement_noise(fs, site);
  const StateMatrix S = prior.asDiagonal();

  ObservabilityResult res;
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
    const LinearisationPoint p = nominal_point(g, site, st.C_n_b, t + 0.5 * dt);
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
    std::vector<std::pair<int, double>> dir;
    for (int k = 0; k < kNumStates; ++k)
      if (std::abs(eig.eigenvectors()(k, i)) > 0.2) dir.emplace_back(k, eig.eigenvectors()(k, i));
    res.unobservable.push_back(dir);
  }
  const StateVector sigma = P.diagonal().cwiseMax(0.0).cwiseSqrt();
  res.sigma_ratio = sigma.cwiseQuotient(prior);
  res.correlation = sigma.cwiseInverse().asDiagonal() * P * sigma.cwiseInverse().asDiagonal();
  for (int i = idx::CALIB; i < kNumStates; ++i) {
    if (res.sigma_ratio[i] > 0.5) res.not_excited.push_back(i);
    for (int j = i + 1; j < kNumStates; ++j)
      if (std::abs(res.correlation(i, j)) > 0.99 && res.sigma_ratio[i] > 0.1 && res.sigma_ratio[j] > 0.1)
        res.coupled.emplace_back(i, j);
  }
  return res;
}

}  // namespace rinscal
