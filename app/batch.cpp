#include "batch.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTextStream>
#include <cstring>

#include "rinscal/ui/main_window.h"
#include "rinscal/version.h"

namespace rinscal::app {
namespace {

const char* const kExitCodes =
    "Exit codes:\n"
    "  0  accepted (or the requested job completed)\n"
    "  1  calibration completed but acceptance failed\n"
    "  2  bad usage or bad input (the message names the file, line or field)\n"
    "  3  internal error (filter divergence and the like)\n";

QTextStream& out() {
  static QTextStream s(stdout);
  return s;
}
QTextStream& err() {
  static QTextStream s(stderr);
  return s;
}

}  // namespace

bool isHeadless(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    for (const char* flag : {"--batch", "--help", "-h", "--help-all", "--version", "-v"}) {
      if (std::strcmp(argv[i], flag) == 0) return true;
    }
  }
  return false;
}

int runHeadless(QCoreApplication& app) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      QStringLiteral("RINScal: self-calibration of the IMU inside a dual-axis RINS.\n"
                     "Without --batch it opens the workstation window.\n\n") +
      QString::fromLatin1(kExitCodes));
  const QCommandLineOption help = parser.addHelpOption();
  const QCommandLineOption version({QStringLiteral("v"), QStringLiteral("version")},
                                   QStringLiteral("Print the version, git revision and library versions."));
  const QCommandLineOption batch(QStringLiteral("batch"),
                                 QStringLiteral("Run headless: no window, no display needed."));
  parser.addOption(version);
  parser.addOption(batch);

  if (!parser.parse(app.arguments())) {
    err() << parser.errorText() << "\n";
    return kBadInput;
  }
  if (parser.isSet(help)) {
    out() << parser.helpText();
    return kAccepted;
  }
  if (parser.isSet(version)) {
    out() << "rinscal " << kVersion << "\nrevision " << kGitRevision << "\n" << ui::libraryVersions() << "\n";
    return kAccepted;
  }
  err() << "rinscal: --batch needs a job; see rinscal --help\n";
  return kBadInput;
}

}  // namespace rinscal::app
