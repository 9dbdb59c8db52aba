#include <gtest/gtest.h>

#include <cmath>

#include "rinscal/io/store/sample_store.h"

namespace rinscal {
namespace {

ImuSample sample(double t_s, double temperature_c) {
  ImuSample s;
  s.t_s = t_s;
  s.dtheta_rad = Vec3(1e-6, 2e-6, 3e-6);
  s.dv_m_s = Vec3(0.0, 0.0, 9.8e-3);
  s.temperature_c = temperature_c;
  return s;
}

TEST(SampleStore, KeepsTheTemperatureOnlyOfTheSamplesThatHaveOne) {
  // No reading in the first chunk, readings from the middle of the second
  // (its first half then reads NaN), a gap of NaN in the third.
  SampleStore store;
  const std::size_t n = 3 * SampleStore::kChunk, from = SampleStore::kChunk + 1000,
                    gap = 2 * SampleStore::kChunk + 10;
  // Quarter degrees: exact in a float, so the test can ask for equality.
  const auto temperature = [&](std::size_t k) {
    return k >= from && k != gap ? 20.0 + 0.25 * static_cast<double>(k % 64) : NAN;
  };
  for (std::size_t k = 0; k < n; ++k) store.push(sample(1e-3 * static_cast<double>(k), temperature(k)));
  ASSERT_EQ(store.size(), n);
  for (std::size_t k : {std::size_t{0}, SampleStore::kChunk - 1, SampleStore::kChunk, from - 1, gap})
    EXPECT_FALSE(store[k].has_temperature()) << k;
  for (std::size_t k : {from, from + 1, gap - 1, gap + 1, n - 1})
    EXPECT_EQ(store[k].temperature_c, temperature(k)) << k;
  EXPECT_EQ(store[from].t_s, 1e-3 * static_cast<double>(from));
  EXPECT_EQ(store.back().dv_m_s, Vec3(0.0, 0.0, 9.8e-3));
}

}  // namespace
}  // namespace rinscal
