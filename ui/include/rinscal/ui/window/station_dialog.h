#pragma once
// Session > Station settings...: the stand this workstation calibrates on
// (rinscal-station/1: gimbal or turntable, encoder resolution, calibration
// certificate), kept in the application settings and archived with every
// session the window records, where the verdict judges the certificate on
// the session's date.

#include <QDialog>
#include <optional>

#include "rinscal/io/document/station_file.h"

class QCheckBox;
class QDateEdit;
class QDialogButtonBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;

namespace rinscal::ui {

// The record in the settings ("station/record", its rinscal-station/1 text);
// empty when none is set or the text no longer reads as one.
std::optional<StationRecord> savedStation();
// Empty removes it.
void saveStation(const std::optional<StationRecord>& station);

class StationDialog : public QDialog {
  Q_OBJECT

 public:
  explicit StationDialog(const std::optional<StationRecord>& station, QWidget* parent = nullptr);
  // What the form holds: empty while "Record the stand" is off, or while the
  // form is not a valid record (problem() says why).
  std::optional<StationRecord> station() const;
  // Why the form is not a valid record, naming the field as the format's
  // errors do; empty when it is.
  QString problem() const { return problem_; }

 private:
  void check();
  StationRecord formRecord() const;

  QGroupBox* stand_;
  QLineEdit *make_, *model_, *serial_, *number_;
  QDoubleSpinBox* resolution_;
  QDateEdit *issued_, *due_;
  QLabel* status_;
  QDialogButtonBox* buttons_;
  QString problem_;
};

}  // namespace rinscal::ui
