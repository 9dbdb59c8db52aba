#include "rinscal/io/document/compensation_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "../decimal.h"
#include "rinscal/io/document/document_file.h"

namespace rinscal {
namespace {

constexpr const char* kPreamble =
    "# Correction of each IMU sample, SI units, vectors in the IMU frame I:\n"
    "#   w = gyro_inverse * (w~ - gyro_bias_rad_s)\n"
    "#   f = accel_inverse * (f~ - accel_bias_m_s2 - accel_quadratic_s2_per_m .* f.^2 - f_inner)\n"
    "#   f_inner_j = -(|w|^2 - w_j^2) * inner_lever_arm_m_j   (size effect, j = x, y, z)\n"
    "# w~ (rad/s), f~ (m/s^2): sensor outputs with nominal scale factors applied; w, f: corrected.\n"
    "# f appears on both sides through the small quadratic term: compute f without it, then\n"
    "# put that f into the term and repeat twice (the term is ~1e-4 m/s^2: error < 1e-15 m/s^2).\n"
    "# For increments over dt: dtheta = gyro_inverse * (dtheta~ - gyro_bias_rad_s * dt), and the\n"
    "# same for dv with the accelerometer terms times dt, using w = dtheta / dt, f = dv / dt.\n"
    "# gyro_inverse = (I + Sg + Mg)^-1 and accel_inverse = (I + Sa + Ma)^-1, row by row.\n"
    "# outer_lever_arm_m: the IMU centre relative to the gimbal rotation centre, in I;\n"
    "# p_centre = p_IMU - C_n_I * outer_lever_arm_m.\n"
    "# accel_delay_s (optional, absent: 0): the accelerometers sample d late against the gyros;\n"
    "# after the corrections above, f += d * (f x w) (dv += d * (dv x dtheta) / dt).\n";

// The keys of version 1, in the order of the file and of a table row.
struct Field {
  const char* key;
  int count;
};
constexpr Field kFields[] = {{"gyro_inverse", 9},
                             {"gyro_bias_rad_s", 3},
                             {"accel_inverse", 9},
                             {"accel_bias_m_s2", 3},
                             {"accel_quadratic_s2_per_m", 3},
                             {"inner_lever_arm_m", 3},
                             {"outer_lever_arm_m", 3},
                             {"accel_delay_s", 1}};
constexpr int kNumFields = sizeof kFields / sizeof kFields[0];
constexpr int kDelayField = kNumFields - 1;  // added after the first files: optional
constexpr int kRowNumbers = 1 + 9 + 3 + 9 + 3 + 3 + 3 + 3 + 1;

// Version 2's own keys. The coefficients are those of version 1's with the
// matrices forward (I + S + M, not its inverse), per degC and per degC^2.
constexpr const char* kTermKeys[] = {
    "gyro_matrix",       "gyro_bias_rad_s",   "accel_matrix", "accel_bias_m_s2", "accel_quadratic_s2_per_m",
    "inner_lever_arm_m", "outer_lever_arm_m", "accel_delay_s"};
constexpr const char* kPowers[] = {"_per_c", "_per_c2"};

constexpr const char* kThermalPreamble =
    "# Thermal model. The keys below without a suffix hold at thermal_reference_c; T is the IMU\n"
    "# temperature (degC), d = T - thermal_reference_c. Either coefficients: each vector\n"
    "#   X(T) = X + d X_per_c + d^2 X_per_c2,\n"
    "# and the matrices forward, I + S + M, then inverted:\n"
    "#   gyro_inverse(T) = (gyro_inverse^-1 + d gyro_matrix_per_c + d^2 gyro_matrix_per_c2)^-1,\n"
    "# the same for accel; or a table: each table_row is T, then the 34 numbers of the keys\n"
    "# above in their order (accel_delay_s included), rows ascending in T: interpolate each number\n"
    "# linearly between rows, and hold the end rows beyond them.\n"
    "# thermal_range_c: the temperatures the model was fitted over; beyond them it extrapolates.\n";

void check_finite(const ImuErrors& e) {
  const CalibVector x = e.to_vector();
  for (int i = 0; i < kNumCalibParams; ++i)
    if (!std::isfinite(x[i]))
      throw CompensationError(std::string(calib_param_names()[i]) + ": cannot write a non-finite value");
  if (!std::isfinite(e.accel_delay_s))
    throw CompensationError("accel_delay_s: cannot write a non-finite value");
}

std::string numbers(const double* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += " " + detail::shortest(v[i]);
  return s;
}

std::string line_of(const std::string& key, const double* v, int n) {
  return key + " =" + numbers(v, n) + "\n";
}

std::string mat_numbers(const Mat3& m) {
  const double rows[9] = {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
  return numbers(rows, 9);
}

std::string mat_line(const std::string& key, const Mat3& m) { return key + " =" + mat_numbers(m) + "\n"; }

// The keys of version 1 for e; the delay only where it is not zero.
std::string block_lines(const ImuErrors& e) {
  check_finite(e);
  const Compensation c(e);
  std::string s = mat_line("gyro_inverse", c.gyro_inverse);
  s += line_of("gyro_bias_rad_s", e.gyro_bias.data(), 3);
  s += mat_line("accel_inverse", c.accel_inverse);
  s += line_of("accel_bias_m_s2", e.accel_bias.data(), 3);
  s += line_of("accel_quadratic_s2_per_m", e.accel_quadratic.data(), 3);
  s += line_of("inner_lever_arm_m", e.inner_lever_arm.data(), 3);
  s += line_of("outer_lever_arm_m", e.outer_lever_arm.data(), 3);
  if (e.accel_delay_s != 0.0) s += line_of("accel_delay_s", &e.accel_delay_s, 1);
  return s;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

Mat3 mat_from_rows(const double* v) {
  Mat3 m;
  m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
  return m;
}

// A key's numbers and where they were.
struct Entry {
  std::vector<double> values;
  int line = 0;
};
struct KeySpec {
  int count;
  bool repeated;  // table_row; every other key once
};
using Entries = std::map<std::string, std::vector<Entry>>;

std::string magic_line(int version) { return "# rinscal-compensation " + std::to_string(version); }

// Every key = numbers line of text, checked against keys: known, once
// (unless repeated), its count of finite numbers. The first line must be the
// magic line of version.
Entries read_entries(const std::string& text, const std::string& source, int version,
                     const std::map<std::string, KeySpec>& keys) {
  Entries entries;
  const std::string magic = magic_line(version);
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  auto fail = [&](const std::string& msg) -> void {
    throw CompensationError(source + ":" + std::to_string(line_no) + ": " + msg);
  };
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string_view line = trim(raw);
    if (line_no == 1 && line != magic) fail("not a compensation file (first line must be \"" + magic + "\")");
    if (line.empty() || line.front() == '#') continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) fail("expected key = values");
    const std::string key(trim(line.substr(0, eq)));
    const auto spec = keys.find(key);
    if (spec == keys.end()) fail("unknown key \"" + key + "\"");
    std::vector<Entry>& seen = entries[key];
    if (!seen.empty() && !spec->second.repeated) fail(key + ": given twice");
    std::string_view rest = line.substr(eq + 1);
    Entry entry;
    entry.line = line_no;
    std::vector<double>& v = entry.values;
    for (;;) {
      rest = trim(rest);
      if (rest.empty()) break;
      const std::size_t end = std::min(rest.find(' '), rest.find('\t'));
      const std::string_view token = rest.substr(0, end);
      double x = 0.0;
      const auto r = std::from_chars(token.data(), token.data() + token.size(), x);
      if (r.ec != std::errc() || r.ptr != token.data() + token.size())
        fail(key + ": \"" + std::string(token) + "\" is not a number");
      if (!std::isfinite(x)) fail(key + ": \"" + std::string(token) + "\" is not finite");
      v.push_back(x);
      rest = end == std::string_view::npos ? std::string_view() : rest.substr(end);
    }
    if (static_cast<int>(v.size()) != spec->second.count)
      fail(key + ": expected " + std::to_string(spec->second.count) + " numbers, found " +
           std::to_string(v.size()));
    seen.push_back(std::move(entry));
  }
  if (line_no == 0) throw CompensationError(source + ": empty, expected \"" + magic + "\"");
  return entries;
}

std::map<std::string, KeySpec> version1_keys() {
  std::map<std::string, KeySpec> keys;
  for (const Field& f : kFields) keys[f.key] = {f.count, false};
  return keys;
}

// The scale factors and misalignments of c.errors from its matrices, for
// display only: apply() uses the matrices.
void recover_display(Compensation& c) {
  ImuErrors& e = c.errors;
  const Mat3 g = c.gyro_inverse.inverse() - Mat3::Identity();
  e.gyro_scale = g.diagonal();
  e.gyro_misalignment = Vec3(g(1, 0), g(2, 0), g(2, 1));
  const Mat3 a = c.accel_inverse.inverse() - Mat3::Identity();
  e.accel_scale = a.diagonal();
  e.accel_misalignment << a(0, 1), a(0, 2), a(1, 0), a(1, 2), a(2, 0), a(2, 1);
}

// A compensation from the 34 numbers of version 1's keys in their order.
Compensation compensation_of(const double* v) {
  Compensation c;
  c.gyro_inverse = mat_from_rows(v);
  ImuErrors& e = c.errors;
  e.gyro_bias = Vec3(v + 9);
  c.accel_inverse = mat_from_rows(v + 12);
  e.accel_bias = Vec3(v + 21);
  e.accel_quadratic = Vec3(v + 24);
  e.inner_lever_arm = Vec3(v + 27);
  e.outer_lever_arm = Vec3(v + 30);
  e.accel_delay_s = v[33];
  recover_display(c);
  return c;
}

// Version 1's keys of entries as one compensation.
Compensation block_from(const Entries& entries, const std::string& source) {
  std::vector<double> row;
  for (int f = 0; f < kNumFields; ++f) {
    const auto it = entries.find(kFields[f].key);
    if (it != entries.end())
      row.insert(row.end(), it->second[0].values.begin(), it->second[0].values.end());
    else if (f == kDelayField)
      row.push_back(0.0);
    else
      throw CompensationError(source + ": missing " + kFields[f].key);
  }
  return compensation_of(row.data());
}

CompensationTerms terms_of(const ImuErrors& e) {
  CompensationTerms t;
  t.gyro_matrix = e.gyro_matrix();
  t.accel_matrix = e.accel_matrix();
  t.gyro_bias = e.gyro_bias;
  t.accel_bias = e.accel_bias;
  t.accel_quadratic = e.accel_quadratic;
  t.inner_lever_arm = e.inner_lever_arm;
  t.outer_lever_arm = e.outer_lever_arm;
  t.accel_delay_s = e.accel_delay_s;
  return t;
}

}  // namespace

std::string compensation_to_text(const ImuErrors& e) {
  return magic_line(1) + "\n" + kPreamble + block_lines(e);
}

void save_compensation(const ImuErrors& e, const std::string& filename) {
  std::ofstream out(filename, std::ios::binary | std::ios::trunc);
  out << compensation_to_text(e);
  out.flush();
  if (!out) throw CompensationError(filename + ": cannot write");
}

Compensation compensation_from_text(const std::string& text, const std::string& source) {
  return block_from(read_entries(text, source, 1, version1_keys()), source);
}

Compensation load_compensation(const std::string& filename) {
  // compensation_from_text names the file in its own messages.
  std::string text;
  if (const char* why = read_document(filename, text)) throw CompensationError(filename + ": " + why);
  return compensation_from_text(text, filename);
}

std::vector<double> compensation_table_temperatures(const CompensationTableSpec& t) {
  constexpr int kMaxRows = 1000;
  if (!(t.step_c > 0.0) || !std::isfinite(t.step_c))
    throw CompensationError("table step " + detail::shortest(t.step_c) + " degC: it must be positive");
  if (!(t.from_c <= t.to_c) || !std::isfinite(t.from_c) || !std::isfinite(t.to_c))
    throw CompensationError("table from " + detail::shortest(t.from_c) + " to " + detail::shortest(t.to_c) +
                            " degC: from must not exceed to");
  const double steps = std::floor((t.to_c - t.from_c) / t.step_c + 1e-9);
  if (steps + 2 > kMaxRows)
    throw CompensationError("a table of more than " + std::to_string(kMaxRows) + " rows");
  std::vector<double> rows;
  // Each from from_c, so that rounding does not accumulate.
  for (int k = 0; k <= static_cast<int>(steps); ++k)
    rows.push_back(std::min(t.from_c + k * t.step_c, t.to_c));
  if (t.to_c - rows.back() > 1e-9 * t.step_c) rows.push_back(t.to_c);
  return rows;
}

std::string thermal_compensation_to_text(const ThermalModel& model,
                                         const std::optional<CompensationTableSpec>& table) {
  const ThermalCoefficients& k = model.coefficients;
  std::string s = magic_line(2) + "\n" + kPreamble + kThermalPreamble;
  s += line_of("thermal_reference_c", &k.reference_c, 1);
  const double range[2] = {model.min_c, model.max_c};
  s += line_of("thermal_range_c", range, 2);
  s += block_lines(model.at_reference);
  if (table) {
    for (const double t : compensation_table_temperatures(*table)) {
      const ImuErrors e = model.at(t);
      check_finite(e);
      const Compensation c(e);
      s += "table_row = " + detail::shortest(t) + mat_numbers(c.gyro_inverse) +
           numbers(e.gyro_bias.data(), 3) + mat_numbers(c.accel_inverse) + numbers(e.accel_bias.data(), 3) +
           numbers(e.accel_quadratic.data(), 3) + numbers(e.inner_lever_arm.data(), 3) +
           numbers(e.outer_lever_arm.data(), 3) + numbers(&e.accel_delay_s, 1) + "\n";
    }
    return s;
  }
  const ImuErrors* powers[2] = {&k.per_c, &k.per_c2};
  for (int n = 0; n < 2; ++n) {
    check_finite(*powers[n]);
    const CompensationTerms t = terms_of(*powers[n]);
    const std::string p = kPowers[n];
    s += mat_line(std::string("gyro_matrix") + p, t.gyro_matrix);
    s += line_of("gyro_bias_rad_s" + p, t.gyro_bias.data(), 3);
    s += mat_line("accel_matrix" + p, t.accel_matrix);
    s += line_of("accel_bias_m_s2" + p, t.accel_bias.data(), 3);
    s += line_of("accel_quadratic_s2_per_m" + p, t.accel_quadratic.data(), 3);
    s += line_of("inner_lever_arm_m" + p, t.inner_lever_arm.data(), 3);
    s += line_of("outer_lever_arm_m" + p, t.outer_lever_arm.data(), 3);
    if (t.accel_delay_s != 0.0) s += line_of("accel_delay_s" + p, &t.accel_delay_s, 1);
  }
  return s;
}

void save_thermal_compensation(const ThermalModel& model, const std::optional<CompensationTableSpec>& table,
                               const std::string& filename) {
  const std::string text = thermal_compensation_to_text(model, table);  // errors before the file is touched
  std::ofstream out(filename, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw CompensationError(filename + ": cannot write");
}

ThermalCompensation thermal_compensation_from_text(const std::string& text, const std::string& source) {
  ThermalCompensation tc;
  if (trim(std::string_view(text).substr(0, text.find('\n'))) == magic_line(1)) {
    tc.at_reference = compensation_from_text(text, source);
    return tc;
  }
  std::map<std::string, KeySpec> keys = version1_keys();
  keys["thermal_reference_c"] = {1, false};
  keys["thermal_range_c"] = {2, false};
  keys["table_row"] = {kRowNumbers, true};
  for (const char* p : kPowers)
    for (const Field& f : kFields) {
      const bool matrix = f.count == 9;
      const std::string key =
          std::string(matrix ? (f.key[0] == 'g' ? "gyro_matrix" : "accel_matrix") : f.key) + p;
      keys[key] = {f.count, false};
    }
  const Entries entries = read_entries(text, source, 2, keys);
  tc.at_reference = block_from(entries, source);
  const auto required = [&](const char* key) -> const std::vector<double>& {
    const auto it = entries.find(key);
    if (it == entries.end()) throw CompensationError(source + ": missing " + key);
    return it->second[0].values;
  };
  tc.reference_c = required("thermal_reference_c")[0];
  const std::vector<double>& range = required("thermal_range_c");
  tc.min_c = range[0];
  tc.max_c = range[1];
  const auto rows = entries.find("table_row");
  bool any_term = false;
  for (const auto& [key, e] : entries)
    any_term |= key.size() > 6 && (key.compare(key.size() - 6, 6, "_per_c") == 0 ||
                                   key.compare(key.size() - 7, 7, "_per_c2") == 0);
  if (rows != entries.end()) {
    if (any_term) throw CompensationError(source + ": coefficients and a table: give one of the two");
    for (const Entry& r : rows->second) {
      if (!tc.table_c.empty() && !(r.values[0] > tc.table_c.back()))
        throw CompensationError(source + ":" + std::to_string(r.line) +
                                ": table_row: " + detail::shortest(r.values[0]) + " degC after " +
                                detail::shortest(tc.table_c.back()) + " degC: rows must ascend");
      tc.table_c.push_back(r.values[0]);
      tc.table.push_back(compensation_of(r.values.data() + 1));
    }
    return tc;
  }
  CompensationTerms terms[2];
  for (int n = 0; n < 2; ++n) {
    const std::string p = kPowers[n];
    const auto get = [&](const std::string& key) -> const std::vector<double>& {
      return required((key + p).c_str());
    };
    CompensationTerms& t = terms[n];
    t.gyro_matrix = mat_from_rows(get("gyro_matrix").data());
    t.gyro_bias = Vec3(get("gyro_bias_rad_s").data());
    t.accel_matrix = mat_from_rows(get("accel_matrix").data());
    t.accel_bias = Vec3(get("accel_bias_m_s2").data());
    t.accel_quadratic = Vec3(get("accel_quadratic_s2_per_m").data());
    t.inner_lever_arm = Vec3(get("inner_lever_arm_m").data());
    t.outer_lever_arm = Vec3(get("outer_lever_arm_m").data());
    const auto delay = entries.find("accel_delay_s" + p);
    if (delay != entries.end()) t.accel_delay_s = delay->second[0].values[0];
  }
  tc.coefficients.emplace(terms[0], terms[1]);
  return tc;
}

ThermalCompensation load_thermal_compensation(const std::string& filename) {
  std::string text;
  if (const char* why = read_document(filename, text)) throw CompensationError(filename + ": " + why);
  return thermal_compensation_from_text(text, filename);
}

Compensation ThermalCompensation::at(double temperature_c) const {
  if (coefficients) {
    const double d = temperature_c - reference_c, d2 = d * d;
    const CompensationTerms &c1 = coefficients->first, &c2 = coefficients->second;
    Compensation c;
    c.gyro_inverse =
        (at_reference.gyro_inverse.inverse() + d * c1.gyro_matrix + d2 * c2.gyro_matrix).inverse();
    c.accel_inverse =
        (at_reference.accel_inverse.inverse() + d * c1.accel_matrix + d2 * c2.accel_matrix).inverse();
    const ImuErrors& r = at_reference.errors;
    ImuErrors& e = c.errors;
    e.gyro_bias = r.gyro_bias + d * c1.gyro_bias + d2 * c2.gyro_bias;
    e.accel_bias = r.accel_bias + d * c1.accel_bias + d2 * c2.accel_bias;
    e.accel_quadratic = r.accel_quadratic + d * c1.accel_quadratic + d2 * c2.accel_quadratic;
    e.inner_lever_arm = r.inner_lever_arm + d * c1.inner_lever_arm + d2 * c2.inner_lever_arm;
    e.outer_lever_arm = r.outer_lever_arm + d * c1.outer_lever_arm + d2 * c2.outer_lever_arm;
    e.accel_delay_s = r.accel_delay_s + d * c1.accel_delay_s + d2 * c2.accel_delay_s;
    recover_display(c);
    return c;
  }
  if (table.empty()) return at_reference;
  if (temperature_c <= table_c.front()) return table.front();
  if (temperature_c >= table_c.back()) return table.back();
  const std::size_t k = static_cast<std::size_t>(
      std::upper_bound(table_c.begin(), table_c.end(), temperature_c) - table_c.begin() - 1);
  const double w = (temperature_c - table_c[k]) / (table_c[k + 1] - table_c[k]);
  const Compensation &a = table[k], &b = table[k + 1];
  const auto mix = [w](const auto& x, const auto& y) { return (1.0 - w) * x + w * y; };
  Compensation c;
  c.gyro_inverse = mix(a.gyro_inverse, b.gyro_inverse);
  c.accel_inverse = mix(a.accel_inverse, b.accel_inverse);
  ImuErrors& e = c.errors;
  e.gyro_bias = mix(a.errors.gyro_bias, b.errors.gyro_bias);
  e.accel_bias = mix(a.errors.accel_bias, b.errors.accel_bias);
  e.accel_quadratic = mix(a.errors.accel_quadratic, b.errors.accel_quadratic);
  e.inner_lever_arm = mix(a.errors.inner_lever_arm, b.errors.inner_lever_arm);
  e.outer_lever_arm = mix(a.errors.outer_lever_arm, b.errors.outer_lever_arm);
  e.accel_delay_s = mix(a.errors.accel_delay_s, b.errors.accel_delay_s);
  recover_display(c);
  return c;
}

}  // namespace rinscal
