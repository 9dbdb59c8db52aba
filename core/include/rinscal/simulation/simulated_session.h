#pragma once
// A simulated session as the calibration sees it, shared by the batch mode and
// the GUI: the scenario's samples as an ImuLog, the noise seeds derived from
// one base seed, and the filter's process noise matched to the sensor grade.

#include <atomic>
#include <cstdint>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/io/log/imu_log.h"
#include "rinscal/simulation/simulator.h"

namespace rinscal {

// The four noise seeds from one base seed (the batch mode's --seed N).
NoiseSeeds seeds_from_base(std::uint64_t base);

// The header of the scenario's log: rate, site, unit, gimbal angles, the
// temperature where the scenario has a profile, and the base attitude as
// metadata (base_heading_deg, base_pitch_deg, base_roll_deg), the truth a
// verification measures the attitude against.
LogHeader simulated_header(const Scenario& scenario);

// Every sample of the scenario with a header (rate, site, unit, gimbal angles).
// `stop`, when given, is polled every few thousand samples; a stopped
// simulation returns the samples made so far.
ImuLog simulate_log(const Scenario& scenario, const std::atomic<bool>* stop = nullptr);

// The filter's white-noise densities and output resolution set to the sensors'
// (floored so that a noise-free scenario keeps a little process noise): the
// simulated unit declares its grade, as a real one does when it identifies
// itself (NoiseOrigin::Unit). Settings that set the noise keep theirs.
void match_sensor_noise(CalibrationSettings& settings, const SensorGrade& sensors);

}  // namespace rinscal
