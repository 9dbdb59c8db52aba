#include "rinscal/simulation/simulated_session.h"

#include <algorithm>
#include <cstdio>

#include "rinscal/math/units.h"

namespace rinscal {

NoiseSeeds seeds_from_base(std::uint64_t base) {
  return {4 * base + 1, 4 * base + 2, 4 * base + 3, 4 * base + 4};
}

LogHeader simulated_header(const Scenario& scenario) {
  LogHeader h;
  h.rate_hz = scenario.rate_hz;
  h.site = scenario.site;
  h.unit_serial = scenario.unit_serial;
  h.has_gimbal = true;
  h.has_temperature = scenario.temperature.known();
  const auto deg = [](double rad) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", units::to_deg(rad));
    return std::string(buf);
  };
  h.metadata = {{"base_heading_deg", deg(scenario.heading_rad)},
                {"base_pitch_deg", deg(scenario.pitch_rad)},
                {"base_roll_deg", deg(scenario.roll_rad)}};
  return h;
}

ImuLog simulate_log(const Scenario& scenario, const std::atomic<bool>* stop) {
  Simulator sim(scenario);
  ImuLog log;
  log.header = simulated_header(scenario);
  log.samples.resize(sim.sample_count());
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    if (stop && i % 4096 == 0 && stop->load(std::memory_order_relaxed)) {
      log.samples.resize(i);
      break;
    }
    sim.next(log.samples[i]);
  }
  return log;
}

void match_sensor_noise(CalibrationSettings& settings, const SensorGrade& sensors) {
  if (settings.noise_origin >= NoiseOrigin::Unit) return;
  settings.noise_origin = NoiseOrigin::Unit;
  FilterSettings& filter = settings.filter;
  filter.gyro_arw_rad_sqrt_s = std::max(sensors.gyro_arw_rad_sqrt_s, 1e-9);
  filter.accel_vrw_m_s_sqrt_s = std::max(sensors.accel_vrw_m_s_sqrt_s, 1e-7);
  filter.gyro_quantum_rad = sensors.gyro_quantum_rad;
  filter.accel_quantum_m_s = sensors.accel_quantum_m_s;
}

}  // namespace rinscal
