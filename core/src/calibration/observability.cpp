#include "rinscal/calibration/observability.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <thread>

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

namespace {

// The calibrator's covariance recursion along the error-free motion of a
// path: its stretches in processing order, each a dwell step (one time
// update, the measurements over it lumped into one) or a measurement
// interval of the gimbal's motion (time updates at the filter rate, then the
// measurement).
struct Stretch {
  bool moving;
  double u, span;  // from u along the pass (time from its start)
};

class PredictionWalk {
 public:
  PredictionWalk(const Site& site, const SigmaPredictionSettings& st)
      : site_(site), st_(st), fs_(st_.calibration.filter) {
    reverse_ = st.calibration.scheme == Scheme::Backtracking;
    direction_ = reverse_ ? TimeDirection::Reverse : TimeDirection::Forward;
    r_ = measurement_noise(fs_, site);
    qa_ = fs_.gyro_arw_rad_sqrt_s * fs_.gyro_arw_rad_sqrt_s;
    qv_ = fs_.accel_vrw_m_s_sqrt_s * fs_.accel_vrw_m_s_sqrt_s;
    qbg_ = fs_.drifts() ? std::pow(fs_.gyro_bias_drift_rad_s_sqrt_s, 2) : 0.0;
    qba_ = fs_.drifts() ? std::pow(fs_.accel_bias_drift_m_s2_sqrt_s, 2) : 0.0;
    Tf_ = 1.0 / fs_.filter_rate_hz;
    Tm_ = 1.0 / fs_.measurement_rate_hz;
  }

  // The filter's covariance where the pass starts: from the alignment on the
  // dwell of the pass's first data, the last dwell for backtracking, the
  // first for the traditional scheme. The calibrator finds the dwell in the
  // data with a 0.1 s window and a window of margin; 0.15 s is that on
  // average (the alignment sigma hardly depends on it: the a-priori biases
  // dominate).
  StateMatrix initial_covariance(const RotationPath& path) const {
    double level_sigma = 0.0, heading_sigma = 0.0;
    alignment_sigmas(fs_, site_, std::max(alignment_dwell(path) - 0.15, 0.1), level_sigma, heading_sigma);
    NavState nav;
    nav.position = site_;
    return CalibrationFilter(fs_, site_, nav, st_.calibration.initial_estimate, level_sigma, heading_sigma,
                             direction_)
        .covariance();
  }

  // What the initial covariance depends on: the length of the dwell aligned on.
  double alignment_dwell(const RotationPath& path) const {
    if (path.steps.empty()) return path.end_s;
    double first = kInf, last = -kInf;
    for (const RotationStep& s : path.steps) {
      first = std::min(first, s.start_s);
      last = std::max(last, s.start_s + step_duration_s(s));
    }
    return reverse_ ? path.end_s - last : first;
  }

  double data_time(const RotationPath& path, double u) const { return reverse_ ? path.end_s - u : u; }

  // The stretches of the pass: in a dwell as many whole measurement
  // intervals as fit in dwell_step_s, while the gimbal turns one
  // measurement interval each.
  std::vector<Stretch> stretches(const RotationPath& path) const {
    std::vector<std::pair<double, double>> motion;
    for (const RotationStep& s : path.steps) motion.emplace_back(s.start_s, s.start_s + step_duration_s(s));
    std::sort(motion.begin(), motion.end());
    // The latest end of the motions up to each: [a, b] is still when none
    // that starts before b ends after a (a search per test, as a designer
    // scores thousands of stretches per path).
    std::vector<double> latest_end(motion.size());
    for (std::size_t i = 0; i < motion.size(); ++i)
      latest_end[i] = i ? std::max(latest_end[i - 1], motion[i].second) : motion[i].second;
    const auto still = [&motion, &latest_end](double a, double b) {
      const std::size_t k =
          std::lower_bound(motion.begin(), motion.end(), b,
                           [](const std::pair<double, double>& m, double t) { return m.first < t; }) -
          motion.begin();
      return k == 0 || latest_end[k - 1] <= a;
    };
    const double end = path.end_s;
    const int n = std::max(1, static_cast<int>(std::floor(st_.dwell_step_s / Tm_ + 1e-9)));
    std::vector<Stretch> out;
    for (double u = 0.0; u < end - 1e-9;) {
      double span = std::min(n * Tm_, end - u);
      const auto range = [&](double w) {
        return std::make_pair(std::min(data_time(path, u), data_time(path, u + w)),
                              std::max(data_time(path, u), data_time(path, u + w)));
      };
      while (span > Tm_ && !still(range(span).first, range(span).second)) span = std::max(Tm_, span - Tm_);
      const auto [a, b] = range(span);
      out.push_back({!still(a, b), u, span});
      u += span;
    }
    return out;
  }

  // The time update of a dwell stretch (F constant), or of a measurement
  // interval of motion: linearised about the attitude at each filter
  // interval's end (in processing order) and the mean rate over it, as the
  // calibrator does. `last` is what the measurement is linearised about.
  template <typename AddStep>
  void time_updates(const GimbalTrajectory& g, const RotationPath& path, const Stretch& s, AddStep add_step,
                    LinearisationPoint& last) const {
    if (!s.moving) {
      last = nominal_point(g, site_, st_.C_n_b, 0.5 * (data_time(path, s.u) + data_time(path, s.u + s.span)),
                           direction_);
      add_step(last, s.span);
      return;
    }
    for (double v = 0.0; v < s.span - 1e-9;) {
      const double T = std::min(Tf_, s.span - v);
      const double t0 = data_time(path, s.u + v), t1 = data_time(path, s.u + v + T);
      last = nominal_point(g, site_, st_.C_n_b, 0.5 * (t0 + t1), direction_);
      last.C_n_I = st_.C_n_b * g.at(t1).C_b_I;
      add_step(last, T);
      v += T;
    }
  }
  // The measurements over a stretch, lumped into one of noise R / n.
  double measurements(const Stretch& s) const {
    return s.moving ? 1.0 : std::max(1.0, std::round(s.span / Tm_));
  }

  const Site& site_;
  SigmaPredictionSettings st_;
  const FilterSettings& fs_;
  bool reverse_ = true;
  TimeDirection direction_ = TimeDirection::Reverse;
  Eigen::Matrix<double, 6, 1> r_;
  double qa_ = 0.0, qv_ = 0.0, qbg_ = 0.0, qba_ = 0.0, Tf_ = 0.01, Tm_ = 0.1;
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

ImuErrors calibration_sigma(const StateMatrix& P) {
  const StateVector sigma = P.diagonal().cwiseMax(0.0).cwiseSqrt();
  ImuErrors e = ImuErrors::from_vector(sigma.segment<kNumCalibParams>(idx::CALIB));
  e.accel_delay_s = sigma[idx::ACCEL_DELAY];
  return e;
}

// The direct recursion with the filter's dense products (dense_reference):
// what the maps are tested against.
ImuErrors predict_dense(const RotationPath& path, const Site& site, const SigmaPredictionSettings& st) {
  const PredictionWalk w(site, st);
  const GimbalTrajectory g(path);
  StateMatrix P = w.initial_covariance(path);
  const Vec3& l_I = st.calibration.initial_estimate.outer_lever_arm;
  GainMatrix K;
  Innovation innovation;
  for (const Stretch& s : w.stretches(path)) {
    LinearisationPoint last;
    w.time_updates(
        g, path, s,
        [&](const LinearisationPoint& p, double T) {
          propagate_covariance(P, error_dynamics(p), T, true);
          P.diagonal().segment<3>(idx::ATT).array() += w.qa_ * T;
          P.diagonal().segment<3>(idx::VEL).array() += w.qv_ * T;
          P.diagonal().segment<3>(idx::GYRO_BIAS).array() += w.qbg_ * T;
          P.diagonal().segment<3>(idx::ACCEL_BIAS).array() += w.qba_ * T;
        },
        last);
    update_covariance(P, centre_measurement(last, l_I).H, w.r_ / w.measurements(s), true, K, innovation);
  }
  return calibration_sigma(P);
}

constexpr int kNav = idx::CALIB;
using NavMatrix = Eigen::Matrix<double, kNav, kNav>;

// The arithmetic below is on the first N states: all of them
// (kNumStates), or those without the temperature coefficients
// (kStatesWithoutTemperature) where the filter leaves the coefficients out
// and their rows and columns of the covariance stay zero.
template <int N>
using Matrix = Eigen::Matrix<double, N, N>;
template <int N>
using Vector = Eigen::Matrix<double, N, 1>;
template <int N>
using NavRows = Eigen::Matrix<double, kNav, N>;
template <int N>
using Measurement = Eigen::Matrix<double, 6, N>;

// B = Fnc T: the calibration states' columns of F T.
template <int N>
Eigen::Matrix<double, kNav, N - kNav> calibration_coupling(const ErrorDynamics& f, double T) {
  Eigen::Matrix<double, kNav, N - kNav> B = Eigen::Matrix<double, kNav, N - kNav>::Zero();
  B.template block<3, kGyroStates>(idx::ATT, idx::GYRO_MATRIX - kNav) = f.gyro * T;
  B.template block<3, kAccelStates>(idx::VEL, idx::ACCEL_MATRIX - kNav) = f.accel * T;
  B.template block<3, 1>(idx::VEL, idx::ACCEL_DELAY - kNav) = f.delay * T;
  if constexpr (N == kNumStates) {
    // b(T) = b + k (T - T_ref): a coefficient's column is its bias's times the offset.
    B.template block<3, 3>(idx::ATT, idx::GYRO_BIAS_TEMP - kNav) =
        B.template block<3, 3>(idx::ATT, idx::GYRO_BIAS - kNav) * f.temperature_offset_c;
    B.template block<3, 3>(idx::VEL, idx::ACCEL_BIAS_TEMP - kNav) =
        B.template block<3, 3>(idx::VEL, idx::ACCEL_BIAS - kNav) * f.temperature_offset_c;
  }
  return B;
}

// The time updates of one stretch composed: P -> Phi P Phi^T + Q + D with
// Phi = [top; 0 I] (the calibration states are constant), Q on the
// navigation states and D the bias drift on the diagonal, added after the
// transition as the filter does (CovarianceInterval).
template <int N>
struct TimeUpdate {
  static constexpr int kCalib = N - kNav;
  NavRows<N> top = NavRows<N>::Identity();
  NavMatrix Q = NavMatrix::Zero();
  Vector<N> drift = Vector<N>::Zero();

  // One step of the filter's second order: Phi_k = [phi G B; 0 I] with
  // phi = I + A + A^2 / 2, G = I + A / 2, A = Fnn T, B = Fnc T.
  void add(const ErrorDynamics& f, double T, double q_att, double q_vel, double q_gyro_bias,
           double q_accel_bias) {
    const NavMatrix A = f.nav * T;
    const NavMatrix phi = NavMatrix::Identity() + A + 0.5 * A * A;
    const NavMatrix G = NavMatrix::Identity() + 0.5 * A;
    const Eigen::Matrix<double, kNav, kCalib> B = calibration_coupling<N>(f, T);
    top = (phi * top).eval();
    top.template rightCols<kCalib>().noalias() += G * B;
    Q = (phi * Q * phi.transpose()).eval();
    Q.diagonal().segment<3>(idx::ATT).array() += q_att;
    Q.diagonal().segment<3>(idx::VEL).array() += q_vel;
    drift.template segment<3>(idx::GYRO_BIAS).array() += q_gyro_bias;
    drift.template segment<3>(idx::ACCEL_BIAS).array() += q_accel_bias;
  }
  // P <- Phi P Phi^T + Q + D: Phi changes the navigation rows and columns only.
  void propagate(Matrix<N>& P) const {
    const NavRows<N> X = top * P;
    const NavMatrix Pnn = X * top.transpose() + Q;
    P.template topRightCorner<kNav, kCalib>() = X.template rightCols<kCalib>();
    P.template bottomLeftCorner<kCalib, kNav>() = X.template rightCols<kCalib>().transpose();
    P.template topLeftCorner<kNav, kNav>() = Pnn;
    P.diagonal() += drift;
  }
  // In states scaled by s (x = s x~).
  void scale(const Vector<N>& s) {
    top = s.template head<kNav>().cwiseInverse().asDiagonal() * top * s.asDiagonal();
    Q = s.template head<kNav>().cwiseInverse().asDiagonal() * Q *
        s.template head<kNav>().cwiseInverse().asDiagonal();
    drift = drift.cwiseQuotient(s.cwiseAbs2());
  }
};

// A stretch's recursion P -> A (I + P G)^-1 P A^T + W: A its transition, G
// the information its measurements add (about the state at its start), W
// the noise it adds. In states scaled by the prior sigmas, where the
// covariance's entries are of order one.
template <int N>
struct RiccatiMap {
  static constexpr int kCalib = N - kNav;
  Matrix<N> A = Matrix<N>::Identity();
  Matrix<N> G = Matrix<N>::Zero();
  Matrix<N> W = Matrix<N>::Zero();
  // Without bias drift the noise enters the navigation states only: the
  // calibration rows of A stay [0 I] and W is zero outside the navigation block.
  bool navigation_noise_only = true;

  void then_time_update(const TimeUpdate<N>& u) {
    const NavRows<N> topA = u.top * A;
    A.template topRows<kNav>() = topA;
    u.propagate(W);
    navigation_noise_only = navigation_noise_only && u.drift.isZero();
  }
  // A measurement z = H x + v, v ~ N(0, diag(r)), after the stretch: the
  // information filter's update of the map.
  void then_measurement(const Measurement<N>& H, const Eigen::Matrix<double, 6, 1>& r) {
    // H has non-zero columns only for the navigation states and the outer lever arm.
    constexpr int lever = idx::OUTER_LEVER;
    const Measurement<N> HW = H.template leftCols<kNav>() * W.template topRows<kNav>() +
                              H.template middleCols<3>(lever) * W.template middleRows<3>(lever);
    const Measurement<N> HA = H.template leftCols<kNav>() * A.template topRows<kNav>() +
                              H.template middleCols<3>(lever) * A.template middleRows<3>(lever);
    Eigen::Matrix<double, 6, 6> S = HW * H.transpose();
    S.diagonal() += r;
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(S);
    const Measurement<N> SiHA = ldlt.solve(HA), SiHW = ldlt.solve(HW);
    A.noalias() -= HW.transpose() * SiHA;
    G.noalias() += HA.transpose() * SiHA;
    W.noalias() -= HW.transpose() * SiHW;
    symmetrise();
  }
  // This stretch, then `next`.
  RiccatiMap then(const RiccatiMap& next) const {
    const Eigen::PartialPivLU<Matrix<N>> lu(Matrix<N>::Identity() + W * next.G);
    const Matrix<N> Y = lu.solve(A), Z = lu.solve(W);
    RiccatiMap m;
    m.A.noalias() = next.A * Y;
    m.G = G;
    m.G.noalias() += A.transpose() * (next.G * Y);
    m.W = next.W;
    m.W.noalias() += next.A * Z * next.A.transpose();
    m.navigation_noise_only = navigation_noise_only && next.navigation_noise_only;
    m.symmetrise();
    return m;
  }
  void apply(Matrix<N>& P) const {
    const Eigen::PartialPivLU<Matrix<N>> lu(Matrix<N>::Identity() + P * G);
    // (I + P G)^-1 P is symmetric; the solve's is to rounding, and its
    // symmetric part is the accurate one.
    Matrix<N> X = lu.solve(P);
    X = 0.5 * (X + X.transpose()).eval();
    if (!navigation_noise_only) {
      Matrix<N> out = W;
      out.noalias() += A * X * A.transpose();
      P = 0.5 * (out + out.transpose());
      return;
    }
    // A = [top; 0 I], W on the navigation block: A X A^T changes X's navigation rows and columns.
    const NavRows<N> T = A.template topRows<kNav>() * X;
    const NavMatrix Pnn = T * A.template topRows<kNav>().transpose() + W.template topLeftCorner<kNav, kNav>();
    X.template topRightCorner<kNav, kCalib>() = T.template rightCols<kCalib>();
    X.template bottomLeftCorner<kCalib, kNav>() = T.template rightCols<kCalib>().transpose();
    X.template topLeftCorner<kNav, kNav>() = 0.5 * (Pnn + Pnn.transpose());
    P = X;
  }
  void symmetrise() {
    G = 0.5 * (G + G.transpose()).eval();
    W = 0.5 * (W + W.transpose()).eval();
  }
};

using MapKey = std::vector<long long>;

long long angle_key(double rad) { return std::llround(std::remainder(rad, 2.0 * M_PI) * 1e7); }
long long time_key(double s) { return std::llround(s * 1e6); }

}  // namespace

namespace {

class Prediction {
 public:
  virtual ~Prediction() = default;
  virtual ImuErrors predict(const RotationPath& path) const = 0;
  // SigmaPredictor::prepare.
  virtual void prepare(const std::vector<RotationPath>& paths, int threads) const = 0;
};

// The prediction on the first N states.
template <int N>
class MapPrediction final : public Prediction {
 public:
  MapPrediction(const Site& site, const SigmaPredictionSettings& st, bool kept)
      : site(site), walk(this->site, st), kept(kept) {
    StateVector scale;
    const FilterSettings& fs = st.calibration.filter;
    const double L = site.latitude_rad;
    const double rm = meridian_radius(L) + site.height_m, rn = prime_vertical_radius(L) + site.height_m;
    // The scale: the filter's prior sigmas with a generic alignment, 1 where a prior is zero.
    scale.segment<3>(idx::ATT) << 1e-3, 1e-3, 5e-3;
    scale.segment<3>(idx::VEL).setConstant(fs.initial_velocity_sigma_m_s);
    scale.segment<3>(idx::POS) << fs.initial_position_sigma_m / rm,
        fs.initial_position_sigma_m / (rn * std::cos(L)), fs.initial_position_sigma_m;
    scale.segment<kNumCalibParams>(idx::CALIB) = fs.prior_sigma.to_vector().cwiseAbs();
    scale[idx::ACCEL_DELAY] = default_filter_settings().prior_sigma.accel_delay_s;
    scale.segment<3>(idx::GYRO_BIAS_TEMP).setConstant(fs.gyro_bias_per_c_prior_rad_s);
    scale.segment<3>(idx::ACCEL_BIAS_TEMP).setConstant(fs.accel_bias_per_c_prior_m_s2);
    for (double& x : scale) x = x > 0.0 && std::isfinite(x) ? x : 1.0;
    this->scale = scale.head<N>();
  }

  // Consecutive stretches with one map: a dwell's steps of one length at
  // one attitude (the map of one, raised to the count), or the measurement
  // intervals of one motion (from the gimbal's angles where it starts and
  // the rotations it takes in, relative to that time).
  struct Run {
    MapKey key;
    std::size_t first = 0, count = 0;
    bool moving = false;
  };

  std::vector<Run> runs(const RotationPath& path, const GimbalTrajectory& g,
                        const std::vector<Stretch>& stretches) const {
    std::vector<Run> out;
    const auto angles = [&](MapKey& key, double t) {
      key.push_back(angle_key(g.axis_at(GimbalAxis::Outer, t).angle_rad));
      key.push_back(angle_key(g.axis_at(GimbalAxis::Inner, t).angle_rad));
    };
    for (std::size_t i = 0; i < stretches.size();) {
      const Stretch& s = stretches[i];
      Run run;
      run.first = i;
      run.moving = s.moving;
      if (!s.moving) {
        run.key = {0, time_key(s.span)};
        angles(run.key, walk.data_time(path, s.u + 0.5 * s.span));
        // Nothing moves between two still stretches: they are at one attitude.
        while (i + run.count < stretches.size() && !stretches[i + run.count].moving &&
               stretches[i + run.count].span == s.span)
          ++run.count;
      } else {
        while (i + run.count < stretches.size() && stretches[i + run.count].moving) ++run.count;
        const Stretch& last = stretches[i + run.count - 1];
        const double ts = walk.data_time(path, s.u), te = walk.data_time(path, last.u + last.span);
        const double a = std::min(ts, te), b = std::max(ts, te);
        run.key = {1, static_cast<long long>(run.count), time_key(last.span)};
        angles(run.key, ts);
        for (const RotationStep& r : path.steps) {
          if (r.start_s >= b || r.start_s + step_duration_s(r) <= a) continue;
          run.key.insert(run.key.end(), {r.axis == GimbalAxis::Outer ? 0 : 1, std::llround(r.angle_deg * 1e6),
                                         std::llround(r.rate_deg_s * 1e6), std::llround(r.accel_deg_s2 * 1e6),
                                         time_key(r.start_s - ts)});
        }
      }
      i += run.count;
      out.push_back(std::move(run));
    }
    return out;
  }

  std::shared_ptr<const RiccatiMap<N>> find(const MapKey& key) const {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = maps.find(key);
    return it == maps.end() ? nullptr : it->second;
  }
  std::shared_ptr<const RiccatiMap<N>> keep(const MapKey& key, RiccatiMap<N> m) const {
    const std::lock_guard<std::mutex> lock(mutex);
    return maps.emplace(key, std::make_shared<const RiccatiMap<N>>(std::move(m))).first->second;
  }

  // The time updates of a stretch composed and its measurement, in scaled states.
  void stretch(const RotationPath& path, const GimbalTrajectory& g, const Stretch& s, TimeUpdate<N>& u,
               Measurement<N>& H, Eigen::Matrix<double, 6, 1>& r) const {
    LinearisationPoint last;
    walk.time_updates(
        g, path, s,
        [&](const LinearisationPoint& p, double T) {
          u.add(error_dynamics_blocks(p), T, walk.qa_ * T, walk.qv_ * T, walk.qbg_ * T, walk.qba_ * T);
        },
        last);
    u.scale(scale);
    H = centre_measurement(last, walk.st_.calibration.initial_estimate.outer_lever_arm).H.leftCols<N>() *
        scale.asDiagonal();
    r = walk.r_ / walk.measurements(s);
  }

  // The map of stretches [first, first + count) built along the path.
  RiccatiMap<N> build(const RotationPath& path, const GimbalTrajectory& g,
                      const std::vector<Stretch>& stretches, std::size_t first, std::size_t count) const {
    RiccatiMap<N> m;
    for (std::size_t i = first; i < first + count; ++i) {
      TimeUpdate<N> u;
      Measurement<N> H;
      Eigen::Matrix<double, 6, 1> r;
      stretch(path, g, stretches[i], u, H, r);
      m.then_time_update(u);
      m.then_measurement(H, r);
    }
    return m;
  }

  std::shared_ptr<const RiccatiMap<N>> map(const MapKey& key,
                                           const std::function<RiccatiMap<N>()>& make) const {
    std::shared_ptr<const RiccatiMap<N>> m = find(key);
    return m ? m : keep(key, make());
  }
  // 2^bit steps of a dwell run's.
  std::shared_ptr<const RiccatiMap<N>> power(const RotationPath& path, const GimbalTrajectory& g,
                                             const std::vector<Stretch>& stretches, const Run& run,
                                             int bit) const {
    MapKey key = run.key;
    key.push_back(bit);
    return map(key, [&] {
      if (bit == 0) return build(path, g, stretches, run.first, 1);
      const std::shared_ptr<const RiccatiMap<N>> half = power(path, g, stretches, run, bit - 1);
      return half->then(*half);
    });
  }

  // For one path (not kept) a motion's recursion costs less than its map
  // and a dwell's squares are applied one by one. Kept, a motion and a whole
  // dwell have a map each, and so has a motion with the dwell after it (in
  // processing order): what a designer's plans are made of, one map
  // application each.
  void apply_once(const RotationPath& path, const GimbalTrajectory& g, const std::vector<Stretch>& stretches,
                  const Run& run, Matrix<N>& P) const {
    if (run.moving) {
      GainMatrix K;
      Innovation innovation;
      // The filter's update on all its states: it runs on the first N
      // where the others' covariance is zero.
      StateMatrix full = StateMatrix::Zero();
      MeasurementMatrix H_full = MeasurementMatrix::Zero();
      for (std::size_t i = run.first; i < run.first + run.count; ++i) {
        TimeUpdate<N> u;
        Measurement<N> H;
        Eigen::Matrix<double, 6, 1> r;
        stretch(path, g, stretches[i], u, H, r);
        u.propagate(P);
        full.topLeftCorner<N, N>() = P;
        H_full.leftCols<N>() = H;
        update_covariance(full, H_full, r, false, K, innovation);
        P = full.topLeftCorner<N, N>();
      }
      return;
    }
    int bit = 0;
    for (std::size_t bits = run.count; bits; bits >>= 1, ++bit)
      if (bits & 1) power(path, g, stretches, run, bit)->apply(P);
  }

  MapKey whole_key(const Run& run) const {
    MapKey key = run.key;
    if (!run.moving) key.push_back(-static_cast<long long>(run.count));
    return key;
  }
  std::shared_ptr<const RiccatiMap<N>> kept_map(const RotationPath& path, const GimbalTrajectory& g,
                                                const std::vector<Stretch>& stretches, const Run& run) const {
    if (run.moving) return map(run.key, [&] { return build(path, g, stretches, run.first, run.count); });
    return map(whole_key(run), [&] {
      std::shared_ptr<const RiccatiMap<N>> sum;
      int bit = 0;
      for (std::size_t bits = run.count; bits; bits >>= 1, ++bit)
        if (bits & 1) {
          const auto p = power(path, g, stretches, run, bit);
          sum = sum ? std::make_shared<const RiccatiMap<N>>(sum->then(*p)) : p;
        }
      return *sum;
    });
  }

  Matrix<N> initial_covariance(const RotationPath& path) const {
    return scale.cwiseInverse().asDiagonal() * walk.initial_covariance(path).topLeftCorner<N, N>() *
           scale.cwiseInverse().asDiagonal();
  }
  ImuErrors sigma(const Matrix<N>& P) const {
    StateMatrix full = StateMatrix::Zero();
    full.topLeftCorner<N, N>() = scale.asDiagonal() * P * scale.asDiagonal();
    return calibration_sigma(full);
  }

  // The maps in the order applied, from the covariance after the longest
  // sequence of them kept (a designer's candidates differ from the path
  // they were made from in one place: what comes before it in processing
  // order is shared). The covariance after a sequence is a function of its
  // maps only, so what is kept changes no figure.
  ImuErrors apply_kept(const RotationPath& path,
                       const std::vector<std::shared_ptr<const RiccatiMap<N>>>& seq) const {
    const long long root = time_key(walk.alignment_dwell(path));
    std::uint64_t node = 0;  // 0: no root yet
    std::shared_ptr<const Matrix<N>> from;
    std::size_t done = 0;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      const auto r = roots.find(root);
      if (r != roots.end()) {
        node = r->second;
        for (; done < seq.size(); ++done) {
          const auto it = after.find({node, seq[done].get()});
          if (it == after.end()) break;
          node = it->second.first;
          from = it->second.second;
        }
      }
    }
    Matrix<N> P = from ? *from : initial_covariance(path);
    bool keep = true;  // false once the sequences kept were cleared under this one
    for (std::size_t i = done; i < seq.size(); ++i) {
      seq[i]->apply(P);
      if (!keep) continue;
      const std::lock_guard<std::mutex> lock(mutex);
      if (after.size() >= kKeptCovariances) {
        after.clear();
        roots.clear();
        keep = false;
        continue;
      }
      if (node == 0) node = roots.emplace(root, ++last_node).first->second;
      node = after
                 .emplace(std::make_pair(node, seq[i].get()),
                          std::make_pair(++last_node, std::make_shared<const Matrix<N>>(P)))
                 .first->second.first;
    }
    return sigma(P);
  }

  // A path's stretches and their runs: what the maps it needs are found from.
  struct Walk {
    GimbalTrajectory g;
    std::vector<Stretch> stretches;
    std::vector<Run> runs;
  };
  Walk walk_of(const RotationPath& path) const {
    Walk w{GimbalTrajectory(path), walk.stretches(path), {}};
    w.runs = runs(path, w.g, w.stretches);
    return w;
  }

  // The kept maps of a path in the order applied, built where missing.
  std::vector<std::shared_ptr<const RiccatiMap<N>>> sequence(const RotationPath& path, const Walk& w) const {
    const std::vector<Run>& all = w.runs;
    std::vector<std::shared_ptr<const RiccatiMap<N>>> seq;
    for (std::size_t i = 0; i < all.size(); ++i) {
      std::shared_ptr<const RiccatiMap<N>> m;
      if (all[i].moving && i + 1 < all.size()) {
        MapKey key = whole_key(all[i]);
        const MapKey next = whole_key(all[i + 1]);
        key.push_back(2);  // a motion and a dwell
        key.insert(key.end(), next.begin(), next.end());
        m = map(key, [&] {
          return kept_map(path, w.g, w.stretches, all[i])
              ->then(*kept_map(path, w.g, w.stretches, all[i + 1]));
        });
        ++i;
      } else {
        m = kept_map(path, w.g, w.stretches, all[i]);
      }
      seq.push_back(std::move(m));
    }
    return seq;
  }

  ImuErrors predict(const RotationPath& path) const override {
    const Walk w = walk_of(path);
    if (kept) return apply_kept(path, sequence(path, w));
    Matrix<N> P = initial_covariance(path);
    for (const Run& run : w.runs) apply_once(path, w.g, w.stretches, run, P);
    return sigma(P);
  }

  void prepare(const std::vector<RotationPath>& paths, int threads) const override {
    std::vector<Walk> walks(paths.size());
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t i; (i = next.fetch_add(1)) < paths.size();) walks[i] = walk_of(paths[i]);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::min<int>(threads, static_cast<int>(paths.size())); ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    for (std::size_t i = 0; i < paths.size(); ++i) sequence(paths[i], walks[i]);
  }

 private:
  Site site;
  PredictionWalk walk;
  bool kept;  // maps kept for many paths
  Vector<N> scale;
  mutable std::mutex mutex;
  mutable std::map<MapKey, std::shared_ptr<const RiccatiMap<N>>> maps;
  // Covariances after sequences of maps: a sequence is a node, numbered,
  // from a root (the initial covariance's key) through the maps applied.
  // Bounded (cleared when full: about 50 MB), as only the sequences of the
  // paths the candidates come from are met again.
  static constexpr std::size_t kKeptCovariances = 4096;
  mutable std::map<long long, std::uint64_t> roots;
  mutable std::map<std::pair<std::uint64_t, const RiccatiMap<N>*>,
                   std::pair<std::uint64_t, std::shared_ptr<const Matrix<N>>>>
      after;
  mutable std::uint64_t last_node = 0;
};

// On the filter's active states: without the temperature coefficients where
// it leaves them out, a third less arithmetic in the maps ((46 / 40)^3).
std::unique_ptr<const Prediction> make_prediction(const Site& site, const SigmaPredictionSettings& st,
                                                  bool kept) {
  const FilterSettings& fs = st.calibration.filter;
  if (fs.estimate_bias_temperature && !fs.hold_calibration)
    return std::make_unique<const MapPrediction<kNumStates>>(site, st, kept);
  return std::make_unique<const MapPrediction<kStatesWithoutTemperature>>(site, st, kept);
}

}  // namespace

struct SigmaPredictor::Impl {
  std::unique_ptr<const Prediction> prediction;
};

ImuErrors predict_calibration_sigma(const RotationPath& path, const Site& site,
                                    const SigmaPredictionSettings& st) {
  if (st.calibration.filter.dense_reference) return predict_dense(path, site, st);
  return make_prediction(site, st, false)->predict(path);
}

SigmaPredictor::SigmaPredictor(const Site& site, const SigmaPredictionSettings& settings)
    : impl_(new Impl{make_prediction(site, settings, true)}) {}
SigmaPredictor::~SigmaPredictor() = default;

ImuErrors SigmaPredictor::predict(const RotationPath& path) const { return impl_->prediction->predict(path); }

void SigmaPredictor::prepare(const std::vector<RotationPath>& paths, int threads) const {
  impl_->prediction->prepare(paths, threads);
}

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
  NavRows<kNumStates> phi_top = NavRows<kNumStates>::Identity();
  StateMatrix P = prior.cwiseAbs2().asDiagonal();
  // Not studied, the coefficients keep their prior and no correlation (their
  // columns of F are zero): left out of the walk's covariance as the filter
  // leaves them out, its measurement updates run on the other states.
  if (studied < kNumStates) P.diagonal().tail<kNumStates - kStatesWithoutTemperature>().setZero();
  const double qa = fs.gyro_arw_rad_sqrt_s * fs.gyro_arw_rad_sqrt_s;
  const double qv = fs.accel_vrw_m_s_sqrt_s * fs.accel_vrw_m_s_sqrt_s;
  for (double t = 0.0; t < path.end_s;) {
    const double dt = std::min(moving(g, t) ? st.moving_step_s : st.static_step_s, path.end_s - t);
    // A steady warm-up over the path: the offset from its mean, linear in time.
    const double mid = t + 0.5 * dt;
    const LinearisationPoint p = nominal_point(g, site, st.C_n_b, mid, TimeDirection::Forward,
                                               st.temperature_span_c * (mid / path.end_s - 0.5));
    // Fourth order: the model's chains are at most four integrations deep and
    // |F dt| stays below 0.1 apart from the nilpotent couplings. With
    // F = [A B; 0 0] / dt, (F dt)^k = [A^k A^(k-1) B; 0 0]: Phi = [e g B; 0 I].
    const ErrorDynamics f = error_dynamics_blocks(p);
    const NavMatrix A = f.nav * dt, A2 = A * A, A3 = A2 * A;
    const NavMatrix e = NavMatrix::Identity() + A + A2 / 2.0 + A3 / 6.0 + A2 * A2 / 24.0;
    const NavMatrix gB = NavMatrix::Identity() + A / 2.0 + A2 / 6.0 + A3 / 24.0;
    TimeUpdate<kNumStates> step;
    step.top.leftCols<kNav>() = e;
    step.top.rightCols<kNumStates - kNav>() = gB * calibration_coupling<kNumStates>(f, dt);
    step.Q.diagonal().segment<3>(idx::ATT).setConstant(qa * dt);
    step.Q.diagonal().segment<3>(idx::VEL).setConstant(qv * dt);
    phi_top = (e * phi_top).eval();
    phi_top.rightCols<kNumStates - kNav>() += step.top.rightCols<kNumStates - kNav>();
    step.propagate(P);
    t += dt;

    // The filter's measurements over this step, lumped into one with R / n.
    // H phi_total, phi_total = [phi_top; 0 I].
    const double n_meas = dt * fs.measurement_rate_hz;
    const MeasurementMatrix H = centre_measurement(p, Vec3::Zero()).H;
    MeasurementMatrix Hphi = H.leftCols<kNav>() * phi_top;
    Hphi.rightCols<kNumStates - kNav>() += H.rightCols<kNumStates - kNav>();
    const MeasurementMatrix rows = (r / n_meas).cwiseSqrt().cwiseInverse().asDiagonal() * Hphi * S;
    gram.selfadjointView<Eigen::Lower>().rankUpdate(rows.transpose());
    GainMatrix K;
    Innovation innovation;
    update_covariance(P, H, r / n_meas, false, K, innovation);
  }
  gram = gram.selfadjointView<Eigen::Lower>();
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
  if (studied < kNumStates)
    P.diagonal().tail<kNumStates - kStatesWithoutTemperature>() =
        prior.tail<kNumStates - kStatesWithoutTemperature>().cwiseAbs2();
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

}  // namespace rinscal
