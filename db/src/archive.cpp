#include "rinscal/db/archive.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QSysInfo>
#include <QUrl>
#include <QUrlQuery>
#include <QUuid>
#include <QVariant>
#include <QtEndian>
#include <atomic>
#include <cstring>

#include "dialect.h"

namespace rinscal::db {
namespace {

// Each step moves the schema from version i to i + 1 (index i); append, never
// edit. The tokens in braces are the dialect's (Dialect::expand): for SQLite
// they give the statements as released.
const QList<QStringList>& migrations() {
  static const QList<QStringList> steps = {
      // 1: base tables.
      {QStringLiteral("CREATE TABLE units ("
                      " id {id},"
                      " serial TEXT NOT NULL UNIQUE,"
                      " model TEXT NOT NULL DEFAULT '',"
                      " notes TEXT NOT NULL DEFAULT '')"),
       QStringLiteral("CREATE TABLE sessions ("
                      " id {id},"
                      " unit_id INTEGER NOT NULL REFERENCES units(id),"
                      " operator TEXT NOT NULL,"
                      " started_utc TEXT NOT NULL,"
                      " ended_utc TEXT,"
                      " source TEXT NOT NULL CHECK (source IN ('device', 'log', 'simulation')),"
                      " log_path TEXT NOT NULL DEFAULT '',"
                      " log_sha256 TEXT NOT NULL DEFAULT '',"
                      " path_json TEXT NOT NULL DEFAULT '',"
                      " settings_json TEXT NOT NULL DEFAULT '',"
                      " state TEXT NOT NULL CHECK (state IN ('recording', 'complete', 'aborted', 'failed')),"
                      " software_version TEXT NOT NULL DEFAULT '',"
                      " notes TEXT NOT NULL DEFAULT '')"),
       QStringLiteral("CREATE TABLE parameter_sets ("
                      " id {id},"
                      " session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,"
                      " kind TEXT NOT NULL CHECK (kind IN ('estimate', 'reference', 'truth', 'imported')),"
                      " params_json TEXT NOT NULL,"
                      " created_utc TEXT NOT NULL,"
                      " active INTEGER NOT NULL DEFAULT 0 CHECK (active IN (0, 1)))"),
       QStringLiteral("CREATE TABLE acceptance_results ("
                      " id {id},"
                      " session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,"
                      " limits_json TEXT NOT NULL,"
                      " verdict TEXT NOT NULL CHECK (verdict IN ('pass', 'fail')),"
                      " parameters_json TEXT NOT NULL,"
                      " created_utc TEXT NOT NULL)"),
       QStringLiteral("CREATE TABLE convergence_history ("
                      " session_id INTEGER PRIMARY KEY REFERENCES sessions(id) ON DELETE CASCADE,"
                      " data {blob} NOT NULL,"
                      " points INTEGER NOT NULL)")},
      // 2: the audit trail, and "one active parameter set per unit" enforced by
      // the database: parameter sets get their unit (filled from the session),
      // duplicates left by version 1 keep only the newest active, and a partial
      // unique index forbids two. Plus the index the archive browser sorts by.
      {QStringLiteral("CREATE TABLE audit ("
                      " id {id},"
                      " time_utc TEXT NOT NULL,"
                      " who TEXT NOT NULL,"
                      " action TEXT NOT NULL,"
                      " object TEXT NOT NULL,"
                      " details TEXT NOT NULL DEFAULT '')"),
       QStringLiteral("ALTER TABLE parameter_sets ADD COLUMN unit_id INTEGER REFERENCES units(id)"),
       QStringLiteral("UPDATE parameter_sets SET unit_id ="
                      " (SELECT unit_id FROM sessions WHERE sessions.id = parameter_sets.session_id)"),
       QStringLiteral("UPDATE parameter_sets SET active = 0 WHERE active = 1 AND id NOT IN"
                      " (SELECT MAX(id) FROM parameter_sets WHERE active = 1 GROUP BY unit_id)"),
       QStringLiteral(
           "CREATE UNIQUE INDEX parameter_sets_one_active ON parameter_sets(unit_id) WHERE active = 1"),
       QStringLiteral("CREATE INDEX parameter_sets_by_session ON parameter_sets(session_id)"),
       QStringLiteral("CREATE INDEX sessions_by_unit ON sessions(unit_id, started_utc)"),
       QStringLiteral("INSERT INTO audit (time_utc, who, action, object, details)"
                      " VALUES ({now}, 'rinscal', 'migrate', 'schema 2',"
                      " 'audit trail added; one active parameter set per unit enforced')")},
      // 3: why a session ended aborted or failed (a full disk, a lost unit, a
      // cancel), so the archive shows it with the session.
      {QStringLiteral("ALTER TABLE sessions ADD COLUMN end_reason TEXT NOT NULL DEFAULT ''"),
       QStringLiteral("INSERT INTO audit (time_utc, who, action, object, details)"
                      " VALUES ({now}, 'rinscal', 'migrate', 'schema 3',"
                      " 'sessions keep the reason they ended')")},
      // 4: verifications by free inertial navigation, each kept with the
      // session whose parameters it navigated with.
      {QStringLiteral("CREATE TABLE verifications ("
                      " id {id},"
                      " session_id INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,"
                      " log_path TEXT NOT NULL DEFAULT '',"
                      " log_sha256 TEXT NOT NULL DEFAULT '',"
                      " result_json TEXT NOT NULL,"
                      " verdict TEXT NOT NULL CHECK (verdict IN ('pass', 'fail')),"
                      " created_utc TEXT NOT NULL)"),
       QStringLiteral("CREATE INDEX verifications_by_session ON verifications(session_id)"),
       QStringLiteral("INSERT INTO audit (time_utc, who, action, object, details)"
                      " VALUES ({now}, 'rinscal', 'migrate', 'schema 4',"
                      " 'verifications by free navigation')")},
      // 5: sessions copied between archives (a station's file and the lab's
      // server) keep one identity, and name the station that recorded them.
      {QStringLiteral("ALTER TABLE sessions ADD COLUMN uid TEXT NOT NULL DEFAULT ''"),
       QStringLiteral("ALTER TABLE sessions ADD COLUMN station TEXT NOT NULL DEFAULT ''"),
       QStringLiteral("UPDATE sessions SET uid = {uid}"),
       QStringLiteral("CREATE UNIQUE INDEX sessions_by_uid ON sessions(uid)"),
       QStringLiteral("INSERT INTO audit (time_utc, who, action, object, details)"
                      " VALUES ({now}, 'rinscal', 'migrate', 'schema 5',"
                      " 'sessions get a unique id and the station that recorded them')")}};
  return steps;
}
static_assert(Archive::kSchemaVersion == 5, "add the migration step to migrations()");

std::atomic<int> g_connections{0};

QString isoUtc(const QDateTime& t) { return t.toUTC().toString(Qt::ISODateWithMs); }
QDateTime fromIso(const QVariant& v) {
  if (v.isNull()) return {};
  return QDateTime::fromString(v.toString(), Qt::ISODateWithMs).toUTC();  // stored with a Z suffix
}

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

// SHA-256 of a file in lower-case hex; empty when it cannot be read.
QString fileSha256(const QString& path) {
  QFile f(path);
  if (path.isEmpty() || !f.open(QIODevice::ReadOnly)) return {};
  QCryptographicHash hash(QCryptographicHash::Sha256);
  if (!hash.addData(&f)) return {};
  return QString::fromLatin1(hash.result().toHex());
}

// LIKE pattern for a literal substring: %, _ and the escape character itself escaped.
QString likeLiteral(QString s) {
  s.replace(QLatin1Char('\\'), QLatin1String("\\\\"));
  s.replace(QLatin1Char('%'), QLatin1String("\\%"));
  s.replace(QLatin1Char('_'), QLatin1String("\\_"));
  return QLatin1Char('%') + s + QLatin1Char('%');
}

// Values are always bound, never spliced into SQL. Qt binds a null QString as
// SQL NULL; the text columns are NOT NULL, so a null string goes in as "".
template <class T>
void bind(QSqlQuery& q, const T& value) {
  q.addBindValue(value);
}
void bind(QSqlQuery& q, const QString& text) {
  q.addBindValue(text.isNull() ? QString::fromLatin1("") : text);
}

constexpr char kHistoryMagic[4] = {'R', 'C', 'H', '1'};

template <class T>
void appendLe(QByteArray& out, T v) {
  char b[sizeof(T)];
  qToLittleEndian(v, b);
  out.append(b, sizeof b);
}

QByteArray encodeHistory(const History& h) {
  QByteArray raw(kHistoryMagic, sizeof kHistoryMagic);
  appendLe<quint32>(raw, static_cast<quint32>(h.rows()));
  appendLe<quint32>(raw, static_cast<quint32>(h.columns.size()));
  for (const QString& c : h.columns) {
    const QByteArray utf8 = c.toUtf8();
    appendLe<quint16>(raw, static_cast<quint16>(utf8.size()));
    raw.append(utf8);
  }
  for (double x : h.values) {
    quint64 bits;
    std::memcpy(&bits, &x, sizeof bits);
    appendLe<quint64>(raw, bits);
  }
  return qCompress(raw);
}

std::optional<History> decodeHistory(const QByteArray& blob) {
  const QByteArray raw = qUncompress(blob);
  const char* p = raw.constData();
  const char* end = p + raw.size();
  if (raw.size() < 12 || std::memcmp(p, kHistoryMagic, sizeof kHistoryMagic) != 0) return std::nullopt;
  const quint32 rows = qFromLittleEndian<quint32>(p + 4);
  const quint32 cols = qFromLittleEndian<quint32>(p + 8);
  p += 12;
  History h;
  for (quint32 c = 0; c < cols; ++c) {
    if (end - p < 2) return std::nullopt;
    const quint16 n = qFromLittleEndian<quint16>(p);
    p += 2;
    if (end - p < n) return std::nullopt;
    h.columns.append(QString::fromUtf8(p, n));
    p += n;
  }
  if (static_cast<quint64>(end - p) != quint64{rows} * cols * 8) return std::nullopt;
  h.values.resize(std::size_t{rows} * cols);
  for (double& x : h.values) {
    const quint64 bits = qFromLittleEndian<quint64>(p);
    std::memcpy(&x, &bits, sizeof x);
    p += 8;
  }
  return h;
}

// Checks an existing file on a read-only connection so that a refused file
// stays byte-identical: SQLite header, PRAGMA quick_check, schema version.
QString checkExisting(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return path + QStringLiteral(": cannot read: ") + f.errorString();
  const QByteArray head = f.read(16);
  f.close();
  if (head.isEmpty()) return {};  // an empty file is an empty database
  if (head != QByteArray("SQLite format 3\0", 16))
    return path + QStringLiteral(": not an SQLite database (no SQLite header); the file was left unchanged");
  const QString name = QStringLiteral("rinscal-archive-check-%1").arg(g_connections.fetch_add(1));
  QString error;
  {
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
    db.setDatabaseName(path);
    db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY;QSQLITE_BUSY_TIMEOUT=%1").arg(kLockTimeoutMs));
    if (!db.open()) {
      error = path + QStringLiteral(": cannot open: ") + db.lastError().text();
    } else {
      QSqlQuery q(db);
      if (!q.exec(QStringLiteral("PRAGMA quick_check")) || !q.next()) {
        error = path + QStringLiteral(": damaged or not an archive (") + q.lastError().text() +
                QStringLiteral("); the file was left unchanged");
      } else if (q.value(0).toString() != QLatin1String("ok")) {
        error = path + QStringLiteral(": damaged (quick_check: ") + q.value(0).toString() +
                QStringLiteral("); the file was left unchanged");
      } else if (!q.exec(QStringLiteral("PRAGMA user_version")) || !q.next()) {
        error = path + QStringLiteral(": cannot read the schema version: ") + q.lastError().text();
      } else {
        const int version = q.value(0).toInt();
        if (version > Archive::kSchemaVersion)
          error = path + QStringLiteral(
                             ": archive schema version %1 is newer than this program's (%2); "
                             "open it with a newer RINScal. The file was left unchanged.")
                             .arg(version)
                             .arg(Archive::kSchemaVersion);
      }
    }
    db.close();
  }
  QSqlDatabase::removeDatabase(name);
  return error;
}

}  // namespace

QString toString(SessionSource s) { return name(s, kSources); }
QString toString(SessionState s) { return name(s, kStates); }
QString toString(ParameterKind k) { return name(k, kKinds); }

std::optional<ArchiveLocation> parseArchiveLocation(const QString& text, QString* why) {
  ArchiveLocation l;
  static const QRegularExpression scheme(QStringLiteral("^([A-Za-z][A-Za-z0-9+.-]+):"));
  const QRegularExpressionMatch m = scheme.match(text);
  if (!m.hasMatch()) {
    if (text.isEmpty()) return *why = QStringLiteral("no archive named"), std::nullopt;
    l.file = text;
    return l;
  }
  const QString usage = QStringLiteral(
      "an archive is an SQLite file or postgresql://USER@HOST:PORT/DBNAME[?host=/socket/dir&sslmode=MODE]");
  const QString name = m.captured(1).toLower();
  if (name != QLatin1String("postgresql") && name != QLatin1String("postgres"))
    return *why = text + QStringLiteral(": unknown archive scheme \"") + m.captured(1) +
                  QStringLiteral(":\"; ") + usage,
           std::nullopt;
  const QUrl url(text, QUrl::StrictMode);
  if (!text.startsWith(m.captured(0) + QStringLiteral("//")) || !url.isValid())
    return *why = text + QStringLiteral(": not a valid archive URL; ") + usage, std::nullopt;
  if (!url.password().isEmpty()) {
    QUrl shown = url;
    shown.setPassword({});
    return *why = shown.toString() + QStringLiteral(
                                         ": a password in the URL is not taken (it would show in process"
                                         " lists and logs); give it by PGPASSWORD or the password file"
                                         " (~/.pgpass, PGPASSFILE)"),
           std::nullopt;
  }
  l.server = true;
  l.host = url.host();
  l.user = url.userName();
  l.port = url.port(0);
  l.database = url.path().mid(1);
  if (l.database.isEmpty() || l.database.contains(QLatin1Char('/')))
    return *why = text + QStringLiteral(": names no database (…/DBNAME); ") + usage, std::nullopt;
  const QList<QPair<QString, QString>> items = QUrlQuery(url).queryItems(QUrl::FullyDecoded);
  for (const auto& [key, value] : items) {
    if (key == QLatin1String("host")) {
      l.host = value;
    } else if (key == QLatin1String("sslmode")) {
      static const QStringList modes = {QStringLiteral("disable"),   QStringLiteral("allow"),
                                        QStringLiteral("prefer"),    QStringLiteral("require"),
                                        QStringLiteral("verify-ca"), QStringLiteral("verify-full")};
      if (!modes.contains(value))
        return *why = text + QStringLiteral(": sslmode \"") + value + QStringLiteral("\" is not one of ") +
                      modes.join(QStringLiteral(", ")),
               std::nullopt;
      l.sslmode = value;
    } else {
      return *why = text + QStringLiteral(": unknown parameter \"") + key +
                    QStringLiteral("\" (host and sslmode are understood)"),
             std::nullopt;
    }
  }
  return l;
}

rinscal::ParameterSet ParameterSetRecord::parameters() const {
  return rinscal::params_from_json(paramsJson.toStdString());
}

// Everything between the constructor and commit() is written whole or not at
// all. SQLite's BEGIN IMMEDIATE takes the write lock up front (waiting up to
// the busy timeout), so a transaction never fails half-way on a lock upgrade.
class Archive::Transaction {
 public:
  explicit Transaction(const Archive& a) : a_(a), q_(QSqlDatabase::database(a.connection_, false)) {
    if (!a.dialect_) {
      a_.fail(QStringLiteral("the archive is not open"));
      return;
    }
    ok_ = q_.exec(QString::fromLatin1(a.dialect_->begin));
    if (!ok_) a_.failWith(q_.lastError(), a_.path_ + QStringLiteral(": cannot start a transaction: "));
  }
  ~Transaction() {
    if (ok_ && !done_) q_.exec(QStringLiteral("ROLLBACK"));
  }
  bool ok() const { return ok_; }
  bool commit() {
    done_ = true;
    if (q_.exec(QStringLiteral("COMMIT"))) return true;
    a_.failWith(q_.lastError(), QStringLiteral("commit failed: "));
    q_.exec(QStringLiteral("ROLLBACK"));
    return false;
  }

 private:
  const Archive& a_;
  QSqlQuery q_;
  bool ok_ = false;
  bool done_ = false;
};

Archive::Archive()
    : actor_(qEnvironmentVariable("USER", QStringLiteral("unknown"))),
      station_(QSysInfo::machineHostName()) {}

Archive::~Archive() { close(); }

QString Archive::defaultPath() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/archive.sqlite");
}

QString Archive::recordingsFolder() const {
  if (isServer())
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recordings");
  return QFileInfo(path_).absolutePath() + QStringLiteral("/recordings");
}

bool Archive::isOpen() const {
  return !connection_.isEmpty() && QSqlDatabase::database(connection_, false).isOpen();
}

void Archive::close() {
  if (connection_.isEmpty()) return;
  if (QSqlDatabase::contains(connection_)) {
    {
      QSqlDatabase db = QSqlDatabase::database(connection_, false);
      db.close();
    }
    QSqlDatabase::removeDatabase(connection_);
  }
  connection_.clear();
  path_.clear();
  dialect_ = nullptr;
}

bool Archive::fail(const QString& message) const {
  lastError_ = message;
  return false;
}

bool Archive::failWith(const QSqlError& e, const QString& context) const {
  if (dialect_ && e.nativeErrorCode() == QLatin1String(dialect_->lockTimeoutCode))
    return fail(path_ + QStringLiteral(": the archive is locked by another program (its write transaction "
                                       "outlasted the %1 s wait); nothing was written")
                            .arg(kLockTimeoutMs / 1000));
  // A lost server answers no statement; the transaction it was in is gone
  // with the connection, so nothing of it was written.
  if (isServer() && !QSqlQuery(QSqlDatabase::database(connection_, false)).exec(QStringLiteral("SELECT 1")))
    return fail(path_ + QStringLiteral(": the connection to the archive server was lost (") +
                e.text().simplified() + QStringLiteral("); nothing of this change was written"));
  return fail(context + e.text());
}

bool Archive::exec(QSqlQuery& q) const {
  if (!q.exec()) return failWith(q.lastError(), {});
  lastError_.clear();  // every call runs a statement, so a call that succeeds leaves no stale error
  return true;
}

QString Archive::open(const QString& location) {
  close();
  lastError_.clear();
  QString why;
  const std::optional<ArchiveLocation> l = parseArchiveLocation(location, &why);
  if (!l) return lastError_ = why;
  const Dialect& dialect = l->server ? kPostgreSql : kSqlite;
  if (!QSqlDatabase::isDriverAvailable(QLatin1String(dialect.driver)))
    return lastError_ = location + QStringLiteral(": the Qt SQL driver %1 is not installed (Debian: %2)")
                                       .arg(QLatin1String(dialect.driver),
                                            l->server ? QStringLiteral("libqt5sql5-psql, libqt6sql6-psql")
                                                      : QStringLiteral("libqt5sql5-sqlite"));
  connection_ = QStringLiteral("rinscal-archive-%1").arg(g_connections.fetch_add(1));
  dialect_ = &dialect;
  location_ = *l;
  path_ = location;
  QString err = l->server ? openServer(*l) : openFile(location);
  if (err.isEmpty()) {
    QSqlQuery q(QSqlDatabase::database(connection_, false));
    for (const QString& statement : dialect.setup) {
      if (!q.exec(statement)) {
        err =
            location + QStringLiteral(": ") + statement + QStringLiteral(" failed: ") + q.lastError().text();
        break;
      }
    }
  }
  if (err.isEmpty() && !l->server) {
    QSqlQuery q(QSqlDatabase::database(connection_, false));
    if (q.exec(QStringLiteral("PRAGMA journal_mode")) && q.next() &&
        q.value(0).toString() != QLatin1String("wal"))
      err = location + QStringLiteral(": cannot switch to WAL journal mode");
  }  // the query is gone before the migration: SQLite refuses to commit while a statement is still reading
  if (err.isEmpty()) {
    const QString migrated = migrate();
    if (!migrated.isEmpty()) err = location + QStringLiteral(": ") + migrated;
  }
  if (!err.isEmpty()) {
    close();
    return lastError_ = err;
  }
  lastError_.clear();
  return {};
}

QString Archive::openFile(const QString& path) {
  if (QFileInfo::exists(path)) {
    // Without any write permission bit the file is meant to be read only;
    // honoured even for root, whom the file system would let write.
    constexpr QFileDevice::Permissions kWrite =
        QFileDevice::WriteOwner | QFileDevice::WriteGroup |
        QFileDevice::WriteOther;  // mode bits; WriteUser asks access()
    if (!(QFileInfo(path).permissions() & kWrite))
      return path + QStringLiteral(": the archive file is read-only; nothing was changed");
    const QString refused = checkExisting(path);
    if (!refused.isEmpty()) return refused;
  } else if (!QDir().mkpath(QFileInfo(path).absolutePath())) {
    return path + QStringLiteral(": cannot create its folder");
  }
  QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), connection_);
  db.setDatabaseName(path);
  db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(kLockTimeoutMs));
  if (!db.open()) return path + QStringLiteral(": cannot open: ") + db.lastError().text();
  return {};
}

QString Archive::openServer(const ArchiveLocation& l) {
  QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), connection_);
  db.setHostName(l.host);
  if (l.port > 0) db.setPort(l.port);
  db.setDatabaseName(l.database);
  db.setUserName(l.user);
  // No password: libpq reads PGPASSWORD or the password file itself. A server
  // that does not answer is reported in seconds, not after TCP's minutes.
  QString options = QStringLiteral("connect_timeout=10");
  if (!l.sslmode.isEmpty()) options += QStringLiteral(";sslmode=") + l.sslmode;
  db.setConnectOptions(options);
  if (!db.open())
    return path_ + QStringLiteral(": cannot connect to the archive server: ") +
           db.lastError().text().simplified();
  return {};
}

QString Archive::migrate() {
  // Up to date is the common case: see that without taking the write lock.
  if (schemaVersion() == kSchemaVersion) return {};
  QSqlDatabase db = QSqlDatabase::database(connection_, false);
  QSqlQuery q(db);
  for (;;) {
    // The version is read again inside the write transaction: another program
    // may have migrated the archive since the check.
    Transaction t(*this);
    if (!t.ok()) return lastError_;
    for (const QString& statement : dialect_->migrationLock)
      if (!q.exec(statement)) return QStringLiteral("cannot lock the schema: ") + q.lastError().text();
    if (!q.exec(QString::fromLatin1(dialect_->readVersion)) || !q.next())
      return QStringLiteral("cannot read the schema version: ") + q.lastError().text();
    const int version = q.value(0).toInt();
    q.finish();
    if (version > kSchemaVersion)
      return QStringLiteral("archive schema version %1 is newer than this program's (%2)")
          .arg(version)
          .arg(kSchemaVersion);
    if (version == kSchemaVersion) return {};
    for (const QString& statement : migrations()[version])
      if (!q.exec(dialect_->expand(statement)))
        return QStringLiteral("migration to schema version %1 failed: %2")
            .arg(version + 1)
            .arg(q.lastError().text());
    if (!q.exec(QString::fromLatin1(dialect_->writeVersion).arg(version + 1)))
      return QStringLiteral("cannot set the schema version: ") + q.lastError().text();
    if (!t.commit()) return lastError_;
  }
}

int Archive::schemaVersion() const {
  if (!dialect_) return -1;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  return q.exec(QString::fromLatin1(dialect_->readVersion)) && q.next() ? q.value(0).toInt() : -1;
}

QString Archive::integrityCheck() const {
  if (!dialect_) return QStringLiteral("the archive is not open");
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  if (!q.exec(QString::fromLatin1(dialect_->integrityCheck))) return q.lastError().text();
  QStringList lines;
  while (q.next()) lines << q.value(0).toString();
  return lines.join(QLatin1Char('\n'));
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
  const QString sha = fileSha256(s.logPath);  // before the transaction: hashing can take seconds
  Transaction t(*this);
  if (!t.ok()) return std::nullopt;
  const std::optional<qint64> unit = unitId(s.unitSerial, QString(), QString());
  if (!unit) return std::nullopt;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(
      QStringLiteral("INSERT INTO sessions (unit_id, operator, started_utc, source, log_path, log_sha256,"
                     " path_json, settings_json, state, software_version, notes, uid, station)"
                     " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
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
  const QString sha = fileSha256(s->logPath);  // outside the transaction: hashing can take seconds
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

namespace {
const char* const kSessionColumns =
    "s.id, u.serial, s.operator, s.started_utc, s.ended_utc, s.source, s.log_path, s.log_sha256, s.path_json,"
    " s.settings_json, s.state, s.software_version, s.notes, s.end_reason, s.uid, s.station"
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
  QList<SessionRecord> out;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(QStringLiteral("SELECT ") + QLatin1String(kSessionColumns) +
            QStringLiteral(" WHERE (? = '' OR u.serial = ?) AND (? = '' OR s.operator %1 ? ESCAPE '\\'"
                           " OR s.notes %1 ? ESCAPE '\\' OR u.serial %1 ? ESCAPE '\\'"
                           " OR s.log_path %1 ? ESCAPE '\\' OR s.station %1 ? ESCAPE '\\')"
                           " ORDER BY s.started_utc DESC, s.id DESC")
                .arg(QLatin1String(dialect_ ? dialect_->like : "LIKE")));
  const QString like = likeLiteral(f.text);
  bind(q, f.unitSerial);
  bind(q, f.unitSerial);
  bind(q, f.text);
  for (int i = 0; i < 5; ++i) bind(q, like);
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
  QList<ParameterSetRecord> out;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(QStringLiteral("SELECT ") + QLatin1String(kParameterColumns) +
            QStringLiteral(" WHERE p.session_id = ? ORDER BY p.id"));
  bind(q, sessionId);
  if (!exec(q)) return out;
  while (q.next()) out.append(parameterSetFrom(q));
  return out;
}

namespace {
const QStringList kAcceptanceColumns = {QStringLiteral("limits_json"), QStringLiteral("parameters_json")};
const QStringList kVerificationColumns = {QStringLiteral("log_path"), QStringLiteral("log_sha256"),
                                          QStringLiteral("result_json")};
}  // namespace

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
  QList<AcceptanceRecord> out;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(
      QStringLiteral("SELECT id, session_id, limits_json, verdict, parameters_json, created_utc"
                     " FROM acceptance_results WHERE session_id = ? ORDER BY id"));
  bind(q, sessionId);
  if (!exec(q)) return out;
  while (q.next())
    out.append({q.value(0).toLongLong(), q.value(1).toLongLong(), q.value(2).toString(),
                q.value(3).toString() == QLatin1String("pass"), q.value(4).toString(), fromIso(q.value(5))});
  return out;
}

std::optional<qint64> Archive::storeVerification(qint64 sessionId, const QString& logPath, bool passed,
                                                 const QString& resultJson) {
  const QString sha = fileSha256(logPath);  // before the transaction: hashing can take seconds
  return insertVerdict("verifications", "verification", sessionId, kVerificationColumns,
                       {logPath, sha, resultJson}, passed);
}

QList<VerificationRecord> Archive::verifications(qint64 sessionId) const {
  QList<VerificationRecord> out;
  QSqlQuery q(QSqlDatabase::database(connection_, false));
  q.prepare(
      QStringLiteral("SELECT id, session_id, log_path, log_sha256, result_json, verdict, created_utc"
                     " FROM verifications WHERE session_id = ? ORDER BY id"));
  bind(q, sessionId);
  if (!exec(q)) return out;
  while (q.next())
    out.append({q.value(0).toLongLong(), q.value(1).toLongLong(), q.value(2).toString(),
                q.value(3).toString(), q.value(4).toString(), q.value(5).toString() == QLatin1String("pass"),
                fromIso(q.value(6))});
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
      " station) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) ON CONFLICT (uid) DO NOTHING"));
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
