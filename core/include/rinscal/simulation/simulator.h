#pragma once
// The RINS simulator: a base fixed on the rotating Earth, the dual-axis gimbal
// following a rotation path, the IMU centre on the outer lever arm, the error
// model of docs/design.md §4 and the sensor noise; output are angle and velocity
// increments integrated over each sample interval. Optionally it adds what
// real units show beyond that error model: accelerometers sampling out of
// step with the gyros, biases drifting while the unit warms up, and the
// gimbal's own errors (gimbal_errors.h), and parameters that follow the
// unit's temperature (thermal.h, temperature_profile.h).

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "rinscal/gimbal/gimbal.h"
#include "rinscal/nav/earth.h"
#include "rinscal/nav/imu.h"
#include "rinscal/nav/thermal.h"
#include "rinscal/simulation/base_vibration.h"
#include "rinscal/simulation/gimbal_errors.h"
#include "rinscal/simulation/temperature_profile.h"
#include "rinscal/simulation/warm_up_drift.h"

namespace rinscal {

// How the bias instability drifts.
enum class BiasModel {
  // One first-order Gauss-Markov process: the instability is its 1-sigma,
  // tau its correlation time.
  GaussMarkov,
  // Flicker (1/f) over a band of tau: the instability is B of IEEE Std 952
  // (Allan deviation floor 0.664 B), the band set by tau (see
  // bias_instability_terms()).
  Flicker,
};

struct SensorGrade {
  double gyro_arw_rad_sqrt_s = 0.0;   // angle random walk
  double accel_vrw_m_s_sqrt_s = 0.0;  // velocity random walk
  // Rate random walk: the bias itself random-walks, its variance growing by
  // K^2 per second (rad/s/sqrt(s); m/s^2/sqrt(s), acceleration random walk).
  double gyro_rrw_rad_s_sqrt_s = 0.0;
  double accel_rrw_m_s2_sqrt_s = 0.0;
  BiasModel gyro_bias_model = BiasModel::GaussMarkov;
  double gyro_bias_instability_rad_s = 0.0;
  double gyro_bias_tau_s = 3600.0;
  BiasModel accel_bias_model = BiasModel::GaussMarkov;
  double accel_bias_instability_m_s2 = 0.0;
  double accel_bias_tau_s = 3600.0;
  double gyro_quantum_rad = 0.0;  // 0: no quantisation
  double accel_quantum_m_s = 0.0;
};

// One first-order Gauss-Markov process: stationary 1-sigma (rad/s or m/s^2)
// and correlation time.
struct GaussMarkovTerm {
  double sigma = 0.0;
  double tau_s = 0.0;
};

// The flicker model's processes: kFlickerTerms, correlation times log-spaced
// from tau_s / 30 to 3 tau_s.
inline constexpr int kFlickerTerms = 3;

// The independent Gauss-Markov processes whose sum is the bias instability
// of `model` (one for GaussMarkov, kFlickerTerms for Flicker).
std::vector<GaussMarkovTerm> bias_instability_terms(BiasModel model, double instability, double tau_s);

// One seed per noise source, so changing one leaves the others as they were.
// The random-walk seeds default to the white seeds with the top bit flipped,
// the base vibration's to the gyro bias seed with it flipped,
// so that four-seed initialisations ({w, a, g, b}, seeds_from_base(),
// scenario files without them) still give every source a seed of its own.
struct NoiseSeeds {
  static constexpr std::uint64_t kRandomWalkSeedBit = std::uint64_t{1} << 63;
  std::uint64_t gyro_white = 1, accel_white = 2, gyro_bias = 3, accel_bias = 4;
  std::uint64_t gyro_rrw = gyro_white ^ kRandomWalkSeedBit;
  std::uint64_t accel_rrw = accel_white ^ kRandomWalkSeedBit;
  std::uint64_t base_vibration = gyro_bias ^ kRandomWalkSeedBit;
};

// When the accelerometers sample against the gyros: the velocity increment
// of the sample that ends at t is the true one over the interval ending at
// t - accel_delay_s (negative: the accelerometers are early).
struct SensorTiming {
  double accel_delay_s = 0.0;
};

struct Scenario {
  Site site;
  double heading_rad = 0.0, pitch_rad = 0.0, roll_rad = 0.0;  // base attitude in n
  RotationPath path;
  double rate_hz = 1000.0;
  double duration_s = 1800.0;
  SensorGrade sensors;
  SensorTiming timing;
  WarmUpDrift gyro_warm_up, accel_warm_up;
  GimbalErrors gimbal_errors;
  BaseVibration base_vibration;
  // The true parameters; with a thermal truth, those at thermal.reference_c.
  ImuErrors truth;
  // The unit's temperature, which the samples carry (None: they carry none).
  TemperatureProfile temperature;
  // How the true parameters follow it: at T(t) they are thermal.at(truth,
  // T(t)), and the gyro bias has thermal.gyro_bias_per_c_per_s dT/dt on top.
  // Zero: the truth at every temperature. Not zero, it needs a temperature
  // profile, and its outer lever arm and accelerometer delay coefficients
  // must be zero (the simulator holds the geometry and the timing fixed).
  ThermalCoefficients thermal;
  NoiseSeeds seeds;
  std::string unit_serial = "SIM-0001";
  Mat3 C_n_b() const { return dcm_n_b_from_hpr(heading_rad, pitch_rad, roll_rad); }
};

// True state of the IMU centre at a time.
struct TruthState {
  Mat3 C_n_I;  // n is the local level at the IMU centre
  Vec3 v_n;    // velocity relative to the Earth (m/s)
  Site position;
  Vec3 w_I_iI;  // true angular rate (rad/s)
  Vec3 f_I;     // true specific force at the IMU centre (m/s^2)
  GimbalMotion gimbal;
};

class Simulator {
 public:
  // Throws std::invalid_argument for a thermal truth the simulator cannot
  // follow (Scenario::thermal).
  explicit Simulator(Scenario scenario);

  std::size_t sample_count() const { return count_; }
  // The next sample; false after the last one.
  bool next(ImuSample& out);
  TruthState truth_at(double t_s) const;
  const Scenario& scenario() const { return sc_; }
  // Error-model output (noise-free, bias at its t=0 value, the parameters
  // at the temperature of each instant) integrated by Gauss-Legendre
  // quadrature split at the path's breakpoints and the temperature
  // profile's corners: the angle increment over [t0, t1], the velocity
  // increment over the same interval shifted by the accelerometer delay.
  void integrate(double t0_s, double t1_s, Vec3& dtheta, Vec3& dv) const;

  // A gimbal driven live (the emulator): the path grows as commands arrive.
  // The step must start at or after time_s(), the end of the last sample
  // produced, so that no sample already out changes; otherwise nothing
  // changes and the result is false. (Early accelerometers or encoders, a
  // negative delay, see that far ahead: the samples within it before a step
  // appended at time_s() saw the gimbal still at rest.)
  bool append_step(const RotationStep& step);
  double time_s() const { return static_cast<double>(index_) * (1.0 / sc_.rate_hz); }
  const GimbalTrajectory& gimbal() const { return gimbal_; }

 private:
  Scenario sc_;
  GimbalTrajectory gimbal_;
  // Whether the parameters follow the temperature; off, every node uses
  // sc_.truth as before, at no cost.
  bool thermal_ = false;
  // Where the quadrature splits: the gimbal's breakpoints, and with thermal_
  // the temperature profile's corners.
  std::vector<double> breakpoints_;
  void update_breakpoints();
  Mat3 C_e_b_;
  Vec3 r_e_centre_;
  Mat3 C_n0_e_;
  BaseVibrationPath base_;
  std::size_t count_ = 0, index_ = 0;
  // at_node(weight, x, truth_at(x)) at each node x of the quadrature over [t0, t1].
  template <typename AtNode>
  void quadrature(double t0_s, double t1_s, AtNode&& at_node) const;
  // A generator and a distribution per noise source: the distribution caches
  // a second variate, so sharing one would couple the sources.
  struct NoiseSource {
    std::mt19937_64 rng;
    std::normal_distribution<double> normal;
    explicit NoiseSource(std::uint64_t seed) : rng(seed) {}
    Vec3 draw3() { return Vec3(normal(rng), normal(rng), normal(rng)); }
  };
  // The slowly varying error of one sensor triad (rad/s or m/s^2): the bias
  // instability's Gauss-Markov processes plus the rate random walk.
  class Drift {
   public:
    Drift(BiasModel model, double instability, double tau_s, double rrw, double dt_s, std::uint64_t bias_seed,
          std::uint64_t rrw_seed);
    // The drift over the next sample interval.
    Vec3 next();

   private:
    struct Process {
      double phi = 0.0, drive = 0.0;  // x <- phi x + drive n, n ~ N(0, 1)
      Vec3 x = Vec3::Zero();
    };
    std::vector<Process> processes_;
    double walk_step_ = 0.0;  // K sqrt(dt)
    Vec3 walk_ = Vec3::Zero();
    NoiseSource bias_, rrw_;
  };
  NoiseSource gyro_white_, accel_white_;
  Drift gyro_drift_, accel_drift_;
  Vec3 gyro_residual_ = Vec3::Zero(), accel_residual_ = Vec3::Zero();
};

}  // namespace rinscal
