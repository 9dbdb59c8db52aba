// A session with all it holds, out of one archive and into another
// (--db-push, archive_push.h).

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QVariant>

#include "dialect.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/history_blob.h"
#include "sql_values.h"
#include "transaction.h"
#include "verdict_tables.h"

namespace rinscal::db {

std::optional<SessionBundle> Archive::bundle(qint64 sessionId) const {
  SessionBundle b;
  const std::optional<SessionRecord> s = session(sessionId);
  if (!s) return std::nullopt;
  b.session = *s;
  b.parameterSets = parameterSets(sessionId);
  if (!lastError_.isEmpty()) return std::nullopt;
  b.acceptance = acceptanceResults(sessionId);
  if (!lastError_.isEmpty()) return std::nullopt;
  b.verifications = verifications(sessionId);
  if (!lastError_.isEmpty()) return std::nullopt;
  b.history = loadHistory(sessionId);
  if (!b.history) {
    // A session without a history is whole; a damaged or unreadable one is not copied.
    QSqlQuery q(QSqlDatabase::database(connection_, false));
    q.prepare(QStringLiteral("SELECT COUNT(*) FROM convergence_history WHERE session_id = ?"));
    bind(q, sessionId);
    if (!exec(q) || !q.next()) return std::nullopt;
    if (q.value(0).toLongLong() != 0)
      return fail(QStringLiteral("the history of session %1 is damaged").arg(sessionId)), std::nullopt;
  }
  lastError_.clear();
  return b;
}

std::optional<Archive::Imported> Archive::importSession(const SessionBundle& b) {
  const SessionRecord& s = b.session;
  if (s.uid.isEmpty()) return fail(QStringLiteral("session %1 has no uid").arg(s.id)), std::nullopt;
  Transaction t(*this);
  if (!t.ok()) return std::nullopt;
  Imported out;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  const std::optional<qint64> unit = unitId(s.unitSerial, QString(), QString());
  if (!unit) return std::nullopt;
  // A second station pushing the same session at once waits for the first
  // one's commit on the unique uid and then writes nothing.
  q.prepare(QStringLiteral(
      "INSERT INTO sessions (unit_id, operator, started_utc, ended_utc, source, log_path,"
      " log_sha256, path_json, settings_json, state, software_version, notes, end_reason, uid,"
      " station, temperature_samples, temperature_mean_c, temperature_min_c, temperature_max_c,"
      " temperature_rate_c_per_h, station_json, software_build, limits_sha256, settings_sha256)"
      " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"
      " ON CONFLICT (uid) DO NOTHING"));
  bind(q, *unit);
  bind(q, s.operatorName);
  bind(q, isoUtc(s.startedUtc));
  q.addBindValue(s.endedUtc.isValid() ? QVariant(isoUtc(s.endedUtc)) : QVariant());  // NULL: not finished
  bind(q, toString(s.source));
  bind(q, s.logPath);
  bind(q, s.logSha256);
  bind(q, s.rotationPathJson);
  bind(q, s.settingsJson);
  bind(q, toString(s.state));
  bind(q, s.softwareVersion);
  bind(q, s.notes);
  bind(q, s.endReason);
  bind(q, s.uid);
  bind(q, s.station);
  bind(q, static_cast<qint64>(s.temperature.samples));
  for (const double v :
       {s.temperature.mean_c, s.temperature.min_c, s.temperature.max_c, s.temperature.rate_c_per_h})
    bind(q, orNull(v));
  bind(q, s.stationJson);
  bind(q, s.softwareBuild);
  bind(q, s.limitsSha256);
  bind(q, s.settingsSha256);
  if (!exec(q)) return std::nullopt;
  if (q.numRowsAffected() == 0) {
    q.prepare(QStringLiteral("SELECT id FROM sessions WHERE uid = ?"));
    bind(q, s.uid);
    if (!exec(q) || !q.next()) return std::nullopt;
    out.id = q.value(0).toLongLong();
    return out;  // nothing written: the transaction rolls back
  }
  out.id = q.lastInsertId().toLongLong();
  out.copied = true;
  std::optional<qint64> toActivate;  // the copy of the set active in the bundle
  QDateTime activeCreated;
  for (const ParameterSetRecord& p : b.parameterSets) {
    q.prepare(
        QStringLiteral("INSERT INTO parameter_sets (session_id, unit_id, kind, params_json, created_utc)"
                       " VALUES (?, ?, ?, ?, ?)"));
    bind(q, out.id);
    bind(q, *unit);
    bind(q, toString(p.kind));
    bind(q, p.paramsJson);
    bind(q, isoUtc(p.createdUtc));
    if (!exec(q)) return std::nullopt;
    if (p.active) {
      toActivate = q.lastInsertId().toLongLong();
      activeCreated = p.createdUtc;
    }
  }
  for (const AcceptanceRecord& a : b.acceptance)
    if (!insertVerdictRow("acceptance_results", out.id, kAcceptanceColumns,
                          {a.limitsJson, a.perParameterJson}, a.passed, a.createdUtc))
      return std::nullopt;
  for (const VerificationRecord& v : b.verifications)
    if (!insertVerdictRow("verifications", out.id, kVerificationColumns,
                          {v.logPath, v.logSha256, v.resultJson}, v.passed, v.createdUtc))
      return std::nullopt;
  if (b.history) {
    q.prepare(QStringLiteral("INSERT INTO convergence_history (session_id, data, points) VALUES (?, ?, ?)"));
    bind(q, out.id);
    bind(q, encodeHistory(*b.history));
    bind(q, b.history->rows());
    if (!exec(q)) return std::nullopt;
  }
  if (!addAudit(QStringLiteral("push"), QStringLiteral("session %1").arg(out.id),
                QStringLiteral("uid %1, unit %2, from station %3 (session %4 there)")
                    .arg(s.uid, s.unitSerial, s.station.isEmpty() ? QStringLiteral("unknown") : s.station)
                    .arg(s.id)))
    return std::nullopt;
  if (toActivate) {
    // The newest active set wins: a station pushing an old session does not
    // undo a newer calibration archived here.
    q.prepare(QStringLiteral("SELECT id FROM units WHERE id = ?") + QLatin1String(dialect_->lockRows));
    bind(q, *unit);
    if (!exec(q)) return std::nullopt;
    q.prepare(QStringLiteral("SELECT created_utc FROM parameter_sets WHERE unit_id = ? AND active = 1"));
    bind(q, *unit);
    if (!exec(q)) return std::nullopt;
    const bool newer = !q.next() || fromIso(q.value(0)) <= activeCreated;
    if (newer) {
      if (!activateInTransaction(*toActivate)) return std::nullopt;
      out.activated = true;
    }
  }
  if (!t.commit()) return std::nullopt;
  return out;
}

}  // namespace rinscal::db
