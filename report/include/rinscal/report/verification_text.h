#pragma once
// A verification's consistency with its calibration (consistency.h) as
// people read it, in the reader's language, for the report's verification
// page and the window's verification view (the reason of core is the
// batch's and the JSON's).

#include <QString>

#include "rinscal/verification/consistency.h"

namespace rinscal::report {

// "consistent with the calibration: ...", "not consistent with the
// calibration: ..." or "... not judged: ...", with the largest ratio and,
// where the error left the band, when (hours after the alignment of
// `compensated`, as the plots' time axis).
QString consistencyText(const ConsistencyVerdict& c, const VerificationResult& compensated);

}  // namespace rinscal::report
