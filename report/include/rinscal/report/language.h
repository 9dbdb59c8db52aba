#pragma once
// The languages of the window and of the acceptance report: English, the
// source text, and each translation of resources/translations (compiled into
// this library, the lowest layer both the window and the batch report link).
// A language is named as QLocale names it ("en", "zh_CN").

#include <QFont>
#include <QLocale>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

class QTranslator;

namespace rinscal::report {

// "en" first, then the translated languages.
QStringList languages();

// The language among languages() that a user in `locale` reads: its exact
// name, else its language without the territory, else English.
QString languageFor(const QLocale& locale);

// The language's name in that language ("English", "简体中文"), for a menu.
QString languageName(const QString& language);

// Sentences run together as the language installed writes them: a space
// between them in English, none in Chinese (its full stop is full width).
QString joinSentences(const QStringList& sentences);

// While it lives, the translations of a language (RINScal's and Qt's own)
// are installed in the running application and its locale is the default,
// so tr() and QLocale() speak it, and the application font has a family
// for its script. The window holds one for its lifetime; the
// batch holds one only while it writes a report, so that its command-line
// messages stay English. English installs nothing.
class LanguageScope {
 public:
  // ok() is false, and nothing is installed, when `language` is not one of
  // languages() or its translation cannot be loaded.
  explicit LanguageScope(const QString& language);
  ~LanguageScope();
  LanguageScope(const LanguageScope&) = delete;
  LanguageScope& operator=(const LanguageScope&) = delete;

  bool ok() const { return ok_; }

 private:
  std::unique_ptr<QTranslator> own_, qt_;
  QLocale previousLocale_;
  std::optional<QFont> previousFont_;
  bool ok_ = false;
};

}  // namespace rinscal::report
