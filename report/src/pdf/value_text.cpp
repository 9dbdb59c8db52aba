#include "value_text.h"

#include <QLocale>
#include <cmath>

#include "report_text.h"
#include "rinscal/math/units.h"

namespace rinscal::report {

QString dash() { return QStringLiteral("\u2014"); }

QString number(double v, int decimals) { return QString::number(v, 'f', decimals); }

QString dateTimeText(const QDateTime& utc) {
  return QLocale().toString(utc, Report::tr("yyyy-MM-dd HH:mm:ss 'UTC'", "date format (QDateTime)"));
}

QString hms(double s) {
  const long t = std::lround(s);
  return Report::tr("%1 s (%2:%3:%4)")
      .arg(number(s, 1))
      .arg(t / 3600)
      .arg((t / 60) % 60, 2, 10, QLatin1Char('0'))
      .arg(t % 60, 2, 10, QLatin1Char('0'));
}

QString siteText(const Site& s) {
  const double lat = units::to_deg(s.latitude_rad), lon = units::to_deg(s.longitude_rad);
  return Report::tr("%1° %2, %3° %4, height %5 m")
      .arg(number(std::abs(lat), 4), lat >= 0 ? QStringLiteral("N") : QStringLiteral("S"))
      .arg(number(std::abs(lon), 4), lon >= 0 ? QStringLiteral("E") : QStringLiteral("W"))
      .arg(number(s.height_m, 1));
}

}  // namespace rinscal::report
