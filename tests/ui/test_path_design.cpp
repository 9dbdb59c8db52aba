// Path > Design... end to end, offscreen and under Xvfb: the
// dialog's constraints, the search on its worker thread with progress,
// the result table, "Use path" as one undoable edit that the table, the
// gimbal view and the observability panel (with its prediction) follow;
// Stop cancels a search. Screenshots of the dialog and of the window.
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "gui_test_support.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/ui/gimbal/gimbal_view.h"
#include "rinscal/ui/gimbal/playback_controller.h"
#include "rinscal/ui/path/observability_panel.h"
#include "rinscal/ui/path/path_design_dialog.h"
#include "rinscal/ui/path/path_table_model.h"

using namespace rinscal;
using namespace rinscal::ui;
using rinscal::test::screenshotPath;

class TestPathDesign : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  QueuedDialogProvider* dialogs_ = nullptr;

  std::unique_ptr<MainWindow> window() {
    auto w = test::makeTestWindow(QDir(dir_.path()).filePath(QStringLiteral("a.sqlite")), &dialogs_);
    w->observabilityPanel()->runner()->setDebounceMs(20);
    return w;
  }
  static PathDesignDialog* openDialog(MainWindow& w) {
    w.findChild<QAction*>(QStringLiteral("actionDesignPath"))->trigger();
    auto* d = w.findChild<PathDesignDialog*>();
    return d && QTest::qWaitForWindowExposed(d) ? d : nullptr;
  }
  template <class T>
  static T* child(QObject* o, const char* name) {
    return o->findChild<T*>(QLatin1String(name));
  }

 private Q_SLOTS:
  void designedPathReplacesTheEditedOneAsOneUndoableEdit() {
    auto w = window();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    QTRY_VERIFY_WITH_TIMEOUT(w->observabilityPanel()->hasResult(), 20000);
    PathTableModel* model = w->pathModel();
    const RotationPath before = model->path();
    const int edits = model->undoStack()->count();

    PathDesignDialog* d = openDialog(*w);
    QVERIFY(d);
    // A 120 s session, quick search: seconds.
    child<QRadioButton>(d, "designLengthMode")->setChecked(true);
    QVERIFY(child<QDoubleSpinBox>(d, "designDuration")->isEnabled());
    child<QDoubleSpinBox>(d, "designDuration")->setValue(120.0);
    child<QComboBox>(d, "designEffort")->setCurrentIndex(0);
    const DesignSettings st = d->settings();
    QCOMPARE(*st.constraints.duration_s, 120.0);
    QCOMPARE(st.starts, 1);
    auto* use = child<QPushButton>(d, "designUseButton");
    auto* stop = child<QPushButton>(d, "designStopButton");
    QVERIFY(!use->isEnabled());
    QSignalSpy finished(d, &PathDesignDialog::designFinished);
    QTest::mouseClick(child<QPushButton>(d, "designStartButton"), Qt::LeftButton);
    QVERIFY(d->isRunning());
    QVERIFY(stop->isEnabled());
    QVERIFY(!child<QDoubleSpinBox>(d, "designMinDwell")->isEnabled());  // constraints locked while it runs
    // The window keeps its event loop: the progress bar moves before the end.
    auto* bar = child<QProgressBar>(d, "designProgress");
    QTRY_VERIFY_WITH_TIMEOUT(bar->value() > 0 || !finished.isEmpty(), 60000);
    QVERIFY(finished.wait(120000) || !finished.isEmpty());
    QVERIFY(d->result().has_value());
    const PathDesign design = *d->result();  // a copy: the dialog is deleted when it closes
    QCOMPARE(bar->value(), 1000);
    QCOMPARE(design.path.end_s, 120.0);
    QVERIFY(validate(design.path, default_gimbal_limits()).empty());
    // The same as core's designer with the dialog's settings.
    QCOMPARE(design.path, design_path(default_scenario().site, st).path);
    const QString status = child<QLabel>(d, "designStatus")->text();
    QVERIFY2(status.startsWith(QStringLiteral("Designed: 120 s")), qPrintable(status));
    auto* table = child<QTableWidget>(d, "designSigmaTable");
    QCOMPARE(table->item(2, 0)->text(), QStringLiteral("Gyro bias"));  // ParamGroup order
    QVERIFY2(table->item(2, 1)->text().endsWith(QStringLiteral("deg/h")),
             qPrintable(table->item(2, 1)->text()));
    QVERIFY(use->isEnabled());
    QVERIFY(!stop->isEnabled());
    QVERIFY(d->grab().save(screenshotPath(QStringLiteral("path_design_dialog"))));

    QTest::mouseClick(use, Qt::LeftButton);
    QTRY_VERIFY(w->findChild<PathDesignDialog*>() == nullptr);  // closed and deleted
    // One edit: the table, the gimbal view and the observability panel follow.
    QCOMPARE(model->path(), design.path);
    QCOMPARE(model->undoStack()->count(), edits + 1);
    QCOMPARE(model->rowCount(), static_cast<int>(design.path.steps.size()));
    QCOMPARE(w->gimbalPanel()->controller()->path(), design.path);
    ObservabilityPanel* panel = w->observabilityPanel();
    const QString expected =
        summarise_observability(analyse_observability(design.path, default_scenario().site)).predictionText;
    QTRY_COMPARE_WITH_TIMEOUT(child<QLabel>(panel, "predictionLabel")->text(), expected, 20000);
    QVERIFY2(expected.startsWith(QStringLiteral("Predicted calibration 1-sigma: at most ")),
             qPrintable(expected));
    QTest::qWait(200);
    QVERIFY(w->grab().save(screenshotPath(QStringLiteral("path_design_result"))));

    model->undoStack()->undo();
    QCOMPARE(model->path(), before);
    QCOMPARE(w->gimbalPanel()->controller()->path(), before);
    model->undoStack()->redo();
    QCOMPARE(model->path(), design.path);
  }

  void stopCancelsASearch() {
    auto w = window();
    QVERIFY(QTest::qWaitForWindowExposed(w.get()));
    const RotationPath before = w->pathModel()->path();
    PathDesignDialog* d = openDialog(*w);
    QVERIFY(d);
    QVERIFY(child<QRadioButton>(d, "designShortestMode")->isChecked());  // the default
    child<QComboBox>(d, "designEffort")->setCurrentIndex(2);             // long enough to stop
    QSignalSpy finished(d, &PathDesignDialog::designFinished);
    QTest::mouseClick(child<QPushButton>(d, "designStartButton"), Qt::LeftButton);
    QTest::mouseClick(child<QPushButton>(d, "designStopButton"), Qt::LeftButton);
    QVERIFY(finished.wait(30000) || !finished.isEmpty());
    QVERIFY(!d->result().has_value());
    QCOMPARE(child<QLabel>(d, "designStatus")->text(), QStringLiteral("Stopped; no path designed."));
    QVERIFY(!child<QPushButton>(d, "designUseButton")->isEnabled());
    QTest::mouseClick(child<QPushButton>(d, "designCloseButton"), Qt::LeftButton);
    QCOMPARE(w->pathModel()->path(), before);
  }

  void closingARunningDialogStopsItsSearch() {
    auto w = window();
    PathDesignDialog* d = openDialog(*w);
    QVERIFY(d);
    QTest::mouseClick(child<QPushButton>(d, "designStartButton"), Qt::LeftButton);
    QVERIFY(d->isRunning());
    QTest::mouseClick(child<QPushButton>(d, "designCloseButton"), Qt::LeftButton);
    // Deleted on close: its destructor stops the worker and waits for it.
    QTRY_VERIFY_WITH_TIMEOUT(w->findChild<PathDesignDialog*>() == nullptr, 30000);
  }
};

QTEST_MAIN(TestPathDesign)
#include "test_path_design.moc"
