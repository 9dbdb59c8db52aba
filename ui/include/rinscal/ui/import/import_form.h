#pragma once
// The mapping form of the import dialog: every word of a rinscal-import/1
// profile as a widget, and nothing more. It keeps no rule of the format:
// words() is the profile as the form states it, which the dialog checks and
// completes with core's parser (write_import_profile, then
// parse_import_profile); a number field left empty or not a number is NaN,
// which the writer writes as null and the parser refuses naming the field.
// The units offered are core's (import_unit_names).

#include <QString>
#include <QWidget>
#include <memory>

#include "rinscal/io/log/import_profile.h"

namespace rinscal::ui {

class ImportForm : public QWidget {
  Q_OBJECT

 public:
  enum class GimbalSource { None, LogColumns, GimbalLog };

  explicit ImportForm(QWidget* parent = nullptr);
  ~ImportForm() override;

  // A NovAtel IMR log carries its own layout: the text sections are
  // disabled, words() has none and its angles can only come from a gimbal log.
  void setImr(bool imr);
  bool isImr() const { return imr_; }

  ImportProfile words() const;
  // Shows a loaded profile; one without a text layout (for IMR logs) leaves
  // the text sections as they are.
  void setWords(const ImportProfile& profile);

  GimbalSource gimbalSource() const;
  // The separate gimbal log (the source GimbalLog); a profile never names it.
  QString gimbalLogFile() const;
  void setGimbalLogFile(const QString& fileName);

 Q_SIGNALS:
  void changed();
  // The Browse button of the gimbal log: the dialog asks for the file.
  void gimbalLogBrowseRequested();

 private:
  struct Sections;
  void updateEnabled();
  std::unique_ptr<Sections> s_;
  bool imr_ = false;
};

}  // namespace rinscal::ui
