// Models and pure functions of ui/, without a display: the path table model
// (editing, undo/redo, validation, letters, JSON round trip), the gimbal scene
// geometry, playback and the observability summary.
#include <QDir>
#include <QGuiApplication>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "gui_test_support.h"
#include "rinscal/gimbal/gimbal.h"
#include "rinscal/math/units.h"
#include "rinscal/nav/imu.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/ui/gimbal/gimbal_scene.h"
#include "rinscal/ui/gimbal/playback_controller.h"
#include "rinscal/ui/path/observability_panel.h"
#include "rinscal/ui/path/path_table_model.h"

using namespace rinscal;
using namespace rinscal::ui;

namespace {

QStringList coreMessages(const RotationPath& p) {
  QStringList out;
  for (const PathProblem& pr : validate(p, default_gimbal_limits()))
    out << QString::fromStdString(pr.message);
  return out;
}

QString cell(const PathTableModel& m, int row, int col) { return m.data(m.index(row, col)).toString(); }

}  // namespace

class TestPathModel : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void defaultIsTable2WithItsLetters() {
    PathTableModel m;
    QCOMPARE(m.rowCount(), 18);
    QCOMPARE(m.columnCount(), int(PathTableModel::ColumnCount));
    QVERIFY(m.path() == table2_path());
    const auto letters = attitude_letters_per_step(table2_path());
    for (int r = 0; r < 18; ++r)
      QCOMPARE(cell(m, r, PathTableModel::AttitudeColumn), QString::fromStdString(letters[r + 1]));
    QCOMPARE(cell(m, 0, PathTableModel::AttitudeColumn), QStringLiteral("EUS"));
    QCOMPARE(cell(m, 3, PathTableModel::AttitudeColumn), QStringLiteral("UWS"));
    QCOMPARE(cell(m, 17, PathTableModel::AttitudeColumn), QStringLiteral("ENU"));
    QVERIFY(m.problems().empty());
    QVERIFY(!(m.flags(m.index(0, PathTableModel::AttitudeColumn)) & Qt::ItemIsEditable));
    QVERIFY(!(m.flags(m.index(0, PathTableModel::DurationColumn)) & Qt::ItemIsEditable));
    QVERIFY(m.flags(m.index(0, PathTableModel::AngleColumn)) & Qt::ItemIsEditable);
  }

  void durationAndDwellColumns() {
    PathTableModel m;
    const RotationStep s = table2_path().steps[0];
    QCOMPARE(m.data(m.index(0, PathTableModel::DurationColumn), Qt::EditRole).toDouble(), step_duration_s(s));
    QCOMPARE(m.data(m.index(0, PathTableModel::DwellColumn), Qt::EditRole).toDouble(),
             270.0 - (180.0 + step_duration_s(s)));
    QCOMPARE(cell(m, 0, PathTableModel::DurationColumn), QStringLiteral("5.5"));  // 90/20 + 20/20
    QVERIFY(m.summary().contains(QStringLiteral("total 1800 s")));
    QVERIFY(m.summary().contains(QStringLiteral("18 rotations")));
  }

  void editUndoRedo() {
    PathTableModel m;
    QSignalSpy changed(&m, &PathTableModel::pathChanged);
    QVERIFY(m.setData(m.index(0, PathTableModel::AngleColumn), 45.0));
    QCOMPARE(m.path().steps[0].angle_deg, 45.0);
    QCOMPARE(changed.count(), 1);
    QVERIFY(m.undoStack()->canUndo());
    QVERIFY(m.undoStack()->undoText().contains(QStringLiteral("step 1")));
    m.undoStack()->undo();
    QCOMPARE(m.path().steps[0].angle_deg, 90.0);
    QVERIFY(m.path() == table2_path());
    m.undoStack()->redo();
    QCOMPARE(m.path().steps[0].angle_deg, 45.0);

    QVERIFY(m.setData(m.index(1, PathTableModel::AxisColumn), QStringLiteral("inner")));
    QCOMPARE(m.path().steps[1].axis, GimbalAxis::Inner);
    QVERIFY(!m.setData(m.index(1, PathTableModel::AxisColumn), QStringLiteral("sideways")));
    QVERIFY(!m.setData(m.index(1, PathTableModel::RateColumn), QStringLiteral("fast")));
    QVERIFY(!m.setData(m.index(1, PathTableModel::AttitudeColumn), QStringLiteral("ENU")));
    QCOMPARE(m.undoStack()->count(), 2);
    m.undoStack()->undo();
    m.undoStack()->undo();
    QVERIFY(m.path() == table2_path());
    QVERIFY(m.undoStack()->isClean());
  }

  void lettersFollowEdits() {
    PathTableModel m;
    // Step 4 turns inner +90 (UWS); make it -90 and the letters follow core.
    QVERIFY(m.setData(m.index(3, PathTableModel::AngleColumn), -90.0));
    const auto letters = attitude_letters_per_step(m.path());
    for (int r = 0; r < m.rowCount(); ++r)
      QCOMPARE(cell(m, r, PathTableModel::AttitudeColumn), QString::fromStdString(letters[r + 1]));
    QVERIFY(cell(m, 3, PathTableModel::AttitudeColumn) != QStringLiteral("UWS"));
  }

  void validationIsCoresMessagesInline() {
    PathTableModel m;
    QVERIFY(m.setData(m.index(2, PathTableModel::RateColumn), 80.0));    // over the 60 deg/s limit
    QVERIFY(m.setData(m.index(4, PathTableModel::AngleColumn), 0.0));    // zero angle
    QVERIFY(m.setData(m.index(6, PathTableModel::StartColumn), 600.0));  // before step 6 ends
    m.setEndTime(1000.0);                                                // before the last rotation
    QCOMPARE(m.problemMessages(), coreMessages(m.path()));
    QVERIFY(m.problemMessages().size() >= 4);
    const QModelIndex rate = m.index(2, PathTableModel::RateColumn);
    QVERIFY(m.data(rate, Qt::BackgroundRole).value<QBrush>().color() != QColor(Qt::white));
    QVERIFY(m.data(rate, Qt::ToolTipRole).toString().contains(QStringLiteral("exceeds the gimbal limit")));
    QCOMPARE(m.data(rate, Qt::ToolTipRole).toString(), QString::fromStdString(m.problems()[0].message));
    QVERIFY(!m.data(m.index(2, PathTableModel::AngleColumn), Qt::BackgroundRole).isValid());
    QVERIFY(m.data(m.index(6, PathTableModel::StartColumn), Qt::ToolTipRole)
                .toString()
                .contains(QStringLiteral("before step 6 ends")));
    QCOMPARE(PathTableModel::columnOfField("accel_deg_s2"), int(PathTableModel::AccelColumn));
    QCOMPARE(PathTableModel::columnOfField("end_s"), -1);
    while (m.undoStack()->canUndo()) m.undoStack()->undo();
    QVERIFY(m.problemMessages().isEmpty());
  }

  void structuralEditsAreUndoable() {
    PathTableModel m;
    m.appendStep();
    QCOMPARE(m.rowCount(), 19);
    QCOMPARE(m.path().steps[18].start_s, time_after_step(table2_path(), 17) + 10.0);
    m.insertStep(0);
    QCOMPARE(m.rowCount(), 20);
    QCOMPARE(m.path().steps[0].start_s, 0.0);
    m.removeStep(0);
    m.removeStep(18);
    QVERIFY(m.path() == table2_path());
    m.duplicateStep(2);
    QCOMPARE(m.rowCount(), 19);
    QCOMPARE(m.path().steps[3].angle_deg, m.path().steps[2].angle_deg);
    m.removeStep(3);
    // Move keeps the schedule and swaps the rotations.
    m.moveStep(3, -1);  // inner 90 at 360 s, outer 180 at 450 s
    QCOMPARE(m.path().steps[2].axis, GimbalAxis::Inner);
    QCOMPARE(m.path().steps[2].start_s, 360.0);
    QCOMPARE(m.path().steps[3].axis, GimbalAxis::Outer);
    QCOMPARE(m.path().steps[3].angle_deg, 180.0);
    m.moveStep(0, -1);   // no-op at the top
    m.moveStep(17, +1);  // no-op at the bottom
    QCOMPARE(m.undoStack()->count(), 7);
    while (m.undoStack()->canUndo()) m.undoStack()->undo();
    QVERIFY(m.path() == table2_path());
    while (m.undoStack()->canRedo()) m.undoStack()->redo();
    QCOMPARE(m.path().steps[2].axis, GimbalAxis::Inner);
  }

  void jsonRoundTripThroughTheEditor() {
    QTemporaryDir dir;
    PathTableModel m;
    QVERIFY(m.setData(m.index(5, PathTableModel::AccelColumn), 12.5));
    QVERIFY(m.setData(m.index(7, PathTableModel::AxisColumn), QStringLiteral("inner")));
    m.setEndTime(1900.0);
    const std::string file = QDir(dir.path()).filePath(QStringLiteral("p.json")).toStdString();
    save_path(m.path(), file);
    PathTableModel back;
    back.resetPath(load_path(file));
    QVERIFY(back.path() == m.path());
    QVERIFY(!back.undoStack()->canUndo());
    for (int r = 0; r < m.rowCount(); ++r)
      for (int c = 0; c < PathTableModel::ColumnCount; ++c) QCOMPARE(cell(back, r, c), cell(m, r, c));
  }

  void scenePoseFollowsTheGimbal() {
    const GimbalPose home = gimbal_pose(0.0, 0.0);
    QCOMPARE(home.letters, std::string("ENU"));
    for (int i = 0; i < 16; ++i) QCOMPARE(home.imu[i], (i % 5 == 0) ? 1.0 : 0.0);
    const GimbalPose p = gimbal_pose(90.0, 0.0);
    QCOMPARE(p.letters, std::string("EUS"));
    // The outer ring turns about base x, the inner ring and the IMU with it.
    QVERIFY((rotation_of(p.outer_ring) - rot_x(units::deg(90.0))).norm() < 1e-12);
    QVERIFY((rotation_of(p.imu) - dcm_b_I_deg(90.0, 0.0)).norm() < 1e-12);
    const auto [outer4, inner4] = gimbal_angles_after(table2_path(), 4);
    const GimbalPose s4 = gimbal_pose(outer4, inner4);
    QCOMPARE(s4.letters, std::string("UWS"));
    QVERIFY((rotation_of(s4.inner_ring) - rotation_of(s4.imu)).norm() < 1e-12);
    QVERIFY(rotation_of(s4.outer_ring).col(0).isApprox(Vec3::UnitX()));  // outer axis stays base x
    // Outer lever arm: the IMU block sits at C_n_I l from the centre, to scale.
    const Vec3 l(0.05, -0.02, 0.03);
    const GimbalPose lp = gimbal_pose(outer4, inner4, Mat3::Identity(), l);
    QVERIFY(translation_of(lp.imu).isApprox(dcm_b_I_deg(outer4, inner4) * l));
    QVERIFY(translation_of(lp.outer_ring).norm() == 0.0);
    // A base attitude turns everything.
    const Mat3 C_n_b = rot_z(units::deg(90.0));
    QCOMPARE(gimbal_pose(0, 0, C_n_b).letters, attitude_letters(C_n_b));
    const Matrix4 a = make_matrix4(rot_x(0.3), Vec3(1, 2, 3)), b = make_matrix4(rot_z(0.2), Vec3(-1, 0, 2));
    const Matrix4 ab = multiply(a, b);
    QVERIFY((rotation_of(ab) - rot_x(0.3) * rot_z(0.2)).norm() < 1e-12);
    QVERIFY(translation_of(ab).isApprox(rot_x(0.3) * Vec3(-1, 0, 2) + Vec3(1, 2, 3)));
  }

  void lettersAlongThePlaybackMatchTheTable() {
    const RotationPath path = table2_path();
    const GimbalTrajectory traj(path);
    const auto letters = attitude_letters_per_step(path);
    QCOMPARE(step_at_time(path, 0.0), -1);
    QCOMPARE(step_at_time(path, 180.0), 0);
    QCOMPARE(step_at_time(path, 452.0), 3);
    for (int i = 0; i < 18; ++i) {
      const double t = time_after_step(path, i);
      QCOMPARE(step_at_time(path, t), i);
      const GimbalMotion m = traj.at(t);
      const GimbalPose p = gimbal_pose(units::to_deg(m.outer.angle_rad), units::to_deg(m.inner.angle_rad));
      QCOMPARE(p.letters, letters[i + 1]);
    }
    const std::string text = gimbal_overlay_text(455.5, 450.0, 90.0, "UWS");
    QVERIFY(text.find("t = 455.5 s") != std::string::npos);
    QVERIFY(text.find("outer +90.0 deg") != std::string::npos);
    QVERIFY(text.find("UWS") != std::string::npos);
  }

  void playbackControllerEmitsAnglesAndSteps() {
    PlaybackController c;
    QSignalSpy angles(&c, &PlaybackController::anglesChanged);
    QSignalSpy steps(&c, &PlaybackController::stepChanged);
    c.setPath(table2_path());
    QCOMPARE(c.currentStep(), -1);
    c.seekToStep(3);
    QCOMPARE(c.time(), time_after_step(table2_path(), 3));
    QCOMPARE(c.currentStep(), 3);
    const QList<QVariant> last = angles.last();
    QCOMPARE(gimbal_pose(last[1].toDouble(), last[2].toDouble()).letters, std::string("UWS"));
    QCOMPARE(steps.last()[0].toInt(), 3);
    c.setSpeed(1000.0);  // clamped to 100x
    QCOMPARE(c.speed(), 100.0);
    c.seek(0.0);
    c.advance(2.0);  // 200 s of path
    QCOMPARE(c.time(), 200.0);
    QCOMPARE(c.currentStep(), 0);
    c.play();
    QVERIFY(c.isPlaying());
    c.advance(100.0);  // past the end: stops there
    QCOMPARE(c.time(), 1800.0);
    QVERIFY(!c.isPlaying());
  }

  void observabilitySummaryNamesWhatIsNotExcited() {
    ObservabilityResult r;
    r.sigma_ratio = StateVector::Constant(0.01);
    r.sigma_ratio[idx::CALIB + 1] = 0.8;
    r.sigma_ratio[idx::CALIB + 4] = 0.3;
    r.not_excited = {idx::CALIB + 1};
    r.coupled = {{idx::CALIB + 4, idx::CALIB + 5}};
    const ObservabilitySummary s = summarise_observability(r);
    QCOMPARE(s.bars.size(), kNumCalibParams + 1);  // and the accelerometer delay, last
    QCOMPARE(s.bars.last().name, QStringLiteral("timing.accel_delay"));
    const QString n1 = QString::fromLatin1(calib_param_names()[1]);
    QCOMPARE(s.bars[1].name, n1);
    QVERIFY(!s.bars[1].excited);
    QVERIFY(s.bars[0].excited);
    QVERIFY(qAbs(s.bars[0].value - 2.0) < 1e-12);  // -log10(0.01)
    QVERIFY(qAbs(s.bars[1].value + std::log10(0.8)) < 1e-12);
    r.sigma_ratio[idx::CALIB + 2] = 1e-9;
    QCOMPARE(summarise_observability(r).bars[2].value, kMaxObservability);
    QCOMPARE(s.notExcitedText, QStringLiteral("not excited: %1").arg(n1));
    QCOMPARE(s.coupledText, QStringLiteral("coupled: %1 ~ %2")
                                .arg(QString::fromLatin1(calib_param_names()[4]),
                                     QString::fromLatin1(calib_param_names()[5])));
    ObservabilityResult all;
    all.sigma_ratio = StateVector::Constant(0.01);
    QCOMPARE(summarise_observability(all).notExcitedText, QStringLiteral("every parameter is excited"));
  }

  void observabilitySaysTheDelayNeedsRotations() {
    // The accelerometer delay shows only while the gimbal turns (docs/filter.md):
    // a path without rotations leaves it unexcited and the panel names it; the
    // short path's seven rotations excite it.
    const Site site = default_scenario().site;
    const ObservabilitySummary still =
        summarise_observability(analyse_observability({"still", {}, 600.0}, site));
    QVERIFY2(still.notExcited.contains(QStringLiteral("timing.accel_delay")),
             qPrintable(still.notExcitedText));
    QVERIFY(still.notExcitedText.contains(QStringLiteral("timing.accel_delay")));
    QVERIFY(!still.bars.last().excited);
    const ObservabilitySummary turning =
        summarise_observability(analyse_observability(path_from_json(test::kShortPath), site));
    QVERIFY2(!turning.notExcited.contains(QStringLiteral("timing.accel_delay")),
             qPrintable(turning.notExcitedText));
    QVERIFY(turning.bars.last().value > 1.0);  // its sigma at least ten times under its prior
  }

  void observabilityRunnerDropsStaleResults() {
    ObservabilityRunner runner;
    runner.setSite(default_scenario().site);
    runner.setDebounceMs(10);
    QSignalSpy started(&runner, &ObservabilityRunner::started);
    QSignalSpy finished(&runner, &ObservabilityRunner::finished);
    // A: only outer rotations (the inner-axis-dependent terms stay unexcited). B: Table 2.
    RotationPath a = table2_path();
    for (RotationStep& s : a.steps) s.axis = GimbalAxis::Outer;
    runner.schedule(a);
    QVERIFY(started.wait(5000));
    runner.schedule(table2_path());  // while A runs: A's result is stale
    QTRY_VERIFY_WITH_TIMEOUT(!runner.isBusy(), 20000);
    QCOMPARE(finished.count(), 1);
    const auto r = finished.first()[0].value<ObservabilityResult>();
    const ObservabilityResult b = analyse_observability(table2_path(), default_scenario().site);
    QCOMPARE(r.not_excited, b.not_excited);
    QVERIFY(r.sigma_ratio.isApprox(b.sigma_ratio));
    // Invalid paths are not analysed.
    QSignalSpy unavailable(&runner, &ObservabilityRunner::unavailable);
    RotationPath bad = table2_path();
    bad.steps[0].rate_deg_s = 0.0;
    runner.schedule(bad);
    QVERIFY(unavailable.wait(5000));
    QCOMPARE(finished.count(), 1);
  }
};

int main(int argc, char** argv) {
  QGuiApplication app(argc, argv);
  TestPathModel t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_path_model.moc"
