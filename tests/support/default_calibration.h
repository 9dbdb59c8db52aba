#pragma once
// The default 30-minute session calibrated as the CTest version does it
// (200 Hz IMU, 50 Hz covariance updates, the simulated unit's declared
// noise): the estimate a verification navigates with in test_verification
// and rinscal-bench verify, and the noise it declares.

#include "rinscal/calibration/calibrator.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/verification/verifier.h"

namespace rinscal::test {

inline CalibrationResult calibrate_default_session_at_200hz() {
  Scenario session = default_scenario();
  session.rate_hz = 200.0;
  CalibrationSettings cs;
  cs.filter.filter_rate_hz = 50.0;
  match_sensor_noise(cs, session.sensors);
  Calibrator cal(session.site, cs);
  Simulator sim(session);
  ImuSample s;
  while (sim.next(s)) cal.push(s);
  return cal.run();
}

// The noise the simulated unit declares, as rinscal --batch --verify --simulate takes it.
inline VerificationSettings declared(const Scenario& sc) {
  VerificationSettings vs;
  vs.filter.gyro_arw_rad_sqrt_s = sc.sensors.gyro_arw_rad_sqrt_s;
  vs.filter.accel_vrw_m_s_sqrt_s = sc.sensors.accel_vrw_m_s_sqrt_s;
  vs.noise_origin = NoiseOrigin::Unit;
  return vs;
}

}  // namespace rinscal::test
