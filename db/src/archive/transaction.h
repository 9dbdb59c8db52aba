#pragma once
// Archive::Transaction, shared by the archive's sources that write.

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>

#include "dialect.h"
#include "rinscal/db/archive.h"

namespace rinscal::db {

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

}  // namespace rinscal::db
