// rinscal --batch --allan --log FILE [--json OUT.json] [--csv OUT.csv]: the
// log's noise from its static dwells (overlapping Allan deviation, IEEE Std
// 952 / 1293), the fitted terms per axis, rinscal-noise/1 and the curves.

#include <cmath>
#include <cstdio>

#include "batch.h"
#include "input/job_input.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/io/document/noise_file.h"
#include "rinscal/io/log/imu_log.h"
#include "rinscal/io/store/sample_store.h"
#include "rinscal/math/units.h"

namespace rinscal::app {
namespace {

// "0.00051 +- 0.00002" or "-" when the curve does not show the term.
std::string term_text(const NoiseTerm& t, double to_user) {
  char text[64];
  if (!t.significant && t.value == 0.0)
    std::snprintf(text, sizeof text, "< %.2g", 2.0 * t.sigma * to_user);
  else
    std::snprintf(text, sizeof text, "%.3g +- %.1g", t.value * to_user, t.sigma * to_user);
  return text;
}

}  // namespace

int runAllan(const Options& o) {
  if (!o.isSet("log")) throw Failure{kBadInput, "--allan analyses a --log FILE"};
  LogHeader header;
  SampleStore samples;
  readLogSamples(o, &header, samples);
  const NoiseIdentification id =
      identify_noise(samples, samples.size(), CalibrationSettings{}.static_rate_threshold_rad_s);
  if (id.dwells.empty()) throw Failure{kBadInput, o.text("log") + ": " + id.reason};
  if (!o.isSet("quiet")) {
    std::printf("%s: %zu samples at %.0f Hz, %zu static dwell(s), %.0f s\n", qPrintable(o.value("log")),
                samples.size(), header.rate_hz, id.dwells.size(), id.static_s);
    std::printf("%-8s %22s %22s %22s %22s\n", "axis", "white noise", "bias instability", "quantization",
                "rate random walk");
    const double h = std::sqrt(units::kHour);
    const char* names[kNumNoiseAxes] = {"gyro.x", "gyro.y", "gyro.z", "accel.x", "accel.y", "accel.z"};
    for (int a = 0; a < kNumNoiseAxes; ++a) {
      const bool gyro = a < 3;
      const NoiseTerms& t = id.terms[a];
      std::printf(
          "%-8s %22s %22s %22s %22s\n", names[a],
          term_text(t.white, gyro ? units::to_deg_per_sqrt_h(1.0) : units::to_ug_per_sqrt_hz(1.0)).c_str(),
          term_text(t.bias_instability, gyro ? units::to_deg_per_h(1.0) : units::to_ug(1.0)).c_str(),
          term_text(t.quantization, gyro ? units::to_arcsec(1.0) : 1.0).c_str(),
          term_text(t.rate_random_walk, gyro ? units::to_deg_per_h(1.0) * h : units::to_ug(1.0)).c_str());
    }
    std::printf(
        "units: gyro deg/sqrt(h), deg/h, arcsec, deg/h/sqrt(h); accelerometer ug/sqrt(Hz), ug, m/s, "
        "ug/sqrt(s); +- is 1-sigma, < is a term the curve does not show\n");
    std::printf(
        "for the filter (the noisiest axis of each triad): ARW %.3g deg/sqrt(h)%s, VRW %.3g ug/sqrt(Hz)%s\n",
        units::to_deg_per_sqrt_h(id.gyro_arw_rad_sqrt_s), id.gyro_usable ? "" : " (not usable)",
        units::to_ug_per_sqrt_hz(id.accel_vrw_m_s_sqrt_s), id.accel_usable ? "" : " (not usable)");
    if (!id.reason.empty()) std::printf("%s\n", id.reason.c_str());
  }
  if (o.isSet("json")) write_text(noise_to_json(id), o.text("json"));
  if (o.isSet("csv")) write_allan_csv(id.curve, o.text("csv"));
  return kAccepted;
}

}  // namespace rinscal::app
