// The window in Simplified Chinese, offscreen: every string a user
// sees on the main window and its docks, before and after a calibration run,
// is Chinese but for units, symbols, file and parameter names; Qt's own
// strings too; View > Language keeps the choice. Screenshots of the window
// and of the run for a person to look at.

#include <qwt_plot.h>
#include <qwt_text.h>

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QSysInfo>
#include <QTabBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextDocument>
#include <QTextDocumentFragment>
#include <QToolBar>
#include <memory>

#include "gui_test_support.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/report/language.h"
#include "rinscal/ui/calibration/calibration_panel.h"
#include "rinscal/ui/calibration/calibration_run.h"
#include "rinscal/ui/calibration/calibration_workbench.h"
#include "rinscal/ui/calibration/limits_chooser.h"
#include "rinscal/ui/path/path_table_model.h"
#include "rinscal/ui/window/main_window.h"

using namespace rinscal;
using namespace rinscal::ui;

namespace {

// Words a Chinese reader reads as they are: unit symbols, acronyms, product
// and standard names, keys, and the name of English in its own language (the
// language menu).
const QStringList kKeptWords = {
    QStringLiteral("Hz"),         QStringLiteral("ppm"),        QStringLiteral("ug"),
    QStringLiteral("mm"),         QStringLiteral("deg"),        QStringLiteral("arcsec"),
    QStringLiteral("nmi"),        QStringLiteral("UTC"),        QStringLiteral("RINScal"),
    QStringLiteral("RINS"),       QStringLiteral("IMU"),        QStringLiteral("ARW"),
    QStringLiteral("VRW"),        QStringLiteral("NIS"),        QStringLiteral("RMS"),
    QStringLiteral("CSV"),        QStringLiteral("JSON"),       QStringLiteral("PDF"),
    QStringLiteral("PNG"),        QStringLiteral("SVG"),        QStringLiteral("TCP"),
    QStringLiteral("OpenGL"),     QStringLiteral("Allan"),      QStringLiteral("IEEE"),
    QStringLiteral("Std"),        QStringLiteral("NovAtel"),    QStringLiteral("IMR"),
    QStringLiteral("Ctrl"),       QStringLiteral("Shift"),      QStringLiteral("Esc"),
    QStringLiteral("English"),    QStringLiteral("rinscal"),    QStringLiteral("SQLite"),
    QStringLiteral("PostgreSQL"), QStringLiteral("postgresql"),
};

// A word that is not English text: a single letter (axes, E N U), an
// attitude (ENU, UWS), or one with a digit, dot, slash or underscore (numbers
// with units, file names, formats like rinscal-params/1, gyro.scale.x, t_c).
bool keptWord(const QString& w) {
  static const QRegularExpression attitude(QStringLiteral("^[ENUWSD]{3}$"));
  static const QRegularExpression axes(QStringLiteral("^[xyz]{1,2}$"));
  static const QRegularExpression technical(QStringLiteral("^[-.]|[0-9._/^=]"));
  return w.size() == 1 || kKeptWords.contains(w) || attitude.match(w).hasMatch() ||
         axes.match(w).hasMatch() || technical.match(w).hasMatch();
}

// The English words left in a string a user sees (markup and mnemonics
// removed), once the names that come from files and people are taken out.
QStringList englishWords(QString text, const QStringList& names) {
  for (const QString& n : names) text.remove(n);
  if (Qt::mightBeRichText(text)) text = QTextDocumentFragment::fromHtml(text).toPlainText();
  text.remove(QLatin1Char('&'));
  static const QRegularExpression word(QStringLiteral("(?:--?|\\.)?[A-Za-z][A-Za-z0-9._/^=\\-]*"));
  QStringList words;
  for (auto it = word.globalMatch(text); it.hasNext();) {
    QString w = it.next().captured();
    while (w.endsWith(QLatin1Char('.'))) w.chop(1);  // a sentence's end
    if (!keptWord(w)) words << w;
  }
  return words;
}

// Every string of the window a user sees, each with where it is: titles,
// labels, buttons, group boxes, tabs, menus and actions, combo box items,
// placeholders, table headers and cells, plot titles, the status bar.
class StringWalk {
 public:
  // `names`: the path's and the limits' names, the operator and the serial,
  // which are shown as they are written.
  StringWalk(QMainWindow& w, QStringList names) : names_(std::move(names)) {
    add(QStringLiteral("window title"), w.windowTitle());
    add(QStringLiteral("status bar"), w.statusBar()->currentMessage());
    for (QAction* a : w.menuBar()->actions()) addAction(QStringLiteral("menu"), a);
    for (QToolBar* t : w.findChildren<QToolBar*>())
      for (QAction* a : t->actions()) addAction(QStringLiteral("toolbar"), a);
    for (QWidget* c : w.findChildren<QWidget*>()) addWidget(c);
  }
  // "where: text [words]" of each string with English words left.
  QStringList english() const { return english_; }
  int count() const { return count_; }

 private:
  void add(const QString& where, const QString& text) {
    if (text.trimmed().isEmpty()) return;
    ++count_;
    const QStringList words = englishWords(text, names_);
    if (!words.isEmpty())
      english_ << QStringLiteral("%1: \"%2\" [%3]").arg(where, text, words.join(QLatin1Char(' ')));
  }
  void addAction(const QString& where, QAction* a) {
    if (a->isSeparator()) return;
    add(where + QStringLiteral(" ") + a->objectName(), a->text());
    if (QMenu* m = a->menu())
      for (QAction* sub : m->actions()) addAction(where + QStringLiteral(" > ") + a->text(), sub);
  }
  void addWidget(QWidget* c) {
    const QString where =
        QString::fromLatin1(c->metaObject()->className()) + QLatin1Char(' ') + c->objectName();
    if (auto* l = qobject_cast<QLabel*>(c)) add(where, l->text());
    if (auto* b = qobject_cast<QAbstractButton*>(c)) add(where, b->text());
    if (auto* g = qobject_cast<QGroupBox*>(c)) add(where, g->title());
    if (auto* d = qobject_cast<QDockWidget*>(c)) add(where, d->windowTitle());
    if (auto* t = qobject_cast<QTabWidget*>(c))
      for (int i = 0; i < t->count(); ++i) add(where, t->tabText(i));
    if (auto* t = qobject_cast<QTabBar*>(c))
      for (int i = 0; i < t->count(); ++i) add(where, t->tabText(i));
    if (auto* e = qobject_cast<QLineEdit*>(c)) add(where, e->placeholderText());
    if (auto* s = qobject_cast<QAbstractSpinBox*>(c)) add(where, s->specialValueText());
    if (auto* box = qobject_cast<QComboBox*>(c))
      for (int i = 0; i < box->count(); ++i) add(where, box->itemText(i));
    if (auto* v = qobject_cast<QAbstractItemView*>(c); v && v->model()) {
      const QAbstractItemModel* m = v->model();
      for (int col = 0; col < m->columnCount(); ++col) {
        add(where + QStringLiteral(" header"), m->headerData(col, Qt::Horizontal).toString());
        for (int row = 0; row < m->rowCount(); ++row)
          add(where + QStringLiteral(" cell"), m->index(row, col).data().toString());
      }
    }
    if (auto* p = qobject_cast<QwtPlot*>(c)) {
      add(where + QStringLiteral(" title"), p->title().text());
      for (int axis = 0; axis < QwtPlot::axisCnt; ++axis)
        if (p->axisEnabled(axis)) add(where + QStringLiteral(" axis"), p->axisTitle(axis).text());
    }
  }

  QStringList names_, english_;
  int count_ = 0;
};

}  // namespace

class TestChinese : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  std::unique_ptr<report::LanguageScope> language_;
  QueuedDialogProvider* dialogs_ = nullptr;

  QString file(const QString& name) const { return QDir(dir_.path()).filePath(name); }

  static void verifyChinese(MainWindow& w) {
    // The station, this machine's host name, is data like the operator.
    QStringList names = {QString::fromStdString(w.pathModel()->path().name), QStringLiteral("tester"),
                         QSysInfo::machineHostName()};
    for (const LimitsChooser* l : w.findChildren<LimitsChooser*>()) names << l->limits().name;
    const StringWalk walk(w, names);
    QVERIFY2(walk.count() > 200, qPrintable(QStringLiteral("only %1 strings found").arg(walk.count())));
    // One line each: a test failure message is cut at 1000 characters.
    for (const QString& e : walk.english()) qWarning("still English: %s", qPrintable(e));
    QVERIFY2(walk.english().isEmpty(),
             qPrintable(
                 QStringLiteral("%1 strings still English (the warnings above)").arg(walk.english().size())));
  }

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QCoreApplication::setOrganizationName(QStringLiteral("RINScalTest"));
    QCoreApplication::setApplicationName(QStringLiteral("test_chinese"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.path());
    // As app/gui does before its first widget.
    language_ = std::make_unique<report::LanguageScope>(QStringLiteral("zh_CN"));
    QVERIFY(language_->ok());
  }
  void cleanupTestCase() { language_.reset(); }

  void everyStringOfTheWindowIsChinese() {
    auto w = test::makeTestWindow(file(QStringLiteral("window.sqlite")), &dialogs_);
    QApplication::processEvents();
    verifyChinese(*w);
    w->grab().save(test::screenshotPath(QStringLiteral("zh_CN_main_window")));
  }

  void aCalibrationRunIsChinese() {
    auto w = test::makeTestWindow(file(QStringLiteral("run.sqlite")), &dialogs_);
    w->pathModel()->resetPath(path_from_json(test::kShortPath));
    CalibrationWorkbench* wb = w->calibration();
    wb->panel()->findChild<QDoubleSpinBox*>(QStringLiteral("rate"))->setValue(100.0);
    wb->panel()->setUnitSerial(QStringLiteral("RINS-0042"));
    wb->panel()->setOperatorName(QStringLiteral("tester"));
    wb->docks()[0]->raise();
    w->resizeDocks({wb->docks()[0], wb->docks()[1]}, {440, 860}, Qt::Horizontal);
    QSignalSpy done(wb->controller(), &CalibrationController::finished);
    QTest::mouseClick(wb->panel()->runButton(), Qt::LeftButton);
    QVERIFY(done.count() > 0 || done.wait(90000));
    wb->docks()[2]->raise();
    QApplication::processEvents();
    verifyChinese(*w);
    w->grab().save(test::screenshotPath(QStringLiteral("zh_CN_calibration_run")));
  }

  // qtbase_zh_CN.qm (qttranslations5-l10n) is installed with RINScal's own.
  void qtsOwnStringsAreChinese() {
    QDialogButtonBox box(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    QCOMPARE(box.button(QDialogButtonBox::Cancel)->text(), QStringLiteral("取消"));
  }

  void theLanguageMenuKeepsTheChoice() {
    auto w = test::makeTestWindow(file(QStringLiteral("menu.sqlite")), &dialogs_);
    auto* english = w->findChild<QAction*>(QStringLiteral("actionLanguage_en"));
    auto* chinese = w->findChild<QAction*>(QStringLiteral("actionLanguage_zh_CN"));
    QVERIFY(english && chinese);
    QCOMPARE(chinese->text(), QStringLiteral("简体中文"));
    QCOMPARE(english->text(), QStringLiteral("English"));
    QSettings().setValue(QStringLiteral("language"), QStringLiteral("zh_CN"));
    english->trigger();
    QCOMPARE(QSettings().value(QStringLiteral("language")).toString(), QStringLiteral("en"));
    QCOMPARE(windowLanguage(), QStringLiteral("en"));
    QCOMPARE(dialogs_->messages().size(), 1);
    QVERIFY(dialogs_->messages()[0].text.contains(QStringLiteral("下次启动")));
    QSettings().remove(QStringLiteral("language"));
    QCOMPARE(windowLanguage(), report::languageFor(QLocale::system()));
  }
};

int main(int argc, char** argv) {
  ui::prepareApplication();
  QApplication app(argc, argv);
  TestChinese test;
  return QTest::qExec(&test, argc, argv);
}
#include "test_chinese.moc"
