#include "errors_object.h"

#include <charconv>
#include <initializer_list>

#include "../decimal.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/math/units.h"

namespace rinscal::detail {
namespace {

using nlohmann::json;
using Convert = double (*)(double);

// A field of the format: its JSON name and the unit conversion at the edge.
struct Unit {
  Convert to_user, from_user;
};
constexpr Unit kDph{units::to_deg_per_h, units::deg_per_h};
constexpr Unit kPpm{units::to_ppm, units::ppm};
constexpr Unit kArcsec{units::to_arcsec, units::arcsec};
constexpr Unit kUg{units::to_ug, units::ug};
constexpr Unit kUgPerG2{units::to_ug_per_g2, units::ug_per_g2};
constexpr Unit kMm{units::to_mm, units::mm};
constexpr Unit kUs{units::to_us, units::us};

constexpr const char* kGyroMis[3] = {"yx", "zx", "zy"};  // ImuErrors::gyro_misalignment order
constexpr const char* kAccelMis[6] = {"xy", "xz", "yx", "yz", "zx", "zy"};

double user_number(double si, Unit u) { return detail::user_number(si, u.to_user, u.from_user); }

json vec_json(const Vec3& v, Unit u) {
  return json::array({user_number(v[0], u), user_number(v[1], u), user_number(v[2], u)});
}

class ErrorsReader {
 public:
  ErrorsReader(std::string prefix, bool is_sigma) : prefix_(std::move(prefix)), sigma_(is_sigma) {}

  ImuErrors read(const json& j) const {
    ImuErrors e;
    if (j.contains("timing")) {
      const json& t = object(j, "timing", "");
      only(t, "timing", {"accel_delay_us"});
      e.accel_delay_s = number(t, "timing.", "accel_delay_us", kUs);
    }
    const json& g = object(j, "gyro", "");
    only(g, "gyro", {"bias_dph", "scale_ppm", "misalignment_arcsec"});
    e.gyro_bias = vec(g, "gyro.bias_dph", "bias_dph", kDph);
    e.gyro_scale = vec(g, "gyro.scale_ppm", "scale_ppm", kPpm);
    const json& gm = object(g, "misalignment_arcsec", "gyro.");
    only(gm, "gyro.misalignment_arcsec", {"yx", "zx", "zy"});
    for (int i = 0; i < 3; ++i)
      e.gyro_misalignment[i] = number(gm, "gyro.misalignment_arcsec.", kGyroMis[i], kArcsec);
    const json& a = object(j, "accel", "");
    only(a, "accel",
         {"bias_ug", "scale_ppm", "misalignment_arcsec", "quadratic_ug_per_g2", "inner_lever_arm_mm"});
    e.accel_bias = vec(a, "accel.bias_ug", "bias_ug", kUg);
    e.accel_scale = vec(a, "accel.scale_ppm", "scale_ppm", kPpm);
    const json& am = object(a, "misalignment_arcsec", "accel.");
    only(am, "accel.misalignment_arcsec", {"xy", "xz", "yx", "yz", "zx", "zy"});
    for (int i = 0; i < 6; ++i)
      e.accel_misalignment[i] = number(am, "accel.misalignment_arcsec.", kAccelMis[i], kArcsec);
    e.accel_quadratic = vec(a, "accel.quadratic_ug_per_g2", "quadratic_ug_per_g2", kUgPerG2);
    e.inner_lever_arm = vec(a, "accel.inner_lever_arm_mm", "inner_lever_arm_mm", kMm);
    e.outer_lever_arm = vec(j, "outer_lever_arm_mm", "outer_lever_arm_mm", kMm);
    return e;
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
    throw ParamsError(prefix_ + field + ": " + msg);
  }

  const json& object(const json& parent, const char* key, const std::string& where) const {
    const auto it = parent.find(key);
    if (it == parent.end()) fail(where + key, "missing");
    if (!it->is_object()) fail(where + key, "expected an object");
    return *it;
  }

  void only(const json& obj, const std::string& where, std::initializer_list<const char*> keys) const {
    for (const auto& item : obj.items()) {
      bool known = false;
      for (const char* k : keys) known = known || item.key() == k;
      if (!known) fail(where + "." + item.key(), "unknown field");
    }
  }

  double checked(const json& v, const std::string& field, Unit u) const {
    const double x = v.get<double>();  // finite: the parser refuses overflow, and JSON has no NaN
    if (sigma_ && x < 0.0) fail(field, "a sigma cannot be negative");
    return u.from_user(x);
  }

  double number(const json& obj, const std::string& where, const char* key, Unit u) const {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(where + key, "missing");
    if (!it->is_number()) fail(where + key, "expected a number");
    return checked(*it, where + key, u);
  }

  Vec3 vec(const json& obj, const std::string& field, const char* key, Unit u) const {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(field, "missing");
    if (!it->is_array() || it->size() != 3 || !(*it)[0].is_number() || !(*it)[1].is_number() ||
        !(*it)[2].is_number())
      fail(field, "expected an array of 3 numbers");
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = checked((*it)[i], field + "[" + std::to_string(i) + "]", u);
    return v;
  }

  std::string prefix_;
  bool sigma_;
};

}  // namespace

double user_number(double si, Convert to_user, Convert from_user) {
  // from_chars, not stod: Qt programs run under the user's locale (decimal comma).
  const std::string text = user_decimal(si, to_user, from_user);
  double x = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), x);
  return x;
}

json errors_json(const ImuErrors& e) {
  json gmis = json::object(), amis = json::object();
  for (int i = 0; i < 3; ++i) gmis[kGyroMis[i]] = user_number(e.gyro_misalignment[i], kArcsec);
  for (int i = 0; i < 6; ++i) amis[kAccelMis[i]] = user_number(e.accel_misalignment[i], kArcsec);
  return {{"gyro",
           {{"bias_dph", vec_json(e.gyro_bias, kDph)},
            {"scale_ppm", vec_json(e.gyro_scale, kPpm)},
            {"misalignment_arcsec", gmis}}},
          {"accel",
           {{"bias_ug", vec_json(e.accel_bias, kUg)},
            {"scale_ppm", vec_json(e.accel_scale, kPpm)},
            {"misalignment_arcsec", amis},
            {"quadratic_ug_per_g2", vec_json(e.accel_quadratic, kUgPerG2)},
            {"inner_lever_arm_mm", vec_json(e.inner_lever_arm, kMm)}}},
          {"outer_lever_arm_mm", vec_json(e.outer_lever_arm, kMm)}};
}

ImuErrors errors_from_json(const json& j, const std::string& prefix, bool is_sigma) {
  return ErrorsReader(prefix, is_sigma).read(j);
}

}  // namespace rinscal::detail
