#include "rinscal/db/sha256.h"

#include <QCryptographicHash>
#include <QFile>

namespace rinscal::db {

QString sha256Of(const QString& filename) {
  // No file (a simulated session's log): QFile would warn on every archive write.
  if (filename.isEmpty()) return {};
  QFile f(filename);
  if (!f.open(QIODevice::ReadOnly)) return {};
  QCryptographicHash hash(QCryptographicHash::Sha256);
  if (!hash.addData(&f)) return {};
  return QString::fromLatin1(hash.result().toHex());
}

QString sha256OfText(const QString& text) {
  return QString::fromLatin1(QCryptographicHash::hash(text.toUtf8(), QCryptographicHash::Sha256).toHex());
}

}  // namespace rinscal::db
