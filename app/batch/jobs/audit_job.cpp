// rinscal --batch --audit --db ARCHIVE --session N: the traceability chain of
// one archived session, from the archive alone: who, which unit, which
// station and stand, whether the stand's certificate was valid on the
// session's date, which program built how, the log and whether the file on
// disk still matches its recorded SHA-256, the SHA-256 of the limits and the
// settings (checked against the texts archived with them), the parameter
// sets and the verdict. One "field: value" line each, so that a script can
// read it.

#include <QFileInfo>
#include <cstdio>
#include <string>

#include "batch.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/calibration/acceptance.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/sha256.h"
#include "rinscal/io/document/station_file.h"

namespace rinscal::app {
namespace {

void line(const char* field, const QString& value) {
  std::printf("%-18s %s\n", (std::string(field) + ":").c_str(), qPrintable(value));
}

QString orNotRecorded(const QString& s) { return s.isEmpty() ? QStringLiteral("not recorded") : s; }

// The log's recorded hash against the file at its path now.
QString logCheck(const db::SessionRecord& s) {
  if (s.logPath.isEmpty()) return QStringLiteral("no log file (simulated, not recorded)");
  if (s.logSha256.isEmpty()) return QStringLiteral("not recorded (the log was not readable)");
  if (!QFileInfo::exists(s.logPath)) return s.logSha256 + QStringLiteral(" (the file is not on disk here)");
  const QString now = db::sha256Of(s.logPath);
  return now == s.logSha256 ? s.logSha256 + QStringLiteral(" (the file on disk matches)")
                            : s.logSha256 + QStringLiteral(" (the file on disk DIFFERS: ") + now + ')';
}

// A recorded hash against the hash of the text archived beside it.
QString textCheck(const QString& recorded, const QString& text, const char* what) {
  if (recorded.isEmpty()) return QStringLiteral("not recorded");
  if (text.isEmpty()) return recorded;
  return recorded == db::sha256OfText(text)
             ? recorded + QStringLiteral(" (matches the %1)").arg(QLatin1String(what))
             : recorded + QStringLiteral(" (DIFFERS from the %1)").arg(QLatin1String(what));
}

void printStation(const db::SessionRecord& s) {
  line("station", orNotRecorded(s.station));
  if (s.stationJson.isEmpty()) {
    line("gimbal", QStringLiteral("not recorded"));
    line("certificate", QStringLiteral("not recorded"));
    return;
  }
  try {
    const StationRecord st = station_from_json(str(s.stationJson));
    line("gimbal", QStringLiteral("%1 %2, serial %3, encoder resolution %4 arcsec")
                       .arg(QString::fromStdString(st.gimbal.make), QString::fromStdString(st.gimbal.model),
                            QString::fromStdString(st.gimbal.serial))
                       .arg(st.encoder_resolution_arcsec));
    const std::string date = str(s.startedUtc.date().toString(Qt::ISODate));
    line("certificate",
         QStringLiteral("%1, issued %2, due %3: %4")
             .arg(QString::fromStdString(st.certificate.number),
                  QString::fromStdString(st.certificate.issued), QString::fromStdString(st.certificate.due),
                  QString::fromStdString(certificate_state_text(st, date))));
  } catch (const StationError& e) {
    line("gimbal", QStringLiteral("the archived station record is damaged: ") + QString::fromUtf8(e.what()));
  }
}

void printVerdict(const db::AcceptanceRecord& a) {
  std::string limits, certificate;
  try {
    const StoredAcceptance stored = acceptance_from_json(str(a.perParameterJson));
    limits = stored.limits_name;
    if (stored.certificate) certificate = stored.certificate->reason;
  } catch (const std::exception&) {
    // An unreadable verdict document: the verdict column still says pass or fail.
  }
  line("acceptance",
       QStringLiteral("%1%2, judged %3")
           .arg(a.passed ? QStringLiteral("pass") : QStringLiteral("fail"),
                limits.empty() ? QString() : QStringLiteral(" against ") + QString::fromStdString(limits),
                a.createdUtc.toString(Qt::ISODate)));
  if (!certificate.empty()) line("verdict station", QString::fromStdString(certificate));
}

}  // namespace

int runAudit(const Options& o) {
  if (!o.isSet("db") || !o.isSet("session"))
    throw Failure{kBadInput, "--audit needs --db FILE|URL and --session N"};
  db::Archive archive;
  open_archive(archive, o, o.value("db"));
  const auto id = static_cast<qint64>(o.number("session", 1.0));
  const std::optional<db::SessionRecord> s = archive.session(id);
  if (!s) throw Failure{kBadInput, o.text("db") + ": " + str(archive.lastError())};
  const QList<db::AcceptanceRecord> verdicts = archive.acceptanceResults(id);

  std::printf("traceability of session %lld in %s\n", static_cast<long long>(id), qPrintable(archive.path()));
  line("session", QStringLiteral("%1 (uid %2), %3, started %4, ended %5, %6")
                      .arg(s->id)
                      .arg(s->uid, db::toString(s->source), s->startedUtc.toString(Qt::ISODate),
                           s->endedUtc.isValid() ? s->endedUtc.toString(Qt::ISODate) : QStringLiteral("-"),
                           db::toString(s->state)));
  line("unit", s->unitSerial);
  line("operator", s->operatorName);
  printStation(*s);
  line("software", orNotRecorded(s->softwareVersion));
  line("build", orNotRecorded(s->softwareBuild));
  line("log", s->logPath.isEmpty() ? QStringLiteral("-") : s->logPath);
  line("log sha256", logCheck(*s));
  line("limits sha256",
       textCheck(s->limitsSha256, verdicts.isEmpty() ? QString() : verdicts.last().limitsJson,
                 "limits archived with the verdict"));
  line("settings sha256", textCheck(s->settingsSha256, s->settingsJson, "archived settings"));
  const QList<db::ParameterSetRecord> sets = archive.parameterSets(id);
  if (sets.isEmpty()) line("parameter set", QStringLiteral("none"));
  for (const db::ParameterSetRecord& p : sets)
    line("parameter set", QStringLiteral("%1, %2%3, created %4")
                              .arg(p.id)
                              .arg(db::toString(p.kind), p.active ? QStringLiteral(", active") : QString(),
                                   p.createdUtc.toString(Qt::ISODate)));
  if (verdicts.isEmpty()) line("acceptance", QStringLiteral("none"));
  for (const db::AcceptanceRecord& a : verdicts) printVerdict(a);
  for (const db::VerificationRecord& v : archive.verifications(id))
    line("verification", QStringLiteral("%1, %2, log %3")
                             .arg(v.id)
                             .arg(v.passed ? QStringLiteral("pass") : QStringLiteral("fail"),
                                  v.logPath.isEmpty() ? QStringLiteral("simulated") : v.logPath));
  return kAccepted;
}

}  // namespace rinscal::app
