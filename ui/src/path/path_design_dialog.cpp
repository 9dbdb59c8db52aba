#include "rinscal/ui/path/path_design_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <array>
#include <cmath>

#include "rinscal/report/calibration_text.h"
#include "rinscal/ui/calibration/limits_chooser.h"
#include "rinscal/ui/common/worker_thread.h"

namespace rinscal::ui {
namespace {

// Search effort: hill climbs and iterations per session length (DesignSettings).
struct Effort {
  int starts, iterations;
};
constexpr std::array<Effort, 3> kEfforts = {{{1, 15}, {3, 80}, {6, 160}}};

// A spin box of whole numbers (seconds, deg/s), named for the tests.
QDoubleSpinBox* wholeSpin(QWidget* parent, const char* name, double lo, double hi, double value,
                          const QString& suffix) {
  auto* s = new QDoubleSpinBox(parent);
  s->setObjectName(QLatin1String(name));
  s->setRange(lo, hi);
  s->setDecimals(0);
  s->setValue(value);
  s->setSuffix(suffix);
  return s;
}

}  // namespace

PathDesignDialog::PathDesignDialog(const Site& site, DialogProvider* dialogs, QWidget* parent)
    : QDialog(parent), site_(site) {
  setObjectName(QStringLiteral("pathDesignDialog"));
  setWindowTitle(tr("Design a rotation path"));
  const DesignConstraints defaults;

  lengthMode_ = new QRadioButton(tr("Session length:"), this);
  lengthMode_->setObjectName(QStringLiteral("designLengthMode"));
  shortestMode_ = new QRadioButton(tr("As short as possible (up to 30 minutes)"), this);
  shortestMode_->setObjectName(QStringLiteral("designShortestMode"));
  shortestMode_->setChecked(true);
  duration_ = wholeSpin(this, "designDuration", std::ceil(shortest_plan_s(defaults)), defaults.longest_s,
                        600.0, tr(" s"));
  minDwell_ = wholeSpin(this, "designMinDwell", 1.0, 300.0, defaults.min_dwell_s, tr(" s"));
  // The default's half second (the noise identification's margin) shown, not rounded away.
  minDwell_->setDecimals(1);
  minDwell_->setValue(defaults.min_dwell_s);
  rate_ =
      wholeSpin(this, "designRate", 1.0, defaults.gimbal.max_rate_deg_s, defaults.rate_deg_s, tr(" deg/s"));
  rate_->setToolTip(
      tr("Rotation rate, at most the gimbal's limit; the acceleration is Table 2's 20 deg/s^2. "
         "Table 2's 20 deg/s is the rate the calibration's sigma is validated at"));
  seed_ = new QSpinBox(this);
  seed_->setObjectName(QStringLiteral("designSeed"));
  seed_->setRange(0, 1000000);
  seed_->setValue(1);
  seed_->setToolTip(tr("The same seed and constraints give the same path"));
  effort_ = new QComboBox(this);
  effort_->setObjectName(QStringLiteral("designEffort"));
  effort_->addItems({tr("Quick"), tr("Normal"), tr("Thorough")});
  effort_->setCurrentIndex(1);
  limits_ = new LimitsChooser(dialogs, this);
  limits_->setObjectName(QStringLiteral("designLimits"));

  auto* lengthRow = new QHBoxLayout;
  lengthRow->addWidget(lengthMode_);
  lengthRow->addWidget(duration_);
  lengthRow->addStretch(1);
  auto* constraints = new QGroupBox(tr("Constraints"), this);
  auto* form = new QFormLayout(constraints);
  form->addRow(lengthRow);
  form->addRow(shortestMode_);
  form->addRow(tr("Minimum dwell:"), minDwell_);
  form->addRow(tr("Rotation rate:"), rate_);
  form->addRow(tr("Acceptance limits (1-sigma):"), limits_);
  form->addRow(tr("Search effort:"), effort_);
  form->addRow(tr("Seed:"), seed_);
  auto* noise =
      new QLabel(tr("Rotations of ±90 and ±180 degrees about either axis; the calibration predicted "
                    "is the default backtracking one with the default sensor noise."),
                 this);
  noise->setWordWrap(true);
  form->addRow(noise);

  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("designProgress"));
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setTextVisible(false);
  status_ = new QLabel(tr("Press Design to search."), this);
  status_->setObjectName(QStringLiteral("designStatus"));
  status_->setWordWrap(true);
  // Room for the longest status (three lines), so the layout does not cut it.
  status_->setMinimumHeight(3 * status_->fontMetrics().lineSpacing());
  status_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  sigmaTable_ = new QTableWidget(kNumParamGroups, 3, this);
  sigmaTable_->setObjectName(QStringLiteral("designSigmaTable"));
  sigmaTable_->setHorizontalHeaderLabels({tr("Group"), tr("Predicted 1-sigma"), tr("Limit")});
  sigmaTable_->verticalHeader()->hide();
  sigmaTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  sigmaTable_->horizontalHeader()->setStretchLastSection(true);
  sigmaTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  sigmaTable_->setSelectionMode(QAbstractItemView::NoSelection);
  // Every group in view without scrolling.
  sigmaTable_->setMinimumHeight(sigmaTable_->verticalHeader()->defaultSectionSize() * kNumParamGroups +
                                sigmaTable_->horizontalHeader()->sizeHint().height() + 4);

  designButton_ = new QPushButton(tr("&Design"), this);
  designButton_->setObjectName(QStringLiteral("designStartButton"));
  cancelButton_ = new QPushButton(tr("&Stop"), this);
  cancelButton_->setObjectName(QStringLiteral("designStopButton"));
  auto* buttons = new QDialogButtonBox(this);
  useButton_ = buttons->addButton(tr("&Use path"), QDialogButtonBox::AcceptRole);
  useButton_->setObjectName(QStringLiteral("designUseButton"));
  QPushButton* close = buttons->addButton(QDialogButtonBox::Close);
  close->setObjectName(QStringLiteral("designCloseButton"));

  auto* layout = new QVBoxLayout(this);
  auto* run = new QHBoxLayout;
  run->addWidget(designButton_);
  run->addWidget(cancelButton_);
  run->addWidget(progress_, 1);
  layout->addWidget(constraints);
  layout->addLayout(run);
  layout->addWidget(status_);
  layout->addWidget(sigmaTable_, 1);
  layout->addWidget(buttons);

  connect(designButton_, &QPushButton::clicked, this, &PathDesignDialog::startDesign);
  connect(cancelButton_, &QPushButton::clicked, this, &PathDesignDialog::cancelDesign);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &PathDesignDialog::reject);
  connect(lengthMode_, &QRadioButton::toggled, this, &PathDesignDialog::updateEnabled);
  poll_.setInterval(40);  // 25 Hz
  connect(&poll_, &QTimer::timeout, this, &PathDesignDialog::pollProgress);
  updateEnabled();
  resize(std::max(640, sizeHint().width()), sizeHint().height());
}

PathDesignDialog::~PathDesignDialog() {
  stop_ = true;
  // The worker reads this dialog's members: it ends before they do.
  if (worker_) worker_->wait();
}

DesignSettings PathDesignDialog::settings() const {
  DesignSettings st;
  DesignConstraints& c = st.constraints;
  if (lengthMode_->isChecked()) c.duration_s = duration_->value();
  c.min_dwell_s = minDwell_->value();
  c.rate_deg_s = rate_->value();
  st.limits = limits_->limits().limits;
  st.seed = static_cast<std::uint64_t>(seed_->value());
  const Effort& e = kEfforts[static_cast<std::size_t>(effort_->currentIndex())];
  st.starts = e.starts;
  st.iterations = e.iterations;
  return st;
}

void PathDesignDialog::startDesign() {
  if (running_) return;
  running_ = true;
  stop_ = false;
  result_.reset();
  sigmaTable_->clearContents();
  progress_->setValue(0);
  status_->setText(tr("Searching..."));
  const DesignSettings st = settings();
  const Site site = site_;
  worker_ = startWorker<PathDesign>(
      this,
      [this, st, site] {
        return design_path(
            site, st,
            [this](const DesignProgress& p) {
              const std::lock_guard<std::mutex> lock(progressMutex_);
              latest_ = p;
            },
            &stop_);
      },
      [this](PathDesign d) { finish(std::move(d)); });
  poll_.start();
  updateEnabled();
}

void PathDesignDialog::cancelDesign() {
  if (running_) stop_ = true;
}

void PathDesignDialog::reject() {
  cancelDesign();
  QDialog::reject();
}

void PathDesignDialog::pollProgress() {
  DesignProgress p;
  {
    const std::lock_guard<std::mutex> lock(progressMutex_);
    p = latest_;
  }
  progress_->setValue(static_cast<int>(std::lround(1000.0 * p.fraction)));
  if (p.duration_s > 0.0)
    status_->setText(tr("Searching: %1 s sessions, best so far %2 % of the limits")
                         .arg(p.duration_s, 0, 'f', 0)
                         .arg(100.0 * p.best_ratio, 0, 'f', 0));
}

void PathDesignDialog::finish(PathDesign d) {
  poll_.stop();
  running_ = false;
  worker_ = nullptr;  // deleted by startWorker after this
  if (d.cancelled) {
    status_->setText(tr("Stopped; no path designed."));
    progress_->setValue(0);
  } else if (!d.ok) {
    status_->setText(tr("Cannot design: %1").arg(QString::fromStdString(d.error)));
  } else {
    progress_->setValue(1000);
    const QString verdict =
        d.meets_limits ? tr("meets every limit") : tr("<b>misses a limit</b> (the best found)");
    status_->setText(tr("Designed: %1 s, %n rotation(s), %2; the largest predicted 1-sigma is %3 % of its "
                        "limit. Table 2 takes 1800 s.",
                        nullptr, static_cast<int>(d.path.steps.size()))
                         .arg(d.path.end_s, 0, 'f', 0)
                         .arg(verdict)
                         .arg(100.0 * d.worst_ratio, 0, 'f', 0));
    // Per group, the largest predicted sigma of its parameters against the group's limit.
    std::array<double, kNumParamGroups> largest{};
    const CalibVector sigma = d.sigma.to_vector();
    for (int i = 0; i < kNumCalibParams; ++i) {
      double& m = largest[static_cast<std::size_t>(group_of_parameter(i))];
      m = std::max(m, sigma[i]);
    }
    const AcceptanceLimits& limits = limits_->limits().limits;
    for (int g = 0; g < kNumParamGroups; ++g) {
      const auto group = static_cast<ParamGroup>(g);
      const double k = param_group_unit(group).si_per_unit;
      const QString unit = QString::fromLatin1(param_group_unit(group).unit);
      sigmaTable_->setItem(g, 0, new QTableWidgetItem(report::paramGroupTitle(group)));
      sigmaTable_->setItem(
          g, 1,
          new QTableWidgetItem(QStringLiteral("%1 %2").arg(
              report::formatUserValue(largest[static_cast<std::size_t>(g)] / k, group), unit)));
      sigmaTable_->setItem(g, 2, new QTableWidgetItem(report::formatLimit(limits.groups[g], group)));
      const auto max = limits.groups[g].max_sigma;
      if (max && largest[static_cast<std::size_t>(g)] > *max)
        sigmaTable_->item(g, 1)->setForeground(QColor(179, 38, 30));
    }
    result_ = std::move(d);
  }
  updateEnabled();
  Q_EMIT designFinished();
}

void PathDesignDialog::updateEnabled() {
  duration_->setEnabled(lengthMode_->isChecked() && !running_);
  for (QWidget* w :
       std::initializer_list<QWidget*>{lengthMode_, shortestMode_, minDwell_, rate_, seed_, effort_, limits_})
    w->setEnabled(!running_);
  designButton_->setEnabled(!running_);
  cancelButton_->setEnabled(running_);
  useButton_->setEnabled(!running_ && result_.has_value());
}

}  // namespace rinscal::ui
