#include "rinscal/ui/calibration/calibration_panel.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStyle>
#include <QVBoxLayout>
#include <cmath>

#include "rinscal/db/provenance.h"
#include "rinscal/math/units.h"
#include "rinscal/report/calibration_text.h"
#include "rinscal/report/noise_text.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/ui/calibration/limits_chooser.h"
#include "rinscal/ui/common/form_scroll_area.h"

namespace rinscal::ui {
namespace {

// The bias drift's three settings (FilterSettings::drift_from_data, drifts).
enum class Drift { FromData, Estimated, Off };

// The a-priori sigma groups in the order of the paper's Table 4.
constexpr std::array<ParamGroup, kNumParamGroups> kPriorOrder = {
    ParamGroup::GyroBias,       ParamGroup::GyroScale,  ParamGroup::GyroMisalignment,
    ParamGroup::AccelBias,      ParamGroup::AccelScale, ParamGroup::AccelMisalignment,
    ParamGroup::AccelQuadratic, ParamGroup::InnerLever, ParamGroup::OuterLever};

double groupSigma(const ImuErrors& e, ParamGroup g) {
  const CalibVector v = e.to_vector();
  double s = 0.0;
  for (int i = 0; i < kNumCalibParams; ++i)
    if (calib_param_units()[i].group == g) s = std::max(s, v[i]);
  return s;
}

void setGroupSigma(ImuErrors& e, ParamGroup g, double si) {
  CalibVector v = e.to_vector();
  for (int i = 0; i < kNumCalibParams; ++i)
    if (calib_param_units()[i].group == g) v[i] = si;
  const double delay = e.accel_delay_s;  // not one of the 30 (imu.h)
  e = ImuErrors::from_vector(v);
  e.accel_delay_s = delay;
}

QDoubleSpinBox* spin(QWidget* parent, const char* name, double lo, double hi, int decimals,
                     const QString& suffix) {
  auto* s = new QDoubleSpinBox(parent);
  s->setObjectName(QLatin1String(name));
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSuffix(suffix);
  s->setAlignment(Qt::AlignRight);
  s->setKeyboardTracking(false);
  s->setMinimumWidth(110);
  return s;
}

QString minutesSeconds(double s) {
  const long t = std::lround(std::max(0.0, s));
  return QStringLiteral("%1:%2").arg(t / 60).arg(t % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace

const std::array<SensorGradeChoice, 3>& sensorGradeChoices() {
  static const std::array<SensorGradeChoice, 3> choices = {{
      {QT_TRANSLATE_NOOP("rinscal::ui::CalibrationPanel", "Navigation grade (paper)"), 1.0},
      {QT_TRANSLATE_NOOP("rinscal::ui::CalibrationPanel", "Degraded (5 \u00d7 noise)"), 5.0},
      {QT_TRANSLATE_NOOP("rinscal::ui::CalibrationPanel", "Noise-free"), 0.0},
  }};
  return choices;
}

QString progressText(const CalibrationProgress& p, double etaS) {
  QString phase;
  switch (p.phase) {
    case Phase::Alignment:
      phase = CalibrationPanel::tr("Coarse alignment");
      break;
    case Phase::Reverse:
      phase = CalibrationPanel::tr("Reverse pass, round %1 of %2").arg(p.round).arg(p.rounds);
      break;
    case Phase::Forward:
      phase = CalibrationPanel::tr("Forward pass, round %1 of %2").arg(p.round).arg(p.rounds);
      break;
  }
  const QString eta = etaS >= 0.0 ? minutesSeconds(etaS) : QStringLiteral("--:--");
  return CalibrationPanel::tr("%1 \u00b7 %2 % \u00b7 ETA %3")
      .arg(phase)
      .arg(static_cast<int>(std::floor(100.0 * p.fraction)))
      .arg(eta);
}

CalibrationPanel::CalibrationPanel(DialogProvider* dialogs, QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("calibrationPanel"));
  base_.filter = default_filter_settings();
  baseScenario_ = default_scenario();

  // Source.
  auto* sourceBox = new QGroupBox(tr("Source"), this);
  sourceGroup_ = new QButtonGroup(this);
  logSource_ = new QRadioButton(tr("Open log"), sourceBox);
  logSource_->setObjectName(QStringLiteral("sourceLog"));
  simSource_ = new QRadioButton(tr("Simulated session"), sourceBox);
  simSource_->setObjectName(QStringLiteral("sourceSimulation"));
  deviceSource_ = new QRadioButton(tr("Connected device"), sourceBox);
  deviceSource_->setObjectName(QStringLiteral("sourceDevice"));
  sourceGroup_->addButton(logSource_, static_cast<int>(db::SessionSource::Log));
  sourceGroup_->addButton(simSource_, static_cast<int>(db::SessionSource::Simulation));
  sourceGroup_->addButton(deviceSource_, static_cast<int>(db::SessionSource::Device));
  simSource_->setChecked(true);
  // Under its source: what it offers, or what it needs first.
  auto sourceDescription = [sourceBox](const QString& text, const char* name) {
    auto* l = new QLabel(text, sourceBox);
    l->setObjectName(QLatin1String(name));
    l->setEnabled(false);
    l->setWordWrap(true);
    l->setContentsMargins(22, 0, 0, 0);
    return l;
  };
  logLabel_ = sourceDescription(tr("no log open (File \u203a Open log)"), "logDescription");
  deviceLabel_ =
      sourceDescription(tr("connect to a unit in the Device dock first (Device \u203a Connect to RINS...)"),
                        "deviceDescription");
  auto* sourceLayout = new QVBoxLayout(sourceBox);
  sourceLayout->setSpacing(2);
  sourceLayout->addWidget(logSource_);
  sourceLayout->addWidget(logLabel_);
  sourceLayout->addWidget(simSource_);
  sourceLayout->addWidget(deviceSource_);
  sourceLayout->addWidget(deviceLabel_);
  deviceNote_ = new QLabel(
      tr("A session on this unit as the Device dock sets it up: its t_c, acceptance limits and recording; "
         "online backtracking with the shipped filter settings and the noise the unit declares, else what "
         "its static dwells show. The result comes to Results and the archive."),
      this);
  deviceNote_->setObjectName(QStringLiteral("deviceNote"));
  deviceNote_->setWordWrap(true);
  deviceNote_->setStyleSheet(QStringLiteral("color: #666;"));
  deviceNote_->hide();  // as wide as the dock is: never what sizes it

  // Scenario.
  scenarioBox_ = new QGroupBox(tr("Simulated session"), this);
  latitude_ = spin(scenarioBox_, "latitude", -89.0, 89.0, 4, tr(" \u00b0"));
  longitude_ = spin(scenarioBox_, "longitude", -180.0, 180.0, 4, tr(" \u00b0"));
  height_ = spin(scenarioBox_, "height", -500.0, 9000.0, 1, tr(" m"));
  heading_ = spin(scenarioBox_, "baseHeading", -180.0, 360.0, 2, tr(" \u00b0"));
  grade_ = new QComboBox(scenarioBox_);
  grade_->setObjectName(QStringLiteral("sensorGrade"));
  for (const SensorGradeChoice& c : sensorGradeChoices()) grade_->addItem(tr(c.name));
  grade_->setToolTip(
      tr("Navigation grade: ring-laser gyros 0.0005 deg/\u221ah, quartz accelerometers "
         "20 ug/\u221aHz (the paper's Section 5); degraded: five times that noise"));
  seed_ = new QSpinBox(scenarioBox_);
  seed_->setObjectName(QStringLiteral("seed"));
  seed_->setRange(0, 1000000);
  seed_->setToolTip(tr("Base seed of the noise sources (as rinscal --batch --seed)"));
  rate_ = spin(scenarioBox_, "rate", 50.0, 2000.0, 0, tr(" Hz"));
  auto* scenarioForm = new QFormLayout(scenarioBox_);
  scenarioForm->addRow(tr("Latitude"), latitude_);
  scenarioForm->addRow(tr("Longitude"), longitude_);
  scenarioForm->addRow(tr("Height"), height_);
  scenarioForm->addRow(tr("Base heading"), heading_);
  scenarioForm->addRow(tr("Sensor grade"), grade_);
  scenarioForm->addRow(tr("Seed"), seed_);
  scenarioForm->addRow(tr("IMU rate"), rate_);
  auto* pathNote = new QLabel(tr("Rotation path and session length: the path editor's."), scenarioBox_);
  pathNote->setStyleSheet(QStringLiteral("color: #666;"));
  pathNote->setWordWrap(true);
  scenarioForm->addRow(pathNote);

  // Settings.
  auto* settingsBox = new QGroupBox(tr("Calibration"), this);
  settingsBox->setObjectName(QStringLiteral("calibrationSettingsBox"));
  scheme_ = new QComboBox(settingsBox);
  scheme_->setObjectName(QStringLiteral("scheme"));
  scheme_->addItem(tr("Backtracking"), static_cast<int>(Scheme::Backtracking));
  scheme_->addItem(tr("Traditional"), static_cast<int>(Scheme::Traditional));
  scheme_->setToolTip(
      tr("Backtracking: a reverse pass over the stored data, then a forward pass (paper "
         "Section 4). Traditional: one forward pass."));
  rounds_ = new QSpinBox(settingsBox);
  rounds_->setObjectName(QStringLiteral("rounds"));
  rounds_->setRange(1, 5);
  measurementRate_ = spin(settingsBox, "measurementRate", 0.5, 100.0, 1, tr(" Hz"));
  accelDelay_ = new QComboBox(settingsBox);
  accelDelay_->setObjectName(QStringLiteral("accelDelay"));
  accelDelay_->addItem(tr("Estimated (the 40th state)"), true);
  accelDelay_->addItem(tr("Off (the paper's 39 states)"), false);
  accelDelay_->setToolTip(
      tr("The accelerometers sampled late against the gyros: estimated as the filter's 40th state, or "
         "left out, where the model check rejects a run whose data show a delay."));
  biasDrift_ = new QComboBox(settingsBox);
  biasDrift_->setObjectName(QStringLiteral("biasDrift"));
  biasDrift_->addItem(tr("From the data (model check)"), static_cast<int>(Drift::FromData));
  biasDrift_->addItem(tr("Random walk of the strengths below"), static_cast<int>(Drift::Estimated));
  biasDrift_->addItem(tr("Off (constant biases)"), static_cast<int>(Drift::Off));
  biasDrift_->setToolTip(
      tr("From the data: constant biases unless the model check finds them drifting, then random walks "
         "of the default strengths. The biases reported are those at the end of the session."));
  biasTemperature_ = new QComboBox(settingsBox);
  biasTemperature_->setObjectName(QStringLiteral("biasTemperature"));
  biasTemperature_->addItem(tr("Off"), false);
  biasTemperature_->addItem(tr("Estimated (6 states)"), true);
  biasTemperature_->setToolTip(
      tr("The biases' temperature coefficients, b(T) = b + k (T - T_mean), as six more states: for a session "
         "whose temperature changes by 2 degC or more (a warm-up). On a steadier session they are left out "
         "with a warning."));
  gyroBiasDrift_ = spin(settingsBox, "gyroBiasDrift", 0.0, 10.0, 4, tr(" deg/h/\u221ah"));
  gyroBiasDrift_->setSingleStep(0.001);
  accelBiasDrift_ = spin(settingsBox, "accelBiasDrift", 0.0, 1e4, 1, tr(" ug/\u221ah"));
  auto* settingsForm = new QFormLayout(settingsBox);
  settingsForm->addRow(tr("Scheme"), scheme_);
  settingsForm->addRow(tr("Rounds"), rounds_);
  settingsForm->addRow(tr("Measurement rate"), measurementRate_);
  settingsForm->addRow(tr("Accelerometer delay"), accelDelay_);
  settingsForm->addRow(tr("Bias drift"), biasDrift_);
  settingsForm->addRow(tr("Gyro bias drift"), gyroBiasDrift_);
  settingsForm->addRow(tr("Accel. bias drift"), accelBiasDrift_);
  settingsForm->addRow(tr("Bias vs temperature"), biasTemperature_);

  auto* noiseBox = new QGroupBox(tr("Sensor noise (the filter's white noise)"), this);
  noiseBox->setObjectName(QStringLiteral("noiseBox"));
  arw_ = spin(noiseBox, "gyroArw", 0.0, 10.0, 6, tr(" deg/\u221ah"));
  arw_->setSingleStep(0.0001);
  arw_->setMinimumWidth(150);
  arw_->setToolTip(tr("Angle random walk of the gyros; an edit makes it the settings' value"));
  vrw_ = spin(noiseBox, "accelVrw", 0.0, 1e5, 2, tr(" ug/\u221aHz"));
  vrw_->setMinimumWidth(150);
  vrw_->setToolTip(tr("Velocity random walk of the accelerometers; an edit makes it the settings' value"));
  arwOrigin_ = new QLabel(noiseBox);
  arwOrigin_->setObjectName(QStringLiteral("gyroArwOrigin"));
  vrwOrigin_ = new QLabel(noiseBox);
  vrwOrigin_->setObjectName(QStringLiteral("accelVrwOrigin"));
  noiseNote_ = new QLabel(noiseBox);
  noiseNote_->setObjectName(QStringLiteral("noiseNote"));
  noiseNote_->setWordWrap(true);
  noiseNote_->setStyleSheet(QStringLiteral("color: #666;"));
  noiseAutomatic_ = new QPushButton(tr("Automatic"), noiseBox);
  noiseAutomatic_->setObjectName(QStringLiteral("noiseAutomaticButton"));
  noiseAutomatic_->setToolTip(
      tr("Back to the noise the unit declares, else what the data's static dwells show, else the defaults"));
  auto* noiseGrid = new QGridLayout(noiseBox);
  noiseGrid->addWidget(new QLabel(tr("Gyro ARW"), noiseBox), 0, 0);
  noiseGrid->addWidget(arw_, 0, 1);
  noiseGrid->addWidget(arwOrigin_, 1, 1);
  noiseGrid->addWidget(new QLabel(tr("Accel. VRW"), noiseBox), 2, 0);
  noiseGrid->addWidget(vrw_, 2, 1);
  noiseGrid->addWidget(vrwOrigin_, 3, 1);
  noiseGrid->addWidget(noiseNote_, 4, 0, 1, 2);
  noiseGrid->addWidget(noiseAutomatic_, 5, 0, 1, 2);
  noiseGrid->setColumnStretch(1, 1);

  auto* priorBox = new QGroupBox(tr("A-priori 1-sigma"), this);
  auto* priorGrid = new QFormLayout(priorBox);
  for (std::size_t k = 0; k < kPriorOrder.size(); ++k) {
    const ParamGroup g = kPriorOrder[k];
    const ParamUnit u = param_group_unit(g);
    auto* s =
        spin(priorBox, param_group_key(g), 0.0, 1e6, 4, QStringLiteral(" ") + QString::fromLatin1(u.unit));
    s->setObjectName(QStringLiteral("prior_%1").arg(QLatin1String(param_group_key(g))));
    priors_[static_cast<std::size_t>(g)] = s;
    priorGrid->addRow(
        report::paramGroupTitle(g).replace(QStringLiteral("Accelerometer"), QStringLiteral("Accel.")), s);
  }
  auto* resetDefaults = new QPushButton(tr("Reset to defaults"), priorBox);
  resetDefaults->setObjectName(QStringLiteral("resetDefaultsButton"));
  resetDefaults->setToolTip(
      tr("Scheme, rounds, measurement rate and a-priori sigmas as shipped, the noise automatic"));
  priorGrid->addRow(resetDefaults);

  // Session.
  auto* sessionBox = new QGroupBox(tr("Session"), this);
  unit_ = new QLineEdit(sessionBox);
  unit_->setObjectName(QStringLiteral("unitSerial"));
  operator_ = new QLineEdit(db::loginName(), sessionBox);
  operator_->setObjectName(QStringLiteral("operatorName"));
  notes_ = new QLineEdit(sessionBox);
  notes_->setObjectName(QStringLiteral("notes"));
  notes_->setPlaceholderText(tr("optional, goes into the archive and the report"));
  auto* sessionForm = new QFormLayout(sessionBox);
  sessionForm->addRow(tr("Unit serial"), unit_);
  sessionForm->addRow(tr("Operator"), operator_);
  sessionForm->addRow(tr("Notes"), notes_);

  auto* limitsBox = new QGroupBox(tr("Acceptance limits"), this);
  limits_ = new LimitsChooser(dialogs, limitsBox);
  auto* limitsLayout = new QVBoxLayout(limitsBox);
  limitsLayout->addWidget(limits_);

  // Run.
  run_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaPlay), tr("Run calibration"), this);
  run_->setObjectName(QStringLiteral("runButton"));
  run_->setDefault(true);
  run_->setMinimumHeight(30);
  cancel_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaStop), tr("Cancel"), this);
  cancel_->setObjectName(QStringLiteral("cancelButton"));
  cancel_->setMinimumHeight(30);
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("calibrationProgress"));
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setTextVisible(true);
  progress_->setFormat(tr("Idle"));
  progress_->setMinimumHeight(22);
  stage_ = new QLabel(tr("Ready."), this);
  stage_->setObjectName(QStringLiteral("calibrationStage"));
  stage_->setWordWrap(true);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_, 2);
  buttons->addWidget(cancel_, 1);

  auto* content = new QWidget;
  auto* v = new QVBoxLayout(content);
  v->setContentsMargins(6, 6, 6, 6);
  v->addWidget(sourceBox);
  v->addWidget(deviceNote_);
  v->addWidget(scenarioBox_);
  v->addWidget(settingsBox);
  v->addWidget(noiseBox);
  v->addWidget(priorBox);
  v->addWidget(sessionBox);
  v->addWidget(limitsBox);
  v->addStretch(1);
  runSettingsBoxes_ = {settingsBox, noiseBox, priorBox, sessionBox, limitsBox};
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 6);
  outer->addWidget(formScrollArea(content, this), 1);
  auto* runBox = new QVBoxLayout;
  runBox->setContentsMargins(8, 0, 8, 0);
  runBox->addLayout(buttons);
  runBox->addWidget(progress_);
  runBox->addWidget(stage_);
  outer->addLayout(runBox);

  setScenario(baseScenario_);
  setUnitSerial(QString::fromStdString(baseScenario_.unit_serial));
  resetFilterDefaults();
  connect(run_, &QPushButton::clicked, this, &CalibrationPanel::runRequested);
  connect(cancel_, &QPushButton::clicked, this, &CalibrationPanel::cancelRequested);
  connect(resetDefaults, &QPushButton::clicked, this, &CalibrationPanel::resetFilterDefaults);
  connect(sourceGroup_, &QButtonGroup::idToggled, this, [this](int, bool) { updateEnabled(); });
  connect(scheme_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { updateEnabled(); });
  connect(biasDrift_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { updateEnabled(); });
  connect(grade_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { updateNoise(); });
  for (QDoubleSpinBox* noise : {arw_, vrw_})
    connect(noise, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] {
      noiseEdited_ = true;
      updateNoise();
    });
  connect(noiseAutomatic_, &QPushButton::clicked, this, &CalibrationPanel::resetNoise);
  updateEnabled();
}

db::SessionSource CalibrationPanel::source() const {
  return static_cast<db::SessionSource>(sourceGroup_->checkedId());
}

void CalibrationPanel::setSource(db::SessionSource source) {
  if (QAbstractButton* b = sourceGroup_->button(static_cast<int>(source))) b->setChecked(true);
}

Scenario CalibrationPanel::scenario() const {
  Scenario s = baseScenario_;
  s.site.latitude_rad = units::deg(latitude_->value());
  s.site.longitude_rad = units::deg(longitude_->value());
  s.site.height_m = height_->value();
  s.heading_rad = units::deg(heading_->value());
  const double k =
      sensorGradeChoices()[static_cast<std::size_t>(std::max(0, grade_->currentIndex()))].noise_scale;
  const SensorGrade paper = default_scenario().sensors;
  s.sensors.gyro_arw_rad_sqrt_s = k * paper.gyro_arw_rad_sqrt_s;
  s.sensors.accel_vrw_m_s_sqrt_s = k * paper.accel_vrw_m_s_sqrt_s;
  s.sensors.gyro_bias_instability_rad_s = k * paper.gyro_bias_instability_rad_s;
  s.sensors.accel_bias_instability_m_s2 = k * paper.accel_bias_instability_m_s2;
  s.sensors.gyro_quantum_rad = k > 0.0 ? paper.gyro_quantum_rad : 0.0;
  s.sensors.accel_quantum_m_s = k > 0.0 ? paper.accel_quantum_m_s : 0.0;
  s.seeds = seeds_from_base(static_cast<std::uint64_t>(seed_->value()));
  s.rate_hz = rate_->value();
  s.unit_serial = unitSerial().toStdString();
  return s;
}

void CalibrationPanel::setScenario(const Scenario& s) {
  baseScenario_ = s;
  latitude_->setValue(units::to_deg(s.site.latitude_rad));
  longitude_->setValue(units::to_deg(s.site.longitude_rad));
  height_->setValue(s.site.height_m);
  heading_->setValue(units::to_deg(s.heading_rad));
  rate_->setValue(s.rate_hz);
  // The seed shown is the base seed when the seeds follow seeds_from_base(), else 0.
  const std::uint64_t base = s.seeds.gyro_white >= 1 ? (s.seeds.gyro_white - 1) / 4 : 0;
  const NoiseSeeds derived = seeds_from_base(base);
  seed_->setValue(derived.gyro_white == s.seeds.gyro_white && derived.accel_bias == s.seeds.accel_bias
                      ? static_cast<int>(base)
                      : 0);
}

CalibrationSettings CalibrationPanel::settings() const {
  CalibrationSettings s = base_;
  s.scheme = static_cast<Scheme>(scheme_->currentData().toInt());
  s.rounds = rounds_->value();
  s.filter.measurement_rate_hz = measurementRate_->value();
  s.filter.estimate_accel_delay = accelDelay_->currentData().toBool();
  s.filter.estimate_bias_temperature = biasTemperature_->currentData().toBool();
  const auto drift = static_cast<Drift>(biasDrift_->currentData().toInt());
  s.filter.estimate_bias_drift = drift != Drift::Off;
  const bool strengths = drift == Drift::Estimated;
  s.filter.gyro_bias_drift_rad_s_sqrt_s =
      strengths ? units::deg_per_h_per_sqrt_h(gyroBiasDrift_->value()) : 0.0;
  s.filter.accel_bias_drift_m_s2_sqrt_s = strengths ? units::ug_per_sqrt_h(accelBiasDrift_->value()) : 0.0;
  for (ParamGroup g : kPriorOrder)
    setGroupSigma(s.filter.prior_sigma, g,
                  priors_[static_cast<std::size_t>(g)]->value() * param_group_unit(g).si_per_unit);
  if (noiseEdited_) {
    s.noise_origin = NoiseOrigin::Settings;
    s.filter.gyro_arw_rad_sqrt_s = units::deg_per_sqrt_h(arw_->value());
    s.filter.accel_vrw_m_s_sqrt_s = units::ug_per_sqrt_hz(vrw_->value());
  }
  return s;
}

CalibrationSettings CalibrationPanel::runSettings() const {
  CalibrationSettings s = settings();
  if (source() == db::SessionSource::Simulation) match_sensor_noise(s, scenario().sensors);
  return s;
}

NoiseReport CalibrationPanel::plannedNoise() const {
  const bool fromLog = source() == db::SessionSource::Log && noiseId_;
  return resolve_noise(runSettings(), fromLog ? *noiseId_ : NoiseIdentification{});
}

void CalibrationPanel::setNoiseIdentification(std::shared_ptr<const NoiseIdentification> id, bool analysing) {
  noiseId_ = std::move(id);
  noiseAnalysing_ = analysing;
  updateNoise();
}

void CalibrationPanel::resetNoise() {
  const FilterSettings defaults = default_filter_settings();
  base_.noise_origin = NoiseOrigin::Defaults;
  base_.identify_noise = true;
  base_.filter.gyro_arw_rad_sqrt_s = defaults.gyro_arw_rad_sqrt_s;
  base_.filter.accel_vrw_m_s_sqrt_s = defaults.accel_vrw_m_s_sqrt_s;
  noiseEdited_ = false;
  updateNoise();
}

void CalibrationPanel::updateNoise() {
  const NoiseReport planned = plannedNoise();
  if (!noiseEdited_) {
    const QSignalBlocker blockArw(arw_), blockVrw(vrw_);
    arw_->setValue(units::to_deg_per_sqrt_h(planned.gyro_arw_rad_sqrt_s));
    vrw_->setValue(units::to_ug_per_sqrt_hz(planned.accel_vrw_m_s_sqrt_s));
  }
  arwOrigin_->setText(report::noiseOriginText(planned.gyro_origin));
  vrwOrigin_->setText(report::noiseOriginText(planned.accel_origin));
  QString note;
  if (noiseEdited_)
    note = tr("As set here, whatever the data show; the result checks them against the data.");
  else if (source() == db::SessionSource::Simulation)
    note = tr("The simulated unit declares its sensors' noise.");
  else if (source() == db::SessionSource::Log && noiseAnalysing_)
    note = tr("Identifying the log's noise from its static dwells...");
  else if (source() == db::SessionSource::Log && noiseId_ && !noiseId_->reason.empty())
    note = QString::fromStdString(noiseId_->reason) + QLatin1Char('.');
  else if (source() == db::SessionSource::Log && noiseId_)
    note = tr("From the log's %n static dwell(s) (Allan deviation, the noisiest axis of each triad).",
              nullptr, static_cast<int>(noiseId_->dwells.size()));
  noiseNote_->setText(note);
  noiseNote_->setVisible(!note.isEmpty());
}

void CalibrationPanel::setSettings(const CalibrationSettings& s) {
  base_ = s;
  scheme_->setCurrentIndex(scheme_->findData(static_cast<int>(s.scheme)));
  rounds_->setValue(s.rounds);
  measurementRate_->setValue(s.filter.measurement_rate_hz);
  accelDelay_->setCurrentIndex(accelDelay_->findData(s.filter.estimate_accel_delay));
  biasTemperature_->setCurrentIndex(biasTemperature_->findData(s.filter.estimate_bias_temperature));
  const FilterSettings& f = s.filter;
  const Drift drift = f.drift_from_data() ? Drift::FromData : f.drifts() ? Drift::Estimated : Drift::Off;
  biasDrift_->setCurrentIndex(biasDrift_->findData(static_cast<int>(drift)));
  // Shown as the strengths a random walk would take: the settings' own, else the defaults.
  gyroBiasDrift_->setValue(units::to_deg_per_h_per_sqrt_h(
      drift == Drift::Estimated ? f.gyro_bias_drift_rad_s_sqrt_s : default_gyro_bias_drift_rad_s_sqrt_s()));
  accelBiasDrift_->setValue(units::to_ug_per_sqrt_h(
      drift == Drift::Estimated ? f.accel_bias_drift_m_s2_sqrt_s : default_accel_bias_drift_m_s2_sqrt_s()));
  for (ParamGroup g : kPriorOrder)
    priors_[static_cast<std::size_t>(g)]->setValue(groupSigma(s.filter.prior_sigma, g) /
                                                   param_group_unit(g).si_per_unit);
  noiseEdited_ = s.noise_origin == NoiseOrigin::Settings;
  if (noiseEdited_) {
    const QSignalBlocker blockArw(arw_), blockVrw(vrw_);
    arw_->setValue(units::to_deg_per_sqrt_h(s.filter.gyro_arw_rad_sqrt_s));
    vrw_->setValue(units::to_ug_per_sqrt_hz(s.filter.accel_vrw_m_s_sqrt_s));
  }
  updateEnabled();
}

void CalibrationPanel::resetFilterDefaults() {
  CalibrationSettings s;
  s.filter = default_filter_settings();
  setSettings(s);
}

QString CalibrationPanel::unitSerial() const { return unit_->text().trimmed(); }
QString CalibrationPanel::operatorName() const { return operator_->text().trimmed(); }
QString CalibrationPanel::notes() const { return notes_->text(); }
void CalibrationPanel::setUnitSerial(const QString& serial) { unit_->setText(serial); }
void CalibrationPanel::setOperatorName(const QString& name) { operator_->setText(name); }

void CalibrationPanel::setLogDescription(const QString& text, const QString& unitSerial) {
  haveLog_ = !text.isEmpty();
  logLabel_->setText(haveLog_ ? text : tr("no log open (File \u203a Open log)"));
  if (haveLog_) {
    setSource(db::SessionSource::Log);
    if (!unitSerial.isEmpty()) setUnitSerial(unitSerial);
  } else if (source() == db::SessionSource::Log) {
    setSource(db::SessionSource::Simulation);
  }
  updateEnabled();
}

void CalibrationPanel::setDeviceDescription(const QString& text) {
  haveDevice_ = !text.isEmpty();
  deviceLabel_->setText(haveDevice_
                            ? text
                            : tr("connect to a unit in the Device dock first (Device \u203a Connect to "
                                 "RINS...)"));
  if (!haveDevice_ && source() == db::SessionSource::Device) setSource(db::SessionSource::Simulation);
  updateEnabled();
}

void CalibrationPanel::setRunning(bool running) {
  running_ = running;
  if (running) {
    progress_->setValue(0);
    progress_->setFormat(tr("Starting..."));
    progress_->setStyleSheet(QString());
  }
  updateEnabled();
}

void CalibrationPanel::showStage(const QString& text) {
  stage_->setText(text + QStringLiteral("..."));
  progress_->setFormat(text);
}

void CalibrationPanel::showProgress(const CalibrationProgress& p, double elapsedS, double etaS) {
  progress_->setValue(static_cast<int>(std::lround(1000.0 * p.fraction)));
  progress_->setFormat(progressText(p, etaS));
  stage_->setText(
      tr("Data time %1 s \u00b7 elapsed %2").arg(p.data_time_s, 0, 'f', 0).arg(minutesSeconds(elapsedS)));
}

void CalibrationPanel::showFinished(const QString& text, bool good) {
  progress_->setFormat(text);
  if (good) progress_->setValue(progress_->maximum());
  stage_->setText(text);
}

void CalibrationPanel::updateEnabled() {
  logSource_->setEnabled(haveLog_ && !running_);
  logLabel_->setEnabled(haveLog_);
  simSource_->setEnabled(!running_);
  deviceSource_->setEnabled(haveDevice_ && !running_);
  deviceLabel_->setEnabled(haveDevice_);
  const bool sim = source() == db::SessionSource::Simulation;
  const bool device = source() == db::SessionSource::Device;
  scenarioBox_->setEnabled(sim && !running_);
  // A device session takes none of them: shown, they would say otherwise.
  for (QWidget* box : runSettingsBoxes_) box->setVisible(!device);
  deviceNote_->setVisible(device);
  for (QWidget* w : std::initializer_list<QWidget*>{scheme_, measurementRate_, accelDelay_, biasDrift_,
                                                    biasTemperature_, unit_, operator_, notes_, limits_})
    w->setEnabled(!running_);
  const bool strengths = biasDrift_->currentData().toInt() == static_cast<int>(Drift::Estimated);
  for (QWidget* w : std::initializer_list<QWidget*>{gyroBiasDrift_, accelBiasDrift_})
    w->setEnabled(!running_ && strengths);
  for (QDoubleSpinBox* s : priors_) s->setEnabled(!running_);
  for (QWidget* w : std::initializer_list<QWidget*>{arw_, vrw_}) w->setEnabled(!running_);
  noiseAutomatic_->setEnabled(!running_ && noiseEdited_);
  rounds_->setEnabled(!running_ && scheme_->currentData().toInt() == static_cast<int>(Scheme::Backtracking));
  run_->setEnabled(!running_ &&
                   (sim || (source() == db::SessionSource::Log && haveLog_) || (device && haveDevice_)));
  cancel_->setEnabled(running_);
  updateNoise();
}

}  // namespace rinscal::ui
