#include "rinscal/ui/import/import_dialog.h"

#include <QDialogButtonBox>
#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QTextBlock>
#include <QTextEdit>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <exception>

#include "rinscal/io/log/import_profile.h"
#include "rinscal/ui/common/fixed_pitch_font.h"
#include "rinscal/ui/import/import_form.h"
#include "rinscal/ui/import/import_preview.h"
#include "rinscal/ui/import/preview_plot.h"
#include "rinscal/ui/window/dialog_provider.h"
#include "rinscal/ui/window/recent_files.h"

namespace rinscal::ui {

namespace {

const char* kRecentKey = "recentImportProfiles";
const char* kProfileFilter = "Import profiles (*.json);;All files (*)";
constexpr int kDebounceMs = 200;

QPlainTextEdit* newLinesView(QWidget* parent, const char* name) {
  auto* v = new QPlainTextEdit(parent);
  v->setObjectName(QLatin1String(name));
  v->setReadOnly(true);
  v->setLineWrapMode(QPlainTextEdit::NoWrap);
  v->setFont(fixedPitchFont());  // columns line up
  return v;
}

}  // namespace

ImportDialog::ImportDialog(const QString& logFile, DialogProvider* dialogs, QWidget* parent)
    : QDialog(parent), logFile_(logFile), dialogs_(dialogs) {
  setObjectName(QStringLiteral("importDialog"));
  setWindowTitle(tr("Import log \u2014 %1").arg(QFileInfo(logFile).fileName()));
  resize(1360, 900);

  form_ = new ImportForm(this);
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(form_);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(form_->sizeHint().width() + 24);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

  tabs_ = new QTabWidget(this);
  lines_ = newLinesView(tabs_, "linesView");
  gimbalLines_ = newLinesView(tabs_, "gimbalLinesView");
  tabs_->addTab(lines_, QFileInfo(logFile).fileName());
  tabs_->addTab(gimbalLines_, tr("Gimbal log"));
  tabs_->setTabEnabled(1, false);
  validation_ = new QLabel(this);
  validation_->setObjectName(QStringLiteral("validationLabel"));
  validation_->setWordWrap(true);
  validation_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  validation_->setMargin(6);
  preview_ = new ImportPreviewPlot(this);

  auto* right = new QSplitter(Qt::Vertical, this);
  right->addWidget(tabs_);
  auto* lower = new QWidget(right);
  auto* lv = new QVBoxLayout(lower);
  lv->setContentsMargins(0, 0, 0, 0);
  lv->addWidget(validation_);
  lv->addWidget(preview_, 1);
  right->addWidget(lower);
  right->setStretchFactor(0, 1);
  right->setStretchFactor(1, 2);
  right->setSizes({300, 600});  // about 15 lines of the file above the plots

  auto* load = new QPushButton(tr("Load profile..."), this);
  load->setObjectName(QStringLiteral("loadProfileButton"));
  auto* save = new QPushButton(tr("Save profile..."), this);
  save->setObjectName(QStringLiteral("saveProfileButton"));
  recentButton_ = new QToolButton(this);
  recentButton_->setObjectName(QStringLiteral("recentProfilesButton"));
  recentButton_->setText(tr("Recent profiles"));
  recentButton_->setPopupMode(QToolButton::InstantPopup);
  recentButton_->setMenu(new QMenu(recentButton_));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  ok_->setText(tr("Open log"));
  ok_->setEnabled(false);

  auto* main = new QHBoxLayout;
  main->addWidget(scroll);
  main->addWidget(right, 1);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(load);
  bottom->addWidget(save);
  bottom->addWidget(recentButton_);
  bottom->addStretch(1);
  bottom->addWidget(buttons);
  auto* v = new QVBoxLayout(this);
  v->addLayout(main, 1);
  v->addLayout(bottom);

  debounce_ = new QTimer(this);
  debounce_->setSingleShot(true);
  debounce_->setInterval(kDebounceMs);
  connect(debounce_, &QTimer::timeout, this, &ImportDialog::validateNow);
  connect(form_, &ImportForm::changed, debounce_, qOverload<>(&QTimer::start));
  connect(form_, &ImportForm::gimbalLogBrowseRequested, this, &ImportDialog::promptGimbalLog);
  connect(load, &QPushButton::clicked, this, &ImportDialog::promptLoadProfile);
  connect(save, &QPushButton::clicked, this, &ImportDialog::promptSaveProfile);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

  try {
    form_->setImr(detect_log_kind(QFile::encodeName(logFile).toStdString()) == LogKind::Imr);
  } catch (const std::exception&) {
    // Cannot be read: the lines view and the validation say why.
  }
  showHead(lines_, logFile_);
  rebuildRecentMenu();
  validateNow();
}

ImportDialog::~ImportDialog() = default;

void ImportDialog::showHead(QPlainTextEdit* view, const QString& fileName) {
  if (view == lines_ && form_->isImr()) {
    view->setPlainText(
        tr("A NovAtel IMR log (binary): its header gives the rate and the scale factors, "
           "so the profile gives only the site, the serial and a gimbal log."));
    return;
  }
  const FileHead head = readFileHead(fileName);
  if (!head.error.isEmpty()) {
    view->setPlainText(tr("Cannot read %1: %2").arg(fileName, head.error));
    return;
  }
  const int width = int(QString::number(head.lines.size()).size());
  QString text;
  for (int i = 0; i < head.lines.size(); ++i)
    text += QStringLiteral("%1  %2\n").arg(i + 1, width).arg(head.lines[i]);
  if (head.truncated)
    text += tr("%1  ... (the first %2 lines)").arg(QString(width, QLatin1Char(' '))).arg(head.lines.size());
  view->setPlainText(text);
}

void ImportDialog::markLine(QPlainTextEdit* view, int line) {
  QList<QTextEdit::ExtraSelection> marks;
  const QTextBlock block = view->document()->findBlockByNumber(line - 1);
  if (line > 0 && block.isValid()) {
    QTextEdit::ExtraSelection mark;
    mark.format.setBackground(QColor(255, 205, 205));
    mark.format.setProperty(QTextFormat::FullWidthSelection, true);
    mark.cursor = QTextCursor(block);
    marks.append(mark);
    view->setTextCursor(mark.cursor);
    view->centerCursor();
  }
  view->setExtraSelections(marks);
}

void ImportDialog::showResult(const QString& message, bool ok) {
  validation_->setText(message);
  validation_->setStyleSheet(ok ? QStringLiteral("QLabel { background: #e3f4e1; color: #1d4d1a; }")
                                : QStringLiteral("QLabel { background: #fde2e2; color: #8a1010; }"));
  ok_->setEnabled(ok);
  Q_EMIT validated(ok);
}

void ImportDialog::validateNow() {
  debounce_->stop();
  profile_.reset();
  import_.reset();
  const QString gimbalLog = form_->gimbalLogFile();
  if (gimbalLog != gimbalShown_) {
    gimbalShown_ = gimbalLog;
    tabs_->setTabEnabled(1, !gimbalLog.isEmpty());
    tabs_->setTabText(1, gimbalLog.isEmpty() ? tr("Gimbal log") : QFileInfo(gimbalLog).fileName());
    if (!gimbalLog.isEmpty()) showHead(gimbalLines_, gimbalLog);
  }
  markLine(lines_, 0);
  markLine(gimbalLines_, 0);

  // The form's words through core's parser: a field at fault comes back named.
  const QString source = profileFile_.isEmpty() ? tr("profile") : QFileInfo(profileFile_).fileName();
  try {
    profile_ = parse_import_profile(write_import_profile(form_->words()), source.toStdString());
  } catch (const ImportProfileError& e) {
    preview_->setPreview(nullptr);
    showResult(QString::fromStdString(e.what()), false);
    return;
  }
  if (form_->gimbalSource() == ImportForm::GimbalSource::GimbalLog && gimbalLog.isEmpty()) {
    preview_->setPreview(nullptr);
    showResult(tr("Gimbal log: no file chosen (Browse...)"), false);
    return;
  }
  const LogImport import{*profile_, QFile::encodeName(gimbalLog).toStdString()};
  auto preview = std::make_shared<const ImportPreview>(
      previewImport(logFile_, import, kPreviewSeconds, kPreviewMaxSamples));
  preview_->setPreview(preview);
  if (!preview->error.isEmpty()) {
    // The reader's "FILE:LINE: column N: why": the line marked and quoted.
    QString message = preview->error;
    for (auto [view, file] : {std::pair{lines_, logFile_}, std::pair{gimbalLines_, gimbalLog}}) {
      const int line = file.isEmpty() ? 0 : errorLine(preview->error, file);
      if (line <= 0) continue;
      markLine(view, line);
      tabs_->setCurrentWidget(view);
      const FileHead head = readFileHead(file, line);
      if (head.lines.size() >= line) message += tr("\nline %1: %2").arg(line).arg(head.lines[line - 1]);
    }
    showResult(message, false);
    return;
  }
  if (preview->samples.empty()) {
    showResult(tr("No data lines after the header lines"), false);
    return;
  }
  import_ = import;
  const double span = preview->samples.back().t_s - preview->samples.front().t_s;
  showResult(tr("Read %1 samples, %2 s from t = %3 s%4 at %5 Hz; gimbal angles: %6")
                 .arg(preview->samples.size())
                 .arg(span, 0, 'f', 2)
                 .arg(preview->samples.front().t_s, 0, 'g', 9)
                 .arg(preview->wholeLog ? tr(" (the whole log)") : tr(" (the start of the log)"))
                 .arg(preview->header.rate_hz, 0, 'g', 6)
                 .arg(!preview->header.has_gimbal ? tr("none")
                      : gimbalLog.isEmpty()       ? tr("from the log's columns")
                                                  : tr("from %1").arg(QFileInfo(gimbalLog).fileName())),
             true);
}

bool ImportDialog::loadProfile(const QString& fileName) {
  try {
    const ImportProfile p = load_import_profile(QFile::encodeName(fileName).toStdString());
    profileFile_ = fileName;
    form_->setWords(p);
  } catch (const std::exception& e) {
    dialogs_->error(this, tr("Cannot load the import profile"), QString::fromStdString(e.what()));
    return false;
  }
  addRecentProfile(fileName);
  validateNow();
  return true;
}

bool ImportDialog::saveProfile(const QString& fileName) {
  validateNow();
  if (!profile_) {
    dialogs_->error(this, tr("Cannot save the import profile"),
                    tr("The profile is not complete: %1").arg(validation_->text()));
    return false;
  }
  try {
    save_import_profile(*profile_, QFile::encodeName(fileName).toStdString());
  } catch (const std::exception& e) {
    dialogs_->error(this, tr("Cannot save the import profile"), QString::fromStdString(e.what()));
    return false;
  }
  profileFile_ = fileName;
  addRecentProfile(fileName);
  validateNow();  // messages now name the saved profile
  return true;
}

void ImportDialog::promptLoadProfile() {
  const QString f = dialogs_->openFileName(this, tr("Load import profile"), QString(), tr(kProfileFilter));
  if (!f.isEmpty()) loadProfile(f);
}

void ImportDialog::promptSaveProfile() {
  QString f = dialogs_->saveFileName(this, tr("Save import profile"), profileFile_, tr(kProfileFilter));
  if (f.isEmpty()) return;
  if (QFileInfo(f).suffix().isEmpty()) f += QStringLiteral(".json");
  saveProfile(f);
}

void ImportDialog::promptGimbalLog() {
  const QString f =
      dialogs_->openFileName(this, tr("Gimbal log"), QFileInfo(logFile_).absolutePath(), tr("All files (*)"));
  if (!f.isEmpty()) form_->setGimbalLogFile(f);
}

QStringList ImportDialog::recentProfiles() { return recentFiles(QLatin1String(kRecentKey)); }

void ImportDialog::addRecentProfile(const QString& fileName) {
  addRecentFile(QLatin1String(kRecentKey), fileName, kMaxRecentProfiles);
  rebuildRecentMenu();
}

void ImportDialog::rebuildRecentMenu() {
  fillRecentMenu(recentButton_->menu(), recentProfiles(), [this](const QString& f) { loadProfile(f); });
  recentButton_->setEnabled(!recentProfiles().isEmpty());
}

}  // namespace rinscal::ui
