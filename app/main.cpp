#include <QApplication>
#include <cstdio>

#include "batch.h"
#include "rinscal/ui/main_window.h"

int main(int argc, char** argv) {
  QCoreApplication::setApplicationName(QStringLiteral("rinscal"));
  QCoreApplication::setOrganizationName(QStringLiteral("RINScal"));
  if (rinscal::app::isHeadless(argc, argv)) {
    if (rinscal::app::needsWidgets(argc, argv)) {
      // The report's plots are widgets, drawn into the PDF: a QApplication on
      // the offscreen platform, so no display is ever needed in batch mode.
      qputenv("QT_QPA_PLATFORM", "offscreen");
      // Without a desktop session Qt warns about XDG_RUNTIME_DIR, which the report never uses.
      qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString& msg) {
        if (type == QtDebugMsg || msg.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR"))) return;
        std::fprintf(stderr, "%s\n", qPrintable(msg));
      });
      QApplication app(argc, argv);
      return rinscal::app::runHeadless(app);
    }
    QCoreApplication app(argc, argv);
    return rinscal::app::runHeadless(app);
  }
  rinscal::ui::prepareApplication();
  QApplication app(argc, argv);
  rinscal::ui::MainWindow window;
  window.show();
  return QApplication::exec();
}
