#pragma once
// Helpers for tests that write files: a fresh directory per test, whole-file
// reads and writes, and reproducible IMU logs.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "rinscal/io/log/imu_log.h"
#include "rinscal/math/units.h"

namespace rinscal::test {

// A directory under the system temp dir named after the running test, emptied first.
inline std::filesystem::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  const auto dir = std::filesystem::temp_directory_path() / ("rinscal-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// Bit-for-bit equality, so that -0.0 vs 0.0 and NaN payloads count too.
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// n samples at rate_hz of random increments of realistic size (seeded).
inline ImuLog random_log(std::size_t n, bool gimbal, unsigned seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gyro(0.0, units::deg_per_s(20.0) / 1000.0);
  std::normal_distribution<double> accel(0.0, 9.8 / 1000.0);
  std::uniform_real_distribution<double> angle(-units::kPi, units::kPi);
  ImuLog log;
  log.header.rate_hz = 1000.0;
  log.header.site = {units::deg(39.7), units::deg(116.3), 50.0};
  log.header.unit_serial = "RINS-0042";
  log.header.has_gimbal = gimbal;
  log.header.metadata = {{"operator", "li"}, {"firmware", "3.1.4"}};
  for (std::size_t i = 0; i < n; ++i) {
    ImuSample s;
    s.t_s = static_cast<double>(i + 1) / 1000.0;
    s.dtheta_rad = Vec3(gyro(rng), gyro(rng), gyro(rng));
    s.dv_m_s = Vec3(accel(rng), accel(rng), accel(rng));
    if (gimbal) {
      s.outer_rad = angle(rng);
      s.inner_rad = angle(rng);
    }
    log.samples.push_back(s);
  }
  return log;
}

// Gives every sample a temperature (degC) of full double precision: a
// warm-up from -40 to +70 degC with noise, so that the decimals of a text
// format cannot be short.
inline void add_temperature(ImuLog& log, unsigned seed = 2) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  log.header.has_temperature = true;
  const double n = static_cast<double>(log.samples.size());
  for (std::size_t i = 0; i < log.samples.size(); ++i)
    log.samples[i].temperature_c = -40.0 + 110.0 * static_cast<double>(i) / n + noise(rng);
}

inline void expect_same_samples(const std::vector<ImuSample>& a, const std::vector<ImuSample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    bool same = same_bits(a[i].t_s, b[i].t_s) && same_bits(a[i].outer_rad, b[i].outer_rad) &&
                same_bits(a[i].inner_rad, b[i].inner_rad) &&
                same_bits(a[i].temperature_c, b[i].temperature_c);
    for (int k = 0; k < 3; ++k)
      same = same && same_bits(a[i].dtheta_rad[k], b[i].dtheta_rad[k]) &&
             same_bits(a[i].dv_m_s[k], b[i].dv_m_s[k]);
    ASSERT_TRUE(same) << "sample " << i;
  }
}

}  // namespace rinscal::test
