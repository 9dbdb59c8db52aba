#include <chrono>
#include <cstdio>
#include <cstdlib>
#include "rinscal/calibrator.h"
#include "rinscal/scenario.h"
#include "rinscal/units.h"
using namespace rinscal;
int main(int argc, char** argv) {
  Scenario sc = default_scenario();
  if (argc > 1) sc.rate_hz = std::atof(argv[1]);
  int seed = argc > 2 ? std::atoi(argv[2]) : 1;
  sc.seeds = {std::uint64_t(seed), std::uint64_t(seed + 100), std::uint64_t(seed + 200),
              std::uint64_t(seed + 300)};
  Simulator sim(sc);
  CalibrationSettings cs;
  if (argc > 3) cs.filter.filter_rate_hz = std::atof(argv[3]);
  if (argc > 4) cs.filter.measurement_rate_hz = std::atof(argv[4]);
  if (argc > 5) cs.filter.meas_velocity_sigma_m_s = std::atof(argv[5]);
  if (argc > 6) cs.filter.meas_position_sigma_m = std::atof(argv[6]);
  Calibrator cal(sc.site, cs);
  ImuSample s;
  while (sim.next(s)) cal.push(s);
  for (Scheme scheme : {Scheme::Backtracking, Scheme::Traditional}) {
    CalibrationSettings c2 = cs;
    c2.scheme = scheme;
    Calibrator cc(sc.site, c2);
    for (auto& x : cal.samples()) cc.push(x);
    auto t0 = std::chrono::steady_clock::now();
    CalibrationResult r = cc.run();
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s ok=%d %s  %.1f s\n", scheme == Scheme::Backtracking ? "BACKTRACKING" : "TRADITIONAL",
                r.ok, r.error.c_str(), secs);
    for (auto& p : r.passes)
      std::printf("  pass dir=%d meas=%ld nis=%.2f\n", int(p.direction), p.measurements, p.mean_nis);
    CalibVector est = r.estimate.to_vector(), tru = sc.truth.to_vector(), sig = r.sigma.to_vector(),
                fsig = r.filter_sigma.to_vector();
    CalibVector scale;
    ImuErrors u;
    u.gyro_scale.setConstant(units::ppm(1));
    u.gyro_misalignment.setConstant(units::arcsec(1));
    u.gyro_bias.setConstant(units::deg_per_h(1));
    u.accel_scale.setConstant(units::ppm(1));
    u.accel_misalignment.setConstant(units::arcsec(1));
    u.accel_bias.setConstant(units::ug(1));
    u.accel_quadratic.setConstant(units::ug_per_g2(1));
    u.inner_lever_arm.setConstant(units::mm(1));
    u.outer_lever_arm.setConstant(units::mm(1));
    scale = u.to_vector();
    for (int i = 0; i < kNumCalibParams; ++i)
      std::printf("  %-24s truth %10.4f est %10.4f err %9.4f sig %8.4f fsig %8.4f e/s %6.2f\n",
                  calib_param_names()[i], tru[i] / scale[i], est[i] / scale[i], (est[i] - tru[i]) / scale[i],
                  sig[i] / scale[i], fsig[i] / scale[i], (est[i] - tru[i]) / sig[i]);
  }
}
