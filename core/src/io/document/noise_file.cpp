#include "rinscal/io/document/noise_file.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "rinscal/math/units.h"

namespace rinscal {
namespace {

using nlohmann::json;

// One term of the three axes of a triad (first axis 0 or 3) in user units.
template <class Member, class ToUser>
json triad(const NoiseIdentification& id, int first, Member term, ToUser to_user, bool with_flags) {
  json values = json::array(), sigmas = json::array(), shown = json::array();
  for (int a = first; a < first + 3; ++a) {
    const NoiseTerm& t = id.terms[a].*term;
    values.push_back(to_user(t.value));
    sigmas.push_back(to_user(t.sigma));
    shown.push_back(t.significant);
  }
  if (!with_flags) return values;
  return json{{"value", values}, {"sigma", sigmas}, {"significant", shown}};
}

json section(const NoiseIdentification& id, bool gyro, bool detailed) {
  const int first = gyro ? 0 : 3;
  const auto rate = [gyro](double x) { return gyro ? units::to_deg_per_h(x) : units::to_ug(x); };
  const auto white = [gyro](double x) {
    return gyro ? units::to_deg_per_sqrt_h(x) : units::to_ug_per_sqrt_hz(x);
  };
  // Quantization: angle (arcsec) for the gyro, velocity (m/s) for the accelerometer.
  const auto quant = [gyro](double x) { return gyro ? units::to_arcsec(x) : x; };
  // Random walk of the rate: deg/h/sqrt(h) and ug/sqrt(s).
  const auto walk = [gyro](double x) {
    return gyro ? units::to_deg_per_h(x) * std::sqrt(units::kHour) : units::to_ug(x);
  };
  json j;
  j[gyro ? "arw_deg_sqrt_h" : "vrw_ug_sqrt_hz"] = triad(id, first, &NoiseTerms::white, white, detailed);
  j[gyro ? "bias_instability_deg_h" : "bias_instability_ug"] =
      triad(id, first, &NoiseTerms::bias_instability, rate, detailed);
  j[gyro ? "quantization_arcsec" : "quantization_m_s"] =
      triad(id, first, &NoiseTerms::quantization, quant, detailed);
  j[gyro ? "rate_random_walk_deg_h_sqrt_h" : "acceleration_random_walk_ug_sqrt_s"] =
      triad(id, first, &NoiseTerms::rate_random_walk, walk, detailed);
  return j;
}

json noise_json(const NoiseIdentification& id) {
  json dwells = json::array();
  for (const StaticInterval& d : id.dwells) dwells.push_back(json::array({d.t0_s, d.t1_s}));
  const json j = {{"format", "rinscal-noise/1"},
                  {"gyro", section(id, true, false)},
                  {"accel", section(id, false, false)},
                  // The same terms with their 1-sigma and whether the curve shows them.
                  {"terms", {{"gyro", section(id, true, true)}, {"accel", section(id, false, true)}}},
                  {"usable", {{"gyro", id.gyro_usable}, {"accel", id.accel_usable}}},
                  {"reason", id.reason},
                  {"static_s", id.static_s},
                  {"dwells_s", dwells},
                  {"filter_noise",
                   {{"gyro_arw_deg_sqrt_h", units::to_deg_per_sqrt_h(id.gyro_arw_rad_sqrt_s)},
                    {"accel_vrw_ug_sqrt_hz", units::to_ug_per_sqrt_hz(id.accel_vrw_m_s_sqrt_s)}}}};
  return j;
}

}  // namespace

std::string noise_to_json(const NoiseIdentification& id) { return noise_json(id).dump(2) + "\n"; }

std::string add_noise_report(const std::string& json_text, const NoiseReport& noise) {
  json j = json::parse(json_text);
  j["noise"] = {{"gyro_arw_deg_sqrt_h", units::to_deg_per_sqrt_h(noise.gyro_arw_rad_sqrt_s)},
                {"gyro_origin", noise_origin_name(noise.gyro_origin)},
                {"accel_vrw_ug_sqrt_hz", units::to_ug_per_sqrt_hz(noise.accel_vrw_m_s_sqrt_s)},
                {"accel_origin", noise_origin_name(noise.accel_origin)},
                {"identified", noise_json(noise.identified)}};
  return j.dump(2) + "\n";
}

void write_allan_csv(const AllanCurve& curve, const std::string& filename) {
  std::ofstream out(filename, std::ios::trunc);
  if (!out) throw std::runtime_error(filename + ": cannot write");
  out << "# rinscal-allan 1: overlapping Allan deviation, gyro deg/h, accelerometer ug\n"
         "tau_s,gyro_x_deg_h,gyro_y_deg_h,gyro_z_deg_h,accel_x_ug,accel_y_ug,accel_z_ug,clusters,"
         "independent_clusters\n";
  char row[320];
  for (const AllanPoint& p : curve.points) {
    std::snprintf(row, sizeof row, "%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.0f,%.1f\n", p.tau_s,
                  units::to_deg_per_h(p.adev[0]), units::to_deg_per_h(p.adev[1]),
                  units::to_deg_per_h(p.adev[2]), units::to_ug(p.adev[3]), units::to_ug(p.adev[4]),
                  units::to_ug(p.adev[5]), p.clusters, p.independent_clusters);
    out << row;
  }
  if (!out.flush()) throw std::runtime_error(filename + ": write failed");
}

}  // namespace rinscal
