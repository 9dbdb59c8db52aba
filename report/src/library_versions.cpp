#include "rinscal/report/library_versions.h"

#include <qwt_global.h>

#include <Eigen/Core>
#include <QStringList>
#include <QtGlobal>

#include "rinscal/db/sqlite_info.h"

namespace rinscal::report {

QString libraryVersions() {
  QStringList lines;
  lines << QStringLiteral("Qt %1 (built with %2)")
               .arg(QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR));
  lines << QStringLiteral("VTK %1").arg(QStringLiteral(RINSCAL_VTK_VERSION));
  lines << QStringLiteral("Qwt %1").arg(QStringLiteral(QWT_VERSION_STR));
  lines << QStringLiteral("Eigen %1.%2.%3")
               .arg(EIGEN_WORLD_VERSION)
               .arg(EIGEN_MAJOR_VERSION)
               .arg(EIGEN_MINOR_VERSION);
  lines << QStringLiteral("SQLite %1").arg(db::sqliteVersion());
  return lines.join(QLatin1Char('\n'));
}

}  // namespace rinscal::report
