// The main window offscreen and under Xvfb: menus, opening files through the
// answered dialog wrapper, editing with undo, drag and drop, log errors,
// layout persistence, the 3-D view (placeholder without OpenGL), a screenshot.
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolBar>
#include <QUrl>
#include <QtTest>
#include <fstream>

#include "gui_test_support.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/ui/calibration/calibration_workbench.h"
#include "rinscal/ui/calibration/log_loader.h"
#include "rinscal/ui/gimbal/gimbal_scene.h"
#include "rinscal/ui/gimbal/gimbal_view.h"
#include "rinscal/ui/gimbal/playback_controller.h"
#include "rinscal/ui/path/observability_panel.h"
#include "rinscal/ui/path/path_editor.h"
#include "rinscal/ui/path/path_table_model.h"
#include "rinscal/ui/window/dialog_provider.h"
#include "rinscal/ui/window/main_window.h"

using namespace rinscal;
using namespace rinscal::ui;
using rinscal::test::screenshotPath;

namespace {

void writeText(const QString& file, const std::string& text) {
  std::ofstream(QFile::encodeName(file).toStdString(), std::ios::binary) << text;
}

}  // namespace

class TestMainWindow : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  QueuedDialogProvider* dialogs_ = nullptr;

  std::unique_ptr<MainWindow> makeWindow() {
    auto d = std::make_unique<QueuedDialogProvider>();
    dialogs_ = d.get();
    auto w = std::make_unique<MainWindow>(nullptr, std::move(d));
    w->observabilityPanel()->runner()->setDebounceMs(20);
    return w;
  }
  QString file(const QString& name) const { return QDir(dir_.path()).filePath(name); }
  QAction* act(MainWindow& w, const char* name) {
    auto* a = w.findChild<QAction*>(QLatin1String(name));
    if (!a) qWarning("no action %s", name);
    return a;
  }

 private Q_SLOTS:
  void init() { QSettings().clear(); }

  void hasTheDesignedMenus() {
    auto w = makeWindow();
    QStringList titles;
    for (QAction* a : w->menuBar()->actions()) titles << a->text().remove(QLatin1Char('&'));
    QCOMPARE(titles, (QStringList{QStringLiteral("File"), QStringLiteral("Edit"), QStringLiteral("Path"),
                                  QStringLiteral("Session"), QStringLiteral("Device"), QStringLiteral("View"),
                                  QStringLiteral("Help")}));
    auto* source = w->findChild<QLabel*>(QStringLiteral("sourceLabel"));
    QVERIFY(source && source->text().startsWith(QStringLiteral("Source:")));
    QVERIFY(w->findChild<QLabel*>(QStringLiteral("unitLabel"))->text().startsWith(QStringLiteral("Unit:")));
    QCOMPARE(act(*w, "actionOpenLog")->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_O));
    QCOMPARE(act(*w, "actionOpenPath")->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    QCOMPARE(act(*w, "actionSavePath")->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_S));
    QCOMPARE(act(*w, "actionUndo")->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Z));
    QCOMPARE(act(*w, "actionRedo")->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
    QVERIFY(!act(*w, "actionExportReport")->isEnabled());
    for (const char* dock : {"pathEditorDock", "gimbalDock", "observabilityDock"})
      QVERIFY(w->findChild<QDockWidget*>(QLatin1String(dock)));
    act(*w, "actionShortcuts")->trigger();
    QCOMPARE(dialogs_->messages().size(), 1);
    QVERIFY(dialogs_->messages()[0].text.contains(QStringLiteral("Open log")));
  }

  void calibrationDocksAndActionsGoWhereTheWindowSays() {
    auto w = makeWindow();
    const QList<QDockWidget*> docks = w->calibration()->docks();
    auto* editor = w->findChild<QDockWidget*>(QStringLiteral("pathEditorDock"));
    auto* gimbal = w->findChild<QDockWidget*>(QStringLiteral("gimbalDock"));
    QCOMPARE(w->tabifiedDockWidgets(editor), QList<QDockWidget*>{docks[0]});
    QCOMPARE(w->tabifiedDockWidgets(gimbal), docks.mid(1));
    // View: the window's panels, the calibration docks, then the toolbar.
    auto* view = w->findChild<QMenu*>(QStringLiteral("menuView"));
    const QList<QAction*> toggles = view->actions().mid(0, 11);
    QCOMPARE(toggles.mid(4, 6),
             (QList<QAction*>{docks[0]->toggleViewAction(), docks[1]->toggleViewAction(),
                              docks[2]->toggleViewAction(), docks[3]->toggleViewAction(),
                              docks[4]->toggleViewAction(), docks[5]->toggleViewAction()}));
    QCOMPARE(toggles[10], w->findChild<QToolBar*>(QStringLiteral("mainToolBar"))->toggleViewAction());
    auto* session = w->findChild<QMenu*>(QStringLiteral("menuSession"));
    QAction* start = act(*w, "actionStartCalibration");
    QAction* cancel = act(*w, "actionCancelCalibration");
    QVERIFY(session->actions().contains(start) && session->actions().contains(cancel));
    QVERIFY(start->isEnabled());
    QCOMPARE(start->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_R));
    QCOMPARE(start->toolTip(),
             QStringLiteral("Run the calibration with the settings of the Calibration panel (Ctrl+R)"));
    QVERIFY(!cancel->isEnabled());
    QCOMPARE(act(*w, "actionExportReport")->toolTip(),
             QStringLiteral("The acceptance report of the results shown"));
  }

  void opensTable2ThroughTheDialogEditsAndUndoes() {
    const QString p = file(QStringLiteral("table2.json"));
    save_path(table2_path(), p.toStdString());
    auto w = makeWindow();
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    PathTableModel* m = w->pathModel();
    m->resetPath(RotationPath{"empty", {}, 100.0});
    QCOMPARE(m->rowCount(), 0);
    dialogs_->queueFileName(p);
    act(*w, "actionOpenPath")->trigger();
    QCOMPARE(dialogs_->fileDialogs(), QStringList{QStringLiteral("Open rotation path")});
    QCOMPARE(w->pathFile(), p);
    QCOMPARE(m->rowCount(), 18);
    QVERIFY(w->windowTitle().contains(QStringLiteral("table2.json")));
    QCOMPARE(w->recentFiles().value(0), QFileInfo(p).absoluteFilePath());

    // Edit a cell through the table's editor, as a user would.
    QTableView* table = w->pathEditor()->table();
    const QModelIndex angle = m->index(3, PathTableModel::AngleColumn);
    table->setCurrentIndex(angle);
    table->edit(angle);
    auto* spin = table->viewport()->findChild<QDoubleSpinBox*>();
    QVERIFY(spin);
    QCOMPARE(spin->value(), 90.0);
    spin->selectAll();
    QTest::keyClicks(spin, QStringLiteral("-90"));
    table->setCurrentIndex(m->index(4, PathTableModel::AngleColumn));  // leaving the cell commits it
    QCOMPARE(m->path().steps[3].angle_deg, -90.0);
    QCOMPARE(m->data(m->index(3, PathTableModel::AttitudeColumn)).toString(),
             QString::fromStdString(attitude_letters_per_step(m->path())[4]));
    QVERIFY(w->isWindowModified());

    act(*w, "actionUndo")->trigger();
    QCOMPARE(m->path().steps[3].angle_deg, 90.0);
    QCOMPARE(m->data(m->index(3, PathTableModel::AttitudeColumn)).toString(), QStringLiteral("UWS"));
    QVERIFY(!w->isWindowModified());
    act(*w, "actionRedo")->trigger();
    QCOMPARE(m->path().steps[3].angle_deg, -90.0);

    // Save through the dialog; what is on disk is what is in the editor.
    const QString out = file(QStringLiteral("edited"));
    dialogs_->queueFileName(out);
    act(*w, "actionSavePathAs")->trigger();
    QVERIFY(load_path((out + QStringLiteral(".json")).toStdString()) == m->path());
    QVERIFY(m->undoStack()->isClean());
  }

  void validationMessagesUnderTheTable() {
    auto w = makeWindow();
    PathTableModel* m = w->pathModel();
    QVERIFY(m->setData(m->index(0, PathTableModel::RateColumn), 75.0));
    QListWidget* list = w->pathEditor()->problemList();
    QStringList shown;
    for (int i = 0; i < list->count(); ++i) shown << list->item(i)->text();
    QCOMPARE(shown, m->problemMessages());
    QCOMPARE(shown.size(), 1);
    QCOMPARE(shown[0], QStringLiteral("step 1: rate 75 deg/s exceeds the gimbal limit of 60 deg/s"));
    dialogs_->queueAnswer(QMessageBox::Yes);  // discard on close
  }

  void droppingAPathFileOpensIt() {
    RotationPath p = table2_path();
    p.steps.resize(4);
    p.name = QStringLiteral("four steps").toStdString();
    const QString f = file(QStringLiteral("dropped.json"));
    save_path(p, f.toStdString());
    auto w = makeWindow();
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(f)});
    const QPointF at(w->width() / 2.0, w->height() / 2.0);
    QDragEnterEvent enter(at.toPoint(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w.get(), &drop);
    QCOMPARE(w->pathFile(), f);
    QVERIFY(w->pathModel()->path() == p);
    QCOMPARE(w->pathModel()->rowCount(), 4);
  }

  void malformedLogShowsTheReadersMessage() {
    const QString f = file(QStringLiteral("bad.csv"));
    writeText(f,
              "# rinscal-imu-csv 1\n# rate_hz=1000\n# latitude_deg=39.7 longitude_deg=116.3 height_m=50\n"
              "t,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y,dv_z\n"
              "0.001,0,0,0,0,0,0\n"
              "0.002,0,zero,0,0,0,0\n");
    auto w = makeWindow();
    dialogs_->queueFileName(f);
    act(*w, "actionOpenLog")->trigger();
    QVERIFY(w->logLoader()->isLoading());
    QTRY_COMPARE_WITH_TIMEOUT(dialogs_->messages().size(), 1, 10000);
    const auto msg = dialogs_->messages()[0];
    QCOMPARE(msg.kind, QStringLiteral("error"));
    QVERIFY2(msg.text.startsWith(f + QStringLiteral(":6:")), qPrintable(msg.text));
    QVERIFY(!w->currentLog());
    QVERIFY(!w->findChild<QWidget*>(QStringLiteral("loadProgress"))->isVisible());
  }

  void goodLogIsReadInTheBackgroundAndCanBeCancelled() {
    const QString f = file(QStringLiteral("good.csv"));
    std::string text =
        "# rinscal-imu-csv 1\n# rate_hz=100\n# latitude_deg=39.7 longitude_deg=116.3 height_m=50\n# "
        "unit_serial=RINS-0007\nt,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y,dv_z\n";
    for (int i = 1; i <= 200; ++i) text += std::to_string(i * 0.01) + ",0,0,0,0,0,0.098\n";
    writeText(f, text);
    auto w = makeWindow();
    QSignalSpy cancelled(w->logLoader(), &LogLoader::cancelled);
    w->openLogFile(f);
    w->logLoader()->cancel();  // before the worker's result is delivered: it is dropped
    QCOMPARE(cancelled.count(), 1);
    QTest::qWait(300);
    QVERIFY(!w->currentLog());
    QVERIFY(dialogs_->messages().isEmpty());

    w->openLogFile(f);
    QTRY_VERIFY_WITH_TIMEOUT(w->currentLog() != nullptr, 10000);
    QCOMPARE(w->currentLog()->samples.size(), std::size_t(200));
    QVERIFY(
        w->findChild<QLabel*>(QStringLiteral("sourceLabel"))->text().contains(QStringLiteral("good.csv")));
    const QString unit = w->findChild<QLabel*>(QStringLiteral("unitLabel"))->text();
    QVERIFY2(unit.contains(QStringLiteral("RINS-0007")), qPrintable(unit));
  }

  void layoutIsSavedAndRestored() {
    {
      auto w = makeWindow();
      w->show();
      QVERIFY(QTest::qWaitForWindowExposed(w.get()));
      auto* obs = w->findChild<QDockWidget*>(QStringLiteral("observabilityDock"));
      auto* gimbal = w->findChild<QDockWidget*>(QStringLiteral("gimbalDock"));
      w->addDockWidget(Qt::BottomDockWidgetArea, gimbal);
      obs->hide();
      QVERIFY(w->close());
    }
    QVERIFY(QSettings().contains(QStringLiteral("window/state")));
    auto w = makeWindow();
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    auto* obs = w->findChild<QDockWidget*>(QStringLiteral("observabilityDock"));
    auto* gimbal = w->findChild<QDockWidget*>(QStringLiteral("gimbalDock"));
    QCOMPARE(w->dockWidgetArea(gimbal), Qt::BottomDockWidgetArea);
    QVERIFY(obs->isHidden());
    act(*w, "actionResetLayout")->trigger();
    QCOMPARE(w->dockWidgetArea(gimbal), Qt::RightDockWidgetArea);
    QVERIFY(!obs->isHidden());
  }

  void tableAndGimbalViewStayInStep() {
    auto w = makeWindow();
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    QTableView* table = w->pathEditor()->table();
    PlaybackController* c = w->gimbalPanel()->controller();
    table->selectRow(3);
    QCOMPARE(c->time(), time_after_step(table2_path(), 3));
    QCOMPARE(w->gimbalPanel()->view()->letters(), std::string("UWS"));
    QCOMPARE(QString::fromStdString(w->gimbalPanel()->view()->letters()),
             w->pathModel()->data(w->pathModel()->index(3, PathTableModel::AttitudeColumn)).toString());
    c->seek(1000.0);  // inside step 10 (starts at 990 s)
    QCOMPARE(table->currentIndex().row(), 9);
    QCOMPARE(c->time(), 1000.0);  // selecting from playback does not seek
    QVERIFY(w->gimbalPanel()->view()->overlayText().find("t = 1000.0 s") != std::string::npos);
  }

  void threeDViewOrItsPlaceholder() {
    auto w = makeWindow();
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    auto* placeholder = w->findChild<QLabel*>(QStringLiteral("glPlaceholder"));
    if (QGuiApplication::platformName() == QStringLiteral("offscreen")) {
      QVERIFY(placeholder);
      QVERIFY(placeholder->text().contains(QStringLiteral("3-D view needs OpenGL")));
      QVERIFY(!w->gimbalPanel()->view()->hasScene());
      QVERIFY(w->gimbalPanel()->view()->grabFrame().isNull());
    } else {
      QVERIFY(!placeholder);
      QVERIFY(w->gimbalPanel()->view()->hasScene());
      QVERIFY(w->findChild<QWidget*>(QStringLiteral("vtkWidget")));
    }
  }

  void observabilityNamesUnexcitedParameters() {
    auto w = makeWindow();
    ObservabilityPanel* panel = w->observabilityPanel();
    QTRY_VERIFY_WITH_TIMEOUT(panel->hasResult(), 15000);
    // Only outer rotations: inner-axis terms are left unexcited and named.
    RotationPath p = table2_path();
    for (RotationStep& s : p.steps) s.axis = GimbalAxis::Outer;
    QSignalSpy updated(panel, &ObservabilityPanel::updated);
    w->pathModel()->setPath(p, QStringLiteral("outer only"));
    QVERIFY(updated.wait(15000));
    const ObservabilityResult expected = analyse_observability(p, default_scenario().site);
    QVERIFY(!expected.not_excited.empty());
    auto* label = w->findChild<QLabel*>(QStringLiteral("notExcitedLabel"));
    QVERIFY(label->text().startsWith(QStringLiteral("not excited: ")));
    QCOMPARE(label->text(), panel->summary().notExcitedText);
    QCOMPARE(panel->summary().notExcited.size(), int(expected.not_excited.size()));
    dialogs_->queueAnswer(QMessageBox::Yes);
  }

  void showsAndWritesAScreenshot() {
    const QString p = file(QStringLiteral("Table2.json"));
    save_path(table2_path(), p.toStdString());
    auto w = makeWindow();
    w->resize(1280, 800);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    dialogs_->queueFileName(p);
    act(*w, "actionOpenPath")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w->observabilityPanel()->hasResult(), 15000);
    w->pathEditor()->table()->selectRow(3);
    QTest::qWait(100);
    const QPixmap shot = w->grab();
    QVERIFY(!shot.isNull());
    QCOMPARE(shot.size(), w->size());
    const QImage img = shot.toImage();
    QSet<QRgb> colours;
    for (int y = 0; y < img.height(); y += 4)
      for (int x = 0; x < img.width(); x += 4) colours.insert(img.pixel(x, y));
    QVERIFY2(colours.size() > 20, qPrintable(QStringLiteral("%1 colours").arg(colours.size())));
    const QString f = screenshotPath(QStringLiteral("main_window"));
    QVERIFY(shot.save(f));
    QVERIFY(QFileInfo(f).size() > 1000);
  }

  void quitActionClosesTheWindow() {
    auto w = makeWindow();
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    QAction* quit = act(*w, "actionQuit");
    QVERIFY(quit);
    QCOMPARE(quit->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Q));
    quit->trigger();
    QVERIFY(!w->isVisible());
  }
};

int main(int argc, char** argv) {
  rinscal::ui::prepareApplication();
  QApplication app(argc, argv);
  // Settings of the tests go to a temporary ini file, never the user's.
  QTemporaryDir settingsDir;
  QCoreApplication::setOrganizationName(QStringLiteral("RINScalTest"));
  QCoreApplication::setApplicationName(QStringLiteral("test_main_window"));
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
  TestMainWindow t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_main_window.moc"
