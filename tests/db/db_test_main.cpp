// GoogleTest main for the db tests: Qt SQL needs a QCoreApplication (plugin
// paths for the QSQLITE driver, thread adoption).
#include <gtest/gtest.h>

#include <QCoreApplication>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("rinscal-test"));
  return RUN_ALL_TESTS();
}
