#include "rinscal/ui/calibration/limits_chooser.h"

#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "rinscal/ui/window/dialog_provider.h"
#include "rinscal/ui/window/recent_files.h"

namespace rinscal::ui {
namespace {

const char* kRecentKey = "recentLimits";

}  // namespace

ChosenLimits shippedLimits() {
  ChosenLimits c;
  c.limits = default_limits();
  c.json = QString::fromStdString(default_limits_json());
  c.name = QString::fromStdString(limits_name(c.limits));
  return c;
}

std::optional<ChosenLimits> readLimitsFile(const QString& fileName, QString* error) {
  const std::string path = QFile::encodeName(fileName).toStdString();
  ChosenLimits c;
  try {
    c.limits = load_limits(path);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return std::nullopt;
  }
  // The archive keeps the file's own text, as the batch mode's --limits does.
  QFile f(fileName);
  if (!f.open(QIODevice::ReadOnly)) {
    if (error) *error = QStringLiteral("%1: %2").arg(fileName, f.errorString());
    return std::nullopt;
  }
  c.json = QString::fromUtf8(f.readAll());
  c.name = QString::fromStdString(limits_name(c.limits, path));
  c.fileName = QFileInfo(fileName).absoluteFilePath();
  return c;
}

LimitsChooser::LimitsChooser(DialogProvider* dialogs, QWidget* parent)
    : QWidget(parent), dialogs_(dialogs), chosen_(shippedLimits()) {
  setObjectName(QStringLiteral("limitsChooser"));
  combo_ = new QComboBox(this);
  combo_->setObjectName(QStringLiteral("limitsCombo"));
  // The defaults' name is long: the combo elides, the label below wraps it in full.
  combo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  combo_->setMinimumContentsLength(18);
  combo_->setToolTip(tr("What the run's verdict checks: the shipped defaults or a rinscal-limits/1 file"));
  name_ = new QLabel(this);
  name_->setObjectName(QStringLiteral("limitsName"));
  name_->setWordWrap(true);
  name_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addWidget(combo_);
  layout->addWidget(name_);
  connect(combo_, QOverload<int>::of(&QComboBox::activated), this, &LimitsChooser::onActivated);
  rebuild();
}

QStringList LimitsChooser::recentLimitsFiles() { return existingRecentFiles(QLatin1String(kRecentKey)); }

void LimitsChooser::onActivated(int index) {
  if (index == 0) {
    chooseShippedDefaults();
  } else if (index == combo_->count() - 1) {
    const QString f = dialogs_->openFileName(this, tr("Choose acceptance limits"),
                                             QFileInfo(chosen_.fileName).absolutePath(),
                                             tr("Acceptance limits (*.json);;All files (*)"));
    if (f.isEmpty() || !chooseFile(f)) rebuild();  // cancelled or refused: the previous choice
  } else if (!chooseFile(combo_->itemData(index).toString())) {
    rebuild();
  }
}

bool LimitsChooser::chooseFile(const QString& fileName) {
  QString error;
  const auto limits = readLimitsFile(fileName, &error);
  if (!limits) {
    dialogs_->error(this, tr("Cannot use these limits"), error);
    rebuild();
    return false;
  }
  addRecentFile(QLatin1String(kRecentKey), limits->fileName, kMaxRecent);
  use(*limits);
  return true;
}

void LimitsChooser::chooseShippedDefaults() { use(shippedLimits()); }

void LimitsChooser::use(const ChosenLimits& limits) {
  chosen_ = limits;
  rebuild();
  Q_EMIT limitsChanged();
}

void LimitsChooser::rebuild() {
  const QSignalBlocker block(combo_);
  combo_->clear();
  combo_->addItem(tr("Shipped defaults (%1)").arg(shippedLimits().name), QString());
  combo_->setItemData(0, tr("resources/limits/default.json, compiled into RINScal"), Qt::ToolTipRole);
  for (const QString& f : recentLimitsFiles()) {
    combo_->addItem(QFileInfo(f).fileName(), f);
    combo_->setItemData(combo_->count() - 1, f, Qt::ToolTipRole);
  }
  // A chosen file deleted since is still what runs use: it stays offered.
  if (!chosen_.fileName.isEmpty() && combo_->findData(chosen_.fileName) < 0) {
    combo_->insertItem(1, QFileInfo(chosen_.fileName).fileName(), chosen_.fileName);
    combo_->setItemData(1, chosen_.fileName, Qt::ToolTipRole);
  }
  combo_->addItem(tr("Choose file\u2026"));
  combo_->setCurrentIndex(chosen_.fileName.isEmpty() ? 0 : combo_->findData(chosen_.fileName));
  name_->setText(chosen_.limits.guard_band_sigma > 0.0
                     ? tr("Judged against: %1, guard band %2\u03c3 on the change limits")
                           .arg(chosen_.name)
                           .arg(chosen_.limits.guard_band_sigma)
                     : tr("Judged against: %1").arg(chosen_.name));
  name_->setToolTip(chosen_.fileName.isEmpty() ? tr("The shipped defaults") : chosen_.fileName);
}

}  // namespace rinscal::ui
