// Google Benchmark: one mechanisation step forward and reverse, the
// covariance time and measurement updates dense and structured, and the
// observability analysis of Table 2.
#include <benchmark/benchmark.h>

#include "rinscal/calibration_filter.h"
#include "rinscal/observability.h"
#include "rinscal/units.h"

#include <random>
#include "rinscal/scenario.h"
#include "rinscal/strapdown.h"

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

// A covariance with the filter's scales, F and H of a turning gimbal.
struct FilterStep {
  StateMatrix P, F;
  MeasurementMatrix H;
  Eigen::Matrix<double, 6, 1> r;
  FilterStep() {
    const FilterSettings fs = default_filter_settings();
    StateVector sig;
    sig << 1e-3, 1e-3, 5e-3, 0.01, 0.01, 0.01, 1.6e-8, 2e-8, 0.1, fs.prior_sigma.to_vector();
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g;
    StateMatrix L = StateMatrix::Identity();
    for (int i = 0; i < kNumStates; ++i)
      for (int j = 0; j < i; ++j) L(i, j) = 0.3 * g(rng);
    P = sig.asDiagonal() * (L * L.transpose()) * sig.asDiagonal();
    LinearisationPoint lp;
    lp.C_n_I = dcm_from_rotvec(Vec3(0.3, -1.1, 0.7));
    lp.v_n = Vec3(0.01, -0.02, 0.005);
    lp.position = default_scenario().site;
    lp.w_I = Vec3(0.35, 0.01, -0.002);
    lp.f_I = lp.C_n_I.transpose() * Vec3(0, 0, 9.80);
    lp.w2_I = lp.w_I.cwiseAbs2();
    F = error_dynamics(lp);
    H = centre_measurement(lp, Vec3(0.03, -0.05, 0.07)).H;
    r = measurement_noise(fs, lp.position);
  }
};

void time_update(benchmark::State& state, bool dense) {
  const FilterStep f;
  StateMatrix P = f.P;
  for (auto _ : state) {
    propagate_covariance(P, f.F, 0.01, dense);
    benchmark::DoNotOptimize(P.data());
    state.PauseTiming();
    P = f.P;  // keep the numbers in range
    state.ResumeTiming();
  }
}
void BM_TimeUpdateDense(benchmark::State& state) { time_update(state, true); }
void BM_TimeUpdateStructured(benchmark::State& state) { time_update(state, false); }

void measurement_update(benchmark::State& state, bool dense) {
  const FilterStep f;
  StateMatrix P = f.P;
  GainMatrix K;
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> S;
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

}  // namespace

BENCHMARK(BM_ObservabilityTable2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TimeUpdateDense);
BENCHMARK(BM_TimeUpdateStructured);
BENCHMARK(BM_MeasurementUpdateDense);
BENCHMARK(BM_MeasurementUpdateStructured);
BENCHMARK(BM_MechanisationForward);
BENCHMARK(BM_MechanisationReverse);
BENCHMARK_MAIN();
