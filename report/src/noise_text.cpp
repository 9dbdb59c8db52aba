#include "rinscal/report/noise_text.h"

#include <cmath>

#include "report_text.h"
#include "rinscal/math/units.h"

namespace rinscal::report {

QString noiseTermName(NoiseTermKind kind, int triad) {
  const bool gyro = triad == 0;
  switch (kind) {
    case NoiseTermKind::White:
      return gyro ? QStringLiteral("ARW") : QStringLiteral("VRW");
    case NoiseTermKind::BiasInstability:
      return Report::tr("Bias instability");
    case NoiseTermKind::Quantization:
      return Report::tr("Quantization");
    case NoiseTermKind::RateRandomWalk:
      return gyro ? Report::tr("Rate random walk") : Report::tr("Accel. random walk");
  }
  return {};
}

QString noiseTermUnit(NoiseTermKind kind, int triad) {
  const bool gyro = triad == 0;
  switch (kind) {
    case NoiseTermKind::White:
      return gyro ? QStringLiteral("deg/\u221ah") : QStringLiteral("ug/\u221aHz");
    case NoiseTermKind::BiasInstability:
      return gyro ? QStringLiteral("deg/h") : QStringLiteral("ug");
    case NoiseTermKind::Quantization:
      return gyro ? QStringLiteral("\u2033") : QStringLiteral("m/s");
    case NoiseTermKind::RateRandomWalk:
      return gyro ? QStringLiteral("deg/h/\u221ah") : QStringLiteral("ug/\u221as");
  }
  return {};
}

double noiseTermToUser(NoiseTermKind kind, int triad) {
  const bool gyro = triad == 0;
  switch (kind) {
    case NoiseTermKind::White:
      return gyro ? units::to_deg_per_sqrt_h(1.0) : units::to_ug_per_sqrt_hz(1.0);
    case NoiseTermKind::BiasInstability:
      return gyro ? units::to_deg_per_h(1.0) : units::to_ug(1.0);
    case NoiseTermKind::Quantization:
      return gyro ? units::to_arcsec(1.0) : 1.0;
    case NoiseTermKind::RateRandomWalk:
      return gyro ? units::to_deg_per_h(1.0) * std::sqrt(units::kHour) : units::to_ug(1.0);
  }
  return 1.0;
}

const NoiseTerm& noiseTerm(const NoiseTerms& terms, NoiseTermKind kind) {
  switch (kind) {
    case NoiseTermKind::White:
      return terms.white;
    case NoiseTermKind::BiasInstability:
      return terms.bias_instability;
    case NoiseTermKind::Quantization:
      return terms.quantization;
    case NoiseTermKind::RateRandomWalk:
      break;
  }
  return terms.rate_random_walk;
}

QString noiseTermText(const NoiseTerms& terms, NoiseTermKind kind, int triad, bool withUnit) {
  const NoiseTerm& t = noiseTerm(terms, kind);
  const double k = noiseTermToUser(kind, triad);
  const QString text =
      !t.significant && t.value == 0.0
          ? QStringLiteral("< %1").arg(QString::number(2.0 * t.sigma * k, 'g', 2))
          : QStringLiteral("%1 \u00b1 %2")
                .arg(QString::number(t.value * k, 'g', 3), QString::number(t.sigma * k, 'g', 1));
  return withUnit ? text + QLatin1Char(' ') + noiseTermUnit(kind, triad) : text;
}

QString noiseOriginText(NoiseOrigin origin) {
  switch (origin) {
    case NoiseOrigin::Defaults:
      return Report::tr("the default");
    case NoiseOrigin::Identified:
      return Report::tr("identified from the data");
    case NoiseOrigin::Unit:
      return Report::tr("declared by the unit");
    case NoiseOrigin::Settings:
      return Report::tr("from the settings");
  }
  return {};
}

}  // namespace rinscal::report
