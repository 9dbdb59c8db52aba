#include <gtest/gtest.h>

#include <QRegularExpression>

#include "rinscal/db/sqlite_info.h"

TEST(SqliteInfo, ReportsTheSqliteVersionBehindQtSql) {
  const QString v = rinscal::db::sqliteVersion();
  EXPECT_TRUE(QRegularExpression(QStringLiteral("^3\\.\\d+\\.\\d+$")).match(v).hasMatch()) << v.toStdString();
}
