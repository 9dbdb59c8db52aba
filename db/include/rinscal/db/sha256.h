#pragma once
// A file's SHA-256, the log hash the archive and the report record.

#include <QString>

namespace rinscal::db {

// Lower-case hex, read in blocks (a log can be gigabytes); empty when the
// file cannot be read.
QString sha256Of(const QString& filename);

}  // namespace rinscal::db
