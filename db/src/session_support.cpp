#include "rinscal/db/session_support.h"

#include <QCryptographicHash>
#include <QFile>

#include "rinscal/db/calibration_history.h"
#include "rinscal/version.h"

namespace rinscal::db {

QString sha256Of(const QString& filename) {
  QFile f(filename);
  if (!f.open(QIODevice::ReadOnly)) return {};
  QCryptographicHash hash(QCryptographicHash::Sha256);
  if (!hash.addData(&f)) return {};
  return QString::fromLatin1(hash.result().toHex());
}

QString loginName() {
  const QString user = qEnvironmentVariable("USER");
  return user.isEmpty() ? QStringLiteral("unknown") : user;
}

QString softwareVersion() {
  return QStringLiteral("%1 (%2)").arg(QString::fromLatin1(kVersion), QString::fromLatin1(kGitRevision));
}

bool becomesActive(const ArchivedRun& run) {
  return run.state == SessionState::Complete && !run.acceptanceJson.isEmpty() && run.passed;
}

bool archiveRun(Archive& archive, qint64 sessionId, const ArchivedRun& run) {
  if (!archive.addParameterSet(sessionId, ParameterKind::Estimate, run.estimate, becomesActive(run)))
    return false;
  if (run.truth && !archive.addParameterSet(sessionId, ParameterKind::Truth, {*run.truth, std::nullopt}))
    return false;
  if (run.history && !archive.storeHistory(sessionId, historyTable(*run.history))) return false;
  if (!run.acceptanceJson.isEmpty() &&
      !archive.storeAcceptance(sessionId, run.limitsJson, run.passed, run.acceptanceJson))
    return false;
  return archive.finishSession(sessionId, run.state, run.endReason);
}

}  // namespace rinscal::db
