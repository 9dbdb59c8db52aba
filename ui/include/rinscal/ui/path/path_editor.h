#pragma once
// The rotation path editor: a thin view over PathTableModel.

#include <QStyledItemDelegate>
#include <QWidget>

class QAction;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QTableView;
class QToolBar;

namespace rinscal::ui {

class PathTableModel;

// "inner" / "outer" as a combo box.
class AxisDelegate : public QStyledItemDelegate {
  Q_OBJECT

 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                        const QModelIndex& index) const override;
  void setEditorData(QWidget* editor, const QModelIndex& index) const override;
  void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override;
};

// A spin box with enough range that out-of-limit values can be typed and then
// flagged by the validation, rather than silently clamped.
class NumberDelegate : public QStyledItemDelegate {
  Q_OBJECT

 public:
  NumberDelegate(double minimum, double maximum, const QString& suffix, QObject* parent = nullptr);
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                        const QModelIndex& index) const override;
  void setEditorData(QWidget* editor, const QModelIndex& index) const override;
  void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override;

 private:
  double min_, max_;
  QString suffix_;
};

class PathEditor : public QWidget {
  Q_OBJECT

 public:
  explicit PathEditor(PathTableModel* model, QWidget* parent = nullptr);

  QTableView* table() { return table_; }
  QListWidget* problemList() { return problems_; }
  int currentStep() const;
  // Actions with their shortcuts, for menus and the toolbar.
  QAction* addAction_ = nullptr;
  QAction* insertAction_ = nullptr;
  QAction* deleteAction_ = nullptr;
  QAction* upAction_ = nullptr;
  QAction* downAction_ = nullptr;
  QAction* duplicateAction_ = nullptr;
  QList<QAction*> stepActions() const;
  QSize sizeHint() const override { return {640, 600}; }

 public Q_SLOTS:
  // Selects a row without emitting stepSelected (playback drives this).
  void selectStep(int row);

 Q_SIGNALS:
  // The user selected a step (row), or -1.
  void stepSelected(int row);

 private:
  void refresh();
  void updateActions();
  void selectRow(int row);
  PathTableModel* model_;
  QTableView* table_;
  QToolBar* toolbar_;
  QDoubleSpinBox* endTime_;
  QLabel* summary_;
  QLabel* validLabel_;
  QListWidget* problems_;
  bool programmatic_ = false;
};

}  // namespace rinscal::ui
