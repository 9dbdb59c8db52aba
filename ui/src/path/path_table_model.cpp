#include "rinscal/ui/path/path_table_model.h"

#include <QBrush>
#include <QColor>
#include <QFont>
#include <QLocale>
#include <QUndoCommand>
#include <algorithm>
#include <cmath>

#include "rinscal/ui/common/fixed_pitch_font.h"

namespace rinscal::ui {

// One undoable change: the whole path before and after (paths are a few dozen
// steps, so a snapshot is cheaper to get right than per-field inverse edits).
class PathEditCommand : public QUndoCommand {
 public:
  PathEditCommand(PathTableModel* model, RotationPath before, RotationPath after, const QString& text)
      : QUndoCommand(text), model_(model), before_(std::move(before)), after_(std::move(after)) {}
  void undo() override { model_->applyPath(before_); }
  void redo() override { model_->applyPath(after_); }

 private:
  PathTableModel* model_;
  RotationPath before_, after_;
};

QString formatNumber(double v, int decimals) {
  QString s = QString::number(v, 'f', decimals);
  if (s.contains(QLatin1Char('.'))) {
    while (s.endsWith(QLatin1Char('0'))) s.chop(1);
    if (s.endsWith(QLatin1Char('.'))) s.chop(1);
  }
  if (s == QStringLiteral("-0")) s = QStringLiteral("0");
  return s;
}

namespace {

const char* kFieldOfColumn[] = {"start_s", "", "angle_deg", "rate_deg_s", "accel_deg_s2", "", "", ""};

double stepEnd(const RotationStep& s) { return s.start_s + step_duration_s(s); }

RotationStep newStepLike(const RotationStep* like) {
  RotationStep s;
  s.axis = like ? like->axis : GimbalAxis::Outer;
  s.angle_deg = 90.0;
  s.rate_deg_s = like ? like->rate_deg_s : 20.0;
  s.accel_deg_s2 = like ? like->accel_deg_s2 : 20.0;
  return s;
}

}  // namespace

PathTableModel::PathTableModel(QObject* parent) : QAbstractTableModel(parent) {
  undo_.setUndoLimit(500);
  path_ = table2_path();
  recompute();
}

int PathTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(path_.steps.size());
}

int PathTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

int PathTableModel::columnOfField(const std::string& field) {
  for (int c = 0; c < ColumnCount; ++c)
    if (!field.empty() && field == kFieldOfColumn[c]) return c;
  return -1;
}

double PathTableModel::dwellAfter(int row) const {
  const auto n = static_cast<int>(path_.steps.size());
  const double next = row + 1 < n ? path_.steps[row + 1].start_s : path_.end_s;
  return next - stepEnd(path_.steps[row]);
}

QVariant PathTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount() || index.column() >= ColumnCount) return {};
  const RotationStep& s = path_.steps[index.row()];
  const int col = index.column();
  if (role == Qt::DisplayRole || role == Qt::EditRole) {
    const bool edit = role == Qt::EditRole;
    auto num = [&](double v, int decimals) -> QVariant {
      return edit ? QVariant(v) : formatNumber(v, decimals);
    };
    switch (col) {
      case StartColumn:
        return num(s.start_s, 3);
      case AxisColumn:
        if (edit) return s.axis == GimbalAxis::Inner ? QStringLiteral("inner") : QStringLiteral("outer");
        return s.axis == GimbalAxis::Inner ? tr("inner") : tr("outer");
      case AngleColumn:
        return num(s.angle_deg, 3);
      case RateColumn:
        return num(s.rate_deg_s, 3);
      case AccelColumn:
        return num(s.accel_deg_s2, 3);
      case DurationColumn:
        return num(step_duration_s(s), 2);
      case DwellColumn:
        return num(dwellAfter(index.row()), 2);
      case AttitudeColumn:
        return QString::fromStdString(letters_[index.row() + 1]);
      default:
        return {};
    }
  }
  if (role == Qt::TextAlignmentRole) {
    const bool centred = col == AxisColumn || col == AttitudeColumn;
    return static_cast<int>((centred ? Qt::AlignHCenter : Qt::AlignRight) | Qt::AlignVCenter);
  }
  if (role == Qt::FontRole && col == AttitudeColumn) {
    QFont f = fixedPitchFont();
    f.setBold(true);
    return f;
  }
  const std::string field = kFieldOfColumn[col];
  QStringList cellProblems;
  if (!field.empty())
    for (const PathProblem& p : problems_)
      if (p.step == index.row() && p.field == field) cellProblems << QString::fromStdString(p.message);
  if (role == Qt::BackgroundRole) {
    if (!cellProblems.isEmpty()) return QBrush(QColor(255, 205, 200));
    if (col == DurationColumn || col == DwellColumn || col == AttitudeColumn)
      return QBrush(QColor(241, 244, 248));
    return {};
  }
  if (role == Qt::ForegroundRole && !cellProblems.isEmpty()) return QBrush(QColor(140, 20, 10));
  if (role == Qt::ToolTipRole) {
    if (!cellProblems.isEmpty()) return cellProblems.join(QLatin1Char('\n'));
    switch (col) {
      case DurationColumn:
        return tr("Time the rotation takes with this rate and acceleration (s)");
      case DwellColumn:
        return tr("Rest after this rotation until the next one starts (s)");
      case AttitudeColumn:
        return tr("Where the IMU x, y, z axes point after this rotation (E N U / W S D)");
      default:
        return {};
    }
  }
  return {};
}

QVariant PathTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation == Qt::Vertical) {
    if (role == Qt::DisplayRole) return section + 1;
    return {};
  }
  if (role == Qt::DisplayRole) {
    switch (section) {
      case StartColumn:
        return tr("Start s");
      case AxisColumn:
        return tr("Axis");
      case AngleColumn:
        return tr("Angle °");
      case RateColumn:
        return tr("Rate °/s");
      case AccelColumn:
        return tr("Accel °/s²");
      case DurationColumn:
        return tr("Duration s");
      case DwellColumn:
        return tr("Dwell s");
      case AttitudeColumn:
        return tr("Attitude");
      default:
        return {};
    }
  }
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case StartColumn:
        return tr("Start time of the rotation (s)");
      case AxisColumn:
        return tr("Gimbal axis: outer (base x) or inner (IMU z)");
      case AngleColumn:
        return tr("Rotation angle, signed (deg)");
      case RateColumn:
        return tr("Cruise rate (deg/s)");
      case AccelColumn:
        return tr("Angular acceleration and braking (deg/s²)");
      case DurationColumn:
        return tr("Duration of the rotation (s), from angle, rate and acceleration");
      case DwellColumn:
        return tr("Dwell after the rotation until the next one or the end (s)");
      case AttitudeColumn:
        return tr("IMU x, y, z axes in East-North-Up after the step (paper Table 2)");
      default:
        return {};
    }
  }
  return {};
}

Qt::ItemFlags PathTableModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  if (index.column() <= AccelColumn) f |= Qt::ItemIsEditable;
  return f;
}

bool PathTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !index.isValid() || index.row() >= rowCount()) return false;
  RotationPath next = path_;
  RotationStep& s = next.steps[index.row()];
  const int col = index.column();
  if (col == AxisColumn) {
    const QString v = value.toString().trimmed().toLower();
    if (v == QStringLiteral("inner"))
      s.axis = GimbalAxis::Inner;
    else if (v == QStringLiteral("outer"))
      s.axis = GimbalAxis::Outer;
    else
      return false;
  } else {
    bool ok = false;
    const double v = value.toDouble(&ok);
    if (!ok || !std::isfinite(v)) return false;
    switch (col) {
      case StartColumn:
        s.start_s = v;
        break;
      case AngleColumn:
        s.angle_deg = v;
        break;
      case RateColumn:
        s.rate_deg_s = v;
        break;
      case AccelColumn:
        s.accel_deg_s2 = v;
        break;
      default:
        return false;
    }
  }
  if (next == path_) return true;
  setPath(next, tr("Edit %1 of step %2")
                    .arg(QString::fromLatin1(col == AxisColumn ? "axis" : kFieldOfColumn[col]))
                    .arg(index.row() + 1));
  return true;
}

void PathTableModel::resetPath(const RotationPath& path) {
  undo_.clear();
  beginResetModel();
  path_ = path;
  recompute();
  endResetModel();
  undo_.setClean();
  Q_EMIT pathChanged();
}

void PathTableModel::setPath(const RotationPath& path, const QString& undoText) {
  undo_.push(new PathEditCommand(this, path_, path, undoText));
}

void PathTableModel::applyPath(const RotationPath& path) {
  if (path.steps.size() == path_.steps.size()) {
    path_ = path;
    recompute();
    if (rowCount() > 0) Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
  } else {
    beginResetModel();
    path_ = path;
    recompute();
    endResetModel();
  }
  Q_EMIT pathChanged();
}

void PathTableModel::recompute() {
  problems_ = validate(path_, default_gimbal_limits());
  letters_ = attitude_letters_per_step(path_, C_n_b_);
}

void PathTableModel::appendStep() {
  RotationPath next = path_;
  const RotationStep* last = next.steps.empty() ? nullptr : &next.steps.back();
  RotationStep s = newStepLike(last);
  s.start_s = last ? stepEnd(*last) + 10.0 : 0.0;
  next.steps.push_back(s);
  setPath(next, tr("Add step %1").arg(next.steps.size()));
}

void PathTableModel::insertStep(int row) {
  if (row < 0 || row > rowCount()) return;
  if (row == rowCount()) return appendStep();
  RotationPath next = path_;
  RotationStep s = newStepLike(&next.steps[row]);
  s.start_s = row > 0 ? stepEnd(next.steps[row - 1]) : 0.0;
  next.steps.insert(next.steps.begin() + row, s);
  setPath(next, tr("Insert step %1").arg(row + 1));
}

void PathTableModel::removeStep(int row) {
  if (row < 0 || row >= rowCount()) return;
  RotationPath next = path_;
  next.steps.erase(next.steps.begin() + row);
  setPath(next, tr("Delete step %1").arg(row + 1));
}

void PathTableModel::duplicateStep(int row) {
  if (row < 0 || row >= rowCount()) return;
  RotationPath next = path_;
  RotationStep s = next.steps[row];
  s.start_s = stepEnd(next.steps[row]);
  next.steps.insert(next.steps.begin() + row + 1, s);
  setPath(next, tr("Duplicate step %1").arg(row + 1));
}

void PathTableModel::moveStep(int row, int delta) {
  const int other = row + delta;
  if (row < 0 || row >= rowCount() || other < 0 || other >= rowCount() || delta == 0) return;
  RotationPath next = path_;
  RotationStep& a = next.steps[row];
  RotationStep& b = next.steps[other];
  std::swap(a.axis, b.axis);
  std::swap(a.angle_deg, b.angle_deg);
  std::swap(a.rate_deg_s, b.rate_deg_s);
  std::swap(a.accel_deg_s2, b.accel_deg_s2);
  setPath(next, delta < 0 ? tr("Move step %1 up").arg(row + 1) : tr("Move step %1 down").arg(row + 1));
}

void PathTableModel::setEndTime(double end_s) {
  if (!std::isfinite(end_s) || end_s == path_.end_s) return;
  RotationPath next = path_;
  next.end_s = end_s;
  setPath(next, tr("Set end time"));
}

QStringList PathTableModel::problemMessages() const {
  QStringList out;
  for (const PathProblem& p : problems_) out << QString::fromStdString(p.message);
  return out;
}

void PathTableModel::setBaseAttitude(const Mat3& C_n_b) {
  C_n_b_ = C_n_b;
  applyPath(path_);
}

double PathTableModel::motionTime() const {
  double t = 0.0;
  for (const RotationStep& s : path_.steps) t += step_duration_s(s);
  return t;
}

double PathTableModel::shortestDwell() const {
  if (path_.steps.empty()) return 0.0;
  double d = dwellAfter(0);
  for (int i = 1; i < rowCount(); ++i) d = std::min(d, dwellAfter(i));
  return d;
}

QString PathTableModel::summary() const {
  const int n = rowCount();
  if (n == 0) return tr("No rotations: %1 s static").arg(formatNumber(path_.end_s, 1));
  const double first = path_.steps.front().start_s;
  const double last = dwellAfter(n - 1);
  return tr("%1 rotations · total %2 s · moving %3 s · dwell %4 s before the first, %5 s after the last, "
            "shortest %6 s")
      .arg(n)
      .arg(formatNumber(path_.end_s, 1), formatNumber(motionTime(), 1), formatNumber(first, 1),
           formatNumber(last, 1), formatNumber(shortestDwell(), 1));
}

}  // namespace rinscal::ui
