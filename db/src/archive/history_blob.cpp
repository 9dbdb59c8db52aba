#include "rinscal/db/history_blob.h"

#include <QtEndian>
#include <cstring>

namespace rinscal::db {
namespace {

constexpr char kHistoryMagic[4] = {'R', 'C', 'H', '1'};

template <class T>
void appendLe(QByteArray& out, T v) {
  char b[sizeof(T)];
  qToLittleEndian(v, b);
  out.append(b, sizeof b);
}

}  // namespace

QByteArray encodeHistory(const History& h) {
  QByteArray raw(kHistoryMagic, sizeof kHistoryMagic);
  appendLe<quint32>(raw, static_cast<quint32>(h.rows()));
  appendLe<quint32>(raw, static_cast<quint32>(h.columns.size()));
  for (const QString& c : h.columns) {
    const QByteArray utf8 = c.toUtf8();
    appendLe<quint16>(raw, static_cast<quint16>(utf8.size()));
    raw.append(utf8);
  }
  for (double x : h.values) {
    quint64 bits;
    std::memcpy(&bits, &x, sizeof bits);
    appendLe<quint64>(raw, bits);
  }
  return qCompress(raw);
}

std::optional<History> decodeHistory(const QByteArray& blob) {
  const QByteArray raw = qUncompress(blob);
  const char* p = raw.constData();
  const char* end = p + raw.size();
  if (raw.size() < 12 || std::memcmp(p, kHistoryMagic, sizeof kHistoryMagic) != 0) return std::nullopt;
  const quint32 rows = qFromLittleEndian<quint32>(p + 4);
  const quint32 cols = qFromLittleEndian<quint32>(p + 8);
  p += 12;
  History h;
  for (quint32 c = 0; c < cols; ++c) {
    if (end - p < 2) return std::nullopt;
    const quint16 n = qFromLittleEndian<quint16>(p);
    p += 2;
    if (end - p < n) return std::nullopt;
    h.columns.append(QString::fromUtf8(p, n));
    p += n;
  }
  if (static_cast<quint64>(end - p) != quint64{rows} * cols * 8) return std::nullopt;
  h.values.resize(std::size_t{rows} * cols);
  for (double& x : h.values) {
    const quint64 bits = qFromLittleEndian<quint64>(p);
    std::memcpy(&x, &bits, sizeof x);
    p += 8;
  }
  return h;
}

}  // namespace rinscal::db
