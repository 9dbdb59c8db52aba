#pragma once
// One quantity of a verification over the hours since the alignment: the
// radial position error (log scale, with the 3x noise-limited RMS dashed
// and, where the parameters had a covariance, the 3-sigma band of the
// prediction with the calibration's uncertainty shaded) or
// the heading error (an axis each, the two differ by an order of magnitude),
// with the parameters in blue against the nominal model in red. The curves
// are views of the results' series, which must outlive the plot. For the
// report's verification page and the window's verification view.

#include <qwt_plot.h>

#include "rinscal/verification/free_navigation.h"

namespace rinscal::report {

class VerificationPlot : public QwtPlot {
 public:
  enum class Quantity { RadialError, Heading };
  VerificationPlot(const VerificationResult& compensated, const VerificationResult& uncompensated,
                   Quantity quantity, QWidget* parent = nullptr);
};

}  // namespace rinscal::report
