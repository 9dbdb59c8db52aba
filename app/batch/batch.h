#pragma once
// The headless front end, `rinscal --batch`: one option table (batch.cpp), a
// dispatcher, and a file per job (jobs.h). No widget code: it links core, db,
// device and report only (tests/layers), so it runs without a display.

class QCoreApplication;
class QString;

namespace rinscal::app {

// Exit codes of rinscal (documented in --help and the man page).
enum ExitCode { kAccepted = 0, kRejected = 1, kBadInput = 2, kInternalError = 3 };

// True when argv asks for a run that needs no display (--batch, --help, --version).
bool isHeadless(int argc, char** argv);

// True when the headless job draws (--report): it then needs a QApplication
// (on the "offscreen" platform) instead of a QCoreApplication.
bool needsWidgets(int argc, char** argv);

// Parses the command line of app and runs the headless job; returns the exit
// code. libraryVersions is what --version prints after the revision (the
// executable knows every library it links, VTK included).
int runHeadless(QCoreApplication& app, const QString& libraryVersions);

}  // namespace rinscal::app
