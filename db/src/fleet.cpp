#include "rinscal/db/fleet.h"

#include "rinscal/db/unit_history.h"

#include <QHash>
#include <QSet>
#include <vector>

namespace rinscal::db {

QStringList unitModels(const QList<UnitRecord>& units) {
  QSet<QString> models;
  for (const UnitRecord& u : units) models.insert(u.model);
  QStringList out(models.begin(), models.end());
  out.sort();
  return out;
}

std::optional<ArchivedFleet> loadFleet(const Archive& archive, const std::optional<QString>& model,
                                       QString* why) {
  const QList<UnitRecord> all = archive.units();
  if (!archive.lastError().isEmpty()) return *why = archive.lastError(), std::nullopt;
  QList<UnitRecord> wanted;
  for (const UnitRecord& u : all)
    if (!model || u.model == *model) wanted.append(u);
  if (model && wanted.isEmpty()) {
    QStringList known;
    for (const QString& m : unitModels(all)) known << (m.isEmpty() ? QStringLiteral("(none)") : m);
    *why = QStringLiteral("no unit of model \"%1\"; the archive's models: %2")
               .arg(*model, known.isEmpty() ? QStringLiteral("none, it has no unit")
                                            : known.join(QStringLiteral(", ")));
    return std::nullopt;
  }
  QHash<QString, int> index;  // serial -> position in wanted
  for (int i = 0; i < wanted.size(); ++i) index.insert(wanted[i].serial, i);
  const auto n = static_cast<std::size_t>(wanted.size());
  std::vector<std::optional<SessionRecord>> found(n);
  std::vector<ParameterSet> estimates(n);
  int missing = wanted.size();
  // A page of 500, the ids one statement binds (Archive's chunks).
  constexpr int kPage = 500;
  std::optional<SessionCursor> cursor;
  while (missing > 0) {
    const QList<SessionRecord> page = archive.listSessions({}, cursor, kPage);
    if (!archive.lastError().isEmpty()) return *why = archive.lastError(), std::nullopt;
    if (page.isEmpty()) break;
    cursor = SessionCursor{page.last().startedUtc, page.last().id};
    QList<qint64> ids;
    for (const SessionRecord& s : page) {
      const auto u = index.constFind(s.unitSerial);
      if (s.state != SessionState::Recording && u != index.cend() && !found[static_cast<std::size_t>(*u)])
        ids << s.id;
    }
    QHash<qint64, bool> passed;  // the last verdict of each session
    for (const AcceptanceRecord& a : archive.acceptanceResults(ids)) passed.insert(a.sessionId, a.passed);
    if (!archive.lastError().isEmpty()) return *why = archive.lastError(), std::nullopt;
    QList<qint64> accepted;
    for (qint64 id : ids)
      if (passed.value(id, false)) accepted << id;
    QHash<qint64, ParameterSetRecord> sets;  // the last estimate of each session
    for (const ParameterSetRecord& p : archive.parameterSets(accepted))
      if (p.kind == ParameterKind::Estimate) sets.insert(p.sessionId, p);
    if (!archive.lastError().isEmpty()) return *why = archive.lastError(), std::nullopt;
    for (const SessionRecord& s : page) {  // newest first: the first found of a unit is its latest
      const auto set = sets.constFind(s.id);
      if (set == sets.cend()) continue;
      const auto u = static_cast<std::size_t>(index.value(s.unitSerial));
      if (found[u]) continue;
      std::optional<ParameterSet> estimate = storedEstimate(*set, why);
      if (!estimate) return std::nullopt;
      if (!estimate->sigma) continue;
      estimates[u] = std::move(*estimate);
      found[u] = s;
      --missing;
    }
    if (page.size() < kPage) break;
  }
  ArchivedFleet out;
  std::vector<FleetUnit> units;
  for (std::size_t i = 0; i < n; ++i) {
    const UnitRecord& u = wanted[static_cast<int>(i)];
    if (!found[i]) {
      out.uncounted.append(u);
      continue;
    }
    out.units.append(u);
    out.sessions.append(*found[i]);
    units.push_back({u.serial.toStdString(), estimates[i]});
  }
  out.fleet = fleet_summary(std::move(units));
  return out;
}

}  // namespace rinscal::db
