#include "rinscal/imu_log.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "rinscal/imu_csv.h"
#include "rinscal/native_log.h"

namespace rinscal {

std::vector<LogGap> find_gaps(const std::vector<ImuSample>& samples, double rate_hz) {
  std::vector<LogGap> gaps;
  if (!(rate_hz > 0.0)) return gaps;
  const double dt = 1.0 / rate_hz;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double step = samples[i].t_s - samples[i - 1].t_s;
    if (step > 1.5 * dt) {
      // A step of k intervals means k - 1 samples are missing.
      const auto missing = static_cast<std::size_t>(std::llround(step / dt)) - 1;
      gaps.push_back({samples[i - 1].t_s, step, missing});
    }
  }
  return gaps;
}

std::string describe_gaps(const std::vector<LogGap>& gaps) {
  if (gaps.empty()) return {};
  std::size_t missing = 0;
  const LogGap* largest = &gaps.front();
  for (const LogGap& g : gaps) {
    missing += g.missing_samples;
    if (g.length_s > largest->length_s) largest = &g;
  }
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "%zu gap%s in the sample times, %zu samples missing, largest %.6g s after t = %.6g s",
                gaps.size(), gaps.size() == 1 ? "" : "s", missing, largest->length_s, largest->after_t_s);
  return buf;
}

ImuSample to_increments(const LogHeader& h, const ImuSample& s) {
  if (h.raw_units != "pulses") return s;
  ImuSample out = s;
  out.dtheta_rad = s.dtheta_rad.cwiseProduct(h.gyro_nominal_scale);
  out.dv_m_s = s.dv_m_s.cwiseProduct(h.accel_nominal_scale);
  return out;
}

void convert_to_increments(ImuLog& log) {
  for (ImuSample& s : log.samples) s = to_increments(log.header, s);
  log.header.raw_units = "increments";
  log.header.gyro_nominal_scale = Vec3::Ones();
  log.header.accel_nominal_scale = Vec3::Ones();
}

ImuLog read_log(const std::string& filename) {
  char magic[sizeof kNativeLogMagic] = {};
  {
    std::ifstream in(filename, std::ios::binary);
    if (!in) throw LogError(filename + ": cannot open");
    in.read(magic, sizeof magic);
  }
  if (std::memcmp(magic, kNativeLogMagic, sizeof magic) == 0) return read_native_log(filename);
  return read_imu_csv(filename);
}

}  // namespace rinscal
