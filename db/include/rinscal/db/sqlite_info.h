#pragma once

#include <QString>

namespace rinscal::db {

// Version of the SQLite library behind Qt's QSQLITE driver, as the archive
// sees it ("select sqlite_version()"); an explanation when the driver is missing.
QString sqliteVersion();

}  // namespace rinscal::db
