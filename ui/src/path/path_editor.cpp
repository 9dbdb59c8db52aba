#include "rinscal/ui/path/path_editor.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QSignalBlocker>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>
#include <limits>

#include "rinscal/ui/path/path_table_model.h"

namespace rinscal::ui {

namespace {
// Tells whether a cell editor is open (QAbstractItemView::state() is protected).
class PathTableView : public QTableView {
 public:
  using QTableView::QTableView;
  bool isEditing() const { return state() == QAbstractItemView::EditingState; }
};
}  // namespace

QWidget* AxisDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex&) const {
  auto* combo = new QComboBox(parent);
  combo->addItem(tr("inner"), QStringLiteral("inner"));
  combo->addItem(tr("outer"), QStringLiteral("outer"));
  return combo;
}

void AxisDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
  auto* combo = static_cast<QComboBox*>(editor);
  combo->setCurrentIndex(combo->findData(index.data(Qt::EditRole).toString()));
}

void AxisDelegate::setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const {
  model->setData(index, static_cast<QComboBox*>(editor)->currentData().toString(), Qt::EditRole);
}

NumberDelegate::NumberDelegate(double minimum, double maximum, const QString& suffix, QObject* parent)
    : QStyledItemDelegate(parent), min_(minimum), max_(maximum), suffix_(suffix) {}

QWidget* NumberDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem&,
                                      const QModelIndex&) const {
  auto* spin = new QDoubleSpinBox(parent);
  spin->setDecimals(3);
  spin->setRange(min_, max_);
  spin->setSuffix(suffix_);
  spin->setFrame(false);
  return spin;
}

void NumberDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
  static_cast<QDoubleSpinBox*>(editor)->setValue(index.data(Qt::EditRole).toDouble());
}

void NumberDelegate::setModelData(QWidget* editor, QAbstractItemModel* model,
                                  const QModelIndex& index) const {
  auto* spin = static_cast<QDoubleSpinBox*>(editor);
  spin->interpretText();
  model->setData(index, spin->value(), Qt::EditRole);
}

namespace {
QAction* makeAction(QObject* parent, const QString& name, const QString& icon, const QString& text,
                    const QKeySequence& key) {
  auto* a = new QAction(QIcon(QStringLiteral(":/icons/%1.svg").arg(icon)), text, parent);
  a->setObjectName(name);
  a->setShortcut(key);
  a->setToolTip(QStringLiteral("%1 (%2)").arg(QString(text).remove(QLatin1Char('&')),
                                              key.toString(QKeySequence::NativeText)));
  return a;
}
}  // namespace

PathEditor::PathEditor(PathTableModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  addAction_ = makeAction(this, QStringLiteral("actionAddStep"), QStringLiteral("step-add"), tr("&Add step"),
                          QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
  insertAction_ = makeAction(this, QStringLiteral("actionInsertStep"), QStringLiteral("step-insert"),
                             tr("&Insert step before"), QKeySequence(Qt::CTRL | Qt::Key_I));
  deleteAction_ = makeAction(this, QStringLiteral("actionDeleteStep"), QStringLiteral("step-delete"),
                             tr("&Delete step"), QKeySequence(Qt::CTRL | Qt::Key_Delete));
  upAction_ = makeAction(this, QStringLiteral("actionMoveStepUp"), QStringLiteral("step-up"),
                         tr("Move step &up"), QKeySequence(Qt::CTRL | Qt::Key_Up));
  downAction_ = makeAction(this, QStringLiteral("actionMoveStepDown"), QStringLiteral("step-down"),
                           tr("Move step do&wn"), QKeySequence(Qt::CTRL | Qt::Key_Down));
  duplicateAction_ = makeAction(this, QStringLiteral("actionDuplicateStep"), QStringLiteral("step-duplicate"),
                                tr("Du&plicate step"), QKeySequence(Qt::CTRL | Qt::Key_D));
  connect(addAction_, &QAction::triggered, this, [this] {
    model_->appendStep();
    selectRow(model_->rowCount() - 1);
  });
  connect(insertAction_, &QAction::triggered, this, [this] {
    const int row = std::max(0, currentStep());
    model_->insertStep(row);
    selectRow(row);
  });
  connect(deleteAction_, &QAction::triggered, this, [this] {
    const int row = currentStep();
    model_->removeStep(row);
    selectRow(std::min(row, model_->rowCount() - 1));
  });
  connect(upAction_, &QAction::triggered, this, [this] {
    const int row = currentStep();
    model_->moveStep(row, -1);
    selectRow(row - 1);
  });
  connect(downAction_, &QAction::triggered, this, [this] {
    const int row = currentStep();
    model_->moveStep(row, +1);
    selectRow(row + 1);
  });
  connect(duplicateAction_, &QAction::triggered, this, [this] {
    const int row = currentStep();
    model_->duplicateStep(row);
    selectRow(row + 1);
  });

  toolbar_ = new QToolBar(this);
  toolbar_->setIconSize(QSize(18, 18));
  toolbar_->setToolButtonStyle(Qt::ToolButtonIconOnly);
  for (QAction* a : stepActions()) toolbar_->addAction(a);

  table_ = new PathTableView(this);
  table_->setObjectName(QStringLiteral("pathTable"));
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setAlternatingRowColors(true);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                          QAbstractItemView::AnyKeyPressed);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 8);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // The stretched last section never gets narrower than it was when the
  // stretch was turned on: from the least size, it keeps to its contents
  // and the table fits the editor at the window's first-start size.
  table_->horizontalHeader()->setDefaultSectionSize(table_->horizontalHeader()->minimumSectionSize());
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  table_->setWordWrap(false);
  table_->horizontalHeader()->setHighlightSections(false);
  constexpr double big = 1e7;
  table_->setItemDelegateForColumn(PathTableModel::StartColumn,
                                   new NumberDelegate(-big, big, QString(), this));
  table_->setItemDelegateForColumn(PathTableModel::AxisColumn, new AxisDelegate(this));
  table_->setItemDelegateForColumn(PathTableModel::AngleColumn,
                                   new NumberDelegate(-big, big, QString(), this));
  table_->setItemDelegateForColumn(PathTableModel::RateColumn,
                                   new NumberDelegate(-big, big, QString(), this));
  table_->setItemDelegateForColumn(PathTableModel::AccelColumn,
                                   new NumberDelegate(-big, big, QString(), this));

  endTime_ = new QDoubleSpinBox(this);
  endTime_->setObjectName(QStringLiteral("endTimeSpin"));
  endTime_->setRange(-big, big);
  endTime_->setDecimals(1);
  endTime_->setSuffix(tr(" s"));
  endTime_->setKeyboardTracking(false);
  endTime_->setToolTip(tr("End of the session: the last dwell lasts until then"));
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("pathSummary"));
  summary_->setWordWrap(true);
  validLabel_ = new QLabel(this);
  validLabel_->setObjectName(QStringLiteral("pathValidLabel"));
  problems_ = new QListWidget(this);
  problems_->setObjectName(QStringLiteral("problemList"));
  problems_->setMaximumHeight(90);
  problems_->setStyleSheet(QStringLiteral("QListWidget { color: #8c1a0e; background: #fff4f2; }"));

  auto* endRow = new QHBoxLayout;
  endRow->addWidget(new QLabel(tr("Session end:"), this));
  endRow->addWidget(endTime_);
  endRow->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 4, 6, 6);
  layout->setSpacing(4);
  layout->addWidget(toolbar_);
  layout->addWidget(table_, 1);
  layout->addLayout(endRow);
  layout->addWidget(summary_);
  layout->addWidget(validLabel_);
  layout->addWidget(problems_);

  connect(model_, &PathTableModel::pathChanged, this, &PathEditor::refresh);
  connect(model_, &QAbstractItemModel::modelReset, this, &PathEditor::updateActions);
  connect(endTime_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), model_,
          &PathTableModel::setEndTime);
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            updateActions();
            if (!programmatic_) Q_EMIT stepSelected(current.isValid() ? current.row() : -1);
          });
  connect(problems_, &QListWidget::currentRowChanged, this, [this](int i) {
    if (i < 0 || i >= static_cast<int>(model_->problems().size())) return;
    const PathProblem& p = model_->problems()[static_cast<std::size_t>(i)];
    if (p.step >= 0)
      table_->setCurrentIndex(model_->index(p.step, std::max(0, PathTableModel::columnOfField(p.field))));
    else
      endTime_->setFocus();
  });
  refresh();
}

QList<QAction*> PathEditor::stepActions() const {
  return {addAction_, insertAction_, deleteAction_, upAction_, downAction_, duplicateAction_};
}

int PathEditor::currentStep() const {
  const QModelIndex i = table_->currentIndex();
  return i.isValid() ? i.row() : -1;
}

void PathEditor::selectRow(int row) {
  if (row < 0 || row >= model_->rowCount()) return;
  table_->setCurrentIndex(model_->index(row, 0));
  table_->selectRow(row);
}

void PathEditor::selectStep(int row) {
  // Never while a cell is being edited: the editor would be closed under the user.
  if (row == currentStep() || static_cast<PathTableView*>(table_)->isEditing()) return;
  programmatic_ = true;
  if (row < 0) {
    table_->clearSelection();
    table_->setCurrentIndex(QModelIndex());
  } else {
    selectRow(row);
    table_->scrollTo(model_->index(row, 0));
  }
  programmatic_ = false;
}

void PathEditor::refresh() {
  {
    const QSignalBlocker block(endTime_);
    endTime_->setValue(model_->path().end_s);
  }
  bool endProblem = false;
  for (const PathProblem& p : model_->problems()) endProblem |= p.field == "end_s";
  endTime_->setStyleSheet(endProblem ? QStringLiteral("background: #ffcdc8;") : QString());
  summary_->setText(model_->summary());
  const QStringList messages = model_->problemMessages();
  problems_->clear();
  problems_->addItems(messages);
  for (int i = 0; i < problems_->count(); ++i)
    problems_->item(i)->setIcon(QIcon(QStringLiteral(":/icons/warning.svg")));
  problems_->setVisible(!messages.isEmpty());
  validLabel_->setText(messages.isEmpty()
                           ? tr("<span style='color:#2e7d4f'>✔ Path valid for the gimbal limits</span>")
                           : tr("<span style='color:#b3261e'><b>%n problem(s)</b> — the path cannot be run "
                                "as it is:</span>",
                                nullptr, static_cast<int>(messages.size())));
  updateActions();
}

void PathEditor::updateActions() {
  const int row = currentStep();
  const bool has = row >= 0;
  deleteAction_->setEnabled(has);
  duplicateAction_->setEnabled(has);
  upAction_->setEnabled(has && row > 0);
  downAction_->setEnabled(has && row + 1 < model_->rowCount());
}

}  // namespace rinscal::ui
