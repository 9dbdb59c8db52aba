// The archive's records: units, sessions, parameter sets, verdicts,
// histories and the audit trail, read and written.

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QUuid>
#include <QVariant>

#include "dialect.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/history_blob.h"
#include "rinscal/db/sha256.h"
#include "sql_values.h"
#include "transaction.h"
#include "verdict_tables.h"

namespace rinscal::db {
namespace {

template <class Enum, int N>
QString name(Enum e, const char* const (&names)[N]) {
  return QString::fromLatin1(names[static_cast<int>(e)]);
}
template <class Enum, int N>
Enum parse(const QString& s, const char* const (&names)[N]) {
  for (int i = 0; i < N; ++i)
    if (s == QLatin1String(names[i])) return static_cast<Enum>(i);
  return static_cast<Enum>(0);  // the CHECK constraints keep other words out
}
const char* const kSources[] = {"device", "log", "simulation"};
const char* const kStates[] = {"recording", "complete", "aborted", "failed"};
const char* const kKinds[] = {"estimate", "reference", "truth", "imported"};

// LIKE pattern for a literal substring: %, _ and the escape character itself escaped.
QString likeLiteral(QString s) {
  s.replace(QLatin1Char('\\'), QLatin1String("\\\\"));
  s.replace(QLatin1Char('%'), QLatin1String("\\%"));
  s.replace(QLatin1Char('_'), QLatin1String("\\_"));
  return QLatin1Char('%') + s + QLatin1Char('%');
}

QString placeholders(int n) {
  QString s = QStringLiteral("?, ").repeated(n);
  s.chop(2);
  return s;
}

// Runs read on the ids 500 at a time (SQLite binds at most 999 values per
// statement in older builds); stops at the first that fails.
template <class Read>
void forEachChunk(const QList<qint64>& ids, const Read& read) {
  constexpr int kChunk = 500;
  for (int i = 0; i < ids.size(); i += kChunk)
    if (!read(ids.mid(i, kChunk))) return;
}

}  // namespace

QString toString(SessionSource s) { return name(s, kSources); }
QString toString(SessionState s) { return name(s, kStates); }
QString toString(ParameterKind k) { return name(k, kKinds); }

rinscal::ParameterSet ParameterSetRecord::parameters() const {
  return rinscal::params_from_json(paramsJson.toStdString());
}

bool Archive::addAudit(const QString& action, const QString& object, const QString& details) {
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(
      QStringLiteral("INSERT INTO audit (time_utc, who, action, object, details) VALUES (?, ?, ?, ?, ?)"));
  bind(q, isoUtc(QDateTime::currentDateTimeUtc()));
  bind(q, actor_);
  bind(q, action);
  bind(q, object);
  bind(q, details);
  return exec(q);
}

std::optional<qint64> Archive::unitId(const QString& serial, const QString& model, const QString& notes) {
  if (serial.isEmpty()) return fail(QStringLiteral("a unit needs a serial number")), std::nullopt;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  const auto find = [&]() -> std::optional<qint64> {
    q.prepare(QStringLiteral("SELECT id FROM units WHERE serial = ?"));
    bind(q, serial);
    if (!exec(q)) return std::nullopt;
    if (q.next()) return q.value(0).toLongLong();
    return 0;
  };
  const std::optional<qint64> known = find();
  if (!known || *known != 0) return known;
  // Another station may create the unit at the same moment: its insert wins,
  // this one does nothing, and both use its row.
  q.prepare(QStringLiteral(
      "INSERT INTO units (serial, model, notes) VALUES (?, ?, ?) ON CONFLICT (serial) DO NOTHING"));
  bind(q, serial);
  bind(q, model);
  bind(q, notes);
  if (!exec(q)) return std::nullopt;
  if (q.numRowsAffected() == 1 &&
      !addAudit(QStringLiteral("create"), QStringLiteral("unit ") + serial, model))
    return std::nullopt;
  return find();
}

std::optional<qint64> Archive::ensureUnit(const QString& serial, const QString& model, const QString& notes) {
  Transaction t(*this);
  if (!t.ok()) return std::nullopt;
  const std::optional<qint64> id = unitId(serial, model, notes);
  if (!id || !t.commit()) return std::nullopt;
  return id;
}

QList<UnitRecord> Archive::units() const {
  QList<UnitRecord> out;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(QStringLiteral("SELECT id, serial, model, notes FROM units ORDER BY serial"));
  if (!exec(q)) return out;
  while (q.next())
    out.append(
        {q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(), q.value(3).toString()});
  return out;
}

std::optional<qint64> Archive::createSession(const NewSession& s) {
  const QDateTime started = s.startedUtc.isValid() ? s.startedUtc : QDateTime::currentDateTimeUtc();
  const QString sha = sha256Of(s.logPath);  // before the transaction: hashing can take seconds
  Transaction t(*this);
  if (!t.ok()) return std::nullopt;
  const std::optional<qint64> unit = unitId(s.unitSerial, QString(), QString());
  if (!unit) return std::nullopt;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(
      QStringLiteral("INSERT INTO sessions (unit_id, operator, started_utc, source, log_path, log_sha256,"
                     " path_json, settings_json, state, software_version, notes, uid, station,"
                     " station_json, software_build, limits_sha256, settings_sha256)"
                     " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
  bind(q, *unit);
  bind(q, s.operatorName);
  bind(q, isoUtc(started));
  bind(q, toString(s.source));
  bind(q, s.logPath);
  bind(q, sha);
  bind(q, s.rotationPathJson);
  bind(q, s.settingsJson);
  bind(q, toString(SessionState::Recording));
  bind(q, s.softwareVersion);
  bind(q, s.notes);
  bind(q, QUuid::createUuid().toString(QUuid::Id128));
  bind(q, station_);
  bind(q, s.stationJson);
  bind(q, s.softwareBuild);
  bind(q, s.limitsJson.isEmpty() ? QString() : sha256OfText(s.limitsJson));
  bind(q, s.settingsJson.isEmpty() ? QString() : sha256OfText(s.settingsJson));
  if (!exec(q)) return std::nullopt;
  const qint64 id = q.lastInsertId().toLongLong();
  if (!addAudit(QStringLiteral("create"), QStringLiteral("session %1").arg(id),
                QStringLiteral("unit %1, source %2").arg(s.unitSerial, toString(s.source))) ||
      !t.commit())
    return std::nullopt;
  return id;
}

bool Archive::updateSessionState(qint64 id, SessionState state) {
  Transaction t(*this);
  if (!t.ok()) return false;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(QStringLiteral("UPDATE sessions SET state = ? WHERE id = ?"));
  bind(q, toString(state));
  bind(q, id);
  if (!exec(q)) return false;
  if (q.numRowsAffected() != 1) return fail(QStringLiteral("no session %1").arg(id));
  return addAudit(QStringLiteral("state"), QStringLiteral("session %1").arg(id), toString(state)) &&
         t.commit();
}

bool Archive::finishSession(qint64 id, SessionState state, const QString& reason) {
  const std::optional<SessionRecord> s = session(id);
  if (!s) return false;
  const QString sha = sha256Of(s->logPath);  // outside the transaction: hashing can take seconds
  Transaction t(*this);
  if (!t.ok()) return false;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(QStringLiteral(
      "UPDATE sessions SET state = ?, ended_utc = ?, log_sha256 = ?, end_reason = ? WHERE id = ?"));
  bind(q, toString(state));
  bind(q, isoUtc(QDateTime::currentDateTimeUtc()));
  bind(q, sha);
  bind(q, reason);
  bind(q, id);
  if (!exec(q)) return false;
  if (q.numRowsAffected() != 1) return fail(QStringLiteral("no session %1").arg(id));
  const QString details =
      reason.isEmpty() ? toString(state) : toString(state) + QStringLiteral(": ") + reason;
  return addAudit(QStringLiteral("finish"), QStringLiteral("session %1").arg(id), details) && t.commit();
}

bool Archive::storeTemperature(qint64 id, const SessionTemperature& temperature) {
  // Not known: whatever its fields hold, the columns get NULL (the defaults' NaN).
  const SessionTemperature stored = temperature.known() ? temperature : SessionTemperature{};
  Transaction t(*this);
  if (!t.ok()) return false;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(
      QStringLiteral("UPDATE sessions SET temperature_samples = ?, temperature_mean_c = ?,"
                     " temperature_min_c = ?, temperature_max_c = ?, temperature_rate_c_per_h = ?"
                     " WHERE id = ?"));
  bind(q, static_cast<qint64>(stored.samples));
  for (const double v : {stored.mean_c, stored.min_c, stored.max_c, stored.rate_c_per_h}) bind(q, orNull(v));
  bind(q, id);
  if (!exec(q)) return false;
  if (q.numRowsAffected() != 1) return fail(QStringLiteral("no session %1").arg(id));
  const QString details = stored.known() ? QStringLiteral("mean %1 degC, min %2, max %3, rate %4 degC/h")
                                               .arg(stored.mean_c, 0, 'f', 2)
                                               .arg(stored.min_c, 0, 'f', 2)
                                               .arg(stored.max_c, 0, 'f', 2)
                                               .arg(stored.rate_c_per_h, 0, 'f', 2)
                                         : QStringLiteral("not in the log");
  return addAudit(QStringLiteral("temperature"), QStringLiteral("session %1").arg(id), details) && t.commit();
}

namespace {
const char* const kSessionColumns =
    "s.id, u.serial, s.operator, s.started_utc, s.ended_utc, s.source, s.log_path, s.log_sha256, s.path_json,"
    " s.settings_json, s.state, s.software_version, s.notes, s.end_reason, s.uid, s.station,"
    " s.temperature_samples, s.temperature_mean_c, s.temperature_min_c, s.temperature_max_c,"
    " s.temperature_rate_c_per_h, s.station_json, s.software_build, s.limits_sha256, s.settings_sha256"
    " FROM sessions s JOIN units u ON u.id = s.unit_id";

SessionRecord sessionFrom(const QSqlQuery& q) {
  SessionRecord r;
  r.id = q.value(0).toLongLong();
  r.unitSerial = q.value(1).toString();
  r.operatorName = q.value(2).toString();
  r.startedUtc = fromIso(q.value(3));
  r.endedUtc = fromIso(q.value(4));
  r.source = parse<SessionSource>(q.value(5).toString(), kSources);
  r.logPath = q.value(6).toString();
  r.logSha256 = q.value(7).toString();
  r.rotationPathJson = q.value(8).toString();
  r.settingsJson = q.value(9).toString();
  r.state = parse<SessionState>(q.value(10).toString(), kStates);
  r.softwareVersion = q.value(11).toString();
  r.notes = q.value(12).toString();
  r.endReason = q.value(13).toString();
  r.uid = q.value(14).toString();
  r.station = q.value(15).toString();
  r.temperature.samples = static_cast<std::size_t>(q.value(16).toLongLong());
  r.temperature.mean_c = orNaN(q.value(17));
  r.temperature.min_c = orNaN(q.value(18));
  r.temperature.max_c = orNaN(q.value(19));
  r.temperature.rate_c_per_h = orNaN(q.value(20));
  r.stationJson = q.value(21).toString();
  r.softwareBuild = q.value(22).toString();
  r.limitsSha256 = q.value(23).toString();
  r.settingsSha256 = q.value(24).toString();
  return r;
}

const char* const kParameterColumns =
    "p.id, p.session_id, u.serial, p.kind, p.params_json, p.created_utc, p.active FROM parameter_sets p"
    " JOIN units u ON u.id = p.unit_id";

ParameterSetRecord parameterSetFrom(const QSqlQuery& q) {
  ParameterSetRecord r;
  r.id = q.value(0).toLongLong();
  r.sessionId = q.value(1).toLongLong();
  r.unitSerial = q.value(2).toString();
  r.kind = parse<ParameterKind>(q.value(3).toString(), kKinds);
  r.paramsJson = q.value(4).toString();
  r.createdUtc = fromIso(q.value(5));
  r.active = q.value(6).toInt() != 0;
  return r;
}
}  // namespace

std::optional<SessionRecord> Archive::session(qint64 id) const {
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(QStringLiteral("SELECT ") + QLatin1String(kSessionColumns) + QStringLiteral(" WHERE s.id = ?"));
  bind(q, id);
  if (!exec(q)) return std::nullopt;
  if (!q.next()) return fail(QStringLiteral("no session %1").arg(id)), std::nullopt;
  return sessionFrom(q);
}

QList<SessionRecord> Archive::listSessions(const SessionFilter& f) const {
  return listSessions(f, std::nullopt, -1);
}

QList<SessionRecord> Archive::listSessions(const SessionFilter& f, const std::optional<SessionCursor>& after,
                                           int limit) const {
  QList<SessionRecord> out;
  // Only the conditions that filter are in the statement: "? = '' OR ..."
  // would keep the planner from the index of the unit's sessions.
  QStringList where;
  if (!f.unitSerial.isEmpty()) where << QStringLiteral("s.unit_id = (SELECT id FROM units WHERE serial = ?)");
  if (!f.text.isEmpty()) {
    QStringList any;
    for (const char* column : {"s.operator", "s.notes", "u.serial", "s.log_path", "s.station"})
      any << QStringLiteral("%1 %2 ? ESCAPE '\\'")
                 .arg(QLatin1String(column), QLatin1String(dialect_ ? dialect_->like : "LIKE"));
    where << QLatin1Char('(') + any.join(QStringLiteral(" OR ")) + QLatin1Char(')');
  }
  if (after) where << QStringLiteral("(s.started_utc < ? OR (s.started_utc = ? AND s.id < ?))");
  QString sql = QStringLiteral("SELECT ") + QLatin1String(kSessionColumns);
  if (!where.isEmpty()) sql += QStringLiteral(" WHERE ") + where.join(QStringLiteral(" AND "));
  sql += QStringLiteral(" ORDER BY s.started_utc DESC, s.id DESC");
  if (limit >= 0) sql += QStringLiteral(" LIMIT ?");
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.setForwardOnly(true);
  q.prepare(sql);
  if (!f.unitSerial.isEmpty()) bind(q, f.unitSerial);
  const QString like = likeLiteral(f.text);
  if (!f.text.isEmpty())
    for (int i = 0; i < 5; ++i) bind(q, like);
  if (after) {
    bind(q, isoUtc(after->startedUtc));
    bind(q, isoUtc(after->startedUtc));
    bind(q, after->id);
  }
  if (limit >= 0) bind(q, limit);
  if (!exec(q)) return out;
  while (q.next()) out.append(sessionFrom(q));
  return out;
}

bool Archive::deleteSession(qint64 id) {
  Transaction t(*this);
  if (!t.ok()) return false;
  const std::optional<SessionRecord> s = session(id);
  if (!s) return false;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(
      QStringLiteral("SELECT COUNT(*), COALESCE(SUM(active), 0) FROM parameter_sets WHERE session_id = ?"));
  bind(q, id);
  if (!exec(q) || !q.next()) return false;
  const qint64 sets = q.value(0).toLongLong();
  const bool hadActive = q.value(1).toLongLong() > 0;
  q.prepare(QStringLiteral("DELETE FROM sessions WHERE id = ?"));  // cascades to its sets, results, history
  bind(q, id);
  if (!exec(q)) return false;
  const QString details = QStringLiteral("unit %1, operator %2, started %3, %4 parameter set(s)%5")
                              .arg(s->unitSerial, s->operatorName, isoUtc(s->startedUtc))
                              .arg(sets)
                              .arg(hadActive ? QStringLiteral(" including the active one") : QString());
  return addAudit(QStringLiteral("delete"), QStringLiteral("session %1").arg(id), details) && t.commit();
}

std::optional<qint64> Archive::addParameterSet(qint64 sessionId, ParameterKind kind,
                                               const rinscal::ParameterSet& set, bool activate) {
  Transaction t(*this);
  if (!t.ok()) return std::nullopt;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(
      QStringLiteral("INSERT INTO parameter_sets (session_id, unit_id, kind, params_json, created_utc)"
                     " SELECT id, unit_id, ?, ?, ? FROM sessions WHERE id = ?"));
  bind(q, toString(kind));
  bind(q, QString::fromStdString(rinscal::params_to_json(set)));
  bind(q, isoUtc(QDateTime::currentDateTimeUtc()));
  bind(q, sessionId);
  if (!exec(q)) return std::nullopt;
  if (q.numRowsAffected() != 1) return fail(QStringLiteral("no session %1").arg(sessionId)), std::nullopt;
  const qint64 id = q.lastInsertId().toLongLong();
  if (!addAudit(QStringLiteral("create"), QStringLiteral("parameter_set %1").arg(id),
                QStringLiteral("session %1, %2").arg(sessionId).arg(toString(kind))))
    return std::nullopt;
  if ((activate && !activateInTransaction(id)) || !t.commit()) return std::nullopt;
  return id;
}

bool Archive::activateInTransaction(qint64 id) {
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  // Two stations activating sets of one unit at once: the second waits here
  // for the first's commit, then sees its set active and deactivates it.
  q.prepare(
      QStringLiteral("SELECT id FROM units WHERE id = (SELECT unit_id FROM parameter_sets WHERE id = ?)") +
      QLatin1String(dialect_->lockRows));
  bind(q, id);
  if (!exec(q)) return false;
  if (!q.next()) return fail(QStringLiteral("no parameter set %1").arg(id));
  // Others first: the partial unique index is checked row by row.
  q.prepare(
      QStringLiteral("UPDATE parameter_sets SET active = 0 WHERE active = 1 AND id != ? AND unit_id ="
                     " (SELECT unit_id FROM parameter_sets WHERE id = ?)"));
  bind(q, id);
  bind(q, id);
  if (!exec(q)) return false;
  const int deactivated = q.numRowsAffected();
  q.prepare(QStringLiteral("UPDATE parameter_sets SET active = 1 WHERE id = ?"));
  bind(q, id);
  if (!exec(q)) return false;
  if (q.numRowsAffected() != 1) return fail(QStringLiteral("no parameter set %1").arg(id));
  return addAudit(QStringLiteral("activate"), QStringLiteral("parameter_set %1").arg(id),
                  QStringLiteral("%1 other set(s) of the unit deactivated").arg(deactivated));
}

bool Archive::activateParameterSet(qint64 id) {
  Transaction t(*this);
  return t.ok() && activateInTransaction(id) && t.commit();
}

std::optional<ParameterSetRecord> Archive::activeParameterSet(const QString& unitSerial) const {
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(QStringLiteral("SELECT ") + QLatin1String(kParameterColumns) +
            QStringLiteral(" WHERE u.serial = ? AND p.active = 1"));
  bind(q, unitSerial);
  if (!exec(q)) return std::nullopt;
  if (!q.next())
    return fail(QStringLiteral("unit %1 has no active parameter set").arg(unitSerial)), std::nullopt;
  return parameterSetFrom(q);
}

QList<ParameterSetRecord> Archive::parameterSets(qint64 sessionId) const {
  return parameterSets(QList<qint64>{sessionId});
}

QList<ParameterSetRecord> Archive::parameterSets(const QList<qint64>& sessionIds) const {
  QList<ParameterSetRecord> out;
  lastError_.clear();  // no ids, no statement
  forEachChunk(sessionIds, [&](const QList<qint64>& ids) {
    QSqlQuery q(QSqlDatabase::database(connection_, false));
    q.setForwardOnly(true);
    q.prepare(QStringLiteral("SELECT ") + QLatin1String(kParameterColumns) +
              QStringLiteral(" WHERE p.session_id IN (%1) ORDER BY p.session_id, p.id")
                  .arg(placeholders(ids.size())));
    for (const qint64 id : ids) bind(q, id);
    if (!exec(q)) return false;
    while (q.next()) out.append(parameterSetFrom(q));
    return true;
  });
  return out;
}

std::optional<qint64> Archive::insertVerdictRow(const char* table, qint64 sessionId,
                                                const QStringList& textColumns, const QStringList& texts,
                                                bool passed, const QDateTime& createdUtc) {
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  // Table and column names are the callers' literals; every value is bound.
  q.prepare(QStringLiteral("INSERT INTO %1 (session_id, %2, verdict, created_utc) VALUES (?%3, ?, ?)")
                .arg(QLatin1String(table), textColumns.join(QStringLiteral(", ")),
                     QStringLiteral(", ?").repeated(static_cast<int>(texts.size()))));
  bind(q, sessionId);
  for (const QString& text : texts) bind(q, text);
  bind(q, passed ? QStringLiteral("pass") : QStringLiteral("fail"));
  bind(q, isoUtc(createdUtc));
  if (!exec(q)) return std::nullopt;
  return q.lastInsertId().toLongLong();
}

std::optional<qint64> Archive::insertVerdict(const char* table, const char* object, qint64 sessionId,
                                             const QStringList& textColumns, const QStringList& texts,
                                             bool passed) {
  Transaction t(*this);
  if (!t.ok()) return std::nullopt;
  const std::optional<qint64> row =
      insertVerdictRow(table, sessionId, textColumns, texts, passed, QDateTime::currentDateTimeUtc());
  if (!row) return std::nullopt;
  const qint64 id = *row;
  if (!addAudit(QStringLiteral("create"), QStringLiteral("%1 %2").arg(QLatin1String(object)).arg(id),
                QStringLiteral("session %1, %2")
                    .arg(sessionId)
                    .arg(passed ? QStringLiteral("pass") : QStringLiteral("fail"))) ||
      !t.commit())
    return std::nullopt;
  return id;
}

std::optional<qint64> Archive::storeAcceptance(qint64 sessionId, const QString& limitsJson, bool passed,
                                               const QString& perParameterJson) {
  return insertVerdict("acceptance_results", "acceptance", sessionId, kAcceptanceColumns,
                       {limitsJson, perParameterJson}, passed);
}

QList<AcceptanceRecord> Archive::acceptanceResults(qint64 sessionId) const {
  return acceptanceResults(QList<qint64>{sessionId});
}

QList<AcceptanceRecord> Archive::acceptanceResults(const QList<qint64>& sessionIds) const {
  QList<AcceptanceRecord> out;
  lastError_.clear();  // no ids, no statement
  forEachChunk(sessionIds, [&](const QList<qint64>& ids) {
    QSqlQuery q(QSqlDatabase::database(connection_, false));
    q.setForwardOnly(true);
    q.prepare(QStringLiteral("SELECT id, session_id, limits_json, verdict, parameters_json, created_utc"
                             " FROM acceptance_results WHERE session_id IN (%1) ORDER BY session_id, id")
                  .arg(placeholders(ids.size())));
    for (const qint64 id : ids) bind(q, id);
    if (!exec(q)) return false;
    while (q.next())
      out.append({q.value(0).toLongLong(), q.value(1).toLongLong(), q.value(2).toString(),
                  q.value(3).toString() == QLatin1String("pass"), q.value(4).toString(),
                  fromIso(q.value(5))});
    return true;
  });
  return out;
}

std::optional<qint64> Archive::storeVerification(qint64 sessionId, const QString& logPath, bool passed,
                                                 const QString& resultJson) {
  const QString sha = sha256Of(logPath);  // before the transaction: hashing can take seconds
  return insertVerdict("verifications", "verification", sessionId, kVerificationColumns,
                       {logPath, sha, resultJson}, passed);
}

QList<VerificationRecord> Archive::verifications(qint64 sessionId) const {
  return verifications(QList<qint64>{sessionId});
}

QList<VerificationRecord> Archive::verifications(const QList<qint64>& sessionIds) const {
  QList<VerificationRecord> out;
  lastError_.clear();  // no ids, no statement
  forEachChunk(sessionIds, [&](const QList<qint64>& ids) {
    QSqlQuery q(QSqlDatabase::database(connection_, false));
    q.setForwardOnly(true);
    q.prepare(QStringLiteral("SELECT id, session_id, log_path, log_sha256, result_json, verdict, created_utc"
                             " FROM verifications WHERE session_id IN (%1) ORDER BY session_id, id")
                  .arg(placeholders(ids.size())));
    for (const qint64 id : ids) bind(q, id);
    if (!exec(q)) return false;
    while (q.next())
      out.append({q.value(0).toLongLong(), q.value(1).toLongLong(), q.value(2).toString(),
                  q.value(3).toString(), q.value(4).toString(),
                  q.value(5).toString() == QLatin1String("pass"), fromIso(q.value(6))});
    return true;
  });
  return out;
}

bool Archive::storeHistory(qint64 sessionId, const History& h) {
  if (h.columns.isEmpty() ? !h.values.empty()
                          : h.values.size() % static_cast<std::size_t>(h.columns.size()) != 0)
    return fail(QStringLiteral("history values are not a whole number of rows"));
  for (const QString& c : h.columns)
    if (c.toUtf8().size() > 0xffff)
      return fail(QStringLiteral("history column name longer than 65535 bytes"));
  Transaction t(*this);
  if (!t.ok()) return false;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(QStringLiteral(
      "INSERT INTO convergence_history (session_id, data, points) VALUES (?, ?, ?)"
      " ON CONFLICT (session_id) DO UPDATE SET data = excluded.data, points = excluded.points"));
  bind(q, sessionId);
  bind(q, encodeHistory(h));
  bind(q, h.rows());
  return exec(q) &&
         addAudit(QStringLiteral("create"), QStringLiteral("history of session %1").arg(sessionId),
                  QStringLiteral("%1 points x %2 columns").arg(h.rows()).arg(h.columns.size())) &&
         t.commit();
}

std::optional<History> Archive::loadHistory(qint64 sessionId) const {
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(QStringLiteral("SELECT data FROM convergence_history WHERE session_id = ?"));
  bind(q, sessionId);
  if (!exec(q)) return std::nullopt;
  if (!q.next()) return fail(QStringLiteral("session %1 has no history").arg(sessionId)), std::nullopt;
  std::optional<History> h = decodeHistory(q.value(0).toByteArray());
  if (!h) fail(QStringLiteral("the history of session %1 is damaged").arg(sessionId));
  return h;
}

QList<AuditEntry> Archive::audit(int limit) const {
  QList<AuditEntry> out;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(QStringLiteral(
      "SELECT id, time_utc, who, action, object, details FROM audit ORDER BY id DESC LIMIT ?"));
  bind(q, limit);
  if (!exec(q)) return out;
  while (q.next())
    out.append({q.value(0).toLongLong(), fromIso(q.value(1)), q.value(2).toString(), q.value(3).toString(),
                q.value(4).toString(), q.value(5).toString()});
  return out;
}

}  // namespace rinscal::db
