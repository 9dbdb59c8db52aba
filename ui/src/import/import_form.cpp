#include "rinscal/ui/import/import_form.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QVBoxLayout>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "rinscal/math/units.h"

namespace rinscal::ui {

namespace {

// "gyro" + "x" -> "gyroX": the object names tests and style sheets find the fields by.
QString fieldName(const QString& prefix, const char* base) {
  const QString b = QLatin1String(base);
  return prefix.isEmpty() ? b : prefix + b.left(1).toUpper() + b.mid(1);
}

// A signed column of the file: +5 is column 5, -4 column 4 negated. 0 is no
// column: the form passes it on and the parser names the field.
class SignedColumnBox : public QSpinBox {
  // No Q_OBJECT (no signals of its own); without this tr() would take QSpinBox's context.
  Q_DECLARE_TR_FUNCTIONS(rinscal::ui::SignedColumnBox)

 public:
  explicit SignedColumnBox(QWidget* parent) : QSpinBox(parent) {
    setRange(-9999, 9999);
    setToolTip(
        tr("The column of the file, from 1; negative: that column negated (the axis points the "
           "other way)"));
  }
  SignedColumn column() const {
    return {static_cast<std::size_t>(std::abs(value())), value() < 0 ? -1.0 : 1.0, {}};
  }
  void setColumn(const SignedColumn& c) { setValue(static_cast<int>(c.column) * (c.sign < 0.0 ? -1 : 1)); }

 protected:
  QString textFromValue(int v) const override {
    return v > 0 ? QStringLiteral("+%1").arg(v) : QString::number(v);
  }
  int valueFromText(const QString& text) const override { return text.trimmed().toInt(); }
  QValidator::State validate(QString& text, int&) const override {
    const QString t = text.trimmed();
    if (t.isEmpty() || t == QLatin1String("+") || t == QLatin1String("-")) return QValidator::Intermediate;
    bool ok = false;
    const int v = t.toInt(&ok);
    return ok && v >= minimum() && v <= maximum() ? QValidator::Acceptable : QValidator::Invalid;
  }
};

// A number as typed, in the C locale or the user's; NaN when empty or not a number.
double numberOf(const QLineEdit* e) {
  const QString t = e->text().trimmed();
  bool ok = false;
  double v = QLocale::c().toDouble(t, &ok);
  if (!ok) v = QLocale().toDouble(t, &ok);
  return ok ? v : std::numeric_limits<double>::quiet_NaN();
}

// 15 significant digits: a number typed into a profile shows as typed.
void setNumber(QLineEdit* e, double v) { e->setText(QString::number(v, 'g', 15)); }

QLineEdit* numberEdit(QWidget* parent, const QString& name, const QString& placeholder) {
  auto* e = new QLineEdit(parent);
  e->setObjectName(name);
  e->setPlaceholderText(placeholder);
  return e;
}

// A combo box whose items carry the profile's word as their data.
QComboBox* wordCombo(QWidget* parent, const QString& name,
                     const std::vector<std::pair<QString, QString>>& items) {
  auto* c = new QComboBox(parent);
  c->setObjectName(name);
  for (const auto& [label, word] : items) c->addItem(label, word);
  return c;
}

QComboBox* unitCombo(QWidget* parent, const QString& name, ImportUnits which) {
  auto* c = new QComboBox(parent);
  c->setObjectName(name);
  for (const std::string& u : import_unit_names(which))
    c->addItem(QString::fromStdString(u), QString::fromStdString(u));
  return c;
}

std::string wordOf(const QComboBox* c) { return c->currentData().toString().toStdString(); }

// Selects the item of `word`, adding it when the list lacks it (a delimiter
// the list does not offer), so that a loaded profile shows what it says.
void setWord(QComboBox* c, const std::string& word) {
  const QString w = QString::fromStdString(word);
  int i = c->findData(w);
  if (i < 0) {
    c->addItem(QStringLiteral("\"%1\"").arg(w), w);
    i = c->count() - 1;
  }
  c->setCurrentIndex(i);
}

QWidget* row(QWidget* parent, std::initializer_list<QWidget*> widgets) {
  auto* w = new QWidget(parent);
  auto* h = new QHBoxLayout(w);
  h->setContentsMargins(0, 0, 0, 0);
  for (QWidget* x : widgets) h->addWidget(x, 1);
  return w;
}

struct LayoutRows {
  QComboBox* delimiter = nullptr;
  QComboBox* decimal = nullptr;
  QSpinBox* skipLines = nullptr;

  void add(QFormLayout* form, QWidget* parent, const QString& prefix) {
    delimiter =
        wordCombo(parent, fieldName(prefix, "delimiter"),
                  {{QObject::tr(", comma"), QStringLiteral(",")},
                   {QObject::tr("; semicolon"), QStringLiteral(";")},
                   {QObject::tr("tab"), QStringLiteral("\t")},
                   {QObject::tr("| bar"), QStringLiteral("|")},
                   {QObject::tr("space"), QStringLiteral(" ")},
                   {QObject::tr("white space (runs of blanks, tabs)"), QStringLiteral("whitespace")}});
    decimal = wordCombo(
        parent, fieldName(prefix, "decimal"),
        {{QObject::tr(". point"), QStringLiteral(".")}, {QObject::tr(", comma"), QStringLiteral(",")}});
    skipLines = new QSpinBox(parent);
    skipLines->setObjectName(fieldName(prefix, "skipLines"));
    skipLines->setRange(0, 1000000);
    skipLines->setToolTip(
        QObject::tr("Lines before the data, not read; after them, lines starting with # are comments"));
    form->addRow(QObject::tr("Delimiter"), delimiter);
    form->addRow(QObject::tr("Decimal mark"), decimal);
    form->addRow(QObject::tr("Header lines"), skipLines);
  }
  TextLayout value() const {
    TextLayout t;
    const std::string d = wordOf(delimiter);
    t.whitespace = d == "whitespace";
    if (!t.whitespace && !d.empty()) t.delimiter = d[0];
    t.decimal = wordOf(decimal).at(0);
    t.skip_lines = static_cast<std::size_t>(skipLines->value());
    return t;
  }
  void set(const TextLayout& t) {
    setWord(delimiter, t.whitespace ? std::string("whitespace") : std::string(1, t.delimiter));
    setWord(decimal, std::string(1, t.decimal));
    skipLines->setValue(static_cast<int>(t.skip_lines));
  }
};

struct TimeRows {
  QComboBox* mode = nullptr;  // "column" or "counter"
  QSpinBox* column = nullptr;
  QComboBox* unit = nullptr;
  QLineEdit* rate = nullptr;  // a counter's rate, Hz

  void add(QFormLayout* form, QWidget* parent, const QString& prefix) {
    mode = wordCombo(parent, fieldName(prefix, "timeMode"),
                     {{QObject::tr("time stamp column"), QStringLiteral("column")},
                      {QObject::tr("sample counter"), QStringLiteral("counter")}});
    column = new QSpinBox(parent);
    column->setObjectName(fieldName(prefix, "timeColumn"));
    column->setRange(0, 9999);
    column->setValue(1);
    unit = unitCombo(parent, fieldName(prefix, "timeUnit"), ImportUnits::Time);
    rate = numberEdit(parent, fieldName(prefix, "counterRate"), QObject::tr("Hz"));
    rate->setToolTip(QObject::tr("t = counter / rate"));
    form->addRow(QObject::tr("Time from"), mode);
    form->addRow(QObject::tr("Column, unit"), row(parent, {column, unit}));
    form->addRow(QObject::tr("Counter rate (Hz)"), rate);
  }
  bool counter() const { return wordOf(mode) == "counter"; }
  void updateEnabled() {
    unit->setEnabled(!counter());
    rate->setEnabled(counter());
  }
  TimeColumn value() const {
    TimeColumn t;
    t.column = static_cast<std::size_t>(column->value());
    t.counter = counter();
    if (t.counter)
      t.rate_hz = numberOf(rate);
    else
      t.unit = wordOf(unit);
    return t;
  }
  void set(const TimeColumn& t) {
    setWord(mode, t.counter ? "counter" : "column");
    column->setValue(static_cast<int>(t.column));
    if (t.counter)
      setNumber(rate, t.rate_hz);
    else
      setWord(unit, t.unit);
  }
};

struct TriadRows {
  bool gyro = true;
  QComboBox* kind = nullptr;
  QComboBox* unit = nullptr;
  QLineEdit* scale = nullptr;  // a pulse's size: arcsec (gyro) or m/s (accel)
  std::array<SignedColumnBox*, 3> axes{};

  void add(QFormLayout* form, QWidget* parent, const QString& prefix, bool isGyro) {
    gyro = isGyro;
    kind = wordCombo(parent, fieldName(prefix, "kind"),
                     {{QObject::tr("rate"), QStringLiteral("rate")},
                      {QObject::tr("increment"), QStringLiteral("increment")}});
    kind->setToolTip(QObject::tr("rate: the mean over the interval that ends at the time stamp"));
    unit = new QComboBox(parent);
    unit->setObjectName(fieldName(prefix, "unit"));
    refillUnits();
    scale = numberEdit(parent, fieldName(prefix, "scale"),
                       gyro ? QObject::tr("arcsec per pulse") : QObject::tr("m/s per pulse"));
    const char* names[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      axes[i] = new SignedColumnBox(parent);
      axes[i]->setObjectName(fieldName(prefix, names[i]));
      axes[i]->setValue((gyro ? 2 : 5) + i);
    }
    form->addRow(QObject::tr("Kind, unit"), row(parent, {kind, unit}));
    form->addRow(QObject::tr("Pulse size"), scale);
    form->addRow(QObject::tr("Columns x, y, z"), row(parent, {axes[0], axes[1], axes[2]}));
  }
  bool rate() const { return wordOf(kind) == "rate"; }
  ImportUnits units() const {
    return gyro ? (rate() ? ImportUnits::GyroRate : ImportUnits::GyroIncrement)
                : (rate() ? ImportUnits::AccelRate : ImportUnits::AccelIncrement);
  }
  // The units of the kind chosen; the same unit stays when the kind offers it.
  void refillUnits() {
    const QString was = unit->currentData().toString();
    unit->clear();
    for (const std::string& u : import_unit_names(units()))
      unit->addItem(QString::fromStdString(u), QString::fromStdString(u));
    const int i = unit->findData(was);
    if (i >= 0) unit->setCurrentIndex(i);
  }
  void updateEnabled() { scale->setEnabled(wordOf(unit) == "pulse"); }
  TriadColumns value() const {
    TriadColumns t;
    t.rate = rate();
    t.unit = wordOf(unit);
    if (t.unit == "pulse") t.scale = numberOf(scale);
    for (int i = 0; i < 3; ++i) t.axes[i] = axes[i]->column();
    return t;
  }
  void set(const TriadColumns& t) {
    setWord(kind, t.rate ? "rate" : "increment");
    setWord(unit, t.unit);
    if (t.unit == "pulse") setNumber(scale, t.scale);
    for (int i = 0; i < 3; ++i) axes[i]->setColumn(t.axes[i]);
  }
};

struct AngleRows {
  QComboBox* unit = nullptr;
  QLineEdit* countsPerRev = nullptr;
  SignedColumnBox* outer = nullptr;
  SignedColumnBox* inner = nullptr;

  void add(QFormLayout* form, QWidget* parent, const QString& prefix, int firstColumn) {
    unit = unitCombo(parent, fieldName(prefix, "unit"), ImportUnits::Angle);
    countsPerRev =
        numberEdit(parent, fieldName(prefix, "countsPerRev"), QObject::tr("counts per revolution"));
    outer = new SignedColumnBox(parent);
    outer->setObjectName(fieldName(prefix, "outer"));
    outer->setValue(firstColumn);
    inner = new SignedColumnBox(parent);
    inner->setObjectName(fieldName(prefix, "inner"));
    inner->setValue(firstColumn + 1);
    form->addRow(QObject::tr("Angle unit"), unit);
    form->addRow(QObject::tr("Counts per rev"), countsPerRev);
    form->addRow(QObject::tr("Columns outer, inner"), row(parent, {outer, inner}));
  }
  void updateEnabled() { countsPerRev->setEnabled(wordOf(unit) == "counts"); }
  GimbalColumns value() const {
    GimbalColumns g;
    g.unit = wordOf(unit);
    if (g.unit == "counts") g.counts_per_rev = numberOf(countsPerRev);
    g.outer = outer->column();
    g.inner = inner->column();
    return g;
  }
  void set(const GimbalColumns& g) {
    setWord(unit, g.unit);
    if (g.unit == "counts") setNumber(countsPerRev, g.counts_per_rev);
    outer->setColumn(g.outer);
    inner->setColumn(g.inner);
  }
};

// The IMU temperature: a column and its unit, or none (column 0).
struct TemperatureRows {
  QSpinBox* column = nullptr;
  QComboBox* unit = nullptr;

  void add(QFormLayout* form, QWidget* parent) {
    column = new QSpinBox(parent);
    column->setObjectName(QStringLiteral("temperatureColumn"));
    column->setRange(0, 9999);
    column->setSpecialValueText(QObject::tr("none"));
    column->setToolTip(QObject::tr("The column of the IMU temperature, from 1; none: the log has none"));
    unit = unitCombo(parent, QStringLiteral("temperatureUnit"), ImportUnits::Temperature);
    unit->setToolTip(QObject::tr("C: degrees Celsius, K: kelvin, F: degrees Fahrenheit"));
    form->addRow(QObject::tr("Column, unit"), row(parent, {column, unit}));
  }
  void updateEnabled() { unit->setEnabled(column->value() > 0); }
  std::optional<TemperatureColumn> value() const {
    if (column->value() == 0) return std::nullopt;
    TemperatureColumn t;
    t.column = static_cast<std::size_t>(column->value());
    t.unit = wordOf(unit);
    return t;
  }
  void set(const std::optional<TemperatureColumn>& t) {
    column->setValue(t ? static_cast<int>(t->column) : 0);
    if (t) setWord(unit, t->unit);
  }
};

QGroupBox* group(QWidget* parent, const QString& title, const char* name, QFormLayout*& form) {
  auto* g = new QGroupBox(title, parent);
  g->setObjectName(QLatin1String(name));
  form = new QFormLayout(g);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  return g;
}

}  // namespace

struct ImportForm::Sections {
  QGroupBox* layoutBox = nullptr;
  LayoutRows layout;
  QGroupBox* timeBox = nullptr;
  TimeRows time;
  QGroupBox* gyroBox = nullptr;
  TriadRows gyro;
  QGroupBox* accelBox = nullptr;
  TriadRows accel;
  QComboBox* gimbalSource = nullptr;
  QWidget* anglesRows = nullptr;
  AngleRows angles;
  QGroupBox* gimbalLogBox = nullptr;
  QLineEdit* gimbalLogFile = nullptr;
  LayoutRows logLayout;
  TimeRows logTime;
  AngleRows logAngles;
  QLineEdit* rate = nullptr;
  QLineEdit* latitude = nullptr;
  QLineEdit* longitude = nullptr;
  QLineEdit* height = nullptr;
  QLineEdit* serial = nullptr;
  QGroupBox* temperatureBox = nullptr;
  TemperatureRows temperature;
  std::string name, comment;  // of a loaded profile, written back when it is saved
};

ImportForm::ImportForm(QWidget* parent) : QWidget(parent), s_(std::make_unique<Sections>()) {
  Sections& s = *s_;
  auto* v = new QVBoxLayout(this);
  QFormLayout* f = nullptr;

  s.layoutBox = group(this, tr("Text layout"), "layoutGroup", f);
  s.layout.add(f, s.layoutBox, QString());
  s.timeBox = group(this, tr("Time"), "timeGroup", f);
  s.time.add(f, s.timeBox, QString());
  s.gyroBox = group(this, tr("Gyros"), "gyroGroup", f);
  s.gyro.add(f, s.gyroBox, QStringLiteral("gyro"), true);
  s.accelBox = group(this, tr("Accelerometers"), "accelGroup", f);
  s.accel.add(f, s.accelBox, QStringLiteral("accel"), false);
  s.temperatureBox = group(this, tr("Temperature"), "temperatureGroup", f);
  s.temperature.add(f, s.temperatureBox);

  QGroupBox* gimbalBox = group(this, tr("Gimbal angles"), "gimbalGroup", f);
  s.gimbalSource = wordCombo(gimbalBox, QStringLiteral("gimbalSource"),
                             {{tr("none"), QStringLiteral("none")},
                              {tr("columns of the log"), QStringLiteral("columns")},
                              {tr("a separate gimbal log"), QStringLiteral("log")}});
  f->addRow(tr("Angles from"), s.gimbalSource);
  s.anglesRows = new QWidget(gimbalBox);
  auto* af = new QFormLayout(s.anglesRows);
  af->setContentsMargins(0, 0, 0, 0);
  af->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  s.angles.add(af, s.anglesRows, QStringLiteral("gimbal"), 10);
  f->addRow(s.anglesRows);

  s.gimbalLogBox = group(this, tr("Gimbal log"), "gimbalLogGroup", f);
  s.gimbalLogFile = new QLineEdit(s.gimbalLogBox);
  s.gimbalLogFile->setObjectName(QStringLiteral("gimbalLogFile"));
  s.gimbalLogFile->setPlaceholderText(tr("the encoder log on the IMU log's clock"));
  auto* browse = new QPushButton(tr("Browse..."), s.gimbalLogBox);
  browse->setObjectName(QStringLiteral("gimbalLogBrowse"));
  auto* fileRow = new QWidget(s.gimbalLogBox);
  auto* fh = new QHBoxLayout(fileRow);
  fh->setContentsMargins(0, 0, 0, 0);
  fh->addWidget(s.gimbalLogFile, 1);
  fh->addWidget(browse);
  f->addRow(tr("File"), fileRow);
  const QString gl = QStringLiteral("gimbalLog");
  s.logLayout.add(f, s.gimbalLogBox, gl);
  s.logTime.add(f, s.gimbalLogBox, gl);
  s.logAngles.add(f, s.gimbalLogBox, gl, 2);

  QGroupBox* unitBox = group(this, tr("Unit and site"), "unitGroup", f);
  s.rate = numberEdit(unitBox, QStringLiteral("rate"), tr("Hz"));
  s.rate->setToolTip(tr("The nominal output rate"));
  s.latitude = numberEdit(unitBox, QStringLiteral("latitude"), tr("deg, -90 to 90"));
  s.longitude = numberEdit(unitBox, QStringLiteral("longitude"), tr("deg"));
  s.height = numberEdit(unitBox, QStringLiteral("height"), tr("m, ellipsoidal"));
  s.serial = new QLineEdit(unitBox);
  s.serial->setObjectName(QStringLiteral("unitSerial"));
  s.serial->setPlaceholderText(tr("optional"));
  f->addRow(tr("Output rate (Hz)"), s.rate);
  f->addRow(tr("Latitude (deg)"), s.latitude);
  f->addRow(tr("Longitude (deg)"), s.longitude);
  f->addRow(tr("Height (m)"), s.height);
  f->addRow(tr("Unit serial"), s.serial);

  for (QWidget* w : {static_cast<QWidget*>(s.layoutBox), static_cast<QWidget*>(s.timeBox),
                     static_cast<QWidget*>(s.gyroBox), static_cast<QWidget*>(s.accelBox),
                     static_cast<QWidget*>(s.temperatureBox), static_cast<QWidget*>(gimbalBox),
                     static_cast<QWidget*>(s.gimbalLogBox), static_cast<QWidget*>(unitBox)})
    v->addWidget(w);
  v->addStretch(1);

  connect(browse, &QPushButton::clicked, this, &ImportForm::gimbalLogBrowseRequested);
  for (TriadRows* t : {&s.gyro, &s.accel})
    connect(t->kind, qOverload<int>(&QComboBox::currentIndexChanged), this, [t] { t->refillUnits(); });
  // Every field: enable what applies, then tell the dialog.
  const auto edited = [this] {
    updateEnabled();
    Q_EMIT changed();
  };
  for (QComboBox* c : findChildren<QComboBox*>())
    connect(c, qOverload<int>(&QComboBox::currentIndexChanged), this, edited);
  for (QSpinBox* b : findChildren<QSpinBox*>())
    connect(b, qOverload<int>(&QSpinBox::valueChanged), this, edited);
  for (QLineEdit* e : findChildren<QLineEdit*>())
    if (!qobject_cast<QSpinBox*>(e->parentWidget())) connect(e, &QLineEdit::textChanged, this, edited);
  updateEnabled();
}

ImportForm::~ImportForm() = default;

void ImportForm::updateEnabled() {
  Sections& s = *s_;
  // NovAtel IMR has no temperature field (docs/formats.md).
  for (QWidget* w : {s.layoutBox, s.timeBox, s.gyroBox, s.accelBox, s.temperatureBox}) w->setEnabled(!imr_);
  s.temperature.updateEnabled();
  s.rate->setEnabled(!imr_);
  s.rate->setToolTip(imr_ ? tr("An IMR log's header gives its rate") : tr("The nominal output rate"));
  // An IMR log has no encoder columns: its angles come from a gimbal log.
  if (auto* m = qobject_cast<QStandardItemModel*>(s.gimbalSource->model())) m->item(1)->setEnabled(!imr_);
  if (imr_ && gimbalSource() == GimbalSource::LogColumns) s.gimbalSource->setCurrentIndex(0);
  for (TimeRows* t : {&s.time, &s.logTime}) t->updateEnabled();
  for (TriadRows* t : {&s.gyro, &s.accel}) t->updateEnabled();
  for (AngleRows* a : {&s.angles, &s.logAngles}) a->updateEnabled();
  s.anglesRows->setVisible(gimbalSource() == GimbalSource::LogColumns);
  s.gimbalLogBox->setVisible(gimbalSource() == GimbalSource::GimbalLog);
}

void ImportForm::setImr(bool imr) {
  imr_ = imr;
  updateEnabled();
  Q_EMIT changed();
}

ImportForm::GimbalSource ImportForm::gimbalSource() const {
  const std::string w = wordOf(s_->gimbalSource);
  return w == "columns" ? GimbalSource::LogColumns
         : w == "log"   ? GimbalSource::GimbalLog
                        : GimbalSource::None;
}

QString ImportForm::gimbalLogFile() const {
  return gimbalSource() == GimbalSource::GimbalLog ? s_->gimbalLogFile->text().trimmed() : QString();
}

void ImportForm::setGimbalLogFile(const QString& fileName) {
  setWord(s_->gimbalSource, "log");
  s_->gimbalLogFile->setText(fileName);
}

ImportProfile ImportForm::words() const {
  const Sections& s = *s_;
  ImportProfile p;
  p.name = s.name;
  p.comment = s.comment;
  p.has_text_layout = !imr_;
  if (!imr_) {
    p.text = s.layout.value();
    p.time = s.time.value();
    p.gyro = s.gyro.value();
    p.accel = s.accel.value();
    if (gimbalSource() == GimbalSource::LogColumns) p.gimbal = s.angles.value();
    p.temperature = s.temperature.value();
    p.rate_hz = numberOf(s.rate);
  }
  p.site = {units::deg(numberOf(s.latitude)), units::deg(numberOf(s.longitude)), numberOf(s.height)};
  p.unit_serial = s.serial->text().trimmed().toStdString();
  if (gimbalSource() == GimbalSource::GimbalLog)
    p.gimbal_log = GimbalLogLayout{s.logLayout.value(), s.logTime.value(), s.logAngles.value()};
  return p;
}

void ImportForm::setWords(const ImportProfile& p) {
  Sections& s = *s_;
  {
    const QSignalBlocker quiet(this);  // one changed() for the whole profile
    s.name = p.name;
    s.comment = p.comment;
    if (p.has_text_layout) {
      s.temperature.set(p.temperature);
      s.layout.set(p.text);
      s.time.set(p.time);
      s.gyro.set(p.gyro);
      s.accel.set(p.accel);
      if (p.gimbal) s.angles.set(*p.gimbal);
      setNumber(s.rate, p.rate_hz);
    }
    setNumber(s.latitude, units::to_deg(p.site.latitude_rad));
    setNumber(s.longitude, units::to_deg(p.site.longitude_rad));
    setNumber(s.height, p.site.height_m);
    s.serial->setText(QString::fromStdString(p.unit_serial));
    if (p.gimbal_log) {
      s.logLayout.set(p.gimbal_log->text);
      s.logTime.set(p.gimbal_log->time);
      s.logAngles.set(p.gimbal_log->angles);
    }
    setWord(s.gimbalSource, p.gimbal_log ? "log" : p.gimbal ? "columns" : "none");
    updateEnabled();
  }
  Q_EMIT changed();
}

}  // namespace rinscal::ui
