#pragma once
// What every batch job reads: the parsed command line of batch.cpp's option
// table, by option name, with the checks that turn a bad value into exit 2.

#include <QCommandLineParser>
#include <QString>
#include <string>

namespace rinscal::app {

// A failure that ends the run with an exit code and a message on stderr.
struct Failure {
  int code;
  std::string message;
};

inline std::string str(const QString& s) { return s.toStdString(); }

class Options {
 public:
  explicit Options(const QCommandLineParser& parser) : parser_(parser) {}
  bool isSet(const char* name) const { return parser_.isSet(QLatin1String(name)); }
  QString value(const char* name) const { return parser_.value(QLatin1String(name)); }
  std::string text(const char* name) const { return str(value(name)); }
  // The value as a number >= lo; Failure (exit 2) naming the option otherwise.
  double number(const char* name, double lo) const;
  // The value as a finite number; Failure (exit 2) naming the option otherwise.
  double number(const char* name) const;

 private:
  const QCommandLineParser& parser_;
};

}  // namespace rinscal::app
