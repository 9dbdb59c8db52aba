// rinscal --batch --design-path [--duration S | --shortest] [--limits FILE]
// [--settings FILE | --log FILE] [--seed N] --save-path OUT.json: the path designer
// (rinscal/calibration/path_design.h) for the default site and gimbal; the
// path as rinscal-path/1, its predicted 1-sigma per parameter beside Table 2's
// at the same noise, and the time saved. Exit 1 when the best path found
// does not meet the limits (the file is written all the same).

#include <cstdio>

#include "batch.h"
#include "input/job_input.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/calibration/path_design.h"
#include "rinscal/simulation/scenario.h"

namespace rinscal::app {

PathDesignRun design_path_for(const Options& o) {
  if (o.isSet("duration") && o.isSet("shortest"))
    throw Failure{kBadInput, "give --duration S or --shortest, not both"};
  PathDesignRun run;
  DesignSettings& st = run.settings;
  CalibrationSettings& cs = st.prediction.calibration;
  cs = calibration_settings(o);
  // The white noise: --settings', else the unit's as its log's static dwells
  // show it (--log, as a calibration of that log would take it), else the defaults.
  NoiseIdentification identified;
  identified.reason = "no --log to identify the noise from";
  if (o.isSet("log")) {
    LogHeader header;
    SampleStore samples;
    readLogSamples(o, &header, samples);
    identified = identify_noise(samples, samples.size(), cs.static_rate_threshold_rad_s);
    if (identified.dwells.empty()) throw Failure{kBadInput, o.text("log") + ": " + identified.reason};
  }
  run.noise = resolve_noise(cs, identified);
  cs.filter.gyro_arw_rad_sqrt_s = run.noise.gyro_arw_rad_sqrt_s;
  cs.filter.accel_vrw_m_s_sqrt_s = run.noise.accel_vrw_m_s_sqrt_s;
  run.limits = limits_option(o);
  st.limits = run.limits.limits;
  // Without --duration: as short as possible.
  if (o.isSet("duration")) st.constraints.duration_s = o.number("duration", 1.0);
  if (o.isSet("seed")) st.seed = static_cast<std::uint64_t>(o.number("seed", 0.0));
  const bool progress = o.isSet("progress");
  run.design = design_path(default_scenario().site, st, [progress](const DesignProgress& p) {
    if (progress)
      std::fprintf(stderr, "design %3.0f %%: %.0f s, worst sigma/limit %.3f\n", 100.0 * p.fraction,
                   p.duration_s, p.best_ratio);
  });
  const PathDesign& d = run.design;
  if (!d.ok) throw Failure{kBadInput, (o.isSet("duration") ? "--duration: " : "--shortest: ") + d.error};
  for (const PathProblem& p : validate(d.path, st.constraints.gimbal))
    throw Failure{kInternalError, "the designed path is not valid: " + p.message};
  return run;
}

int runDesignPath(const Options& o) {
  if (!o.isSet("save-path")) throw Failure{kBadInput, "--design-path needs --save-path OUT.json"};
  const bool verbose = !o.isSet("quiet");
  const PathDesignRun run = design_path_for(o);
  const PathDesign& d = run.design;
  const DesignSettings& st = run.settings;
  const NoiseReport& noise = run.noise;
  const LimitsOption& limits = run.limits;
  const Site site = default_scenario().site;
  save_path(d.path, o.text("save-path"));

  const RotationPath t2 = table2_path();
  const CalibVector designed = d.sigma.to_vector();
  const CalibVector table2 = predict_calibration_sigma(t2, site, st.prediction).to_vector();
  if (verbose) {
    print_noise(noise);
    print_path(d.path);
    std::printf("\npredicted 1-sigma (the calibration's reported sigma), against %s\n", limits.name.c_str());
    std::printf("%-24s %11s %11s %11s %7s\n", "parameter", "designed", "table2", "limit", "unit");
    for (int i = 0; i < kNumCalibParams; ++i) {
      const ParamUnit& u = calib_param_units()[i];
      const auto limit = st.limits.limit_for(i).max_sigma;
      char limitText[32] = "-";
      if (limit) std::snprintf(limitText, sizeof limitText, "%.4f", *limit / u.si_per_unit);
      std::printf("%-24s %11.4f %11.4f %11s %7s\n", calib_param_names()[i], designed[i] / u.si_per_unit,
                  table2[i] / u.si_per_unit, limitText, u.unit);
    }
    std::printf(
        "\ndesigned %.0f s against Table 2's %.0f s: %.0f s saved; worst sigma/limit %.3f (Table 2 %.3f)\n",
        d.path.end_s, t2.end_s, t2.end_s - d.path.end_s, d.worst_ratio,
        worst_sigma_ratio(st.limits, ImuErrors::from_vector(table2)));
    std::printf("wrote %s (%ld candidates scored)\n", o.text("save-path").c_str(), d.evaluations);
  }
  if (!d.meets_limits) {
    std::fprintf(stderr,
                 "rinscal: the best path of %.0f s does not meet the limits (worst sigma/limit %.3f)\n",
                 d.path.end_s, d.worst_ratio);
    return kRejected;
  }
  return kAccepted;
}

}  // namespace rinscal::app
