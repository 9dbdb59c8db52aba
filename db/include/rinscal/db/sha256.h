#pragma once
// A file's or a text's SHA-256, the hashes the archive and the report record.

#include <QString>

namespace rinscal::db {

// Lower-case hex, read in blocks (a log can be gigabytes); empty when the
// file cannot be read.
QString sha256Of(const QString& filename);
// Of a text's UTF-8 bytes (the limits and the settings a session records).
QString sha256OfText(const QString& text);

}  // namespace rinscal::db
