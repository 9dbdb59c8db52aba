#include "rinscal/calibration/calibration_filter.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "rinscal/math/units.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define RINSCAL_AVX2_KERNELS 1
#include <immintrin.h>
#endif

namespace rinscal {

double default_gyro_bias_drift_rad_s_sqrt_s() {
  // A bias that wanders by 0.01 deg/h and 20 ug (1 sigma) over 30 minutes,
  // the warm-up of docs/accuracy.md ("Model"): 0.014 deg/h/sqrt(h) and
  // 28 ug/sqrt(h), as the settings file writes them.
  return units::deg_per_h_per_sqrt_h(0.014);
}
double default_accel_bias_drift_m_s2_sqrt_s() { return units::ug_per_sqrt_h(28.0); }

const char* calibration_state_name(int state) {
  static const char* const temperature[6] = {"temperature.gyro.bias.x",  "temperature.gyro.bias.y",
                                             "temperature.gyro.bias.z",  "temperature.accel.bias.x",
                                             "temperature.accel.bias.y", "temperature.accel.bias.z"};
  if (state == idx::ACCEL_DELAY) return "timing.accel_delay";
  if (state >= idx::BIAS_TEMP) return temperature[state - idx::BIAS_TEMP];
  return calib_param_names()[static_cast<std::size_t>(state - idx::CALIB)];
}

FilterSettings default_filter_settings() {
  FilterSettings s;
  s.gyro_arw_rad_sqrt_s = units::deg_per_sqrt_h(0.0005);
  s.accel_vrw_m_s_sqrt_s = units::ug_per_sqrt_hz(20);
  s.gyro_quantum_rad = units::arcsec(0.2);
  s.accel_quantum_m_s = 1e-5;
  ImuErrors& p = s.prior_sigma;
  p.gyro_scale.setConstant(units::ppm(100));
  p.gyro_misalignment.setConstant(units::arcsec(600));
  p.gyro_bias.setConstant(units::deg_per_h(0.05));
  p.accel_scale.setConstant(units::ppm(100));
  p.accel_misalignment.setConstant(units::arcsec(600));
  p.accel_bias.setConstant(units::ug(1000));
  p.accel_quadratic.setConstant(units::ug_per_g2(30));
  p.inner_lever_arm.setConstant(units::mm(10));
  p.outer_lever_arm.setConstant(units::mm(100));
  p.accel_delay_s = units::ms(1.0);
  // A navigation-grade unit's biases move by up to about this per degC.
  s.gyro_bias_per_c_prior_rad_s = units::deg_per_h(0.01);
  s.accel_bias_per_c_prior_m_s2 = units::ug(50.0);
  return s;
}

ErrorDynamics error_dynamics_blocks(const LinearisationPoint& p) {
  const Mat3& C = p.C_n_I;
  const Vec3& w_I = p.w_I;
  const Vec3& f_I = p.f_I;
  const Vec3& w2 = p.w2_I;
  const Latitude L(p.position.latitude_rad);
  const double h = p.position.height_m;
  const double rm = L.meridian_radius() + h, rn = L.prime_vertical_radius() + h;
  const double sign = p.direction == TimeDirection::Forward ? 1.0 : -1.0;
  const double cl = L.cos, sl = L.sin, tl = sl / cl;
  const Vec3& v = p.v_n;
  const Vec3 w_ie = sign * L.earth_rate_n();
  const Vec3 w_en = L.transport_rate_n(v, h);
  const Vec3 f_n = C * f_I;

  // Error dynamics in ENU (docs/filter.md; paper Eq. 9 with PSINS's blocks).
  Mat3 Mav, M1 = Mat3::Zero(), M2 = Mat3::Zero(), Mpv, Mpp = Mat3::Zero();
  Mav << 0, -1 / rm, 0, 1 / rn, 0, 0, tl / rn, 0, 0;
  M1(1, 0) = -sign * wgs84::kOmegaIe * sl;
  M1(2, 0) = sign * wgs84::kOmegaIe * cl;
  M2(0, 2) = v.y() / (rm * rm);
  M2(1, 2) = -v.x() / (rn * rn);
  M2(2, 0) = v.x() / (rn * cl * cl);
  M2(2, 2) = -v.x() * tl / (rn * rn);
  Mpv << 0, 1 / rm, 0, 1 / (rn * cl), 0, 0, 0, 0, 1;
  Mpp(0, 2) = -v.y() / (rm * rm);
  Mpp(1, 0) = v.x() * tl / (rn * cl);
  Mpp(1, 2) = -v.x() / (rn * rn * cl);

  ErrorDynamics F;
  auto& N = F.nav;
  N.block<3, 3>(idx::ATT, idx::ATT) = -skew(w_ie + w_en);
  N.block<3, 3>(idx::ATT, idx::VEL) = Mav;
  N.block<3, 3>(idx::ATT, idx::POS) = M1 + M2;
  N.block<3, 3>(idx::VEL, idx::ATT) = skew(f_n);
  N.block<3, 3>(idx::VEL, idx::VEL) = skew(v) * Mav - skew(2.0 * w_ie + w_en);
  N.block<3, 3>(idx::VEL, idx::POS) = skew(v) * (2.0 * M1 + M2);
  // Gravity falls with height: an error dh feeds back as 2 g / R dh (vertical channel).
  N(idx::VEL + 2, idx::POS + 2) += 2.0 * L.normal_gravity(h) / std::sqrt(rm * rn);
  N.block<3, 3>(idx::POS, idx::ATT).setZero();
  N.block<3, 3>(idx::POS, idx::VEL) = Mpv;
  N.block<3, 3>(idx::POS, idx::POS) = Mpp;

  // Gyro errors (Eq. 9, M_g; Eq. 20): columns of the rate the mechanisation
  // was fed; the bias enters with the sign of time.
  Eigen::Matrix<double, 3, 6> Mg = Eigen::Matrix<double, 3, 6>::Zero();
  Mg(0, 0) = w_I.x();
  Mg(1, 1) = w_I.x();
  Mg(2, 2) = w_I.x();
  Mg(1, 3) = w_I.y();
  Mg(2, 4) = w_I.y();
  Mg(2, 5) = w_I.z();
  F.gyro.leftCols<6>() = -C * Mg;
  F.gyro.rightCols<3>() = -sign * C;
  // Accelerometer errors (M_a): [fx I, fy I, fz I, diag(f^2), -diag(|w|^2 - w_j^2), I].
  constexpr int quad = idx::ACCEL_QUAD - idx::ACCEL_MATRIX, inner = idx::INNER_LEVER - idx::ACCEL_MATRIX,
                bias = idx::ACCEL_BIAS - idx::ACCEL_MATRIX;
  for (int j = 0; j < 3; ++j) F.accel.middleCols<3>(3 * j) = C * f_I[j];
  F.accel.middleCols<3>(quad) = C * f_I.cwiseProduct(f_I).asDiagonal();
  F.accel.middleCols<3>(inner) = -C * (Vec3::Constant(w2.sum()) - w2).asDiagonal();
  F.accel.middleCols<3>(bias) = C;
  // Accelerometer delay x = d - d_est: the compensated force is
  // f(t - x) = f - x df/dt, and a force fixed in n turns in I as
  // df/dt = f x w (imu.h); reversed, the mechanisation is fed -w.
  F.delay = -sign * C * f_I.cross(w_I);
  F.temperature_offset_c = p.temperature_offset_c;
  return F;
}

StateMatrix error_dynamics(const LinearisationPoint& p) {
  const ErrorDynamics b = error_dynamics_blocks(p);
  StateMatrix F = StateMatrix::Zero();
  F.topLeftCorner<idx::CALIB, idx::CALIB>() = b.nav;
  F.block<3, kGyroStates>(idx::ATT, idx::GYRO_MATRIX) = b.gyro;
  F.block<3, kAccelStates>(idx::VEL, idx::ACCEL_MATRIX) = b.accel;
  F.block<3, 1>(idx::VEL, idx::ACCEL_DELAY) = b.delay;
  // b(T) = b + k (T - T_ref): the coefficient's column is the bias's times the offset.
  F.block<3, 3>(idx::ATT, idx::GYRO_BIAS_TEMP) = b.gyro.rightCols<3>() * b.temperature_offset_c;
  F.block<3, 3>(idx::VEL, idx::ACCEL_BIAS_TEMP) = b.accel.rightCols<3>() * b.temperature_offset_c;
  return F;
}

ErrorDynamics error_dynamics_blocks(const StateMatrix& F) {
  ErrorDynamics b{
      F.topLeftCorner<idx::CALIB, idx::CALIB>(), F.block<3, kGyroStates>(idx::ATT, idx::GYRO_MATRIX),
      F.block<3, kAccelStates>(idx::VEL, idx::ACCEL_MATRIX), F.block<3, 1>(idx::VEL, idx::ACCEL_DELAY)};
  // The offset back from the accelerometer bias block (C, orthonormal, never zero).
  const Mat3 bias = F.block<3, 3>(idx::VEL, idx::ACCEL_BIAS);
  b.temperature_offset_c =
      (bias.transpose() * F.block<3, 3>(idx::VEL, idx::ACCEL_BIAS_TEMP)).trace() / bias.squaredNorm();
  return b;
}

CentreMeasurement centre_measurement(const LinearisationPoint& p, const Vec3& l) {
  const Mat3& C = p.C_n_I;
  const double L = p.position.latitude_rad, h = p.position.height_m;
  const double rm = meridian_radius(L) + h, rn = prime_vertical_radius(L) + h;
  const double sign = p.direction == TimeDirection::Forward ? 1.0 : -1.0;
  const Vec3 w_in = sign * earth_rate_n(L) + transport_rate_n(p.v_n, L, h);
  const Vec3 w_nI_I = p.w_I - C.transpose() * w_in;
  const Vec3 u_v = C * w_nI_I.cross(l);
  const Vec3 Cl = C * l;
  Mat3 F32;
  F32 << 0, 1 / rm, 0, 1 / (rn * std::cos(L)), 0, 0, 0, 0, 1;
  CentreMeasurement m;
  m.v_centre_n = p.v_n - u_v;
  m.p_centre = Vec3(L, p.position.longitude_rad, h) - F32 * Cl;
  // Eq. 12-13 for our sign conventions (docs/filter.md).
  m.H.setZero();
  m.H.block<3, 3>(0, idx::ATT) = -skew(u_v);
  m.H.block<3, 3>(0, idx::VEL) = Mat3::Identity();
  m.H.block<3, 3>(0, idx::OUTER_LEVER) = C * skew(w_nI_I);
  m.H.block<3, 3>(3, idx::ATT) = -F32 * skew(Cl);
  m.H.block<3, 3>(3, idx::POS) = Mat3::Identity();
  m.H.block<3, 3>(3, idx::OUTER_LEVER) = F32 * C;
  return m;
}

Eigen::Matrix<double, 6, 1> measurement_noise(const FilterSettings& s, const Site& position) {
  const double L = position.latitude_rad, h = position.height_m;
  const double rm = meridian_radius(L) + h, rn = prime_vertical_radius(L) + h;
  const double sv = s.meas_velocity_sigma_m_s, sp = s.meas_position_sigma_m;
  Eigen::Matrix<double, 6, 1> r;
  r << sv * sv, sv * sv, sv * sv, std::pow(sp / rm, 2), std::pow(sp / (rn * std::cos(L)), 2), sp * sp;
  return r;
}

PaddedCompensation::PaddedCompensation(const Compensation& c)
    : gyro_inverse{},
      accel_inverse{},
      gyro_bias{},
      accel_bias{},
      inner_lever_arm{},
      accel_quadratic{},
      accel_delay_s(c.errors.accel_delay_s) {
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      gyro_inverse[j][i] = c.gyro_inverse(i, j);
      accel_inverse[j][i] = c.accel_inverse(i, j);
    }
  std::copy_n(c.errors.gyro_bias.data(), 3, gyro_bias);
  std::copy_n(c.errors.accel_bias.data(), 3, accel_bias);
  std::copy_n(c.errors.inner_lever_arm.data(), 3, inner_lever_arm);
  std::copy_n(c.errors.accel_quadratic.data(), 3, accel_quadratic);
}

void CovarianceInterval::add_step(const ErrorDynamics& f, double T, double q_att, double q_vel) {
  Step& s = steps_.emplace_back();
  s.A.setZero();
  s.A.topLeftCorner<idx::CALIB, idx::CALIB>() = f.nav * T;
  s.gyro = f.gyro * T;
  s.accel = f.accel * T;
  s.delay = f.delay * T;
  s.temperature_offset_c = f.temperature_offset_c;
  s.q_att = q_att;
  s.q_vel = q_vel;
}

namespace {

bool detect_avx2_fma() {
#ifdef RINSCAL_AVX2_KERNELS
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

CovarianceKernels initial_kernels() {
  const char* forced = std::getenv("RINSCAL_COVARIANCE_KERNELS");
  const bool portable = forced && std::strcmp(forced, "portable") == 0;
  return detect_avx2_fma() && !portable ? CovarianceKernels::Avx2Fma : CovarianceKernels::Portable;
}

std::atomic<CovarianceKernels>& kernels() {
  static std::atomic<CovarianceKernels> k{initial_kernels()};
  return k;
}

}  // namespace

bool avx2_fma_available() {
  static const bool available = detect_avx2_fma();
  return available;
}

CovarianceKernels covariance_kernels() { return kernels().load(std::memory_order_relaxed); }

bool set_covariance_kernels(CovarianceKernels k) {
  if (k == CovarianceKernels::Avx2Fma && !avx2_fma_available()) return false;
  kernels().store(k, std::memory_order_relaxed);
  return true;
}

namespace {

#ifdef RINSCAL_AVX2_KERNELS
// The AVX2/FMA kernels: column-major products on raw storage, C's rows in
// registers of four (the navigation blocks padded to 12 rows, the 40 states
// of the measurement update as they are). Compiled for AVX2 and FMA
// whatever the build's flags and called only where the CPU has both.
namespace avx2 {

// C (m x n, column stride ldc) += alpha A B, A m x k (column stride lda), m
// a multiple of 4, B(p, j) = b[p * bp + j * bj]: each of J columns of C in R
// registers, accumulated over k in R x J independent chains (the FMA's
// latency hidden), then added to C once.
template <int R, int J>
__attribute__((target("avx2,fma"))) inline void block(int k, const double* a, int lda, const double* b,
                                                      int bp, int bj, double alpha, double* c, int ldc) {
  __m256d acc[J][R];
  for (int j = 0; j < J; ++j)
    for (int r = 0; r < R; ++r) acc[j][r] = _mm256_setzero_pd();
  for (int p = 0; p < k; ++p) {
    __m256d col[R];
    for (int r = 0; r < R; ++r) col[r] = _mm256_loadu_pd(a + p * lda + 4 * r);
    for (int j = 0; j < J; ++j) {
      const __m256d x = _mm256_broadcast_sd(b + p * bp + j * bj);
      for (int r = 0; r < R; ++r) acc[j][r] = _mm256_fmadd_pd(col[r], x, acc[j][r]);
    }
  }
  const __m256d s = _mm256_set1_pd(alpha);
  for (int j = 0; j < J; ++j)
    for (int r = 0; r < R; ++r) {
      double* out = c + j * ldc + 4 * r;
      _mm256_storeu_pd(out, _mm256_fmadd_pd(acc[j][r], s, _mm256_loadu_pd(out)));
    }
}

// The columns of C in groups of J (R x J accumulators within the 16 registers), the rest one by one.
template <int R, int J>
__attribute__((target("avx2,fma"))) inline void rows(int n, int k, const double* a, int lda, const double* b,
                                                     int bp, int bj, double alpha, double* c, int ldc) {
  int j = 0;
  for (; j + J <= n; j += J) block<R, J>(k, a, lda, b + j * bj, bp, bj, alpha, c + j * ldc, ldc);
  for (; j < n; ++j) block<R, 1>(k, a, lda, b + j * bj, bp, bj, alpha, c + j * ldc, ldc);
}

__attribute__((target("avx2,fma"))) void multiply_add(int m, int n, int k, const double* a, int lda,
                                                      const double* b, int bp, int bj, double alpha,
                                                      double* c, int ldc) {
  int i = 0;
  for (; i + 16 <= m; i += 16) rows<4, 2>(n, k, a + i, lda, b, bp, bj, alpha, c + i, ldc);
  switch ((m - i) / 4) {
    case 3:
      rows<3, 3>(n, k, a + i, lda, b, bp, bj, alpha, c + i, ldc);
      break;
    case 2:
      rows<2, 4>(n, k, a + i, lda, b, bp, bj, alpha, c + i, ldc);
      break;
    case 1:
      rows<1, 4>(n, k, a + i, lda, b, bp, bj, alpha, c + i, ldc);
      break;
    default:
      break;
  }
}

}  // namespace avx2
#endif

// P <- [Phi Gamma; 0 I] P [Phi Gamma; 0 I]^T + Q on P's first N rows and
// columns (N: all the states, or those without the temperature
// coefficients, whose rows and columns are then zero and stay so). With the
// navigation and the coupled states first and the t = N - d tail states
// last (the delay, then the coefficients), X = [Phi Gamma] P_(n+m),all +
// Gamma_t P_t,all:
//   P_nc' = X_c,   P_nn' = X_(n+m) [Phi Gamma]^T + X_t Gamma_t^T + Q.
template <int N, class Block, class Psi, class Gamma, class Tail, class Q>
void compose(Block P, const Psi& psi, const Gamma& gamma, const Tail& gamma_t, const Q& q) {
  constexpr int n = idx::CALIB, m = kGyroStates + kAccelStates, d = idx::ACCEL_DELAY, t = N - d, c = N - n,
                np = n + 1;
  Eigen::Matrix<double, np, n + m> T;
  T << psi.template leftCols<n>(), gamma;
  const auto tail = gamma_t.template leftCols<t>();
  Eigen::Matrix<double, np, N> X = T.lazyProduct(P.template topRows<n + m>());
  X.noalias() += tail.lazyProduct(P.template middleRows<t>(d));
  const Eigen::Matrix<double, np, np> Pnn = X.template leftCols<n + m>().lazyProduct(T.transpose()) +
                                            X.template rightCols<t>() * tail.transpose() + q;
  P.template topLeftCorner<n, n>() = Pnn.template topLeftCorner<n, n>();
  P.template topRightCorner<n, c>() = X.template topRightCorner<n, c>();
  P.template bottomLeftCorner<c, n>() = X.template topRightCorner<n, c>().transpose();
}

bool temperature_left_out(const StateMatrix& P) {
  return (P.diagonal().segment<6>(idx::BIAS_TEMP).array() == 0.0).all();
}

#ifdef RINSCAL_AVX2_KERNELS
namespace avx2 {

// The composition of CovarianceInterval::apply on the 40 states without the
// temperature coefficients, the same arithmetic on 12-row blocks: T = [Psi
// Gamma] (12 x 36; rows 9-11 zero), the delay's column of Gamma and Q.
constexpr int kRows = 12, kNav = idx::CALIB, kCoupled = kNav + kGyroStates + kAccelStates,
              kActive = kStatesWithoutTemperature, kLd = kNumStates;
static_assert(kActive % 4 == 0, "the measurement update's rows in registers of four");

struct Interval {
  double T[kRows * kCoupled] = {};
  double delay[kRows] = {};
  double Q[kRows * kNav] = {};
  Interval() {
    for (int i = 0; i < kNav; ++i) T[i + kRows * i] = 1.0;
  }
  // One step, backwards: A is the padded Fnn T (column stride a_ld).
  __attribute__((target("avx2,fma"))) void step(const double* A, int a_ld, const double* gyro,
                                                const double* accel, const double* dly, double q_att,
                                                double q_vel) {
    double Y[kRows * kNav] = {}, W[kRows * 6];
    double* psi = T;
    multiply_add(kRows, kNav, kNav, psi, kRows, A, 1, a_ld, 1.0, Y, kRows);
    for (int i = 0; i < kRows * 6; ++i) W[i] = psi[i] + 0.5 * Y[i];
    multiply_add(kRows, kGyroStates, 3, W, kRows, gyro, 1, 3, 1.0, T + kRows * kNav, kRows);
    multiply_add(kRows, kAccelStates, 3, W + kRows * 3, kRows, accel, 1, 3, 1.0,
                 T + kRows * (kNav + kGyroStates), kRows);
    multiply_add(kRows, 1, 3, W + kRows * 3, kRows, dly, 1, 0, 1.0, delay, kRows);
    multiply_add(kRows, kNav, 3, psi, kRows, psi, kRows, 1, q_att, Q, kRows);
    multiply_add(kRows, kNav, 3, psi + kRows * 3, kRows, psi + kRows * 3, kRows, 1, q_vel, Q, kRows);
    for (int i = 0; i < kRows * kNav; ++i) psi[i] += Y[i];
    multiply_add(kRows, kNav, kNav, Y, kRows, A, 1, a_ld, 0.5, psi, kRows);
  }
  // compose<kActive> (below) with these blocks.
  __attribute__((target("avx2,fma"))) void compose(double* P) const {
    constexpr int d = idx::ACCEL_DELAY;
    double X[kRows * kActive] = {}, Pnn[kRows * kNav];
    multiply_add(kRows, kActive, kCoupled, T, kRows, P, 1, kLd, 1.0, X, kRows);
    multiply_add(kRows, kActive, 1, delay, kRows, P + d, 1, kLd, 1.0, X, kRows);
    std::memcpy(Pnn, Q, sizeof Pnn);
    multiply_add(kRows, kNav, kCoupled, X, kRows, T, kRows, 1, 1.0, Pnn, kRows);
    multiply_add(kRows, kNav, 1, X + kRows * d, kRows, delay, 1, 1, 1.0, Pnn, kRows);
    for (int j = 0; j < kNav; ++j)
      for (int i = 0; i < kNav; ++i) P[i + kLd * j] = Pnn[i + kRows * j];
    for (int j = kNav; j < kActive; ++j)
      for (int i = 0; i < kNav; ++i) P[i + kLd * j] = P[j + kLd * i] = X[i + kRows * j];
  }
};

// Compensation::apply in registers of four, lane 3 zero throughout: the
// matrix products as columns times broadcast lanes, the size effect's |a|^2
// and the cross product by lane rotations that keep lane 3 in place. Same
// terms, same order of the fixed-point steps; FMA rounding only.
// Element by element: the samples were just stored so, and one wide load of
// narrower stores waits for them to retire instead of forwarding.
__attribute__((target("avx2,fma"))) inline __m256d load3(const Vec3& v) {
  return _mm256_set_pd(0.0, v[2], v[1], v[0]);
}
__attribute__((target("avx2,fma"))) inline void store3(__m256d x, Vec3& v) {
  _mm_storeu_pd(v.data(), _mm256_castpd256_pd128(x));
  _mm_store_sd(v.data() + 2, _mm256_extractf128_pd(x, 1));
}
// (x1, x2, x0, x3): twice, (x2, x0, x1, x3).
__attribute__((target("avx2,fma"))) inline __m256d rotate(__m256d x) {
  return _mm256_permute4x64_pd(x, 0xC9);
}
__attribute__((target("avx2,fma"))) inline __m256d product(const double (*m)[4], __m256d x) {
  const __m256d p = _mm256_mul_pd(_mm256_load_pd(m[0]), _mm256_permute4x64_pd(x, 0x00));
  return _mm256_fmadd_pd(_mm256_load_pd(m[2]), _mm256_permute4x64_pd(x, 0xAA),
                         _mm256_fmadd_pd(_mm256_load_pd(m[1]), _mm256_permute4x64_pd(x, 0x55), p));
}
__attribute__((target("avx2,fma"))) void compensate(const PaddedCompensation& c, const Vec3& dtheta_meas,
                                                    const Vec3& dv_meas, double dt_s, Vec3& dtheta_out,
                                                    Vec3& dv_out) {
  const double per_s = 1.0 / dt_s;
  const __m256d dt = _mm256_set1_pd(dt_s), per = _mm256_set1_pd(per_s);
  const __m256d dtheta =
      product(c.gyro_inverse, _mm256_fnmadd_pd(_mm256_load_pd(c.gyro_bias), dt, load3(dtheta_meas)));
  const __m256d a2 = _mm256_mul_pd(dtheta, dtheta);
  const __m256d sum = _mm256_add_pd(_mm256_add_pd(a2, rotate(a2)), rotate(rotate(a2)));
  const __m256d size =
      _mm256_mul_pd(_mm256_mul_pd(_mm256_sub_pd(sum, a2), _mm256_load_pd(c.inner_lever_arm)), per);
  const __m256d linear =
      _mm256_add_pd(_mm256_fnmadd_pd(_mm256_load_pd(c.accel_bias), dt, load3(dv_meas)), size);
  const __m256d dv0 = product(c.accel_inverse, linear);
  const __m256d quadratic = _mm256_mul_pd(_mm256_load_pd(c.accel_quadratic), per);
  __m256d dv = dv0;
  for (int i = 0; i < 2; ++i)
    dv = _mm256_sub_pd(dv0, product(c.accel_inverse, _mm256_mul_pd(quadratic, _mm256_mul_pd(dv, dv))));
  // dv x dtheta = dv.yzx dtheta.zxy - dv.zxy dtheta.yzx
  const __m256d cross =
      _mm256_fmsub_pd(rotate(dv), rotate(rotate(dtheta)), _mm256_mul_pd(rotate(rotate(dv)), rotate(dtheta)));
  store3(dtheta, dtheta_out);
  store3(_mm256_fmadd_pd(_mm256_set1_pd(c.accel_delay_s * per_s), cross, dv), dv_out);
}

}  // namespace avx2
#endif

}  // namespace

void CovarianceInterval::apply(StateMatrix& P) {
  if (steps_.empty()) return;
  constexpr int m = kGyroStates + kAccelStates, np = kPadded, d = idx::ACCEL_DELAY, t = kNumStates - d;
  static_assert(idx::ACCEL_MATRIX == idx::GYRO_MATRIX + kGyroStates && idx::OUTER_LEVER == idx::CALIB + m &&
                    idx::BIAS_TEMP == d + 1 && idx::ACCEL_BIAS_TEMP == idx::GYRO_BIAS_TEMP + 3 &&
                    kNumStates == idx::ACCEL_BIAS_TEMP + 3,
                "the coupled calibration states come first, then the outer lever arm, the delay and the "
                "temperature coefficients last");
  // Step k: Phi_k = [phi G B; 0 I] with phi = I + A + A^2 / 2 and G = I + A / 2,
  // the two terms of (F T)^2 / 2. Backwards from the last step, with Psi the
  // product of the phi after step k: Phi = Psi_0, Gamma = sum Psi_k+1 G_k B_k,
  // Q = sum Psi_k+1 Q_k Psi_k+1^T. Psi G and Psi phi share Y = Psi A. The
  // padding row stays zero in Y, W, Gamma and Q. A coefficient's column of
  // B_k is its bias's times the step's temperature offset.
#ifdef RINSCAL_AVX2_KERNELS
  if (covariance_kernels() == CovarianceKernels::Avx2Fma && temperature_left_out(P)) {
    avx2::Interval interval;
    for (auto s = steps_.rbegin(); s != steps_.rend(); ++s)
      interval.step(s->A.data(), kPadded, s->gyro.data(), s->accel.data(), s->delay.data(), s->q_att,
                    s->q_vel);
    steps_.clear();
    interval.compose(P.data());
    add_bias_drift_to(P);
    return;
  }
#endif
  Padded psi = Padded::Identity();
  Eigen::Matrix<double, np, m> gamma = Eigen::Matrix<double, np, m>::Zero();
  // The tail: the delay's column, then the gyro and accelerometer coefficients'.
  Eigen::Matrix<double, np, t> gamma_t = Eigen::Matrix<double, np, t>::Zero();
  Padded Q = Padded::Zero();
  for (auto s = steps_.rbegin(); s != steps_.rend(); ++s) {
    const Padded Y = psi.lazyProduct(s->A);
    const Eigen::Matrix<double, np, 6> W = psi.leftCols<6>() + 0.5 * Y.leftCols<6>();
    gamma.leftCols<kGyroStates>().noalias() += W.leftCols<3>().lazyProduct(s->gyro);
    gamma.rightCols<kAccelStates>().noalias() += W.rightCols<3>().lazyProduct(s->accel);
    gamma_t.col(0).noalias() += W.rightCols<3>() * s->delay;
    if (s->temperature_offset_c != 0.0) {
      gamma_t.middleCols<3>(1).noalias() +=
          s->temperature_offset_c * W.leftCols<3>().lazyProduct(s->gyro.rightCols<3>());
      gamma_t.rightCols<3>().noalias() +=
          s->temperature_offset_c * W.rightCols<3>().lazyProduct(s->accel.rightCols<3>());
    }
    Q.noalias() += s->q_att * psi.leftCols<3>().lazyProduct(psi.leftCols<3>().transpose());
    Q.noalias() += s->q_vel * psi.middleCols<3>(3).lazyProduct(psi.middleCols<3>(3).transpose());
    psi += Y + 0.5 * Y.lazyProduct(s->A);
  }
  steps_.clear();
  if (temperature_left_out(P))
    compose<kStatesWithoutTemperature>(
        P.topLeftCorner<kStatesWithoutTemperature, kStatesWithoutTemperature>(), psi, gamma, gamma_t, Q);
  else
    compose<kNumStates>(P.topLeftCorner<kNumStates, kNumStates>(), psi, gamma, gamma_t, Q);
  add_bias_drift_to(P);
}

void CovarianceInterval::add_bias_drift_to(StateMatrix& P) {
  P.diagonal().segment<3>(idx::GYRO_BIAS).array() += q_gyro_bias_;
  P.diagonal().segment<3>(idx::ACCEL_BIAS).array() += q_accel_bias_;
  q_gyro_bias_ = q_accel_bias_ = 0.0;
}

void propagate_covariance(StateMatrix& P, const StateMatrix& F, double T, bool dense) {
  if (dense) {
    const StateMatrix FT = F * T;
    const StateMatrix Phi = StateMatrix::Identity() + FT + 0.5 * FT * FT;
    P = Phi * P * Phi.transpose();
    return;
  }
  CovarianceInterval step;
  step.add_step(error_dynamics_blocks(F), T, 0.0, 0.0);
  step.apply(P);
}

namespace {

// The structured update on P's first N rows and columns and K's first N
// rows (the rest of K zero): with the temperature coefficients left out,
// their rows of P and K are zero.
template <int N>
bool structured_update(StateMatrix& P, const MeasurementMatrix& H, const Eigen::Matrix<double, 6, 1>& r,
                       GainMatrix& K, Innovation& innovation) {
  // H has non-zero columns only for the navigation states and the outer
  // lever arm; the structured products skip the 27 zero columns.
  constexpr int nav = idx::CALIB, lever = idx::OUTER_LEVER;
  auto Pn = P.topLeftCorner<N, N>();
#ifdef RINSCAL_AVX2_KERNELS
  const bool avx = N == avx2::kActive && covariance_kernels() == CovarianceKernels::Avx2Fma;
#else
  constexpr bool avx = false;
#endif
  Eigen::Matrix<double, N, 6> PHt;
  if (avx) {
#ifdef RINSCAL_AVX2_KERNELS
    PHt.setZero();
    avx2::multiply_add(N, 6, nav, P.data(), kNumStates, H.data(), 6, 1, 1.0, PHt.data(), N);
    avx2::multiply_add(N, 6, 3, P.data() + kNumStates * lever, kNumStates, H.data() + 6 * lever, 6, 1, 1.0,
                       PHt.data(), N);
#endif
  } else {
    PHt = Pn.template leftCols<nav>() * H.leftCols<nav>().transpose() +
          Pn.template middleCols<3>(lever) * H.middleCols<3>(lever).transpose();
  }
  Eigen::Matrix<double, 6, 6>& S = innovation.S;
  S = H.leftCols<nav>() * PHt.template topRows<nav>() +
      H.middleCols<3>(lever) * PHt.template middleRows<3>(lever);
  S.diagonal() += r;
  auto& ldlt = innovation.ldlt;
  ldlt.compute(S);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return false;
  // K = P H^T S^-1 through S^-1: Eigen's triangular solve for the 40
  // right-hand sides is a general blocked one, slower than the 6 x 6 inverse
  // and a product.
  const Eigen::Matrix<double, 6, 6> S_inverse = ldlt.solve(Eigen::Matrix<double, 6, 6>::Identity());
  Eigen::Matrix<double, N, 6> Kn;
  if (avx) {
#ifdef RINSCAL_AVX2_KERNELS
    Kn.setZero();
    avx2::multiply_add(N, 6, 6, PHt.data(), N, S_inverse.data(), 1, 6, 1.0, Kn.data(), N);
#endif
  } else {
    Kn.noalias() = PHt * S_inverse;
  }
  K.setZero();
  K.template topRows<N>() = Kn;
  // Joseph form, (I - K H) P (I - K H)^T + K R K^T; structured, the same
  // expression multiplied out, P - K (P H^T)^T - (P H^T) K^T + K S K^T,
  // regrouped as P + [K  P H^T] [D; -K^T] with D = S K^T - (P H^T)^T, and
  // added to the lower triangle only, column by column (Eigen's triangular
  // product packs its operands, which costs more than it saves at this size).
  // D vanishes for the exact gain, and the first-order effect of an error
  // in K still cancels (K S = P H^T).
  if (avx) {
#ifdef RINSCAL_AVX2_KERNELS
    // The same as K D^T - (P H^T) K^T with D^T = K S^T - P H^T, four
    // columns at a time from the first row of four that holds their lower
    // triangle; the few upper entries it touches are overwritten below.
    Eigen::Matrix<double, N, 6> Dt = -PHt;
    avx2::multiply_add(N, 6, 6, Kn.data(), N, S.data(), 6, 1, 1.0, Dt.data(), N);
    for (int j = 0; j < N; j += 4) {
      double* c = P.data() + j + kNumStates * j;
      avx2::multiply_add(N - j, 4, 6, Kn.data() + j, N, Dt.data() + j, N, 1, 1.0, c, kNumStates);
      avx2::multiply_add(N - j, 4, 6, PHt.data() + j, N, Kn.data() + j, N, 1, -1.0, c, kNumStates);
    }
#endif
  } else {
    Eigen::Matrix<double, N, 12> U;
    U << Kn, PHt;
    Eigen::Matrix<double, 12, N> V;
    V << S * Kn.transpose() - PHt.transpose(), -Kn.transpose();
    for (int j = 0; j < N; ++j) Pn.col(j).tail(N - j).noalias() += U.bottomRows(N - j) * V.col(j);
  }
  Pn = Pn.template selfadjointView<Eigen::Lower>();
  return true;
}

}  // namespace

bool update_covariance(StateMatrix& P, const MeasurementMatrix& H, const Eigen::Matrix<double, 6, 1>& r,
                       bool dense, GainMatrix& K, Innovation& innovation) {
  if (!dense)
    return temperature_left_out(P) ? structured_update<kStatesWithoutTemperature>(P, H, r, K, innovation)
                                   : structured_update<kNumStates>(P, H, r, K, innovation);
  const GainMatrix PHt = P * H.transpose();
  Eigen::Matrix<double, 6, 6>& S = innovation.S;
  S = H * PHt;
  S.diagonal() += r;
  auto& ldlt = innovation.ldlt;
  ldlt.compute(S);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return false;
  K = ldlt.solve(PHt.transpose()).transpose();
  StateMatrix IKH = StateMatrix::Identity();
  IKH.noalias() -= K * H;
  P = IKH * P * IKH.transpose();
  P.noalias() += K * r.asDiagonal() * K.transpose();
  P = 0.5 * (P + P.transpose()).eval();
  return true;
}

CalibrationFilter::CalibrationFilter(const FilterSettings& settings, const Site& site, const NavState& nav,
                                     const ImuErrors& estimate, double level_sigma, double heading_sigma,
                                     TimeDirection direction)
    : settings_(settings), site_(site), nav_(nav, direction), estimate_(estimate), compensation_(estimate) {
  if (!settings.dense_reference && covariance_kernels() == CovarianceKernels::Avx2Fma)
    padded_.emplace(compensation_);
  P_.setZero();
  const double L = nav.position.latitude_rad, h = nav.position.height_m;
  const double rm = meridian_radius(L) + h, rn = prime_vertical_radius(L) + h;
  const double sv = settings.initial_velocity_sigma_m_s, sp = settings.initial_position_sigma_m;
  P_.diagonal().segment<3>(idx::ATT) << level_sigma * level_sigma, level_sigma * level_sigma,
      heading_sigma * heading_sigma;
  P_.diagonal().segment<3>(idx::VEL).setConstant(sv * sv);
  P_.diagonal().segment<3>(idx::POS) << std::pow(sp / rm, 2), std::pow(sp / (rn * std::cos(L)), 2), sp * sp;
  if (!settings.hold_calibration)
    P_.diagonal().segment<kNumCalibParams>(idx::CALIB) = settings.prior_sigma.to_vector().cwiseAbs2();
  if (delay_estimated())
    P_(idx::ACCEL_DELAY, idx::ACCEL_DELAY) = std::pow(settings.prior_sigma.accel_delay_s, 2);
  if (temperature_estimated()) {
    P_.diagonal()
        .segment<3>(idx::GYRO_BIAS_TEMP)
        .setConstant(std::pow(settings.gyro_bias_per_c_prior_rad_s, 2));
    P_.diagonal()
        .segment<3>(idx::ACCEL_BIAS_TEMP)
        .setConstant(std::pow(settings.accel_bias_per_c_prior_m_s2, 2));
  }
}

void CalibrationFilter::compensate_temperature(double temperature_c) {
  if (!std::isnan(temperature_c)) temperature_offset_c_ = temperature_c - settings_.reference_temperature_c;
  compensation_.errors.gyro_bias = estimate_.gyro_bias + bias_per_c_.head<3>() * temperature_offset_c_;
  compensation_.errors.accel_bias = estimate_.accel_bias + bias_per_c_.tail<3>() * temperature_offset_c_;
  if (padded_) {
    std::copy_n(compensation_.errors.gyro_bias.data(), 3, padded_->gyro_bias);
    std::copy_n(compensation_.errors.accel_bias.data(), 3, padded_->accel_bias);
  }
}

void CalibrationFilter::set_compensation(const Compensation& c) {
  compensation_ = c;
  if (padded_) padded_.emplace(c);
}

void CalibrationFilter::set_direction(TimeDirection d) {
  if (d == nav_.direction()) return;
  finish_time_updates();
  nav_.set_direction(d);
  // The velocity (and so its error) changes sign with time; every other
  // state keeps its meaning (the gyro-bias column of F changes sign instead, Eq. 20).
  P_.middleRows<3>(idx::VEL) *= -1.0;
  P_.middleCols<3>(idx::VEL) *= -1.0;
}

bool CalibrationFilter::process(const Vec3& dtheta_raw, const Vec3& dv_raw, double dt, double temperature_c) {
  // The biases at this sample's temperature; only the two bias vectors
  // change, so the compensation's inverses stay.
  if (temperature_estimated()) compensate_temperature(temperature_c);
  Vec3 dtheta, dv;
#ifdef RINSCAL_AVX2_KERNELS
  if (padded_)
    avx2::compensate(*padded_, dtheta_raw, dv_raw, dt, dtheta, dv);
  else
#endif
    compensation_.apply(dtheta_raw, dv_raw, dt, dtheta, dv);
  if (nav_.direction() == TimeDirection::Reverse) dtheta = -dtheta;
  if (settings_.dense_reference)
    nav_.update(dtheta, dv, dt);
  else
    nav_.add_sample(dtheta, dv, dt);
  const Vec3 w = dtheta / dt;
  sum_w_ += dtheta;
  sum_f_ += dv;
  sum_w2_ += w.cwiseProduct(w) * dt;
  sum_temperature_offset_ += temperature_offset_c_ * dt;
  interval_s_ += dt;
  since_measurement_s_ += dt;
  // Half a sample of slack so that rates that divide evenly never drift.
  if (interval_s_ >= 1.0 / settings_.filter_rate_hz - 0.5 * dt) {
    time_update();
    if (settings_.dense_reference && !covariance_ok()) return false;
  }
  if (since_measurement_s_ >= 1.0 / settings_.measurement_rate_hz - 0.5 * dt) {
    since_measurement_s_ = 0.0;
    finish_time_updates();
    if (!covariance_ok() || !measurement_update() || !covariance_ok()) return false;
  }
  return true;
}

bool CalibrationFilter::process_interpolated(const Vec3& dtheta_raw, const Vec3& dv_raw, double dt,
                                             double temperature_c) {
  apply_time_updates();
  P_.diagonal().segment<3>(idx::ATT).array() += 0.5 * settings_.gyro_quantum_rad * settings_.gyro_quantum_rad;
  P_.diagonal().segment<3>(idx::VEL).array() +=
      0.5 * settings_.accel_quantum_m_s * settings_.accel_quantum_m_s;
  return process(dtheta_raw, dv_raw, dt, temperature_c);
}

void CalibrationFilter::bridge_gap(const Vec3& dtheta_I, double gap_s, double attitude_sigma,
                                   double velocity_sigma, double position_sigma) {
  finish_time_updates();
  const NavState& n = nav_.state();
  const Mat3 C = n.C_n_I();
  const Vec3 earth_I = C.transpose() * earth_rate_n(n.position.latitude_rad);
  // Specific force at rest: up, averaged over the attitudes at both ends.
  const Vec3 up_n = -gravity_n(n.position.latitude_rad, n.position.height_m);
  const Vec3 f_I = 0.5 * (C.transpose() * up_n + (C * dcm_from_rotvec(dtheta_I)).transpose() * up_n);
  Vec3 dtheta = dtheta_I + earth_I * gap_s;
  if (nav_.direction() == TimeDirection::Reverse) dtheta = -dtheta;
  nav_.restart_history();
  nav_.update(dtheta, f_I * gap_s, gap_s);
  nav_.restart_history();
  const double L = n.position.latitude_rad, h = n.position.height_m;
  const double rm = meridian_radius(L) + h, rn = prime_vertical_radius(L) + h;
  const double qa = settings_.gyro_arw_rad_sqrt_s * settings_.gyro_arw_rad_sqrt_s * gap_s;
  const double qv = settings_.accel_vrw_m_s_sqrt_s * settings_.accel_vrw_m_s_sqrt_s * gap_s;
  P_.diagonal().segment<3>(idx::ATT).array() += qa + attitude_sigma * attitude_sigma;
  P_.diagonal().segment<3>(idx::VEL).array() += qv + velocity_sigma * velocity_sigma;
  if (bias_drift()) {
    P_.diagonal().segment<3>(idx::GYRO_BIAS).array() +=
        std::pow(settings_.gyro_bias_drift_rad_s_sqrt_s, 2) * gap_s;
    P_.diagonal().segment<3>(idx::ACCEL_BIAS).array() +=
        std::pow(settings_.accel_bias_drift_m_s2_sqrt_s, 2) * gap_s;
  }
  const double sp2 = position_sigma * position_sigma;
  P_.diagonal().segment<3>(idx::POS) += Vec3(sp2 / (rm * rm), sp2 / std::pow(rn * std::cos(L), 2), sp2);
}

void CalibrationFilter::time_update() {
  nav_.complete_update();
  const double T = interval_s_;
  const NavState& n = nav_.state();
  LinearisationPoint lp{n.C_n_I(),  n.v_n,       n.position,       sum_w_ / T,
                        sum_f_ / T, sum_w2_ / T, nav_.direction(), sum_temperature_offset_ / T};
  last_w_I_ = lp.w_I;
  sum_w_.setZero();
  sum_f_.setZero();
  sum_w2_.setZero();
  sum_temperature_offset_ = 0.0;
  interval_s_ = 0.0;

  // G W G^T: white rate noise through -C, specific-force noise through C;
  // C is orthonormal, so both stay isotropic.
  const double qa = settings_.gyro_arw_rad_sqrt_s * settings_.gyro_arw_rad_sqrt_s * T;
  const double qv = settings_.accel_vrw_m_s_sqrt_s * settings_.accel_vrw_m_s_sqrt_s * T;
  const double qbg = bias_drift() ? std::pow(settings_.gyro_bias_drift_rad_s_sqrt_s, 2) * T : 0.0;
  const double qba = bias_drift() ? std::pow(settings_.accel_bias_drift_m_s2_sqrt_s, 2) * T : 0.0;
  if (!settings_.dense_reference) {
    pending_.add_step(error_dynamics_blocks(lp), T, qa, qv);
    pending_.add_bias_drift(qbg, qba);
    return;
  }
  propagate_covariance(P_, error_dynamics(lp), T, true);
  P_.diagonal().segment<3>(idx::ATT).array() += qa;
  P_.diagonal().segment<3>(idx::VEL).array() += qv;
  P_.diagonal().segment<3>(idx::GYRO_BIAS).array() += qbg;
  P_.diagonal().segment<3>(idx::ACCEL_BIAS).array() += qba;
}

void CalibrationFilter::apply_time_updates() { pending_.apply(P_); }

void CalibrationFilter::finish_time_updates() {
  if (interval_s_ > 0.0) time_update();
  apply_time_updates();
}

bool CalibrationFilter::measurement_update() {
  const NavState& n = nav_.state();
  const LinearisationPoint lp{n.C_n_I(),    n.v_n,        n.position,      last_w_I_,
                              Vec3::Zero(), Vec3::Zero(), nav_.direction()};
  const CentreMeasurement m = centre_measurement(lp, estimate_.outer_lever_arm);
  Eigen::Matrix<double, 6, 1> z;
  z.head<3>() = m.v_centre_n;  // the centre is at rest at the site
  z.tail<3>() = m.p_centre - Vec3(site_.latitude_rad, site_.longitude_rad, site_.height_m);
  MeasurementMatrix H = m.H;
  if (!horizontal_measurements_) {
    // Zero rows with zero innovation: S stays block diagonal, so their gain
    // columns are exactly zero and the update is that of the vertical rows.
    for (int row : {0, 1, 3, 4}) {
      H.row(row).setZero();
      z[row] = 0.0;
    }
  }
  const Eigen::Matrix<double, 6, 1> r = measurement_noise(settings_, n.position);

  GainMatrix K;
  Innovation innovation;
  if (!update_covariance(P_, H, r, settings_.dense_reference, K, innovation)) {
    error_ = "innovation covariance is not positive definite";
    return false;
  }
  const StateVector x = K * z;
  nis_.sum += z.dot(innovation.ldlt.solve(z));
  nis_.row_sum += z.cwiseAbs2().cwiseQuotient(innovation.S.diagonal());
  ++nis_.count;
  feed_back(x);
  return true;
}

void CalibrationFilter::feed_back(const StateVector& x) {
  NavState& n = nav_.state();
  // Computed attitude C~ = (I - phi x) C, so C = exp(phi x) C~.
  n.q_n_I = (quat_from_rotvec(x.segment<3>(idx::ATT)) * n.q_n_I).normalized();
  n.v_n -= x.segment<3>(idx::VEL);
  n.position.latitude_rad -= x[idx::POS];
  n.position.longitude_rad -= x[idx::POS + 1];
  n.position.height_m -= x[idx::POS + 2];
  last_correction_ = x;
  if (settings_.hold_calibration) return;
  // Calibration states are true minus estimate: add them to the estimate.
  const double delay = estimate_.accel_delay_s + x[idx::ACCEL_DELAY];
  estimate_ = ImuErrors::from_vector(estimate_.to_vector() + x.segment<kNumCalibParams>(idx::CALIB));
  estimate_.accel_delay_s = delay;
  set_compensation(Compensation(estimate_));
  if (temperature_estimated()) {
    bias_per_c_ += x.segment<6>(idx::BIAS_TEMP);
    compensate_temperature(std::numeric_limits<double>::quiet_NaN());
  }
}

bool CalibrationFilter::covariance_ok() {
  // Held calibration states (and a delay or coefficients left out) have zero variance by design.
  const auto d = P_.diagonal().head(settings_.hold_calibration ? idx::CALIB : idx::ACCEL_DELAY);
  if (!P_.diagonal().allFinite()) {
    error_ = "covariance is not finite";
    return false;
  }
  if ((d.array() <= 0.0).any() || (delay_estimated() && !(P_(idx::ACCEL_DELAY, idx::ACCEL_DELAY) > 0.0)) ||
      (temperature_estimated() && (P_.diagonal().segment<6>(idx::BIAS_TEMP).array() <= 0.0).any())) {
    error_ = "covariance lost positiveness";
    return false;
  }
  return true;
}

CalibrationFilter::NisStats CalibrationFilter::take_nis() {
  const NisStats s = nis_;
  nis_ = {};
  return s;
}

}  // namespace rinscal
