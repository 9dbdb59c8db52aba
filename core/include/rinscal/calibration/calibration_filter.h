#pragma once
// The self-calibration Kalman filter (docs/design.md §4-5, paper Eq. 7-13,
// 20): the paper's 39 states, the accelerometer delay as state 39 and the
// biases' temperature coefficients as states 40-45 (optional).
// Error-state, closed loop: navigation errors are fed back after each
// measurement update and calibration errors folded into the compensation of
// the raw increments. docs/filter.md derives F, G and H for our error model.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "rinscal/nav/imu.h"
#include "rinscal/nav/strapdown.h"

namespace rinscal {

inline constexpr int kNumStates = 46;
using StateVector = Eigen::Matrix<double, kNumStates, 1>;
using StateMatrix = Eigen::Matrix<double, kNumStates, kNumStates>;

// State offsets (docs/design.md §4; ACCEL_DELAY, GYRO_BIAS_TEMP, ACCEL_BIAS_TEMP: docs/filter.md).
namespace idx {
inline constexpr int ATT = 0, VEL = 3, POS = 6, CALIB = 9;
inline constexpr int GYRO_MATRIX = 9, GYRO_BIAS = 15, ACCEL_MATRIX = 18, ACCEL_QUAD = 27, INNER_LEVER = 30,
                     ACCEL_BIAS = 33, OUTER_LEVER = 36, ACCEL_DELAY = 39, BIAS_TEMP = 40, GYRO_BIAS_TEMP = 40,
                     ACCEL_BIAS_TEMP = 43;
}  // namespace idx
// The states without the temperature coefficients: while those are left out
// (their covariance zero), the covariance updates run on this corner only.
inline constexpr int kStatesWithoutTemperature = idx::BIAS_TEMP;
using BiasTemperatureVector = Eigen::Matrix<double, 6, 1>;  // gyro rad/s/degC, then accel m/s^2/degC
// The name of calibration state `state` (idx::CALIB and after) as the files
// spell it: "gyro.bias.x", "timing.accel_delay", "temperature.accel.bias.z".
const char* calibration_state_name(int state);

struct FilterSettings {
  double filter_rate_hz = 100.0;      // covariance time updates
  double measurement_rate_hz = 10.0;  // zero-velocity + known-position updates
  // The rotation centre at rest at the site, to what a stand's base moves
  // by: sized for a base vibrating by up to 0.3 mm/s per axis (a lab floor
  // of VC-A, 50 um/s, is well inside it). A base moving more shows in the
  // velocity rows' NIS, which the consistency check bounds (docs/filter.md,
  // "Measurement noise").
  double meas_velocity_sigma_m_s = 3e-4;
  double meas_position_sigma_m = 3e-3;
  // Process noise: white rate and specific-force noise of the sensors.
  double gyro_arw_rad_sqrt_s = 0.0;
  double accel_vrw_m_s_sqrt_s = 0.0;
  // Output resolution (pulse quantum) of the sensors: what an interpolated
  // sample in place of a lost one can be wrong by.
  double gyro_quantum_rad = 0.0;
  double accel_quantum_m_s = 0.0;
  // A-priori 1-sigma of the calibration parameters and the initial navigation errors.
  ImuErrors prior_sigma;
  // Settings "model.accel_delay": false (or a zero prior) leaves state 39 out,
  // held at the estimate's value with zero covariance: the paper's 39 states.
  bool estimate_accel_delay = true;
  // Settings "model.bias_drift": the gyro and accelerometer biases as random
  // walks of these strengths (noise.gyro_bias_drift_dph_sqrt_h,
  // noise.accel_bias_drift_ug_sqrt_h); off, they are constant over the
  // session. Both strengths 0 (the default): the data decide, through the
  // model check (Calibrator::run). The reported biases are those at the end
  // of the session.
  bool estimate_bias_drift = true;
  // Settings "model.bias_temperature": the gyro and accelerometer biases
  // follow the temperature, b(t) = b + k (T(t) - reference_temperature_c),
  // with k as states 40-45 of these priors (per degC); off (the default),
  // the states have zero covariance and k stays 0. The calibrator sets the
  // reference (the session's mean temperature) and leaves the states out of
  // a session whose temperature spans too little to show them.
  bool estimate_bias_temperature = false;
  double reference_temperature_c = 20.0;
  double gyro_bias_per_c_prior_rad_s = 0.0;
  double accel_bias_per_c_prior_m_s2 = 0.0;
  double gyro_bias_drift_rad_s_sqrt_s = 0.0;
  double accel_bias_drift_m_s2_sqrt_s = 0.0;
  // Whether the biases drift in this filter: estimated, of a strength.
  bool drifts() const {
    return estimate_bias_drift && (gyro_bias_drift_rad_s_sqrt_s > 0.0 || accel_bias_drift_m_s2_sqrt_s > 0.0);
  }
  // Estimated, the strength left to the data.
  bool drift_from_data() const {
    return estimate_bias_drift && gyro_bias_drift_rad_s_sqrt_s == 0.0 && accel_bias_drift_m_s2_sqrt_s == 0.0;
  }
  double initial_velocity_sigma_m_s = 0.01;
  double initial_position_sigma_m = 0.1;
  // Time updates: false runs the mechanisation in two speeds (strapdown.h;
  // its navigation update once per covariance step) and composes the
  // covariance steps between two measurement updates into one transition
  // applied to P (CovarianceInterval); true mechanises each sample on its
  // own and runs the plain dense 39x39 products every step: the reference
  // the fast path is tested against.
  bool dense_reference = false;
  // Verification (rinscal/verification/free_navigation.h): the calibration
  // is given, not estimated. Its states then have zero covariance, stay
  // uncorrelated with the navigation states and get no correction, so the
  // filter is the plain 9-state navigation error filter.
  bool hold_calibration = false;
};

// The documented drift strengths where the data show a drift and the
// settings give none (docs/filter.md, "Bias drift").
double default_gyro_bias_drift_rad_s_sqrt_s();
double default_accel_bias_drift_m_s2_sqrt_s();

// Defaults sized for docs/design.md §6 (Table 4-like errors) and paper-grade sensors.
FilterSettings default_filter_settings();

// What the error model is linearised about over one covariance interval:
// the navigation solution at its end and the means, over the interval, of
// what the mechanisation was fed.
struct LinearisationPoint {
  Mat3 C_n_I;
  Vec3 v_n;
  Site position;
  Vec3 w_I;   // mean rate fed to the mechanisation (negated gyro output in reverse)
  Vec3 f_I;   // mean specific force
  Vec3 w2_I;  // mean of the squared rate components (size effect)
  TimeDirection direction = TimeDirection::Forward;
  // Mean over the interval of T - reference_temperature_c (bias-temperature states).
  double temperature_offset_c = 0.0;
};

// F of the continuous error dynamics (docs/filter.md; paper Eq. 9, 20).
// The calibration states are constant, so F = [Fnn Fnc; 0 0], and Fnc has
// three non-zero blocks: attitude rows x the 9 gyro states, velocity rows x
// the 18 accelerometer states and x the accelerometer delay (the outer
// lever arm enters only H). The temperature coefficients' columns are the
// bias columns times the temperature offset.
inline constexpr int kGyroStates = 9, kAccelStates = 18;
struct ErrorDynamics {
  Eigen::Matrix<double, idx::CALIB, idx::CALIB> nav;
  Eigen::Matrix<double, 3, kGyroStates> gyro;
  Eigen::Matrix<double, 3, kAccelStates> accel;
  Vec3 delay;
  double temperature_offset_c = 0.0;
};
ErrorDynamics error_dynamics_blocks(const LinearisationPoint& p);
// The same as the full matrix, and its blocks back from it.
StateMatrix error_dynamics(const LinearisationPoint& p);
ErrorDynamics error_dynamics_blocks(const StateMatrix& F);

// Measurement of the rotation centre through the outer lever arm l_I
// (docs/filter.md; paper Eq. 11-13): where the IMU solution puts the centre
// (velocity in n; latitude, longitude, height) and H.
using MeasurementMatrix = Eigen::Matrix<double, 6, kNumStates>;
struct CentreMeasurement {
  Vec3 v_centre_n;
  Vec3 p_centre;  // (L rad, lambda rad, h m)
  MeasurementMatrix H;
};
CentreMeasurement centre_measurement(const LinearisationPoint& p, const Vec3& l_I);
// Covariance time updates P <- Phi_k P Phi_k^T + Q_k, Phi_k = I + F_k T_k +
// (F_k T_k)^2 / 2, with Q_k the white rate and specific-force noise over
// T_k on the attitude and velocity diagonal (G W G^T: C is orthonormal), for
// the steps between two measurement updates: composed into one transition
// [Phi Gamma; 0 I] (calibration states constant) and one Q, then applied to
// P once. Composing the n x n navigation blocks backwards from the last step
// costs less per step than updating the 9 x 30 cross-covariance, the
// dominant product of a per-step update (docs/filter.md, "Time update").
class CovarianceInterval {
 public:
  void add_step(const ErrorDynamics& f, double T, double q_att, double q_vel);
  // Random-walk variance of each gyro and accelerometer bias over the steps
  // added: put on P's bias diagonal after the transition. What the walk
  // within the interval does to the navigation states is left out: it is
  // second order in the interval's length (docs/filter.md, "Bias drift").
  void add_bias_drift(double q_gyro_bias, double q_accel_bias) {
    q_gyro_bias_ += q_gyro_bias;
    q_accel_bias_ += q_accel_bias;
  }
  // Applies the steps added since the last call; none: P unchanged. With the
  // temperature coefficients' variances zero (left out), on P's first
  // kStatesWithoutTemperature rows and columns only.
  void apply(StateMatrix& P);
  bool empty() const { return steps_.empty(); }

 private:
  // The 9 navigation states padded to 10 (a zero row and column): Eigen
  // vectorises 10-row products in pairs and leaves 9-row ones scalar, so the
  // padded products take 40 % less time for 37 % more arithmetic.
  static constexpr int kPadded = idx::CALIB + 1;
  using Padded = Eigen::Matrix<double, kPadded, kPadded>;
  struct Step {
    Padded A;                                    // Fnn T, padded
    Eigen::Matrix<double, 3, kGyroStates> gyro;  // the blocks of B = Fnc T
    Eigen::Matrix<double, 3, kAccelStates> accel;
    Vec3 delay;
    double temperature_offset_c;
    double q_att, q_vel;
  };
  std::vector<Step> steps_;
  double q_gyro_bias_ = 0.0, q_accel_bias_ = 0.0;
  void add_bias_drift_to(StateMatrix& P);
};

// Compensation::apply's terms in registers of four: the matrices' columns
// and the vectors padded with a zero, for the AVX2/FMA kernel.
struct PaddedCompensation {
  explicit PaddedCompensation(const Compensation& c);
  alignas(32) double gyro_inverse[3][4], accel_inverse[3][4];
  alignas(32) double gyro_bias[4], accel_bias[4], inner_lever_arm[4], accel_quadratic[4];
  double accel_delay_s;
};

// The instruction set of the fast covariance updates (CovarianceInterval,
// update_covariance without `dense`) on the 40 states of a filter without
// the temperature coefficients, and of each sample's compensation in a
// filter: AVX2 with FMA where the CPU has both
// (x86-64, GCC or Clang; chosen at run time, so one binary runs on every
// x86-64), else the portable SSE2 products. They differ in rounding only.
// The environment variable RINSCAL_COVARIANCE_KERNELS=portable forces the
// portable ones; set_covariance_kernels switches for tests and benches
// (process-wide, not while a filter runs).
enum class CovarianceKernels { Portable, Avx2Fma };
bool avx2_fma_available();
CovarianceKernels covariance_kernels();
// Avx2Fma where it is not available: false, unchanged.
bool set_covariance_kernels(CovarianceKernels k);

// One step over T (no process noise): `dense` selects the plain 39x39
// products, the reference; otherwise CovarianceInterval with that one step.
void propagate_covariance(StateMatrix& P, const StateMatrix& F, double T, bool dense);

// The innovation covariance S = H P H^T + R of a measurement update, and its factorisation.
struct Innovation {
  Eigen::Matrix<double, 6, 6> S;
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt;
};

// Measurement update of P for H and noise r (diagonal of R), Joseph form;
// with the temperature coefficients left out, on the other states only.
// Returns the gain K and fills the innovation; false when S is not positive
// definite (P untouched then).
using GainMatrix = Eigen::Matrix<double, kNumStates, 6>;
bool update_covariance(StateMatrix& P, const MeasurementMatrix& H, const Eigen::Matrix<double, 6, 1>& r,
                       bool dense, GainMatrix& K, Innovation& innovation);

// Diagonal of R at a position: velocity (m/s)^2, then latitude, longitude (rad^2), height (m^2).
Eigen::Matrix<double, 6, 1> measurement_noise(const FilterSettings& s, const Site& position);

class CalibrationFilter {
 public:
  // Starts at nav (attitude from an alignment with the given 1-sigma level and
  // heading errors) with the calibration estimate `estimate` and its prior.
  CalibrationFilter(const FilterSettings& settings, const Site& site, const NavState& nav,
                    const ImuErrors& estimate, double level_sigma_rad, double heading_sigma_rad,
                    TimeDirection direction);

  // One raw sample over dt_s, in the filter's current time direction, at
  // temperature_c (NaN: unknown, the last known one holds; used by the
  // bias-temperature states only). Returns false when the covariance lost
  // positiveness or finiteness (see error()).
  bool process(const Vec3& dtheta_raw, const Vec3& dv_raw, double dt_s,
               double temperature_c = std::numeric_limits<double>::quiet_NaN());
  // The same for a sample interpolated in place of a lost one: the lost
  // increment's pulse remainder is unknown, so the attitude and velocity
  // variances grow by quantum^2 / 2 per axis (a difference of two uniform
  // remainders, rounded up).
  bool process_interpolated(const Vec3& dtheta_raw, const Vec3& dv_raw, double dt_s,
                            double temperature_c = std::numeric_limits<double>::quiet_NaN());

  // Crosses a gap in the data of gap_s seconds, in the current direction.
  // dtheta_I is the rotation of I over the gap in forward time (from the
  // gimbal encoders; zero when the gimbal stood still); the Earth rate is
  // added here. The navigation moves on with the rate and specific force of
  // a gimbal at rest, turned by dtheta_I: increments free of sensor errors,
  // so the covariance grows only by the sensor noise over the gap and by what
  // the encoders do not tell (attitude_sigma_rad, and velocity and position
  // sigmas for the lever-arm motion of a turning gimbal).
  void bridge_gap(const Vec3& dtheta_I, double gap_s, double attitude_sigma_rad, double velocity_sigma_m_s,
                  double position_sigma_m);

  // Free inertial navigation from here on: no more updates of the horizontal
  // velocity and position, so the covariance predicts the navigation error.
  // The vertical channel, unstable in pure inertial navigation (it grows with
  // the time constant sqrt(R / 2g), about 9.5 minutes), stays held by the up
  // velocity and height rows of the measurement: a base at a known height.
  void end_horizontal_measurements() { horizontal_measurements_ = false; }

  // Switches time direction, keeping the filter state (paper Section 4).
  void set_direction(TimeDirection d);
  TimeDirection direction() const { return nav_.direction(); }

  const ImuErrors& estimate() const { return estimate_; }
  // The biases' temperature coefficients (states 40-45; zero when not estimated).
  const BiasTemperatureVector& bias_per_c() const { return bias_per_c_; }
  // As of the last measurement update (or direction change, gap): the
  // time updates in between are applied together (CovarianceInterval). They
  // leave the calibration block alone, so its sigmas are current.
  const StateMatrix& covariance() const { return P_; }
  const NavState& nav() const { return nav_.state(); }
  const StateVector& last_correction() const { return last_correction_; }
  const std::string& error() const { return error_; }

  // Innovation statistics since the last call of take_nis().
  struct NisStats {
    long count = 0;
    double sum = 0.0;                                                           // of z^T S^-1 z
    Eigen::Matrix<double, 6, 1> row_sum = Eigen::Matrix<double, 6, 1>::Zero();  // of z_i^2 / S_ii
  };
  NisStats take_nis();

 private:
  FilterSettings settings_;
  Site site_;
  Strapdown nav_;
  ImuErrors estimate_;
  BiasTemperatureVector bias_per_c_ = BiasTemperatureVector::Zero();
  Compensation compensation_;
  // compensation_ for the AVX2/FMA kernel, when the filter was made with it
  // (covariance_kernels()); kept equal to compensation_.
  std::optional<PaddedCompensation> padded_;
  void set_compensation(const Compensation& c);
  double temperature_offset_c_ = 0.0;  // of the last sample with a reading
  StateMatrix P_;
  StateVector last_correction_ = StateVector::Zero();
  std::string error_;
  NisStats nis_;
  bool horizontal_measurements_ = true;
  CovarianceInterval pending_;  // time updates since the last measurement update

  // Means over the current filter interval of what the mechanisation was fed.
  Vec3 sum_w_ = Vec3::Zero(), sum_f_ = Vec3::Zero(), sum_w2_ = Vec3::Zero();
  double sum_temperature_offset_ = 0.0;  // times dt
  double interval_s_ = 0.0, since_measurement_s_ = 0.0;
  Vec3 last_w_I_ = Vec3::Zero();  // mean rate of the last interval (lever-arm velocity)

  // The compensation's biases at temperature_c (NaN: the last reading's).
  void compensate_temperature(double temperature_c);
  void time_update();
  void apply_time_updates();
  // The partial step too: P (and the navigation) current at this sample.
  void finish_time_updates();
  bool measurement_update();
  void feed_back(const StateVector& x);
  bool covariance_ok();
  bool bias_drift() const { return settings_.drifts() && !settings_.hold_calibration; }
  bool temperature_estimated() const {
    return settings_.estimate_bias_temperature && !settings_.hold_calibration;
  }
  bool delay_estimated() const {
    return settings_.estimate_accel_delay && !settings_.hold_calibration &&
           settings_.prior_sigma.accel_delay_s > 0.0;
  }
};

}  // namespace rinscal
