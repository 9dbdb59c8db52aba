#include "rinscal/db/sqlite_info.h"

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QVariant>

namespace rinscal::db {

QString sqliteVersion() {
  const QString name = QStringLiteral("rinscal-sqlite-version");
  QString version;
  {
    if (!QSqlDatabase::isDriverAvailable(QStringLiteral("QSQLITE")))
      return QStringLiteral("unavailable (Qt SQL driver QSQLITE not installed)");
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
    db.setDatabaseName(QStringLiteral(":memory:"));
    if (db.open()) {
      QSqlQuery q(db);
      if (q.exec(QStringLiteral("select sqlite_version()")) && q.next()) version = q.value(0).toString();
      db.close();
    }
  }
  QSqlDatabase::removeDatabase(name);
  return version.isEmpty() ? QStringLiteral("unknown") : version;
}

}  // namespace rinscal::db
