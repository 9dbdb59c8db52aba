// Where an archive is: the text of --db parsed into an ArchiveLocation.

#include <QRegularExpression>
#include <QUrl>
#include <QUrlQuery>

#include "rinscal/db/archive.h"

namespace rinscal::db {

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

}  // namespace rinscal::db
