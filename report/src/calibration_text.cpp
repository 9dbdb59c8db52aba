#include "rinscal/report/calibration_text.h"

#include <QStringList>

#include "report_text.h"

namespace rinscal::report {

QString schemeText(Scheme scheme, int rounds) {
  return scheme == Scheme::Backtracking ? Report::tr("backtracking, %n round(s)", nullptr, rounds)
                                        : Report::tr("traditional (one forward pass)");
}

QString temperatureText(const SessionTemperature& t) {
  if (!t.known()) return Report::tr("not in the log");
  return Report::tr("mean %1 °C, span %2 °C, rate %3 °C/h")
      .arg(t.mean_c, 0, 'f', 2)
      .arg(t.span_c(), 0, 'f', 2)
      .arg(QString::asprintf("%+.2f", t.rate_c_per_h));
}

QString paramGroupTitle(ParamGroup group) {
  switch (group) {
    case ParamGroup::GyroScale:
      return Report::tr("Gyro scale factor");
    case ParamGroup::GyroMisalignment:
      return Report::tr("Gyro misalignment");
    case ParamGroup::GyroBias:
      return Report::tr("Gyro bias");
    case ParamGroup::AccelScale:
      return Report::tr("Accelerometer scale factor");
    case ParamGroup::AccelMisalignment:
      return Report::tr("Accelerometer misalignment");
    case ParamGroup::AccelQuadratic:
      return Report::tr("Accelerometer quadratic term");
    case ParamGroup::InnerLever:
      return Report::tr("Inner lever arm");
    case ParamGroup::AccelBias:
      return Report::tr("Accelerometer bias");
    case ParamGroup::OuterLever:
      return Report::tr("Outer lever arm");
  }
  return {};
}

std::vector<int> table4Order() {
  const ParamGroup order[] = {
      ParamGroup::GyroBias,       ParamGroup::GyroScale,  ParamGroup::GyroMisalignment,
      ParamGroup::AccelBias,      ParamGroup::AccelScale, ParamGroup::AccelMisalignment,
      ParamGroup::AccelQuadratic, ParamGroup::InnerLever, ParamGroup::OuterLever};
  std::vector<int> rows;
  for (ParamGroup g : order)
    for (int i = 0; i < kNumCalibParams; ++i)
      if (calib_param_units()[i].group == g) rows.push_back(i);
  return rows;
}

QString formatLimit(const ParamLimit& l, ParamGroup g) {
  const double k = param_group_unit(g).si_per_unit;
  QStringList parts;
  if (l.max_sigma) parts << QStringLiteral("\u03c3 \u2264 ") + QString::number(*l.max_sigma / k, 'g', 6);
  if (l.max_change) parts << QStringLiteral("|\u0394| \u2264 ") + QString::number(*l.max_change / k, 'g', 6);
  return parts.isEmpty() ? QStringLiteral("\u2014") : parts.join(QStringLiteral("; "));
}

QString formatUserValue(double value_user, ParamGroup group) {
  const int decimals = group == ParamGroup::GyroBias ? 5 : 3;
  QString s = QString::number(value_user, 'f', decimals);
  if (s.startsWith(QLatin1Char('-')) && s.count(QLatin1Char('0')) == s.size() - 2)
    s.remove(0, 1);  // "-0.000"
  return s;
}

}  // namespace rinscal::report
