#include <gtest/gtest.h>

#include <QByteArray>
#include <QCryptographicHash>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <optional>

#include "qt_print.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/provenance.h"
#include "rinscal/db/sha256.h"
#include "rinscal/version.h"

using namespace rinscal::db;

namespace {

void writeFile(const QString& path, const QByteArray& data) {
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  ASSERT_EQ(f.write(data), data.size());
}

// Sets $USER (nullopt: unsets it) for the scope, and puts it back after.
class UserScope {
 public:
  explicit UserScope(const std::optional<QByteArray>& user)
      : had_(qEnvironmentVariableIsSet("USER")), old_(qgetenv("USER")) {
    if (user)
      qputenv("USER", *user);
    else
      qunsetenv("USER");
  }
  ~UserScope() {
    if (had_)
      qputenv("USER", old_);
    else
      qunsetenv("USER");
  }

 private:
  bool had_;
  QByteArray old_;
};

}  // namespace

TEST(Sha256, KnownDigestsInLowerCaseHex) {
  QTemporaryDir dir;
  const QString abc = dir.filePath(QStringLiteral("abc")), empty = dir.filePath(QStringLiteral("empty"));
  writeFile(abc, "abc");
  writeFile(empty, {});
  // FIPS 180-2, appendix B.1, and the digest of no bytes.
  EXPECT_EQ(sha256Of(abc),
            QStringLiteral("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
  EXPECT_EQ(sha256Of(empty),
            QStringLiteral("e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"));
}

TEST(Sha256, AFileOfManyBlocksHashesAsItsBytes) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("log.rlog"));
  QByteArray data(3 * 1024 * 1024 + 7, '\0');
  for (int i = 0; i < data.size(); ++i) data[i] = static_cast<char>((i * 131 + i / 4096) & 0xff);
  writeFile(path, data);
  EXPECT_EQ(sha256Of(path),
            QString::fromLatin1(QCryptographicHash::hash(data, QCryptographicHash::Sha256).toHex()));
}

TEST(Sha256, AFileThatCannotBeReadHasNone) {
  QTemporaryDir dir;
  EXPECT_EQ(sha256Of(dir.filePath(QStringLiteral("missing"))), QString());
  EXPECT_EQ(sha256Of(dir.path()), QString());  // a folder
  // No name, as for a simulated session: nothing, and no Qt warning on stderr.
  static int warnings = 0;
  const QtMessageHandler previous = qInstallMessageHandler(
      [](QtMsgType type, const QMessageLogContext&, const QString&) { warnings += type == QtWarningMsg; });
  EXPECT_EQ(sha256Of(QString()), QString());
  qInstallMessageHandler(previous);
  EXPECT_EQ(warnings, 0);
}

TEST(Provenance, TheLoginNameIsUserElseUnknown) {
  {
    const UserScope user(QByteArray("li"));
    EXPECT_EQ(loginName(), QStringLiteral("li"));
  }
  {
    const UserScope user(QByteArray(""));
    EXPECT_EQ(loginName(), QStringLiteral("unknown"));
  }
  {
    const UserScope user(std::nullopt);
    EXPECT_EQ(loginName(), QStringLiteral("unknown"));
  }
}

TEST(Provenance, TheAuditTrailNamesTheLoginNameUnlessAnActorIsSet) {
  QTemporaryDir dir;
  for (const auto& [user, who] : {std::pair{QByteArray("qe-wu"), QStringLiteral("qe-wu")},
                                  std::pair{QByteArray(""), QStringLiteral("unknown")}}) {
    const UserScope scope(user);
    Archive a;
    ASSERT_EQ(a.open(dir.filePath(QStringLiteral("a.sqlite"))), QString());
    ASSERT_TRUE(a.ensureUnit(QStringLiteral("RINS-") + who));
    EXPECT_EQ(a.audit(1).value(0).who, who);
    a.setActor(QStringLiteral("li"));
    ASSERT_TRUE(a.ensureUnit(QStringLiteral("RINS-2-") + who));
    EXPECT_EQ(a.audit(1).value(0).who, QStringLiteral("li"));
  }
}

TEST(Provenance, TheSoftwareVersionNamesTheReleaseAndTheRevision) {
  const QString v = softwareVersion();
  EXPECT_TRUE(v.startsWith(QString::fromLatin1(rinscal::kVersion) + QStringLiteral(" ("))) << v.toStdString();
  EXPECT_TRUE(v.endsWith(QString::fromLatin1(rinscal::kGitRevision) + QLatin1Char(')'))) << v.toStdString();
  EXPECT_TRUE(QRegularExpression(QStringLiteral("^\\d+\\.\\d+\\.\\d+ \\(.+\\)$")).match(v).hasMatch())
      << v.toStdString();
}
