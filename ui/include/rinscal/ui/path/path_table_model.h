#pragma once
// The rotation path as a table (one row per RotationStep), every edit undoable.
// Validation is core's validate(), shown per cell; no display is needed, so
// the model is tested on its own (tests/ui/test_path_model.cpp).

#include <QAbstractTableModel>
#include <QStringList>
#include <QUndoStack>
#include <string>
#include <vector>

#include "rinscal/gimbal/path.h"

namespace rinscal::ui {

class PathTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    StartColumn,     // start time (s)
    AxisColumn,      // "inner" / "outer"
    AngleColumn,     // deg
    RateColumn,      // deg/s
    AccelColumn,     // deg/s^2
    DurationColumn,  // s, read-only: step_duration_s()
    DwellColumn,     // s, read-only: rest after the step until the next one (or the end)
    AttitudeColumn,  // read-only: the Table 2 letters after the step
    ColumnCount
  };

  explicit PathTableModel(QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  // Undoable. The axis column takes "inner" or "outer"; number columns a finite double.
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

  const RotationPath& path() const { return path_; }
  // Replaces the path without undo history (open, new): the undo stack is cleared and marked clean.
  void resetPath(const RotationPath& path);
  // Replaces the path as one undoable edit.
  void setPath(const RotationPath& path, const QString& undoText);
  QUndoStack* undoStack() { return &undo_; }

  // Undoable structural edits. New steps copy axis, rate and acceleration of
  // their neighbour and turn 90 deg; the user fixes the times the validation flags.
  void appendStep();
  void insertStep(int row);  // before row, starting where the previous step ends
  void removeStep(int row);
  void duplicateStep(int row);  // copy after row, starting where row ends
  // Swaps the rotation (axis, angle, rate, acceleration) of row and row + delta
  // and keeps the schedule (start times) in place, so the path stays ordered.
  void moveStep(int row, int delta);
  void setEndTime(double end_s);

  // core validate() with the default gimbal limits, as of the last change.
  const std::vector<PathProblem>& problems() const { return problems_; }
  // Exactly the messages of validate(), in its order.
  QStringList problemMessages() const;
  // Letters per step (index 0: before any rotation), for the base attitude.
  const std::vector<std::string>& letters() const { return letters_; }
  void setBaseAttitude(const Mat3& C_n_b);
  const Mat3& baseAttitude() const { return C_n_b_; }

  // Time of the motion and of the dwells (s).
  double motionTime() const;
  double shortestDwell() const;  // between rotations and after the last one; 0 without steps
  QString summary() const;       // one line for the editor

  static int columnOfField(const std::string& field);  // -1 for path-wide fields

 Q_SIGNALS:
  // After every change of the path (edit, undo, redo, reset).
  void pathChanged();

 private:
  friend class PathEditCommand;
  void applyPath(const RotationPath& path);  // no undo, keeps selection when the row count is unchanged
  void recompute();
  double dwellAfter(int row) const;

  RotationPath path_;
  Mat3 C_n_b_ = Mat3::Identity();
  std::vector<PathProblem> problems_;
  std::vector<std::string> letters_;
  QUndoStack undo_;
};

// Formats seconds and degrees for display: up to 3 decimals, no trailing zeros.
QString formatNumber(double v, int decimals = 3);

}  // namespace rinscal::ui
