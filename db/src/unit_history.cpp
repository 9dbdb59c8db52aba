#include "rinscal/db/unit_history.h"

#include <algorithm>

namespace rinscal::db {

std::optional<ArchivedUnitHistory> loadUnitHistory(const Archive& archive, const QString& unitSerial,
                                                   QString* why) {
  QList<SessionRecord> list = archive.listSessions({unitSerial, {}});
  if (!archive.lastError().isEmpty()) return *why = archive.lastError(), std::nullopt;
  std::reverse(list.begin(), list.end());  // oldest first, as unit_history keeps them
  ArchivedUnitHistory out;
  std::vector<UnitSession> sessions;
  for (const SessionRecord& s : list) {
    if (s.state == SessionState::Recording) continue;
    const QList<ParameterSetRecord> sets = archive.parameterSets(s.id);
    if (!archive.lastError().isEmpty()) return *why = archive.lastError(), std::nullopt;
    const auto estimate = std::find_if(sets.rbegin(), sets.rend(), [](const ParameterSetRecord& p) {
      return p.kind == ParameterKind::Estimate;
    });
    if (estimate == sets.rend()) continue;
    const QList<AcceptanceRecord> verdicts = archive.acceptanceResults(s.id);
    if (!archive.lastError().isEmpty()) return *why = archive.lastError(), std::nullopt;
    UnitSession u;
    u.label = std::to_string(s.id);
    u.time_s = s.startedUtc.toMSecsSinceEpoch() / 1000.0;
    u.accepted = !verdicts.isEmpty() && verdicts.back().passed;
    try {
      u.estimate = estimate->parameters();
    } catch (const ParamsError& e) {
      *why = QStringLiteral("session %1: the stored estimate is damaged: %2")
                 .arg(s.id)
                 .arg(QString::fromUtf8(e.what()));
      return std::nullopt;
    }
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
