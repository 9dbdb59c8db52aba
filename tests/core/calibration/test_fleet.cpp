#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "rinscal/calibration/fleet.h"

using namespace rinscal;

namespace {

int param(const char* name) {
  const auto& names = calib_param_names();
  for (int i = 0; i < kNumCalibParams; ++i)
    if (std::string(names[i]) == name) return i;
  ADD_FAILURE() << name;
  return 0;
}

FleetUnit unit(const std::string& serial, const CalibVector& value, const CalibVector& sigma) {
  FleetUnit u;
  u.serial = serial;
  u.estimate.value = ImuErrors::from_vector(value);
  u.estimate.sigma = ImuErrors::from_vector(sigma);
  return u;
}

// n units whose every parameter is the same truth plus the calibration's
// noise: N(0, sigma), sigma 1 in every parameter.
std::vector<FleetUnit> identicalLot(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> noise;
  std::vector<FleetUnit> lot;
  for (int i = 0; i < n; ++i) {
    CalibVector v;
    for (int p = 0; p < kNumCalibParams; ++p) v[p] = noise(rng);
    lot.push_back(unit("U-" + std::to_string(i), v, CalibVector::Constant(1.0)));
  }
  return lot;
}

}  // namespace

// x = 1, 2, 3, 4, 100: median 3, absolute deviations 2, 1, 0, 1, 97, MAD 1,
// spread 1.4826 (above the sigma 0.1, so the scale); 100 is 97 / 1.4826
// robust sd away and named, 1 is 1.35 and not.
TEST(Fleet, MedianSpreadAndZAreTheClosedForms) {
  const int p = param("gyro.bias.x");
  std::vector<FleetUnit> in;
  for (double x : {1.0, 2.0, 3.0, 4.0, 100.0}) {
    CalibVector v = CalibVector::Zero();
    v[p] = x;
    in.push_back(unit("S" + std::to_string(static_cast<int>(x)), v, CalibVector::Constant(0.1)));
  }
  const FleetSummary f = fleet_summary(in);
  const FleetParameter& r = f.parameters[p];
  EXPECT_DOUBLE_EQ(r.median, 3.0);
  EXPECT_DOUBLE_EQ(r.spread, 1.4826);
  EXPECT_DOUBLE_EQ(r.typical_sigma, 0.1);
  EXPECT_DOUBLE_EQ(r.scale, 1.4826);
  EXPECT_DOUBLE_EQ(r.z[4], 97.0 / 1.4826);
  EXPECT_DOUBLE_EQ(r.z[0], -2.0 / 1.4826);
  ASSERT_EQ(r.outliers, std::vector<int>{4});
  EXPECT_EQ(f.units[4].serial, "S100");
  EXPECT_EQ(f.outlier_units(), std::vector<int>{4});
  // Every other parameter is 0 in every unit: spread 0, scale the sigma, z 0.
  const FleetParameter& q = f.parameters[param("accel.bias.y")];
  EXPECT_EQ(q.spread, 0.0);
  EXPECT_DOUBLE_EQ(q.scale, 0.1);
  EXPECT_TRUE(q.outliers.empty());
}

// Copies of one calibration (spread 0) and a unit 2 of its sigma away, as the
// calibration's noise puts it: without the floor its z would be infinite.
TEST(Fleet, IdenticalUnitsNameNoneEvenWithZeroSpread) {
  const int p = param("accel.scale.z");
  std::vector<FleetUnit> in;
  for (int i = 0; i < 6; ++i)
    in.push_back(unit("C" + std::to_string(i), CalibVector::Zero(), CalibVector::Constant(3.0)));
  CalibVector v = CalibVector::Zero();
  v[p] = 6.0;
  in.push_back(unit("noisy", v, CalibVector::Constant(3.0)));
  const FleetSummary f = fleet_summary(in);
  EXPECT_EQ(f.parameters[p].spread, 0.0);
  EXPECT_DOUBLE_EQ(f.parameters[p].z[6], 2.0);
  EXPECT_TRUE(f.outlier_units().empty());
}

// A lot of 20 identical units (every parameter N(0, sigma)) names none; the
// same lot with one unit's gyro x bias planted 8 sigma off names that unit in
// that parameter alone; and a lot whose units truly differ by 10 sigma
// (production spread) names the unit 6 spreads off, not one 2 spreads off.
TEST(Fleet, PlantedOutlierUnitIsNamed) {
  std::mt19937_64 rng(33);
  std::vector<FleetUnit> lot = identicalLot(20, rng);
  EXPECT_TRUE(fleet_summary(lot).outlier_units().empty());

  const int gx = param("gyro.bias.x");
  CalibVector v = lot[7].estimate.value.to_vector();
  v[gx] += 8.0;
  lot[7].estimate.value = ImuErrors::from_vector(v);
  FleetSummary f = fleet_summary(lot);
  EXPECT_EQ(f.parameters[gx].outliers, std::vector<int>{7});
  EXPECT_EQ(f.outlier_units(), std::vector<int>{7});
  EXPECT_EQ(f.units[7].serial, "U-7");

  const int sz = param("accel.scale.z");
  std::normal_distribution<double> production(0.0, 10.0);
  for (FleetUnit& u : lot) {
    CalibVector w = u.estimate.value.to_vector();
    w[sz] = production(rng);
    u.estimate.value = ImuErrors::from_vector(w);
  }
  f = fleet_summary(lot);
  const double median = f.parameters[sz].median, spread = f.parameters[sz].spread;
  EXPECT_GT(spread, 5.0);  // the production spread, not the sigma 1
  for (auto [i, k] : {std::pair{3, 6.0}, std::pair{12, 2.0}}) {
    CalibVector w = lot[i].estimate.value.to_vector();
    w[sz] = median + k * spread;
    lot[i].estimate.value = ImuErrors::from_vector(w);
  }
  f = fleet_summary(lot);
  EXPECT_EQ(f.parameters[sz].outliers, std::vector<int>{3});
}

// The false alarm rate: over 2000 lots of 20 identical units, a unit is named
// in a parameter at most as often as a normal value lies beyond 3.5 sd,
// 2 (1 - Phi(3.5)) = 4.65e-4 (the scale is never below the true sd 1; the
// median's own scatter adds a little): 18.6 of 40,000 expected, and 35 is 3.7
// Poisson sd above.
TEST(Fleet, FalseAlarmRateIsTheDesignRate) {
  std::mt19937_64 rng(7);
  const int p = param("gyro.bias.z");
  int named = 0, draws = 0;
  for (int lot = 0; lot < 2000; ++lot) {
    const FleetSummary f = fleet_summary(identicalLot(20, rng));
    named += static_cast<int>(f.parameters[p].outliers.size());
    draws += 20;
  }
  std::printf("named %d of %d unit-parameters (design 4.65e-4: %.1f)\n", named, draws, 4.65e-4 * draws);
  EXPECT_LE(named, 35);
}

TEST(Fleet, FewUnitsNameNoneAndASetWithoutSigmaIsRefused) {
  const int p = param("gyro.bias.x");
  CalibVector far = CalibVector::Zero();
  far[p] = 1000.0;
  const FleetSummary two = fleet_summary({unit("A", CalibVector::Zero(), CalibVector::Constant(1.0)),
                                          unit("B", far, CalibVector::Constant(1.0))});
  EXPECT_DOUBLE_EQ(two.parameters[p].median, 500.0);
  EXPECT_TRUE(two.outlier_units().empty());
  EXPECT_TRUE(fleet_summary({}).outlier_units().empty());
  FleetUnit bare;
  bare.serial = "bare";
  EXPECT_THROW(fleet_summary({bare}), std::invalid_argument);
}
