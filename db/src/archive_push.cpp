#include "rinscal/db/archive_push.h"

#include <algorithm>

namespace rinscal::db {

PushReport pushSessions(const Archive& from, Archive& to,
                        const std::function<void(const PushedSession&)>& copiedOne) {
  PushReport report;
  QList<SessionRecord> sessions = from.listSessions();
  if (!from.lastError().isEmpty()) {
    report.error = from.path() + QStringLiteral(": ") + from.lastError();
    return report;
  }
  std::reverse(sessions.begin(), sessions.end());
  for (const SessionRecord& s : sessions) {
    if (s.state == SessionState::Recording) {
      report.stillRecording.append(s);
      continue;
    }
    std::optional<SessionBundle> b = from.bundle(s.id);
    if (!b) {
      report.error = from.path() + QStringLiteral(": session %1: ").arg(s.id) + from.lastError();
      return report;
    }
    if (b->session.station.isEmpty()) b->session.station = from.station();
    const std::optional<Archive::Imported> done = to.importSession(*b);
    if (!done) {
      report.error = to.lastError();
      return report;
    }
    if (!done->copied) {
      ++report.alreadyThere;
      continue;
    }
    report.copied.append({s.id, done->id, s.uid, s.unitSerial, done->activated});
    if (copiedOne) copiedOne(report.copied.back());
  }
  return report;
}

}  // namespace rinscal::db
