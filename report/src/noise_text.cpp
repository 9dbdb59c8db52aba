#include "rinscal/report/noise_text.h"

#include <QStringList>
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

QString modelCheckText(const ModelCheck& c) {
  if (!c.made) return Report::tr("not made: the model estimates the accelerometer delay and the bias drift");
  const QString delay = c.delay_tested ? QString::number(units::to_us(c.delay_s), 'f', 1) : QString();
  const QString delayZ = QString::number(std::abs(c.delay_z), 'f', 1);
  if (!c.passed && c.delay_failed())
    return Report::tr(
               "FAILED: the data show an accelerometer delay of %1 us (%2 sigma, bound %3) that the model "
               "leaves out (model.accel_delay \"off\")")
        .arg(delay, delayZ)
        .arg(kMaxDelayZ);
  const QString chi2 = QString::number(c.drift_chi2, 'f', 1), bound = QString::number(kMaxDriftChi2, 'f', 1);
  if (!c.passed && c.drift_worst >= 0) {
    const int i = bias_parameter(c.drift_worst);
    const ParamUnit& u = calib_param_units()[i];
    return Report::
        tr("FAILED: the biases drift during the session: chi2 %1 over the six biases (bound %2); %3 at the "
           "end differs from the constant-bias estimate by %4 %5 (%6 sigma)")
            .arg(chi2, bound, QString::fromLatin1(calib_param_names()[i]),
                 QString::number(c.drift_difference[c.drift_worst] / u.si_per_unit, 'g', 3),
                 QString::fromLatin1(u.unit), QString::number(std::abs(c.drift_z[c.drift_worst]), 'f', 1));
  }
  QStringList parts;
  if (c.drift_tested)
    parts << (c.drift_found
                  ? Report::tr("bias drift chi2 %1 (bound %2), found: the biases estimated as random walks")
                  : Report::tr("bias drift chi2 %1 (bound %2)"))
                 .arg(chi2, bound);
  if (c.delay_tested)
    parts << Report::tr("accelerometer delay %1 us, %2 sigma (bound %3)").arg(delay, delayZ).arg(kMaxDelayZ);
  return Report::tr("passed: %1").arg(parts.join(QStringLiteral("; ")));
}

}  // namespace rinscal::report
