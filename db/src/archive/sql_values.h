#pragma once
// How the archive's statements pass values: times as ISO 8601 UTC text with
// milliseconds and a Z, and every value bound, never spliced into SQL.

#include <QDateTime>
#include <QSqlQuery>
#include <QString>
#include <QVariant>
#include <limits>

namespace rinscal::db {

inline QString isoUtc(const QDateTime& t) { return t.toUTC().toString(Qt::ISODateWithMs); }

// Invalid for NULL (a session not finished).
inline QDateTime fromIso(const QVariant& v) {
  if (v.isNull()) return {};
  return QDateTime::fromString(v.toString(), Qt::ISODateWithMs).toUTC();  // stored with a Z suffix
}

// A measurement that may be missing: NaN is NULL, both ways.
inline QVariant orNull(double v) { return v == v ? QVariant(v) : QVariant(); }
inline double orNaN(const QVariant& v) {
  return v.isNull() ? std::numeric_limits<double>::quiet_NaN() : v.toDouble();
}

template <class T>
void bind(QSqlQuery& q, const T& value) {
  q.addBindValue(value);
}
// Qt binds a null QString as SQL NULL; the text columns are NOT NULL, so a
// null string goes in as "".
inline void bind(QSqlQuery& q, const QString& text) {
  q.addBindValue(text.isNull() ? QString::fromLatin1("") : text);
}

}  // namespace rinscal::db
