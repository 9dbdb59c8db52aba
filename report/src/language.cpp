#include "rinscal/report/language.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QLibraryInfo>
#include <QTranslator>

// Q_INIT_RESOURCE must be called from the global namespace; the resource is
// compiled into this static library (report/CMakeLists.txt).
static void initTranslationResources() { Q_INIT_RESOURCE(rinscal_translations); }

namespace rinscal::report {
namespace {

const QString kEnglish = QStringLiteral("en");

// The font a language's script comes from when the application font lacks
// it. Named, not left to fontconfig: without a Chinese system locale it
// falls back to the Japanese forms of the Han characters (Noto Sans CJK JP).
QString scriptFontFamily(const QString& language) {
  return language == QLatin1String("zh_CN") ? QStringLiteral("Noto Sans CJK SC") : QString();
}

std::unique_ptr<QTranslator> loadTranslator(const QString& file, const QString& directory) {
  auto t = std::make_unique<QTranslator>();
  if (!t->load(file, directory)) t.reset();
  return t;
}

}  // namespace

QStringList languages() { return {kEnglish, QStringLiteral("zh_CN")}; }

QString languageFor(const QLocale& locale) {
  const QStringList all = languages();
  if (all.contains(locale.name())) return locale.name();
  const QString bare = locale.name().section(QLatin1Char('_'), 0, 0);
  return all.contains(bare) ? bare : kEnglish;
}

QString languageName(const QString& language) {
  // Qt names "en" for its default territory ("American English").
  return language == kEnglish ? QStringLiteral("English") : QLocale(language).nativeLanguageName();
}

QString joinSentences(const QStringList& sentences) {
  return sentences.join(QLocale().language() == QLocale::Chinese ? QString() : QStringLiteral(" "));
}

LanguageScope::LanguageScope(const QString& language) {
  if (!languages().contains(language)) return;
  if (language == kEnglish) {
    ok_ = true;
    return;
  }
  initTranslationResources();
  own_ = loadTranslator(QStringLiteral("rinscal_") + language, QStringLiteral(":/translations"));
  if (!own_) return;
    // Qt's own strings (dialog buttons, the file dialog) come from Debian's
    // qttranslations5-l10n; without it they stay English and RINScal's are still translated.
#if QT_VERSION >= QT_VERSION_CHECK(6, 0, 0)
  const QString qtDir = QLibraryInfo::path(QLibraryInfo::TranslationsPath);
#else
  const QString qtDir = QLibraryInfo::location(QLibraryInfo::TranslationsPath);
#endif
  qt_ = loadTranslator(QStringLiteral("qtbase_") + language, qtDir);
  if (qt_) QCoreApplication::installTranslator(qt_.get());
  QCoreApplication::installTranslator(own_.get());
  QLocale::setDefault(QLocale(language));
  // Widgets and plots made from now on take the application font.
  const QString scriptFamily = scriptFontFamily(language);
  if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) && !scriptFamily.isEmpty()) {
    previousFont_ = QGuiApplication::font();
    QFont f = *previousFont_;
    f.setFamilies({f.family(), scriptFamily});
    QGuiApplication::setFont(f);
  }
  ok_ = true;
}

LanguageScope::~LanguageScope() {
  if (!own_) return;
  QCoreApplication::removeTranslator(own_.get());
  if (qt_) QCoreApplication::removeTranslator(qt_.get());
  QLocale::setDefault(previousLocale_);
  if (previousFont_) QGuiApplication::setFont(*previousFont_);
}

}  // namespace rinscal::report
