// Google Benchmark: one mechanisation step, forward and reverse.
#include <benchmark/benchmark.h>

#include "rinscal/observability.h"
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

// The path editor reruns this after every edit; the target is under 1 s.
void BM_ObservabilityTable2(benchmark::State& state) {
  const RotationPath path = table2_path();
  const Site site = default_scenario().site;
  for (auto _ : state) benchmark::DoNotOptimize(analyse_observability(path, site));
  state.SetLabel("Table 2, 1800 s");
}

}  // namespace

BENCHMARK(BM_ObservabilityTable2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MechanisationForward);
BENCHMARK(BM_MechanisationReverse);
BENCHMARK_MAIN();
