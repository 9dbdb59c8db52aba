#pragma once
// The noise identification of a log as "rinscal-noise/1" JSON (docs/formats.md)
// and its Allan deviation curves as CSV: user units at this edge (deg/sqrt(h),
// deg/h, arcsec; ug/sqrt(Hz), ug), each term with its 1-sigma and whether the
// data show it.

#include <string>

#include "rinscal/calibration/calibrator.h"

namespace rinscal {

// {"format": "rinscal-noise/1", "gyro": {"arw_deg_sqrt_h": [x, y, z], ...}, "accel": {...}, ...}
std::string noise_to_json(const NoiseIdentification& id);

// json_text (a JSON object: a result's rinscal-params/1, its rinscal-acceptance/1)
// with a "noise" member added: the noise the filter used per triad, where it
// came from, and the identification (as noise_to_json) of what the data showed.
std::string add_noise_report(const std::string& json_text, const NoiseReport& noise);

// One row per averaging time: tau_s, the deviation of the six axes
// (gyro deg/h, accelerometer ug), clusters and independent clusters.
// Throws std::runtime_error naming the file when it cannot be written.
void write_allan_csv(const AllanCurve& curve, const std::string& filename);

}  // namespace rinscal
