#pragma once
// The compensation a navigation computer applies, as a text file
// "rinscal-compensation 1" (docs/formats.md): the inverse of the error model
// of docs/design.md §4 written out as matrices and vectors in SI,
//   w = (I + Sg + Mg)^-1 (w~ - bg)
//   f = (I + Sa + Ma)^-1 (f~ - ba - Ka2 .* f.^2 - f_inner(w, r)).

#include <stdexcept>
#include <string>

#include "rinscal/nav/imu.h"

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

}  // namespace rinscal
