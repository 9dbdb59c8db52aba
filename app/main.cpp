#include <QApplication>

#include "batch.h"
#include "rinscal/ui/main_window.h"

int main(int argc, char** argv) {
  QCoreApplication::setApplicationName(QStringLiteral("rinscal"));
  QCoreApplication::setOrganizationName(QStringLiteral("RINScal"));
  if (rinscal::app::isHeadless(argc, argv)) {
    QCoreApplication app(argc, argv);
    return rinscal::app::runHeadless(app);
  }
  rinscal::ui::prepareApplication();
  QApplication app(argc, argv);
  rinscal::ui::MainWindow window;
  window.show();
  return QApplication::exec();
}
