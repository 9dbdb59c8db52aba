#pragma once
// The fitted noise terms and the origin of a filter's noise as people read
// them, shared by the report's noise page and the window's Allan view and
// calibration panel: each term in the user unit of its triad (the units of
// rinscal-noise/1, docs/formats.md) with its 1-sigma, "<" for a term the
// curve does not show.

#include <QString>

#include "rinscal/calibration/calibrator.h"

namespace rinscal::report {

// The IEEE 952 terms of one axis (NoiseTerms), in the order of rinscal-noise/1.
enum class NoiseTermKind { White, BiasInstability, Quantization, RateRandomWalk };
inline constexpr NoiseTermKind kNoiseTermKinds[] = {NoiseTermKind::White, NoiseTermKind::BiasInstability,
                                                    NoiseTermKind::Quantization,
                                                    NoiseTermKind::RateRandomWalk};

// triad 0: gyros, 1: accelerometers. "ARW" / "VRW", "Bias instability",
// "Quantization", "Rate random walk" / "Accel. random walk".
QString noiseTermName(NoiseTermKind kind, int triad);
// "deg/√h" / "ug/√Hz", "deg/h" / "ug", "″" / "m/s", "deg/h/√h" / "ug/√s".
QString noiseTermUnit(NoiseTermKind kind, int triad);
// The factor from the term's SI unit to its user unit.
double noiseTermToUser(NoiseTermKind kind, int triad);
const NoiseTerm& noiseTerm(const NoiseTerms& terms, NoiseTermKind kind);
// "0.000503 ± 5e-06", or "< 2e-05" (twice its sigma) for a term the curve
// does not show; the unit appended when withUnit.
QString noiseTermText(const NoiseTerms& terms, NoiseTermKind kind, int triad, bool withUnit);
// "the default", "identified from the data", "declared by the unit", "from the settings".
QString noiseOriginText(NoiseOrigin origin);
// The model check in the reader's language (model_check_summary of core is
// the batch's and the JSON's): "passed: ...", "FAILED: ..." or "not made: ...",
// with its figures and bounds.
QString modelCheckText(const ModelCheck& c);

}  // namespace rinscal::report
