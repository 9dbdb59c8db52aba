#include <QVTKOpenGLNativeWidget.h>
#include <qwt_global.h>
#include <vtkVersionMacros.h>
#include <Eigen/Core>
#include <QSurfaceFormat>
#include <QtGlobal>

#include "rinscal/db/sqlite_info.h"
#include "rinscal/ui/main_window.h"
#include "rinscal/version.h"

// Q_INIT_RESOURCE must be called from the global namespace.
static void initResources() { Q_INIT_RESOURCE(rinscal); }

namespace rinscal::ui {

QString libraryVersions() {
  QStringList lines;
  lines << QStringLiteral("Qt %1 (built with %2)")
               .arg(QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR));
  lines << QStringLiteral("VTK %1").arg(QStringLiteral(VTK_VERSION));
  lines << QStringLiteral("Qwt %1").arg(QStringLiteral(QWT_VERSION_STR));
  lines << QStringLiteral("Eigen %1.%2.%3")
               .arg(EIGEN_WORLD_VERSION)
               .arg(EIGEN_MAJOR_VERSION)
               .arg(EIGEN_MINOR_VERSION);
  lines << QStringLiteral("SQLite %1").arg(db::sqliteVersion());
  return lines.join(QLatin1Char('\n'));
}

void prepareApplication() {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  initResources();
}

}  // namespace rinscal::ui
