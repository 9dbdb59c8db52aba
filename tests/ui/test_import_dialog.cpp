// File > Import log...: the short path of test_calibration_gui
// simulated at 100 Hz, written as a native log and in layout (a) of the issue
// (rates in deg/s and g, time in ms, permuted and negated axes, ';' and a
// decimal comma, three header lines; tests/support/import_layouts.h). The
// dialog is driven through its form's widgets: a column beyond the line and
// an axis used twice are named, the fixed form previews the first minute,
// and the imported log calibrates to the native log's estimates within 0.01
// sigma. Profiles saved, loaded and remembered; an IMR log with a separate
// gimbal log chosen in the dialog; a drop opens a native log as it is and
// any other in the dialog. Screenshots of the mapping form, the preview and
// an error.
#include <qwt_plot.h>
#include <qwt_plot_curve.h>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFontInfo>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUrl>
#include <QtTest>
#include <cmath>
#include <fstream>

#include "gui_test_support.h"
#include "import_layouts.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/io/log/gimbal_log.h"
#include "rinscal/io/log/import_profile.h"
#include "rinscal/io/log/imr.h"
#include "rinscal/io/log/native_log.h"
#include "rinscal/math/units.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/ui/calibration/calibration_panel.h"
#include "rinscal/ui/calibration/calibration_run.h"
#include "rinscal/ui/calibration/calibration_workbench.h"
#include "rinscal/ui/calibration/log_loader.h"
#include "rinscal/ui/import/import_dialog.h"
#include "rinscal/ui/import/import_form.h"
#include "rinscal/ui/import/preview_plot.h"
#include "rinscal/ui/path/path_table_model.h"
#include "rinscal/ui/window/dialog_provider.h"
#include "rinscal/ui/window/main_window.h"

using namespace rinscal;
using namespace rinscal::ui;
using rinscal::test::kShortPath;
using rinscal::test::screenshotPath;

namespace {

template <class W>
W* child(QObject* parent, const char* name) {
  W* w = parent->findChild<W*>(QLatin1String(name));
  if (!w) qFatal("no widget %s", name);
  return w;
}

void choose(QObject* form, const char* combo, const QString& word) {
  QComboBox* c = child<QComboBox>(form, combo);
  const int i = c->findData(word);
  if (i < 0) qFatal("%s offers no %s", combo, qPrintable(word));
  c->setCurrentIndex(i);
}

void setColumn(QObject* form, const char* box, int column) { child<QSpinBox>(form, box)->setValue(column); }
void setText(QObject* form, const char* edit, const QString& text) {
  child<QLineEdit>(form, edit)->setText(text);
}
QString digits(double x) { return QString::number(x, 'g', 15); }  // as a user types them

std::vector<QwtPlotCurve*> curves(QwtPlot* plot) {
  std::vector<QwtPlotCurve*> out;
  for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve))
    out.push_back(static_cast<QwtPlotCurve*>(item));
  return out;
}

}  // namespace

class TestImportDialog : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  QueuedDialogProvider* dialogs_ = nullptr;
  Scenario scenario_;
  ImuLog native_;
  QString nativeFile_, foreignFile_;

  QString file(const QString& name) const { return QDir(dir_.path()).filePath(name); }

  std::unique_ptr<MainWindow> makeWindow(const QString& archive) {
    auto w = test::makeTestWindow(archive, &dialogs_);
    w->pathModel()->resetPath(path_from_json(kShortPath));
    w->calibration()->panel()->setOperatorName(QStringLiteral("tester"));
    return w;
  }

  // Layout (a) word by word, as a user fills in the form.
  void fillLayoutA(ImportForm* f) {
    choose(f, "delimiter", QStringLiteral(";"));
    choose(f, "decimal", QStringLiteral(","));
    child<QSpinBox>(f, "skipLines")->setValue(3);
    choose(f, "timeMode", QStringLiteral("column"));
    setColumn(f, "timeColumn", 1);
    choose(f, "timeUnit", QStringLiteral("ms"));
    choose(f, "gyroKind", QStringLiteral("rate"));
    choose(f, "gyroUnit", QStringLiteral("deg/s"));
    setColumn(f, "gyroX", 5);
    setColumn(f, "gyroY", -4);
    setColumn(f, "gyroZ", 6);
    choose(f, "accelKind", QStringLiteral("rate"));
    choose(f, "accelUnit", QStringLiteral("g"));
    setColumn(f, "accelX", 8);
    setColumn(f, "accelY", -7);
    setColumn(f, "accelZ", 9);
    choose(f, "gimbalSource", QStringLiteral("columns"));
    choose(f, "gimbalUnit", QStringLiteral("deg"));
    setColumn(f, "gimbalOuter", 10);
    setColumn(f, "gimbalInner", 11);
    fillUnit(f, QStringLiteral("100"));
  }

  void fillUnit(ImportForm* f, const QString& rate) {
    setText(f, "rate", rate);
    setText(f, "latitude", digits(units::to_deg(scenario_.site.latitude_rad)));
    setText(f, "longitude", digits(units::to_deg(scenario_.site.longitude_rad)));
    setText(f, "height", digits(scenario_.site.height_m));
    setText(f, "unitSerial", QStringLiteral("RINS-LOG-7"));
  }

  // The calibration of the window's open log, with the panel's settings.
  CalibrationOutcome calibrate(MainWindow* w) {
    CalibrationWorkbench* wb = w->calibration();
    QSignalSpy done(wb->controller(), &CalibrationController::finished);
    QTest::mouseClick(wb->panel()->runButton(), Qt::LeftButton);
    if (done.count() == 0 && !done.wait(120000)) qFatal("the calibration did not finish");
    return done.first().first().value<CalibrationOutcome>();
  }

  bool openNative(MainWindow* w) {
    QSignalSpy loaded(w->logLoader(), &LogLoader::loaded);
    w->openLogFile(nativeFile_);
    return loaded.wait(30000);
  }

  static bool drop(MainWindow* w, const QString& fileName) {
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(fileName)});
    const QPointF at(w->width() / 2.0, w->height() / 2.0);
    QDragEnterEvent enter(at.toPoint(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w, &enter);
    QDropEvent dropped(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w, &dropped);
    return enter.isAccepted() && dropped.isAccepted();
  }

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QCoreApplication::setOrganizationName(QStringLiteral("RINScalTest"));
    QCoreApplication::setApplicationName(QStringLiteral("test_import_dialog"));
    scenario_ = default_scenario();
    scenario_.path = path_from_json(kShortPath);
    scenario_.duration_s = scenario_.path.end_s;
    scenario_.rate_hz = 100.0;
    scenario_.unit_serial = "RINS-LOG-7";
    native_ = simulate_log(scenario_);
    nativeFile_ = file(QStringLiteral("session.rlog"));
    write_native_log(native_, QFile::encodeName(nativeFile_).toStdString());
    foreignFile_ = file(QStringLiteral("unit-export.txt"));
    std::ofstream(QFile::encodeName(foreignFile_).toStdString(), std::ios::binary)
        << test::rate_layout(native_);
  }
  void init() { QSettings().clear(); }

  void importedLogCalibratesAsTheNativeOne() {
    auto w = makeWindow(file(QStringLiteral("import.sqlite")));
    QVERIFY(openNative(w.get()));
    const CalibrationOutcome native = calibrate(w.get());
    QCOMPARE(int(native.state), int(db::SessionState::Complete));

    ImportDialog* d = w->importLogFile(foreignFile_);
    QVERIFY(d->isVisible());
    ImportForm* f = d->form();
    // The first lines, numbered, in a fixed-pitch font.
    QPlainTextEdit* lines = d->linesView();
    QVERIFY(QFontInfo(lines->font()).fixedPitch());
    QVERIFY(lines->toPlainText().startsWith(QStringLiteral("  1  Unit RINS-0042 export\n")));
    QVERIFY(lines->toPlainText().contains(QStringLiteral("\n  4  10;0;21,5;")));
    // An empty form is not a profile: the first field it lacks is named.
    QVERIFY(!d->okButton()->isEnabled());
    QCOMPARE(d->validationLabel()->text(), QStringLiteral("profile: rate_hz: expected a number > 0 (Hz)"));

    fillLayoutA(f);
    // A column beyond the line: the reader names the file, the line, the column and the field.
    setColumn(f, "gimbalInner", 12);
    d->validateNow();
    QVERIFY(!d->okButton()->isEnabled());
    QVERIFY(!d->logImport());
    const QString beyond = d->validationLabel()->text();
    QVERIFY2(beyond.startsWith(foreignFile_ +
                               QStringLiteral(":4: column 12: beyond the line's 11 columns (profile field "
                                              "gimbal.inner)\nline 4: 10;0;21,5;")),
             qPrintable(beyond));
    QCOMPARE(d->linesView()->extraSelections().size(), 1);
    QCOMPARE(d->linesView()->extraSelections()[0].cursor.blockNumber(), 3);  // line 4 marked
    QCoreApplication::processEvents();  // the layout takes the message's height
    d->grab().save(screenshotPath(QStringLiteral("import_error")));
    // An axis used twice: the parser names the field.
    setColumn(f, "gimbalInner", 11);
    setColumn(f, "gyroY", 5);
    d->validateNow();
    QCOMPARE(d->validationLabel()->text(), QStringLiteral("profile: gyro.y: column 5 is already gyro.x"));
    QVERIFY(!d->okButton()->isEnabled());
    setColumn(f, "gyroY", -4);

    // Fixed: valid as the form changes (after the pause), with a preview of the first minute.
    QSignalSpy validated(d, &ImportDialog::validated);
    QVERIFY(validated.wait(2000));
    QCOMPARE(validated.last().first().toBool(), true);
    QVERIFY2(d->okButton()->isEnabled(), qPrintable(d->validationLabel()->text()));
    QVERIFY(d->linesView()->extraSelections().isEmpty());
    const ImuLog imported = read_log(QFile::encodeName(foreignFile_).toStdString(), *d->logImport());
    std::size_t firstMinute = 0;
    while (firstMinute < imported.samples.size() &&
           imported.samples[firstMinute].t_s <= imported.samples.front().t_s + ImportDialog::kPreviewSeconds)
      ++firstMinute;
    QVERIFY2(firstMinute >= 6000 && firstMinute <= 6001, qPrintable(QString::number(firstMinute)));
    QCOMPARE(d->validationLabel()->text(),
             QStringLiteral("Read %1 samples, %2 s from t = %3 s (the start of the log) at 100 Hz; gimbal "
                            "angles: from the log's columns")
                 .arg(firstMinute)
                 .arg(imported.samples[firstMinute - 1].t_s - imported.samples[0].t_s, 0, 'f', 2)
                 .arg(imported.samples[0].t_s, 0, 'g', 9));
    ImportPreviewPlot* plot = d->previewPlot();
    const auto gyro = curves(plot->gyroPlot()), accel = curves(plot->accelPlot()),
               gimbal = curves(plot->gimbalPlot());
    QCOMPARE(int(gyro.size()), 3);
    QCOMPARE(int(accel.size()), 3);
    QCOMPARE(int(gimbal.size()), 2);
    for (const auto* set : {&gyro, &accel, &gimbal})
      for (QwtPlotCurve* c : *set) QCOMPARE(std::size_t(c->dataSize()), firstMinute);
    // The curves are the native samples as rates: deg/s and m/s^2 on the IMU's axes.
    for (std::size_t i : {std::size_t(1), std::size_t(4321)}) {
      const ImuSample& s = native_.samples[i];
      const double dt = s.t_s - native_.samples[i - 1].t_s;
      QVERIFY(std::abs(gyro[1]->sample(i).y() - units::to_deg_per_s(s.dtheta_rad.y() / dt)) < 1e-9);
      QVERIFY(std::abs(accel[2]->sample(i).y() - s.dv_m_s.z() / dt) < 1e-9);
      QVERIFY(std::abs(accel[0]->sample(i).y() - s.dv_m_s.x() / dt) < 1e-9);
    }
    d->linesView()->moveCursor(QTextCursor::Start);
    QCoreApplication::processEvents();
    d->grab().save(screenshotPath(QStringLiteral("import_preview")));
    f->grab().save(screenshotPath(QStringLiteral("import_mapping")));

    // OK: the log opens as a native one does and calibrates to its estimates.
    QSignalSpy loaded(w->logLoader(), &LogLoader::loaded);
    QTest::mouseClick(d->okButton(), Qt::LeftButton);
    QVERIFY(loaded.wait(30000));
    QCOMPARE(w->currentLog()->samples.size(), native_.samples.size());
    QCOMPARE(w->calibration()->panel()->unitSerial(), QStringLiteral("RINS-LOG-7"));
    const CalibrationOutcome outcome = calibrate(w.get());
    QCOMPARE(int(outcome.state), int(db::SessionState::Complete));
    const CalibVector a = outcome.result->estimate.to_vector(), b = native.result->estimate.to_vector(),
                      sigma = native.result->sigma.to_vector();
    double worst = 0.0;
    for (int i = 0; i < kNumCalibParams; ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / sigma[i]);
    qInfo("largest |estimate - native| / sigma over the %d parameters: %.3g", kNumCalibParams, worst);
    QVERIFY2(worst < 0.01, qPrintable(QString::number(worst)));
  }

  void profilesAreSavedLoadedAndRemembered() {
    auto w = makeWindow(file(QStringLiteral("profiles.sqlite")));
    ImportDialog* d = w->importLogFile(foreignFile_);
    fillLayoutA(d->form());
    d->validateNow();
    QVERIFY(d->okButton()->isEnabled());
    const QString saved = file(QStringLiteral("lab-a"));
    dialogs_->queueFileName(saved);
    QTest::mouseClick(child<QPushButton>(d, "saveProfileButton"), Qt::LeftButton);
    const ImportProfile p = load_import_profile(QFile::encodeName(saved + ".json").toStdString());
    QCOMPARE(int(p.gyro.axes[1].column), 4);
    QCOMPARE(p.gyro.axes[1].sign, -1.0);
    QCOMPARE(QString::fromStdString(p.accel.unit), QStringLiteral("g"));
    QCOMPARE(p.rate_hz, 100.0);
    QCOMPARE(p.site.latitude_rad, scenario_.site.latitude_rad);
    QCOMPARE(ImportDialog::recentProfiles(), QStringList{saved + ".json"});
    d->reject();

    // A new dialog: the profile from the recent list fills the form.
    ImportDialog* e = w->importLogFile(foreignFile_);
    QVERIFY(!e->okButton()->isEnabled());
    QToolButton* recent = child<QToolButton>(e, "recentProfilesButton");
    QVERIFY(recent->isEnabled());
    QCOMPARE(recent->menu()->actions().size(), 1);
    recent->menu()->actions()[0]->trigger();
    QVERIFY2(e->okButton()->isEnabled(), qPrintable(e->validationLabel()->text()));
    QCOMPARE(child<QSpinBox>(e->form(), "gyroY")->text(), QStringLiteral("-4"));
    QCOMPARE(child<QSpinBox>(e->form(), "gyroX")->text(), QStringLiteral("+5"));
    QCOMPARE(child<QComboBox>(e->form(), "delimiter")->currentData().toString(), QStringLiteral(";"));
    QCOMPARE(child<QLineEdit>(e->form(), "rate")->text(), QStringLiteral("100"));

    // A profile with a field at fault is refused naming it, and the form stays as it was.
    const QString bad = file(QStringLiteral("bad.json"));
    std::string text = write_import_profile(p);
    text.replace(text.find("\"deg/s\""), 7, "\"dps\"");
    std::ofstream(QFile::encodeName(bad).toStdString()) << text;
    dialogs_->queueFileName(bad);
    QTest::mouseClick(child<QPushButton>(e, "loadProfileButton"), Qt::LeftButton);
    QCOMPARE(dialogs_->messages().constLast().kind, QStringLiteral("error"));
    QCOMPARE(dialogs_->messages().constLast().text,
             bad + QStringLiteral(": gyro.unit: expected rad/s, deg/s or deg/h for kind rate, not \"dps\""));
    QVERIFY(e->okButton()->isEnabled());
    QCOMPARE(ImportDialog::recentProfiles().size(), 1);

    // The temperature mapping: a loaded profile's shows in its row and the
    // preview plots it (layout (a)'s third column reads 21.5); as saved, the
    // row's column and unit, or none.
    QVERIFY(!e->previewPlot()->temperaturePlot()->isVisibleTo(e));
    const QString warm = file(QStringLiteral("warm.json")), resaved = file(QStringLiteral("warm-again"));
    text = write_import_profile(p);
    text.replace(text.find("\"rate_hz\""), 0, "\"temperature\": {\"column\": 3, \"unit\": \"C\"}, ");
    std::ofstream(QFile::encodeName(warm).toStdString()) << text;
    dialogs_->queueFileName(warm);
    QTest::mouseClick(child<QPushButton>(e, "loadProfileButton"), Qt::LeftButton);
    QCOMPARE(child<QSpinBox>(e->form(), "temperatureColumn")->value(), 3);
    QCOMPARE(child<QComboBox>(e->form(), "temperatureUnit")->currentData().toString(), QStringLiteral("C"));
    QVERIFY(child<QComboBox>(e->form(), "temperatureUnit")->isEnabled());
    e->validateNow();
    QVERIFY2(e->okButton()->isEnabled(), qPrintable(e->validationLabel()->text()));
    QwtPlot* temperature = e->previewPlot()->temperaturePlot();
    QVERIFY(temperature->isVisibleTo(e));
    const auto warmCurves = curves(temperature);
    QCOMPARE(int(warmCurves.size()), 1);
    QVERIFY(warmCurves[0]->dataSize() >= 6000);
    for (std::size_t i : {std::size_t(0), std::size_t(5999)}) QCOMPARE(warmCurves[0]->sample(i).y(), 21.5);
    e->linesView()->moveCursor(QTextCursor::Start);
    QCoreApplication::processEvents();
    e->grab().save(screenshotPath(QStringLiteral("import_preview_temperature")));
    choose(e->form(), "temperatureUnit", QStringLiteral("F"));
    dialogs_->queueFileName(resaved);
    QTest::mouseClick(child<QPushButton>(e, "saveProfileButton"), Qt::LeftButton);
    const ImportProfile q = load_import_profile(QFile::encodeName(resaved + ".json").toStdString());
    QVERIFY(q.temperature.has_value());
    QCOMPARE(int(q.temperature->column), 3);
    QCOMPARE(QString::fromStdString(q.temperature->unit), QStringLiteral("F"));
    // None: the unit is not asked for, the profile has no mapping and the preview no plot.
    setColumn(e->form(), "temperatureColumn", 0);
    QCOMPARE(child<QSpinBox>(e->form(), "temperatureColumn")->text(), QStringLiteral("none"));
    QVERIFY(!child<QComboBox>(e->form(), "temperatureUnit")->isEnabled());
    e->validateNow();
    QVERIFY(!temperature->isVisibleTo(e));
    dialogs_->queueFileName(resaved);
    QTest::mouseClick(child<QPushButton>(e, "saveProfileButton"), Qt::LeftButton);
    QVERIFY(!load_import_profile(QFile::encodeName(resaved + ".json").toStdString()).temperature);
  }

  void imrWithAGimbalLogChosenInTheDialog() {
    const QString imr = file(QStringLiteral("session.imr")), gimbalLog = file(QStringLiteral("gimbal.csv"));
    {
      ImrWriter out(QFile::encodeName(imr).toStdString(), native_.header);
      GimbalLogWriter angles(QFile::encodeName(gimbalLog).toStdString());
      for (const ImuSample& s : native_.samples) {
        out.append(s);
        angles.append(s);
      }
      out.close();
      angles.close();
    }
    auto w = makeWindow(file(QStringLiteral("imr.sqlite")));
    QVERIFY(drop(w.get(), imr));  // not a native log: the dialog
    auto* d = w->findChild<ImportDialog*>();
    QVERIFY(d);
    ImportForm* f = d->form();
    QVERIFY(f->isImr());
    QVERIFY(!child<QGroupBox>(f, "layoutGroup")->isEnabled());
    QVERIFY(!child<QLineEdit>(f, "rate")->isEnabled());
    QVERIFY(d->linesView()->toPlainText().startsWith(QStringLiteral("A NovAtel IMR log")));
    fillUnit(f, QString());
    choose(f, "gimbalSource", QStringLiteral("log"));
    d->validateNow();
    QCOMPARE(d->validationLabel()->text(), QStringLiteral("Gimbal log: no file chosen (Browse...)"));
    dialogs_->queueFileName(gimbalLog);
    QTest::mouseClick(child<QPushButton>(f, "gimbalLogBrowse"), Qt::LeftButton);
    QCOMPARE(child<QLineEdit>(f, "gimbalLogFile")->text(), gimbalLog);
    choose(f, "gimbalLogDelimiter", QStringLiteral(","));
    d->validateNow();
    // Its header row read as data: the gimbal log's line is named, shown and marked.
    QCOMPARE(d->validationLabel()->text(),
             gimbalLog + QStringLiteral(":1: column 1: \"t_s\" is not a number (gimbal_log.time)\nline 1: "
                                        "t_s,outer_deg,inner_deg"));
    auto* gimbalLines = child<QPlainTextEdit>(d, "gimbalLinesView");
    QVERIFY(gimbalLines->toPlainText().contains(QStringLiteral("  2  0.01,0,0\n")));
    QCOMPARE(gimbalLines->extraSelections().size(), 1);
    QCOMPARE(gimbalLines->extraSelections()[0].cursor.blockNumber(), 0);
    child<QSpinBox>(f, "gimbalLogSkipLines")->setValue(1);
    setColumn(f, "gimbalLogTimeColumn", 1);
    choose(f, "gimbalLogTimeUnit", QStringLiteral("s"));
    choose(f, "gimbalLogUnit", QStringLiteral("deg"));
    setColumn(f, "gimbalLogOuter", 2);
    setColumn(f, "gimbalLogInner", 3);
    d->validateNow();
    QVERIFY2(d->okButton()->isEnabled(), qPrintable(d->validationLabel()->text()));
    QVERIFY(d->validationLabel()->text().contains(QStringLiteral("gimbal angles: from gimbal.csv")));
    QCOMPARE(int(curves(d->previewPlot()->gimbalPlot()).size()), 2);
    // The angles as the native log has them (the gimbal log holds each sample's, to a few ulps).
    const QwtPlotCurve* outer = curves(d->previewPlot()->gimbalPlot())[0];
    for (std::size_t i : {std::size_t(0), std::size_t(5000)})
      QVERIFY(std::abs(outer->sample(i).y() - units::to_deg(native_.samples[i].outer_rad)) < 1e-9);
    QSignalSpy loaded(w->logLoader(), &LogLoader::loaded);
    d->accept();
    QVERIFY(loaded.wait(30000));
    QCOMPARE(w->currentLog()->samples.size(), native_.samples.size());
    QVERIFY(w->currentLog()->header.has_gimbal);
  }

  void aDropOpensANativeLogAndAnyOtherInTheDialog() {
    auto w = makeWindow(file(QStringLiteral("drop.sqlite")));
    QSignalSpy started(w->logLoader(), &LogLoader::started);
    QVERIFY(drop(w.get(), nativeFile_));
    QCOMPARE(started.count(), 1);
    QCOMPARE(started.first().first().toString(), nativeFile_);
    QVERIFY(!w->findChild<ImportDialog*>());
    QVERIFY(drop(w.get(), foreignFile_));
    QCOMPARE(started.count(), 1);  // not read: the dialog asks how
    auto* d = w->findChild<ImportDialog*>();
    QVERIFY(d);
    QCOMPARE(d->logFile(), foreignFile_);
    QVERIFY(d->isVisible());
  }
};

int main(int argc, char** argv) {
  rinscal::ui::prepareApplication();
  QApplication app(argc, argv);
  // Settings of the tests (the recent profiles) go to a temporary ini file, never the user's.
  QTemporaryDir settingsDir;
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
  TestImportDialog t;
  return QTest::qExec(&t, argc, argv);
}
#include "test_import_dialog.moc"
