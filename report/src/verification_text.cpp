#include "rinscal/report/verification_text.h"

#include "report_text.h"
#include "rinscal/math/units.h"

namespace rinscal::report {

QString consistencyText(const ConsistencyVerdict& c, const VerificationResult& compensated) {
  const double after_h =
      compensated.series.empty() ? 0.0 : (c.at_s - compensated.series.front().t_s) / units::kHour;
  switch (c.state) {
    case VerificationConsistency::Consistent:
      return Report::tr(
                 "consistent with the calibration: radial error within %1σ of its prediction (at most %2σ)")
          .arg(c.sigma, 0, 'g', 3)
          .arg(c.largest_ratio, 0, 'f', 2);
    case VerificationConsistency::NotConsistent:
      return Report::tr(
                 "not consistent with the calibration: radial error %2σ of its prediction at %3 h, beyond "
                 "%1σ")
          .arg(c.sigma, 0, 'g', 3)
          .arg(c.largest_ratio, 0, 'f', 2)
          .arg(after_h, 0, 'f', 2);
    case VerificationConsistency::CannotJudge:
      break;
  }
  return Report::tr("consistency with the calibration not judged: the parameters have no sigma");
}

}  // namespace rinscal::report
