// Google Benchmark: one mechanisation step forward and reverse, the
// covariance time and measurement updates dense and structured, and the
// observability analysis of Table 2.
#include <benchmark/benchmark.h>

#include "filter_step.h"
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

using rinscal::testing::FilterStep;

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
