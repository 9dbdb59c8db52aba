#include "rinscal/db/provenance.h"

#include "rinscal/version.h"

namespace rinscal::db {

QString loginName() {
  const QString user = qEnvironmentVariable("USER");
  return user.isEmpty() ? QStringLiteral("unknown") : user;
}

QString softwareVersion() {
  return QStringLiteral("%1 (%2)").arg(QString::fromLatin1(kVersion), QString::fromLatin1(kGitRevision));
}

QString softwareBuild() { return QString::fromLatin1(kBuild); }

}  // namespace rinscal::db
