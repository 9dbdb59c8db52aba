#include "rinscal/gimbal/path.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rinscal/io/document/document_file.h"
#include "rinscal/io/document/embedded.h"
#include "rinscal/math/units.h"

namespace rinscal {
namespace {

using nlohmann::json;

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

const char* axis_name(GimbalAxis a) { return a == GimbalAxis::Inner ? "inner" : "outer"; }

double number_field(const json& obj, const char* key, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end()) throw PathError(where + ": missing field \"" + key + "\"");
  if (!it->is_number()) throw PathError(where + ": field \"" + key + "\" must be a number");
  const double v = it->get<double>();
  if (!std::isfinite(v)) throw PathError(where + ": field \"" + key + "\" is not finite");
  return v;
}

std::vector<RotationStep> steps_from_json(const json& steps, const std::string& prefix) {
  std::vector<RotationStep> out;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const json& js = steps[i];
    const std::string where = prefix + "[" + std::to_string(i) + "]";
    if (!js.is_object()) throw PathError(where + ": must be an object");
    RotationStep s;
    s.start_s = number_field(js, "start_s", where);
    const auto ax = js.find("axis");
    if (ax == js.end() || !ax->is_string() || (*ax != "inner" && *ax != "outer"))
      throw PathError(where + ": field \"axis\" must be \"inner\" or \"outer\"");
    s.axis = *ax == "inner" ? GimbalAxis::Inner : GimbalAxis::Outer;
    s.angle_deg = number_field(js, "angle_deg", where);
    s.rate_deg_s = number_field(js, "rate_deg_s", where);
    s.accel_deg_s2 = number_field(js, "accel_deg_s2", where);
    out.push_back(s);
  }
  return out;
}

// A path expands to at most this many steps: 5 days of a 16-position cycle
// of one step a minute, and a bound on what a hostile file can allocate.
constexpr std::size_t kMaxSteps = 100000;

// "repeat": {"start_s", "period_s", "until_s", "steps"}: the cycle's steps
// (start_s relative to the cycle) appended for each cycle k starting at
// start_s + k period_s that ends by until_s. Only whole cycles: a modulation
// sequence cut short no longer cancels what it is meant to.
void expand_repeat(const json& r, RotationPath& p) {
  if (!r.is_object()) throw PathError("repeat: must be an object");
  for (const auto& [key, value] : r.items())
    if (key != "start_s" && key != "period_s" && key != "until_s" && key != "steps")
      throw PathError("repeat." + key + ": unknown field (expected start_s, period_s, until_s, steps)");
  const double start = number_field(r, "start_s", "repeat");
  const double period = number_field(r, "period_s", "repeat");
  const double until = number_field(r, "until_s", "repeat");
  if (start < 0.0) throw PathError("repeat: field \"start_s\" must not be negative");
  if (!(period > 0.0)) throw PathError("repeat: field \"period_s\" must be positive");
  const auto steps = r.find("steps");
  if (steps == r.end() || !steps->is_array() || steps->empty())
    throw PathError("repeat: missing non-empty array \"steps\"");
  const std::vector<RotationStep> cycle = steps_from_json(*steps, "repeat.steps");
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const std::string where = "repeat.steps[" + std::to_string(i) + "]";
    if (cycle[i].start_s < 0.0) throw PathError(where + ": start_s must not be negative");
    const double end = cycle[i].start_s + step_duration_s(cycle[i]);
    if (end > period)
      throw PathError(where + ": ends at " + fmt(end) + " s into the cycle, after its period_s of " +
                      fmt(period) + " s");
  }
  const double cycles = std::floor((until - start) / period + 1e-9);
  if (!(cycles >= 1.0))
    throw PathError("repeat: no whole cycle of " + fmt(period) + " s fits between start_s " + fmt(start) +
                    " s and until_s " + fmt(until) + " s");
  if (cycles * static_cast<double>(cycle.size()) + static_cast<double>(p.steps.size()) >
      static_cast<double>(kMaxSteps))
    throw PathError("repeat: " + fmt(cycles) + " cycles of " + std::to_string(cycle.size()) +
                    " steps are more than " + std::to_string(kMaxSteps) + " steps");
  for (int k = 0; k < static_cast<int>(cycles); ++k)
    for (RotationStep s : cycle) {
      s.start_s += start + k * period;
      p.steps.push_back(s);
    }
}

}  // namespace

bool RotationStep::operator==(const RotationStep& o) const {
  return start_s == o.start_s && axis == o.axis && angle_deg == o.angle_deg && rate_deg_s == o.rate_deg_s &&
         accel_deg_s2 == o.accel_deg_s2;
}

GimbalLimits default_gimbal_limits() { return {60.0, 200.0}; }

double step_duration_s(const RotationStep& s) {
  const double A = std::abs(s.angle_deg), w = s.rate_deg_s, a = s.accel_deg_s2;
  if (w <= 0.0 || a <= 0.0) return 0.0;
  if (A >= w * w / a) return A / w + w / a;
  return 2.0 * std::sqrt(A / a);
}

std::vector<PathProblem> validate(const RotationPath& path, const GimbalLimits& limits,
                                  std::optional<double> session_s) {
  std::vector<PathProblem> out;
  auto add = [&](int step, const char* field, std::string msg) {
    out.push_back(
        {step, field, (step >= 0 ? "step " + std::to_string(step + 1) + ": " : std::string()) + msg});
  };
  double prev_end = 0.0;
  for (int i = 0; i < static_cast<int>(path.steps.size()); ++i) {
    const RotationStep& s = path.steps[i];
    if (s.start_s < 0.0) add(i, "start_s", "start time " + fmt(s.start_s) + " s is negative");
    if (i > 0 && s.start_s < prev_end)
      add(i, "start_s",
          "starts at " + fmt(s.start_s) + " s, before step " + std::to_string(i) + " ends at " +
              fmt(prev_end) + " s");
    if (s.angle_deg == 0.0) add(i, "angle_deg", "rotation angle is zero");
    if (s.rate_deg_s <= 0.0)
      add(i, "rate_deg_s", "rate must be positive");
    else if (s.rate_deg_s > limits.max_rate_deg_s)
      add(i, "rate_deg_s",
          "rate " + fmt(s.rate_deg_s) + " deg/s exceeds the gimbal limit of " + fmt(limits.max_rate_deg_s) +
              " deg/s");
    if (s.accel_deg_s2 <= 0.0)
      add(i, "accel_deg_s2", "acceleration must be positive");
    else if (s.accel_deg_s2 > limits.max_accel_deg_s2)
      add(i, "accel_deg_s2",
          "acceleration " + fmt(s.accel_deg_s2) + " deg/s^2 exceeds the gimbal limit of " +
              fmt(limits.max_accel_deg_s2) + " deg/s^2");
    prev_end = std::max(prev_end, s.start_s + step_duration_s(s));
  }
  if (path.end_s <= 0.0) add(-1, "end_s", "end time must be positive");
  if (!path.steps.empty() && path.end_s < prev_end)
    add(-1, "end_s",
        "path ends at " + fmt(path.end_s) + " s, before the last rotation finishes at " + fmt(prev_end) +
            " s");
  if (session_s && path.end_s > *session_s + 1e-9)
    add(-1, "end_s",
        "path of " + fmt(path.end_s) + " s is longer than the session (" + fmt(*session_s) + " s)");
  return out;
}

RotationPath truncated(const RotationPath& path, double end_s) {
  RotationPath out;
  out.name = path.name;
  out.end_s = end_s;
  for (const RotationStep& s : path.steps)
    if (s.start_s + step_duration_s(s) <= end_s) out.steps.push_back(s);
  return out;
}

std::pair<double, double> gimbal_angles_after(const RotationPath& path, int count) {
  double outer = 0.0, inner = 0.0;
  for (int i = 0; i < count && i < static_cast<int>(path.steps.size()); ++i)
    (path.steps[i].axis == GimbalAxis::Outer ? outer : inner) += path.steps[i].angle_deg;
  return {outer, inner};
}

Mat3 dcm_b_I(double outer_rad, double inner_rad) { return rot_x(outer_rad) * rot_z(inner_rad); }

Mat3 dcm_b_I_deg(double outer_deg, double inner_deg) {
  return dcm_b_I(units::deg(outer_deg), units::deg(inner_deg));
}

std::string attitude_letters(const Mat3& C_n_I) {
  static const char pos[3] = {'E', 'N', 'U'}, neg[3] = {'W', 'S', 'D'};
  std::string s;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Index k;
    C_n_I.col(axis).cwiseAbs().maxCoeff(&k);
    s += C_n_I(k, axis) > 0 ? pos[k] : neg[k];
  }
  return s;
}

std::vector<std::string> attitude_letters_per_step(const RotationPath& path, const Mat3& C_n_b) {
  std::vector<std::string> out;
  for (int i = 0; i <= static_cast<int>(path.steps.size()); ++i) {
    const auto [outer, inner] = gimbal_angles_after(path, i);
    out.push_back(attitude_letters(C_n_b * dcm_b_I_deg(outer, inner)));
  }
  return out;
}

RotationPath path_from_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // syntax errors, and overflow such as 1e999
    throw PathError(std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw PathError("top level must be an object");
  const auto fmt_it = j.find("format");
  if (fmt_it == j.end() || !fmt_it->is_string())
    throw PathError("missing \"format\" (expected \"rinscal-path/1\")");
  if (fmt_it->get<std::string>() != "rinscal-path/1")
    throw PathError("unknown format \"" + fmt_it->get<std::string>() + "\" (expected \"rinscal-path/1\")");
  RotationPath p;
  if (j.contains("name")) {
    if (!j["name"].is_string()) throw PathError("field \"name\" must be a string");
    p.name = j["name"].get<std::string>();
  }
  p.end_s = number_field(j, "end_s", "path");
  const auto steps = j.find("steps");
  if (steps == j.end() || !steps->is_array()) throw PathError("path: missing array \"steps\"");
  p.steps = steps_from_json(*steps, "steps");
  const auto repeat = j.find("repeat");
  if (repeat != j.end()) expand_repeat(*repeat, p);
  return p;
}

std::string path_to_json(const RotationPath& p) {
  json steps = json::array();
  for (const RotationStep& s : p.steps)
    steps.push_back({{"start_s", s.start_s},
                     {"axis", axis_name(s.axis)},
                     {"angle_deg", s.angle_deg},
                     {"rate_deg_s", s.rate_deg_s},
                     {"accel_deg_s2", s.accel_deg_s2}});
  const json j = {{"format", "rinscal-path/1"}, {"name", p.name}, {"end_s", p.end_s}, {"steps", steps}};
  return j.dump(2) + "\n";
}

RotationPath load_path(const std::string& filename) {
  return load_document<PathError>(filename, path_from_json);
}

void save_path(const RotationPath& p, const std::string& filename) {
  std::ofstream out(filename, std::ios::binary | std::ios::trunc);
  out << path_to_json(p);
  out.flush();
  if (!out) throw PathError(filename + ": cannot write");
}

RotationPath table2_path() { return path_from_json(std::string(embedded_resource("paths/table2.json"))); }

}  // namespace rinscal
