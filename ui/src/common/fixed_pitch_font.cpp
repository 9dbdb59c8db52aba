#include "rinscal/ui/common/fixed_pitch_font.h"

#include <QFontDatabase>
#include <QFontInfo>
#include <QStringList>

namespace rinscal::ui {
namespace {

// Tried first, in this order: common on Linux desktops, then elsewhere.
constexpr const char* kKnownMonospace[] = {
    "DejaVu Sans Mono", "Liberation Mono", "Noto Mono", "Noto Sans Mono",
    "Ubuntu Mono",      "Source Code Pro", "Hack",      "Cousine",
    "Courier New",      "Nimbus Mono PS",  "FreeMono",  "Menlo",
    "Consolas",         "Courier"};

bool confirmedFixedPitch(const QFont& font) { return QFontInfo(font).fixedPitch(); }

// The family to use instead of the system's fixed font; empty when that one is fixed pitch or
// no family is.
QString replacementFamily() {
  const QFont system = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  if (confirmedFixedPitch(system)) return {};
#if QT_VERSION >= QT_VERSION_CHECK(6, 0, 0)
  const QStringList families = QFontDatabase::families();
  auto listedFixed = [](const QString& family) { return QFontDatabase::isFixedPitch(family); };
#else
  const QFontDatabase database;
  const QStringList families = database.families();
  auto listedFixed = [&database](const QString& family) { return database.isFixedPitch(family); };
#endif
  QStringList candidates;
  for (const char* family : kKnownMonospace) candidates << QLatin1String(family);
  for (const QString& family : families)
    if (listedFixed(family)) candidates << family;
  for (const QString& family : candidates) {
    if (!families.contains(family)) continue;
    QFont f = system;
    f.setFamily(family);
    if (confirmedFixedPitch(f)) return family;
  }
  return {};
}

}  // namespace

QFont fixedPitchFont() {
  // Chosen once: RINScal adds no fonts while it runs.
  static const QString family = replacementFamily();
  QFont f = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  if (!family.isEmpty()) {
    f.setFamily(family);
    f.setStyleHint(QFont::TypeWriter);
  }
  return f;
}

}  // namespace rinscal::ui
