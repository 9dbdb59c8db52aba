#pragma once
// File > Import log...: a log in a unit's own layout mapped onto IMU samples
// with a rinscal-import/1 profile. The file's first lines, the mapping form
// (import_form.h), live validation and a preview of the first samples, and
// profiles saved, loaded and remembered. Every check is core's: the form's
// words go through write_import_profile and parse_import_profile (a field at
// fault is named), then the first samples through LogReader (a line at fault
// is named with its column), the same reader that opens the log on OK.

#include <QDialog>
#include <QString>
#include <QStringList>
#include <optional>

#include "rinscal/io/log/imu_log.h"

class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTabWidget;
class QTimer;
class QToolButton;

namespace rinscal::ui {

class DialogProvider;
class ImportForm;
class ImportPreviewPlot;

class ImportDialog : public QDialog {
  Q_OBJECT

 public:
  // The preview: the samples of the first minute, at most 30000 (30 s at
  // 1000 Hz), whichever comes first.
  static constexpr double kPreviewSeconds = 60.0;
  static constexpr std::size_t kPreviewMaxSamples = 30000;
  static constexpr int kMaxRecentProfiles = 8;

  // `dialogs` answers the file dialogs and messages and must outlive the dialog.
  ImportDialog(const QString& logFile, DialogProvider* dialogs, QWidget* parent = nullptr);
  ~ImportDialog() override;

  const QString& logFile() const { return logFile_; }
  ImportForm* form() const { return form_; }
  ImportPreviewPlot* previewPlot() const { return preview_; }
  QLabel* validationLabel() const { return validation_; }
  QPushButton* okButton() const { return ok_; }
  QPlainTextEdit* linesView() const { return lines_; }
  // The import as the form stood when it last validated; nullopt while it does not.
  const std::optional<LogImport>& logImport() const { return import_; }
  // Validates now; changes of the form are validated after a short pause.
  void validateNow();

  // Profiles: errors go to the DialogProvider; both remember the file in
  // the recent profiles.
  bool loadProfile(const QString& fileName);
  bool saveProfile(const QString& fileName);
  // Most recent first (QSettings "recentImportProfiles").
  static QStringList recentProfiles();

 Q_SIGNALS:
  void validated(bool ok);

 private:
  void promptLoadProfile();
  void promptSaveProfile();
  void promptGimbalLog();
  void addRecentProfile(const QString& fileName);
  void rebuildRecentMenu();
  void showHead(QPlainTextEdit* view, const QString& fileName);
  void showResult(const QString& message, bool ok);
  void markLine(QPlainTextEdit* view, int line);

  QString logFile_;
  DialogProvider* dialogs_;
  ImportForm* form_ = nullptr;
  ImportPreviewPlot* preview_ = nullptr;
  QLabel* validation_ = nullptr;
  QPushButton* ok_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QPlainTextEdit* lines_ = nullptr;
  QPlainTextEdit* gimbalLines_ = nullptr;
  QToolButton* recentButton_ = nullptr;
  QTimer* debounce_ = nullptr;
  QString profileFile_;                   // the profile loaded or saved last: its name in messages
  QString gimbalShown_;                   // the gimbal log whose lines gimbalLines_ shows
  std::optional<ImportProfile> profile_;  // the form's profile when it parses
  std::optional<LogImport> import_;       // ... and its first samples read
};

}  // namespace rinscal::ui
