#include <QApplication>
#include <QFileInfo>
#include <QLibrary>
#include <cstdio>

#include "batch.h"
#include "rinscal/report/library_versions.h"

namespace {

// The window lives in librinscal_gui.so (app/gui/gui_main.cpp): beside the
// executable in the build tree, in ../lib/rinscal installed.
int runWindow(int argc, char** argv) {
  const QString exe = QFileInfo(QStringLiteral("/proc/self/exe")).canonicalFilePath();
  const QString dir = QFileInfo(exe).absolutePath();
  const QString candidates[] = {dir + QStringLiteral("/librinscal_gui.so"),
                                dir + QStringLiteral("/../lib/rinscal/librinscal_gui.so")};
  QString errors;
  for (const QString& file : candidates) {
    if (!QFileInfo::exists(file)) continue;
    QLibrary gui(file);
    using GuiMain = int (*)(int, char**);
    if (const auto guiMain = reinterpret_cast<GuiMain>(gui.resolve("rinscal_gui_main")))
      return guiMain(argc, argv);
    errors += QStringLiteral("\n  ") + gui.errorString();
  }
  std::fprintf(stderr, "rinscal: cannot open the window: librinscal_gui.so not loadable from %s or %s%s\n",
               qPrintable(candidates[0]), qPrintable(candidates[1]), qPrintable(errors));
  return rinscal::app::kBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication::setApplicationName(QStringLiteral("rinscal"));
  QCoreApplication::setOrganizationName(QStringLiteral("RINScal"));
  if (!rinscal::app::isHeadless(argc, argv)) return runWindow(argc, argv);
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
    return rinscal::app::runHeadless(app, rinscal::report::libraryVersions());
  }
  QCoreApplication app(argc, argv);
  return rinscal::app::runHeadless(app, rinscal::report::libraryVersions());
}
