#pragma once
// Decimal text for doubles in the file formats (private to core).

#include <charconv>
#include <cmath>
#include <string>

namespace rinscal::detail {

// Shortest decimal that reads back as exactly x (std::to_chars round-trip guarantee).
inline std::string shortest(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// A value in user units for a file, given its SI value: the shortest decimal u
// near to_user(si) with from_user(u) == si exactly. Unit factors are not exact
// in binary, so to_user(si) itself may read back one ulp off, and for a value
// typed as "0.03" it may print as "0.030000000000000002"; searching a few ulps
// around it restores both the SI bits and the short text. When no nearby u maps
// back exactly (the conversion can skip SI values), the nearest one is used.
inline std::string user_decimal(double si, double (*to_user)(double), double (*from_user)(double)) {
  const double u0 = to_user(si);
  std::string best = shortest(u0);
  if (!std::isfinite(u0)) return best;
  bool exact = from_user(u0) == si;
  double lo = u0, hi = u0;
  for (int k = 0; k < 4; ++k) {
    lo = std::nextafter(lo, -INFINITY);
    hi = std::nextafter(hi, INFINITY);
    for (double u : {lo, hi}) {
      if (from_user(u) != si) continue;
      std::string s = shortest(u);
      if (!exact || s.size() < best.size()) best = std::move(s);
      exact = true;
    }
  }
  return best;
}

}  // namespace rinscal::detail
