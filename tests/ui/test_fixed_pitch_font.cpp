// The font of the views that line up columns, on a machine whose fontconfig
// "monospace" is a family without the spacing flag: main() points
// FONTCONFIG_FILE at a fonts.conf that makes "monospace" Noto Sans Mono CJK SC
// (fonts-noto-cjk), else DejaVu Sans, before the system's rules, so the
// platform's fixed font is not fixed pitch. fixedPitchFont() must still be one
// that Qt confirms is, and every view that lines up columns must use it: the
// import dialog's raw lines, the results' and the archive comparison's
// numbers, the path table's attitude letters.

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFontDatabase>
#include <QFontInfo>
#include <QFontMetrics>
#include <QPlainTextEdit>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>
#include <memory>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/ui/archive/archive_browser.h"
#include "rinscal/ui/calibration/calibration_run.h"
#include "rinscal/ui/calibration/results_view.h"
#include "rinscal/ui/common/fixed_pitch_font.h"
#include "rinscal/ui/import/import_dialog.h"
#include "rinscal/ui/path/path_table_model.h"
#include "rinscal/ui/window/dialog_provider.h"
#include "rinscal/ui/window/main_window.h"

using namespace rinscal;
using namespace rinscal::ui;

namespace {

// Written before the system's configuration is included, so its rules (which
// put DejaVu Sans Mono first for "monospace") never see the generic name.
const char* const kFontsConf = R"(<?xml version="1.0"?>
<!DOCTYPE fontconfig SYSTEM "urn:fontconfig:fonts.dtd">
<fontconfig>
  <match target="pattern">
    <test name="family"><string>monospace</string></test>
    <edit name="family" mode="assign" binding="strong">
      <string>Noto Sans Mono CJK SC</string>
      <string>DejaVu Sans</string>
    </edit>
  </match>
  <include ignore_missing="yes">/etc/fonts/fonts.conf</include>
</fontconfig>
)";

// Columns line up: narrow and wide glyphs advance alike.
bool linesUp(const QFont& font) {
  const QFontMetrics m(font);
  return m.horizontalAdvance(QStringLiteral("iiii1111")) == m.horizontalAdvance(QStringLiteral("WWWW0000"));
}

QString describe(const QFont& font) {
  const QFontInfo info(font);
  return QStringLiteral("%1 (fixed pitch: %2)").arg(info.family()).arg(info.fixedPitch());
}

}  // namespace

class TestFixedPitchFont : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

 private Q_SLOTS:
  void monospaceIsNotFixedPitchHere() {
    QFont generic;
    generic.setFamily(QStringLiteral("monospace"));
    QVERIFY2(!QFontInfo(generic).fixedPitch(), qPrintable(describe(generic)));
    const QFont system = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    QVERIFY2(!QFontInfo(system).fixedPitch(), qPrintable(describe(system)));
  }

  void theHelperFindsAFixedPitchFamily() {
    const QFont f = fixedPitchFont();
    QVERIFY2(QFontInfo(f).fixedPitch(), qPrintable(describe(f)));
    QVERIFY2(linesUp(f), qPrintable(describe(f)));
    // At the size of the system's fixed font.
    QCOMPARE(f.pointSizeF(), QFontDatabase::systemFont(QFontDatabase::FixedFont).pointSizeF());
  }

  void importDialogLinesLineUp() {
    const QString log = QDir(dir_.path()).filePath(QStringLiteral("unit-export.txt"));
    QFile out(log);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write("t;wx;wy\n10;0,5;21,5\n");
    out.close();
    QueuedDialogProvider dialogs;
    ImportDialog d(log, &dialogs);
    const QFont f = d.linesView()->font();
    QVERIFY2(QFontInfo(f).fixedPitch(), qPrintable(describe(f)));
    QVERIFY(linesUp(f));
  }

  void tableNumbersLineUp() {
    CalibrationOutcome o;
    o.result = std::make_shared<const CalibrationResult>();
    ResultsTableModel results;
    results.setOutcome(o);
    const auto estimate =
        results.data(results.index(0, ResultsTableModel::Estimate), Qt::FontRole).value<QFont>();
    QVERIFY2(QFontInfo(estimate).fixedPitch(), qPrintable(describe(estimate)));

    ParameterComparisonModel comparison;
    comparison.setSets(QStringLiteral("a"), ImuErrors{}, QStringLiteral("b"), ImuErrors{}, default_limits());
    const auto difference =
        comparison.data(comparison.index(0, ParameterComparisonModel::Difference), Qt::FontRole)
            .value<QFont>();
    QVERIFY2(QFontInfo(difference).fixedPitch(), qPrintable(describe(difference)));

    PathTableModel path;
    path.resetPath(table2_path());
    const auto attitude =
        path.data(path.index(0, PathTableModel::AttitudeColumn), Qt::FontRole).value<QFont>();
    QVERIFY2(QFontInfo(attitude).fixedPitch(), qPrintable(describe(attitude)));
    QVERIFY(attitude.bold());
  }
};

int main(int argc, char** argv) {
  // Before QApplication: fontconfig reads its configuration once, at the first font.
  QTemporaryDir confDir;
  const QString conf = QDir(confDir.path()).filePath(QStringLiteral("fonts.conf"));
  QFile f(conf);
  if (!f.open(QIODevice::WriteOnly) || f.write(kFontsConf) < 0) return 2;
  f.close();
  qputenv("FONTCONFIG_FILE", QFile::encodeName(conf));
  rinscal::ui::prepareApplication();
  QApplication app(argc, argv);
  // The import dialog reads its recent profiles: from a temporary ini file, never the user's.
  QTemporaryDir settingsDir;
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
  TestFixedPitchFont t;
  return QTest::qExec(&t, argc, argv);
}
#include "test_fixed_pitch_font.moc"
