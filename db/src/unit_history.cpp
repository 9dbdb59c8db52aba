#include "rinscal/db/unit_history.h"

#include <QHash>
#include <algorithm>

namespace rinscal::db {

std::optional<ParameterSet> storedEstimate(const ParameterSetRecord& set, QString* why) {
  try {
    return set.parameters();
  } catch (const ParamsError& e) {
    *why = QStringLiteral("session %1: the stored estimate is damaged: %2")
               .arg(set.sessionId)
               .arg(QString::fromUtf8(e.what()));
    return std::nullopt;
  }
}

std::optional<ArchivedUnitHistory> loadUnitHistory(const Archive& archive, const QString& unitSerial,
                                                   QString* why) {
  QList<SessionRecord> list = archive.listSessions({unitSerial, {}});
  if (!archive.lastError().isEmpty()) return *why = archive.lastError(), std::nullopt;
  std::reverse(list.begin(), list.end());  // oldest first, as unit_history keeps them
  // The sets and verdicts of all its sessions in a few queries, not two per
  // session: on a server each query is a round trip.
  QList<qint64> ids;
  for (const SessionRecord& s : list)
    if (s.state != SessionState::Recording) ids << s.id;
  QHash<qint64, ParameterSetRecord> estimates;  // the last estimate of each session
  for (const ParameterSetRecord& p : archive.parameterSets(ids))
    if (p.kind == ParameterKind::Estimate) estimates.insert(p.sessionId, p);
  if (!archive.lastError().isEmpty()) return *why = archive.lastError(), std::nullopt;
  QHash<qint64, bool> passed;  // the last verdict of each session
  for (const AcceptanceRecord& a : archive.acceptanceResults(ids)) passed.insert(a.sessionId, a.passed);
  if (!archive.lastError().isEmpty()) return *why = archive.lastError(), std::nullopt;
  ArchivedUnitHistory out;
  std::vector<UnitSession> sessions;
  for (const SessionRecord& s : list) {
    if (s.state == SessionState::Recording) continue;
    const auto estimate = estimates.constFind(s.id);
    if (estimate == estimates.cend()) continue;
    UnitSession u;
    u.label = std::to_string(s.id);
    u.time_s = s.startedUtc.toMSecsSinceEpoch() / 1000.0;
    u.accepted = passed.value(s.id, false);
    std::optional<ParameterSet> parameters = storedEstimate(*estimate, why);
    if (!parameters) return std::nullopt;
    u.estimate = std::move(*parameters);
    out.sessions.append(s);
    sessions.push_back(std::move(u));
  }
  out.history = unit_history(std::move(sessions));
  return out;
}

std::optional<QList<AcceptedSession>> acceptedSessionsWithTemperature(const Archive& archive,
                                                                      const QString& unitSerial,
                                                                      QString* why) {
  const std::optional<ArchivedUnitHistory> h = loadUnitHistory(archive, unitSerial, why);
  if (!h) return std::nullopt;
  QList<AcceptedSession> out;
  for (int i = 0; i < h->sessions.size(); ++i)
    if (h->history.sessions[static_cast<std::size_t>(i)].accepted)
      out.append({h->sessions[i], h->history.sessions[static_cast<std::size_t>(i)].estimate});
  return out;
}

}  // namespace rinscal::db
