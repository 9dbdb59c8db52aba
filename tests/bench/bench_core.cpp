// Google Benchmark: one mechanisation step forward and reverse, the
// covariance time and measurement updates dense and structured, the
// observability analysis of Table 2, and the Allan deviation of a log.
#include <benchmark/benchmark.h>

#include "filter_step.h"
#include "rinscal/calibration/calibration_filter.h"
#include "rinscal/calibration/observability.h"
#include "rinscal/math/units.h"
#include "rinscal/noise/allan.h"

#include <random>
#include "rinscal/nav/strapdown.h"
#include "rinscal/simulation/scenario.h"

using namespace rinscal;

namespace {

std::vector<ImuSample> rotating_samples() {
  Scenario sc = default_scenario();
  sc.duration_s = 20.0;
  sc.path.steps = {{1.0, GimbalAxis::Outer, 360.0, 20.0, 20.0}};
  sc.path.end_s = 20.0;
  Simulator sim(sc);
  std::vector<ImuSample> s(sim.sample_count());
  for (auto& x : s) sim.next(x);
  return s;
}

void mechanisation(benchmark::State& state, TimeDirection dir) {
  static const std::vector<ImuSample> samples = rotating_samples();
  NavState init;
  init.position = default_scenario().site;
  Strapdown ins(init, dir);
  const double sign = dir == TimeDirection::Forward ? 1.0 : -1.0;
  std::size_t k = 0;
  for (auto _ : state) {
    const ImuSample& s = samples[k];
    ins.update(sign * s.dtheta_rad, s.dv_m_s, 1e-3);
    benchmark::DoNotOptimize(ins.state());
    if (++k == samples.size()) k = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_MechanisationForward(benchmark::State& state) { mechanisation(state, TimeDirection::Forward); }
void BM_MechanisationReverse(benchmark::State& state) { mechanisation(state, TimeDirection::Reverse); }

using rinscal::testing::FilterStep;

// The time updates of one measurement interval: 10 covariance steps of 10 ms.
void time_update(benchmark::State& state, bool dense) {
  const FilterStep f;
  StateMatrix P = f.P;
  CovarianceInterval interval;
  for (auto _ : state) {
    f.interval_time_updates(P, dense, interval);
    benchmark::DoNotOptimize(P.data());
    state.PauseTiming();
    P = f.P;  // keep the numbers in range
    state.ResumeTiming();
  }
  state.SetLabel("10 steps");
}
void BM_TimeUpdateDense(benchmark::State& state) { time_update(state, true); }
void BM_TimeUpdateStructured(benchmark::State& state) { time_update(state, false); }
void measurement_update(benchmark::State& state, bool dense) {
  const FilterStep f;
  StateMatrix P = f.P;
  GainMatrix K;
  Innovation S;
  for (auto _ : state) {
    benchmark::DoNotOptimize(update_covariance(P, f.H, f.r, dense, K, S));
    state.PauseTiming();
    P = f.P;
    state.ResumeTiming();
  }
}
void BM_MeasurementUpdateDense(benchmark::State& state) { measurement_update(state, true); }
void BM_MeasurementUpdateStructured(benchmark::State& state) { measurement_update(state, false); }

// The path editor reruns this after every edit; the target is under 1 s.
void BM_ObservabilityTable2(benchmark::State& state) {
  const RotationPath path = table2_path();
  const Site site = default_scenario().site;
  for (auto _ : state) benchmark::DoNotOptimize(analyse_observability(path, site));
  state.SetLabel("Table 2, 1800 s");
}

// The sigma prediction alone (analyse_observability's last part).
void BM_SigmaPredictionTable2(benchmark::State& state) {
  const RotationPath path = table2_path();
  const Site site = default_scenario().site;
  for (auto _ : state) benchmark::DoNotOptimize(predict_calibration_sigma(path, site));
  state.SetLabel("Table 2, 1800 s");
}

// 30 min at 1000 Hz (1.8 M samples) of a static IMU: gravity, Earth rate
// and the default scenario's white noise.
std::vector<ImuSample> static_log() {
  const double dt = 1e-3;
  std::vector<ImuSample> samples(1800000);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  const Vec3 w(0.0, 5.6e-5, 4.6e-5), f(0.0, 0.0, 9.8);
  const double arw = units::deg_per_sqrt_h(0.0005), vrw = units::ug_per_sqrt_hz(20);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    ImuSample& s = samples[k];
    s.t_s = static_cast<double>(k + 1) * dt;
    for (int a = 0; a < 3; ++a) {
      s.dtheta_rad[a] = w[a] * dt + arw * std::sqrt(dt) * g(rng);
      s.dv_m_s[a] = f[a] * dt + vrw * std::sqrt(dt) * g(rng);
    }
  }
  return samples;
}

// Noise identification of a whole static log: the six axes' overlapping
// Allan deviation at octave taus and the fitted noise terms. The target is
// well under a second.
void BM_AllanDeviation30MinAt1000Hz(benchmark::State& state) {
  static const std::vector<ImuSample> samples = static_log();
  for (auto _ : state) {
    const AllanCurve curve = allan_deviation(samples);
    benchmark::DoNotOptimize(fit_noise_terms(curve));
  }
  state.SetLabel("1.8 M samples, 6 axes, octave taus, fit");
}

}  // namespace

BENCHMARK(BM_AllanDeviation30MinAt1000Hz)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ObservabilityTable2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SigmaPredictionTable2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TimeUpdateDense);
BENCHMARK(BM_TimeUpdateStructured);
BENCHMARK(BM_MeasurementUpdateDense);
BENCHMARK(BM_MeasurementUpdateStructured);
BENCHMARK(BM_MechanisationForward);
BENCHMARK(BM_MechanisationReverse);
BENCHMARK_MAIN();
