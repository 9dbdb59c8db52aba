#pragma once
// The bytes a convergence History is archived as (convergence_history.data):
// qCompress of the little-endian layout in docs/formats.md ("Convergence
// history blob"), every double bit for bit.

#include <QByteArray>
#include <optional>

#include "rinscal/db/archive.h"

namespace rinscal::db {

// The caller keeps the table whole (values a multiple of the columns) and
// each column name within 65535 UTF-8 bytes, as Archive::storeHistory checks.
QByteArray encodeHistory(const History& history);
// Empty when the bytes are not that layout (not compressed, another magic,
// names or values cut short, bytes left over).
std::optional<History> decodeHistory(const QByteArray& blob);

}  // namespace rinscal::db
