#pragma once
// The compensation a navigation computer applies, as a text file
// "rinscal-compensation 1" (docs/formats.md): the inverse of the error model
// of docs/design.md §4 written out as matrices and vectors in SI,
//   w = (I + Sg + Mg)^-1 (w~ - bg)
//   f = (I + Sa + Ma)^-1 (f~ - ba - Ka2 .* f.^2 - f_inner(w, r)).

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rinscal/nav/thermal_model.h"

namespace rinscal {

// Errors name the source and line and the key: "nav.comp:7: accel_bias_m_s2: expected 3 numbers, found 2".
class CompensationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The file text for a parameter set (SI), numbers in shortest round-trip form.
std::string compensation_to_text(const ImuErrors& errors);
void save_compensation(const ImuErrors& errors, const std::string& filename);

// Reads the text back into a Compensation whose matrices are the file's, bit
// for bit; its `errors` holds the biases, quadratic and lever arms as read and
// the scale factors and misalignments recovered from the matrices (to rounding).
// `source` names the text in errors (usually the file name).
Compensation compensation_from_text(const std::string& text, const std::string& source);
Compensation load_compensation(const std::string& filename);

// A thermal model for the navigation computer, "rinscal-compensation 2": the
// keys of version 1 at the model's reference temperature, then either its
// coefficients (the derivatives of the forward matrices I + S + M and of the
// vectors, per degC and per degC^2; the computer forms the matrices at T and
// inverts them) or a table (every key of version 1 at temperatures a step
// apart; the computer interpolates linearly, which is within |c2| step^2 / 4
// of the model: the model is quadratic at most).
struct CompensationTerms {                                       // one power of (T - T_ref)
  Mat3 gyro_matrix = Mat3::Zero(), accel_matrix = Mat3::Zero();  // of Sg + Mg, Sa + Ma
  Vec3 gyro_bias = Vec3::Zero(), accel_bias = Vec3::Zero(), accel_quadratic = Vec3::Zero();
  Vec3 inner_lever_arm = Vec3::Zero(), outer_lever_arm = Vec3::Zero();
  double accel_delay_s = 0.0;
};
struct ThermalCompensation {
  double reference_c = 20.0;
  double min_c = 0.0, max_c = 0.0;  // the model's fitted range (informative)
  Compensation at_reference;
  // One of the two (neither: a version 1 file, the same at every temperature).
  std::optional<std::pair<CompensationTerms, CompensationTerms>> coefficients;  // c1, c2
  std::vector<double> table_c;                                                  // ascending
  std::vector<Compensation> table;
  // What the navigation computer applies at T: the coefficients' matrices
  // inverted, or the table interpolated (held at its end rows beyond them).
  Compensation at(double temperature_c) const;
};

// table_step_c: a table at from_c, from_c + step, ... and to_c (default the
// model's range); without it, the coefficients.
struct CompensationTableSpec {
  double step_c = 0.0;
  double from_c = 0.0, to_c = 0.0;
};
std::string thermal_compensation_to_text(const ThermalModel& model,
                                         const std::optional<CompensationTableSpec>& table = std::nullopt);
void save_thermal_compensation(const ThermalModel& model, const std::optional<CompensationTableSpec>& table,
                               const std::string& filename);
// Reads version 2, and version 1 as a compensation without thermal terms.
ThermalCompensation thermal_compensation_from_text(const std::string& text, const std::string& source);
ThermalCompensation load_thermal_compensation(const std::string& filename);
// The table's temperatures (CompensationError naming the spec's problem:
// a step not positive, from above to, more than 1000 rows).
std::vector<double> compensation_table_temperatures(const CompensationTableSpec& table);

}  // namespace rinscal
