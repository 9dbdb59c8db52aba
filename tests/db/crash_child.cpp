// Child process of CrashSafety (test_crash_safety.cpp): records into a native
// log and the archive, forever, until the test kills it with SIGKILL.
//   rinscal_crash_child LOG ARCHIVE
// After each block reaches the file it writes "B <samples in file>\n" to
// stdout, after each committed session "S <id>\n", so that the test knows
// what must survive.

#include <unistd.h>

#include <QCoreApplication>
#include <filesystem>
#include <string>

#include "crash_pattern.h"
#include "rinscal/db/archive.h"
#include "rinscal/io/log/native_log.h"

namespace {

void say(const std::string& line) {
  const std::string out = line + "\n";
  // One write() per line: the test must never see half of a line it trusts.
  if (::write(STDOUT_FILENO, out.data(), out.size()) != static_cast<ssize_t>(out.size())) std::_Exit(3);
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  if (argc != 3) return 2;
  const std::string log = argv[1];
  rinscal::db::Archive archive;
  const QString error = archive.open(QString::fromLocal8Bit(argv[2]));
  if (!error.isEmpty()) {
    say("E " + error.toStdString());
    return 1;
  }
  rinscal::LogHeader header;
  header.rate_hz = 1000.0;
  header.unit_serial = "CRASH-1";
  rinscal::NativeLogWriter writer = std::filesystem::exists(log)
                                        ? rinscal::NativeLogWriter::append_to(log, rinscal::test::kCrashBlock)
                                        : rinscal::NativeLogWriter(log, header, rinscal::test::kCrashBlock);
  rinscal::ParameterSet set;
  std::size_t n = writer.samples_in_file();
  for (int round = 1;; ++round) {
    for (std::size_t i = 0; i < rinscal::test::kCrashBlock; ++i)
      writer.append(rinscal::test::crash_sample(n++));
    say("B " + std::to_string(writer.samples_in_file()));
    if (round % 10 == 0) writer.sync();  // as a recorder does once a second

    rinscal::db::NewSession s;
    s.unitSerial = QStringLiteral("CRASH-1");
    s.operatorName = QStringLiteral("child");
    s.source = rinscal::db::SessionSource::Device;
    const std::optional<qint64> id = archive.createSession(s);
    set.value.gyro_bias.x() = static_cast<double>(round) * 1e-9;
    if (!id || !archive.addParameterSet(*id, rinscal::db::ParameterKind::Estimate, set, true) ||
        !archive.finishSession(*id, rinscal::db::SessionState::Complete)) {
      say("E " + archive.lastError().toStdString());
      return 1;
    }
    say("S " + std::to_string(*id));
  }
}
