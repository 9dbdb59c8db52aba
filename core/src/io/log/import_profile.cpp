#include "rinscal/io/log/import_profile.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "../decimal.h"
#include "rinscal/io/document/document_file.h"
#include "rinscal/math/units.h"

namespace rinscal {
namespace {

using json = nlohmann::ordered_json;  // errors follow the file's order

constexpr const char* kFormat = "rinscal-import/1";
// More columns than any unit writes; a larger number is a typing error.
constexpr std::int64_t kMaxColumn = 10000;

[[noreturn]] void fail(const std::string& field, const std::string& why) {
  throw ImportProfileError(field + ": " + why);
}

// The name of a member in messages: "gyro.unit", or "unit_serial" at the top.
std::string sub(const std::string& field, const std::string& key) {
  return field.empty() ? key : field + "." + key;
}

std::string join(const std::vector<const char*>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i]);
  return s;
}

// The object's members, each of them one of `known`.
const json& object(const json& v, const std::string& field, const std::vector<const char*>& known) {
  if (!v.is_object()) fail(field, "expected an object");
  for (const auto& [key, value] : v.items()) {
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (!ok) fail(sub(field, key), "unknown field (expected " + join(known) + ")");
  }
  return v;
}

const json& member(const json& obj, const std::string& field, const char* key) {
  if (!obj.contains(key)) fail(sub(field, key), "missing");
  return obj[key];
}

std::string text(const json& v, const std::string& field) {
  if (!v.is_string()) fail(field, "expected a string");
  return v.get<std::string>();
}

double positive(const json& v, const std::string& field, const char* unit) {
  if (!v.is_number() || !(v.get<double>() > 0.0) || !std::isfinite(v.get<double>()))
    fail(field, std::string("expected a number > 0 (") + unit + ")");
  return v.get<double>();
}

double number(const json& v, const std::string& field) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) fail(field, "expected a number");
  return v.get<double>();
}

std::size_t column_number(const json& v, const std::string& field) {
  if (!v.is_number_integer() || v.get<std::int64_t>() < 1 || v.get<std::int64_t>() > kMaxColumn)
    fail(field, "expected a column number from 1 to " + std::to_string(kMaxColumn));
  return static_cast<std::size_t>(v.get<std::int64_t>());
}

SignedColumn signed_column(const json& v, const std::string& field) {
  const std::string why = "expected a signed column like \"+5\" or \"-5\" (columns count from 1)";
  if (!v.is_string()) fail(field, why);
  const std::string s = v.get<std::string>();
  if (s.size() < 2 || s.size() > 6 || (s[0] != '+' && s[0] != '-') || s[1] == '0') fail(field, why);
  std::int64_t n = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') fail(field, why);
    n = 10 * n + (s[i] - '0');
  }
  if (n > kMaxColumn) fail(field, "column " + std::to_string(n) + " is beyond " + std::to_string(kMaxColumn));
  return {static_cast<std::size_t>(n), s[0] == '-' ? -1.0 : 1.0, field};
}

// A unit name and how many SI units one of it is (0: given by the profile,
// a pulse's scale or the encoder's counts per revolution).
struct Unit {
  const char* name;
  double si;
};

const std::vector<Unit>& units_of(ImportUnits which) {
  static const std::vector<Unit> time = {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}};
  static const std::vector<Unit> gyro_rate = {
      {"rad/s", 1.0}, {"deg/s", units::deg_per_s(1.0)}, {"deg/h", units::deg_per_h(1.0)}};
  static const std::vector<Unit> gyro_increment = {
      {"rad", 1.0}, {"deg", units::deg(1.0)}, {"arcsec", units::arcsec(1.0)}, {"pulse", 0.0}};
  static const std::vector<Unit> accel_rate = {{"m/s^2", 1.0}, {"g", units::kG0}};
  static const std::vector<Unit> accel_increment = {{"m/s", 1.0}, {"pulse", 0.0}};
  static const std::vector<Unit> angle = {{"deg", units::deg(1.0)}, {"rad", 1.0}, {"counts", 0.0}};
  // degC per unit; the offsets are in read_temperature.
  static const std::vector<Unit> temperature = {{"C", 1.0}, {"K", 1.0}, {"F", 5.0 / 9.0}};
  switch (which) {
    case ImportUnits::Time:
      return time;
    case ImportUnits::GyroRate:
      return gyro_rate;
    case ImportUnits::GyroIncrement:
      return gyro_increment;
    case ImportUnits::AccelRate:
      return accel_rate;
    case ImportUnits::AccelIncrement:
      return accel_increment;
    case ImportUnits::Angle:
      return angle;
    case ImportUnits::Temperature:
      break;
  }
  return temperature;
}

Unit unit_named(const json& v, const std::string& field, const std::vector<Unit>& units,
                const std::string& context) {
  std::vector<const char*> names;
  for (const Unit& u : units) names.push_back(u.name);
  const std::string name = v.is_string() ? v.get<std::string>() : std::string();
  for (const Unit& u : units)
    if (name == u.name) return u;
  fail(field, "expected " + join(names) + context + ", not " + v.dump());
}

void read_text_layout(const json& obj, const std::string& prefix, TextLayout& layout) {
  if (obj.contains("delimiter")) {
    const std::string field = prefix + "delimiter";
    const std::string d = text(obj["delimiter"], field);
    if (d == "whitespace") {
      layout.whitespace = true;
    } else {
      if (d.size() != 1) fail(field, "expected one character or \"whitespace\", not \"" + d + "\"");
      if (std::string("0123456789.+-eE#\n").find(d[0]) != std::string::npos)
        fail(field, "\"" + d + "\" can be part of a number or a comment");
      layout.delimiter = d[0];
    }
  }
  if (obj.contains("decimal")) {
    const std::string field = prefix + "decimal";
    const std::string d = text(obj["decimal"], field);
    if (d != "." && d != ",") fail(field, "expected \".\" or \",\", not \"" + d + "\"");
    layout.decimal = d[0];
  }
  if (!layout.whitespace && layout.delimiter == layout.decimal)
    fail(prefix + (obj.contains("decimal") ? "decimal" : "delimiter"),
         std::string("\"") + layout.decimal + "\" cannot be both the delimiter and the decimal mark");
  if (obj.contains("skip_lines")) {
    const json& v = obj["skip_lines"];
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > 1000000)
      fail(prefix + "skip_lines", "expected a whole number from 0 to 1000000");
    layout.skip_lines = static_cast<std::size_t>(v.get<std::int64_t>());
  }
}

TimeColumn read_time(const json& v, const std::string& field) {
  object(v, field, {"column", "unit", "counter", "rate_hz"});
  TimeColumn t;
  t.field = field;
  if (v.contains("column") == v.contains("counter"))
    fail(field, "expected either {\"column\": N, \"unit\": \"s|ms|us\"} or {\"counter\": N, \"rate_hz\": R}");
  if (v.contains("column")) {
    if (v.contains("rate_hz")) fail(field + ".rate_hz", "only with \"counter\"");
    t.column = column_number(v["column"], field + ".column");
    const Unit unit = unit_named(member(v, field, "unit"), field + ".unit", units_of(ImportUnits::Time), "");
    t.unit = unit.name;
    t.s_per_unit = unit.si;
  } else {
    if (v.contains("unit")) fail(field + ".unit", "only with \"column\" (a counter counts samples)");
    t.column = column_number(v["counter"], field + ".counter");
    t.rate_hz = positive(member(v, field, "rate_hz"), field + ".rate_hz", "Hz");
    t.s_per_unit = 1.0 / t.rate_hz;
    t.counter = true;
  }
  return t;
}

// gyro or accel.
TriadColumns read_triad(const json& v, const std::string& field, bool gyro) {
  object(v, field, {"kind", "unit", "scale", "x", "y", "z"});
  TriadColumns t;
  const json& kind = member(v, field, "kind");
  if (kind != "rate" && kind != "increment")
    fail(field + ".kind", "expected \"rate\" or \"increment\", not " + kind.dump());
  t.rate = kind == "rate";
  const ImportUnits which = gyro ? (t.rate ? ImportUnits::GyroRate : ImportUnits::GyroIncrement)
                                 : (t.rate ? ImportUnits::AccelRate : ImportUnits::AccelIncrement);
  const Unit unit = unit_named(member(v, field, "unit"), field + ".unit", units_of(which),
                               std::string(" for kind ") + (t.rate ? "rate" : "increment"));
  t.unit = unit.name;
  t.si_per_unit = unit.si;
  const bool pulse = std::string(unit.name) == "pulse";
  if (pulse && !v.contains("scale"))
    fail(field + ".scale", std::string("missing: the size of a pulse (") + (gyro ? "arcsec" : "m/s") + ")");
  if (!pulse && v.contains("scale")) fail(field + ".scale", "only with unit \"pulse\"");
  if (pulse) {
    t.scale = positive(v["scale"], field + ".scale", gyro ? "arcsec per pulse" : "m/s per pulse");
    t.si_per_unit = gyro ? units::arcsec(t.scale) : t.scale;
  }
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) t.axes[i] = signed_column(member(v, field, axes[i]), field + "." + axes[i]);
  return t;
}

// "unit", "counts_per_rev", "outer", "inner" of gimbal or gimbal_log.
GimbalColumns read_angles(const json& v, const std::string& field) {
  GimbalColumns g;
  const std::string prefix = field + ".";
  const Unit unit = unit_named(member(v, field, "unit"), prefix + "unit", units_of(ImportUnits::Angle), "");
  g.unit = unit.name;
  const bool counts = g.unit == "counts";
  if (counts != v.contains("counts_per_rev"))
    fail(prefix + "counts_per_rev", counts ? "missing: unit \"counts\" needs the counts of one revolution"
                                           : "only with unit \"counts\"");
  if (counts) g.counts_per_rev = positive(v["counts_per_rev"], prefix + "counts_per_rev", "counts");
  g.rad_per_unit = counts ? 2.0 * units::kPi / g.counts_per_rev : unit.si;
  g.outer = signed_column(member(v, field, "outer"), prefix + "outer");
  g.inner = signed_column(member(v, field, "inner"), prefix + "inner");
  return g;
}

TemperatureColumn read_temperature(const json& v) {
  const std::string field = "temperature";
  object(v, field, {"column", "unit"});
  TemperatureColumn t;
  t.column = column_number(member(v, field, "column"), field + ".column");
  const Unit unit =
      unit_named(member(v, field, "unit"), field + ".unit", units_of(ImportUnits::Temperature), "");
  t.unit = unit.name;
  t.c_per_unit = unit.si;
  t.offset = t.unit == "K" ? -273.15 : t.unit == "F" ? -32.0 : 0.0;
  return t;
}

// Every column of one file is read for one thing only.
void check_distinct(const std::vector<std::pair<std::size_t, std::string>>& columns) {
  for (std::size_t i = 0; i < columns.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (columns[i].first == columns[j].first)
        fail(columns[i].second,
             "column " + std::to_string(columns[i].first) + " is already " + columns[j].second);
}

GimbalLogLayout read_gimbal_log(const json& v) {
  const std::string field = "gimbal_log";
  object(v, field,
         {"delimiter", "decimal", "skip_lines", "time", "unit", "counts_per_rev", "outer", "inner"});
  GimbalLogLayout g;
  read_text_layout(v, field + ".", g.text);
  g.time = read_time(member(v, field, "time"), field + ".time");
  g.angles = read_angles(v, field);
  check_distinct({{g.time.column, g.time.field},
                  {g.angles.outer.column, g.angles.outer.field},
                  {g.angles.inner.column, g.angles.inner.field}});
  return g;
}

Site read_site(const json& v) {
  object(v, "site", {"latitude_deg", "longitude_deg", "height_m"});
  const double lat = number(member(v, "site", "latitude_deg"), "site.latitude_deg");
  if (std::abs(lat) > 90.0) fail("site.latitude_deg", "outside [-90, 90]");
  const double lon = number(member(v, "site", "longitude_deg"), "site.longitude_deg");
  const double h = number(member(v, "site", "height_m"), "site.height_m");
  return {units::deg(lat), units::deg(lon), h};
}

ImportProfile parse(const std::string& text_in) {
  json j;
  try {
    j = json::parse(text_in);
  } catch (const json::exception& e) {
    throw ImportProfileError(std::string("not valid JSON: ") + e.what());
  }
  const std::vector<const char*> text_keys = {"delimiter", "decimal", "skip_lines", "time",       "gyro",
                                              "accel",     "gimbal",  "rate_hz",    "temperature"};
  std::vector<const char*> known = {"format", "name", "comment", "site", "unit_serial", "gimbal_log"};
  known.insert(known.end(), text_keys.begin(), text_keys.end());
  object(j, "", known);
  if (!j.contains("format") || j["format"] != kFormat)
    fail("format", std::string("expected \"") + kFormat + "\"");
  ImportProfile p;
  if (j.contains("name")) p.name = text(j["name"], "name");
  if (j.contains("comment")) p.comment = text(j["comment"], "comment");
  for (const char* k : text_keys) p.has_text_layout = p.has_text_layout || j.contains(k);
  if (p.has_text_layout) {
    for (const char* k : {"time", "gyro", "accel"})
      if (!j.contains(k))
        fail(k, "missing (a profile with " + join(text_keys) +
                    " describes a text log, which needs time, gyro and accel)");
    read_text_layout(j, "", p.text);
    p.time = read_time(j["time"], "time");
    p.gyro = read_triad(j["gyro"], "gyro", true);
    p.accel = read_triad(j["accel"], "accel", false);
    if (j.contains("gimbal"))
      p.gimbal =
          read_angles(object(j["gimbal"], "gimbal", {"unit", "counts_per_rev", "outer", "inner"}), "gimbal");
    if (j.contains("temperature")) p.temperature = read_temperature(j["temperature"]);
    if (j.contains("rate_hz"))
      p.rate_hz = positive(j["rate_hz"], "rate_hz", "Hz");
    else if (p.time.counter)
      p.rate_hz = 1.0 / p.time.s_per_unit;
    else
      fail("rate_hz", "missing: the nominal output rate (Hz)");
    std::vector<std::pair<std::size_t, std::string>> columns = {{p.time.column, p.time.field}};
    for (const TriadColumns* t : {&p.gyro, &p.accel})
      for (const SignedColumn& c : t->axes) columns.emplace_back(c.column, c.field);
    if (p.gimbal) {
      columns.emplace_back(p.gimbal->outer.column, p.gimbal->outer.field);
      columns.emplace_back(p.gimbal->inner.column, p.gimbal->inner.field);
    }
    if (p.temperature) columns.emplace_back(p.temperature->column, p.temperature->field);
    check_distinct(columns);
  }
  if (!j.contains("site"))
    fail("site", "missing: latitude_deg, longitude_deg, height_m of the rotation centre");
  p.site = read_site(j["site"]);
  if (j.contains("unit_serial")) p.unit_serial = text(j["unit_serial"], "unit_serial");
  if (j.contains("gimbal_log")) p.gimbal_log = read_gimbal_log(j["gimbal_log"]);
  return p;
}

// The writer's side, word for word what the reader above takes.

std::string signed_text(const SignedColumn& c) {
  return (c.sign < 0.0 ? "-" : "+") + std::to_string(c.column);
}

void write_text_layout(const TextLayout& layout, json& j) {
  j["delimiter"] = layout.whitespace ? std::string("whitespace") : std::string(1, layout.delimiter);
  j["decimal"] = std::string(1, layout.decimal);
  j["skip_lines"] = layout.skip_lines;
}

json time_json(const TimeColumn& t) {
  if (t.counter) return {{"counter", t.column}, {"rate_hz", t.rate_hz}};
  return {{"column", t.column}, {"unit", t.unit}};
}

json triad_json(const TriadColumns& t) {
  json j = {{"kind", t.rate ? "rate" : "increment"}, {"unit", t.unit}};
  if (t.unit == "pulse") j["scale"] = t.scale;
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) j[axes[i]] = signed_text(t.axes[i]);
  return j;
}

void write_angles(const GimbalColumns& g, json& j) {
  j["unit"] = g.unit;
  if (g.unit == "counts") j["counts_per_rev"] = g.counts_per_rev;
  j["outer"] = signed_text(g.outer);
  j["inner"] = signed_text(g.inner);
}

// Degrees that read back as the same radians (decimal.h), as a JSON number.
double degrees(double rad) {
  // from_chars, not stod: Qt programs run under the user's locale (decimal comma).
  const std::string text = detail::user_decimal(rad, units::to_deg, units::deg);
  double x = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), x);
  return x;
}

}  // namespace

std::string write_import_profile(const ImportProfile& p) {
  json j = {{"format", kFormat}};
  if (!p.name.empty()) j["name"] = p.name;
  if (!p.comment.empty()) j["comment"] = p.comment;
  if (p.has_text_layout) {
    write_text_layout(p.text, j);
    j["time"] = time_json(p.time);
    j["gyro"] = triad_json(p.gyro);
    j["accel"] = triad_json(p.accel);
    if (p.gimbal) write_angles(*p.gimbal, j["gimbal"]);
    if (p.temperature) j["temperature"] = {{"column", p.temperature->column}, {"unit", p.temperature->unit}};
    j["rate_hz"] = p.rate_hz;
  }
  j["site"] = {{"latitude_deg", degrees(p.site.latitude_rad)},
               {"longitude_deg", degrees(p.site.longitude_rad)},
               {"height_m", p.site.height_m}};
  if (!p.unit_serial.empty()) j["unit_serial"] = p.unit_serial;
  if (p.gimbal_log) {
    json& g = j["gimbal_log"];
    write_text_layout(p.gimbal_log->text, g);
    g["time"] = time_json(p.gimbal_log->time);
    write_angles(p.gimbal_log->angles, g);
  }
  return j.dump(2) + "\n";
}

void save_import_profile(const ImportProfile& profile, const std::string& filename) {
  std::ofstream out(filename, std::ios::binary | std::ios::trunc);
  out << write_import_profile(profile);
  out.flush();
  if (!out) throw ImportProfileError(filename + ": cannot write");
}

std::vector<std::string> import_unit_names(ImportUnits which) {
  std::vector<std::string> names;
  for (const Unit& u : units_of(which)) names.emplace_back(u.name);
  return names;
}

ImportProfile parse_import_profile(const std::string& text, const std::string& source_name) {
  try {
    ImportProfile p = parse(text);
    p.source = source_name;
    return p;
  } catch (const ImportProfileError& e) {
    throw ImportProfileError(source_name + ": " + e.what());
  }
}

ImportProfile load_import_profile(const std::string& filename) {
  std::string text;
  if (const char* why = read_document(filename, text)) throw ImportProfileError(filename + ": " + why);
  return parse_import_profile(text, filename);
}

}  // namespace rinscal
