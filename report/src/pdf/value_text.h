#pragma once
// How the reports print values: a missing one, fixed decimals, a time, a
// duration and a site, in the language installed (language.h).

#include <QDateTime>
#include <QString>

#include "rinscal/nav/earth.h"

namespace rinscal::report {

// "—", for a value there is not.
QString dash();
QString number(double v, int decimals);
// In the reader's locale, in the form the translation gives; UTC always.
QString dateTimeText(const QDateTime& utc);
// "1800.0 s (0:30:00)".
QString hms(double s);
// "39.9042° N, 116.4074° E, height 43.5 m".
QString siteText(const Site& s);

}  // namespace rinscal::report
