#pragma once
// The report's text for translation (resources/translations): Report::tr()
// speaks the language installed while the report is drawn (language.h).

#include <QCoreApplication>

namespace rinscal::report {

struct Report {
  Q_DECLARE_TR_FUNCTIONS(Report)
};

}  // namespace rinscal::report
