#include "rinscal/io/document/compensation_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "../decimal.h"
#include "rinscal/io/document/document_file.h"

namespace rinscal {
namespace {

constexpr const char* kMagicLine = "# rinscal-compensation 1";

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

std::string line_of(const char* key, const double* v, int n) {
  std::string s = std::string(key) + " =";
  for (int i = 0; i < n; ++i) s += " " + detail::shortest(v[i]);
  return s + "\n";
}

std::string mat_line(const char* key, const Mat3& m) {
  const double rows[9] = {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
  return line_of(key, rows, 9);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

Mat3 mat_from_rows(const std::vector<double>& v) {
  Mat3 m;
  m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
  return m;
}

}  // namespace

std::string compensation_to_text(const ImuErrors& e) {
  const CalibVector x = e.to_vector();
  for (int i = 0; i < kNumCalibParams; ++i)
    if (!std::isfinite(x[i]))
      throw CompensationError(std::string(calib_param_names()[i]) + ": cannot write a non-finite value");
  if (!std::isfinite(e.accel_delay_s))
    throw CompensationError("accel_delay_s: cannot write a non-finite value");
  const Compensation c(e);
  std::string s = std::string(kMagicLine) + "\n" + kPreamble;
  s += mat_line("gyro_inverse", c.gyro_inverse);
  s += line_of("gyro_bias_rad_s", e.gyro_bias.data(), 3);
  s += mat_line("accel_inverse", c.accel_inverse);
  s += line_of("accel_bias_m_s2", e.accel_bias.data(), 3);
  s += line_of("accel_quadratic_s2_per_m", e.accel_quadratic.data(), 3);
  s += line_of("inner_lever_arm_m", e.inner_lever_arm.data(), 3);
  s += line_of("outer_lever_arm_m", e.outer_lever_arm.data(), 3);
  if (e.accel_delay_s != 0.0) s += line_of("accel_delay_s", &e.accel_delay_s, 1);
  return s;
}

void save_compensation(const ImuErrors& e, const std::string& filename) {
  std::ofstream out(filename, std::ios::binary | std::ios::trunc);
  out << compensation_to_text(e);
  out.flush();
  if (!out) throw CompensationError(filename + ": cannot write");
}

Compensation compensation_from_text(const std::string& text, const std::string& source) {
  std::vector<double> values[kNumFields];
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  auto fail = [&](const std::string& msg) -> void {
    throw CompensationError(source + ":" + std::to_string(line_no) + ": " + msg);
  };
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string_view line = trim(raw);
    if (line_no == 1 && line != kMagicLine)
      fail(std::string("not a compensation file (first line must be \"") + kMagicLine + "\")");
    if (line.empty() || line.front() == '#') continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) fail("expected key = values");
    const std::string key(trim(line.substr(0, eq)));
    int f = 0;
    while (f < kNumFields && key != kFields[f].key) ++f;
    if (f == kNumFields) fail("unknown key \"" + key + "\"");
    if (!values[f].empty()) fail(key + ": given twice");
    std::string_view rest = line.substr(eq + 1);
    std::vector<double>& v = values[f];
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
    if (static_cast<int>(v.size()) != kFields[f].count)
      fail(key + ": expected " + std::to_string(kFields[f].count) + " numbers, found " +
           std::to_string(v.size()));
  }
  if (line_no == 0) throw CompensationError(source + ": empty, expected \"" + kMagicLine + "\"");
  for (int f = 0; f < kDelayField; ++f)
    if (values[f].empty()) throw CompensationError(source + ": missing " + kFields[f].key);

  Compensation c;
  c.gyro_inverse = mat_from_rows(values[0]);
  c.accel_inverse = mat_from_rows(values[2]);
  ImuErrors& e = c.errors;
  e.gyro_bias = Vec3(values[1].data());
  e.accel_bias = Vec3(values[3].data());
  e.accel_quadratic = Vec3(values[4].data());
  e.inner_lever_arm = Vec3(values[5].data());
  e.outer_lever_arm = Vec3(values[6].data());
  if (!values[kDelayField].empty()) e.accel_delay_s = values[kDelayField][0];
  // Scale factors and misalignments for display only: apply() uses the matrices.
  const Mat3 g = c.gyro_inverse.inverse() - Mat3::Identity();
  e.gyro_scale = g.diagonal();
  e.gyro_misalignment = Vec3(g(1, 0), g(2, 0), g(2, 1));
  const Mat3 a = c.accel_inverse.inverse() - Mat3::Identity();
  e.accel_scale = a.diagonal();
  e.accel_misalignment << a(0, 1), a(0, 2), a(1, 0), a(1, 2), a(2, 0), a(2, 1);
  return c;
}

Compensation load_compensation(const std::string& filename) {
  // compensation_from_text names the file in its own messages.
  std::string text;
  if (const char* why = read_document(filename, text)) throw CompensationError(filename + ": " + why);
  return compensation_from_text(text, filename);
}

}  // namespace rinscal
