#pragma once
// Every file dialog and message box of the GUI goes through this one wrapper
// (docs/design.md §9.10, after QGroundControl's test base), so tests can answer them.

#include <QMessageBox>
#include <QString>
#include <QStringList>
#include <QVector>

class QWidget;

namespace rinscal::ui {

class DialogProvider {
 public:
  virtual ~DialogProvider() = default;
  // An empty string means the user cancelled.
  virtual QString openFileName(QWidget* parent, const QString& caption, const QString& dir,
                               const QString& filter) = 0;
  virtual QString saveFileName(QWidget* parent, const QString& caption, const QString& dir,
                               const QString& filter) = 0;
  virtual void error(QWidget* parent, const QString& title, const QString& text) = 0;
  virtual void information(QWidget* parent, const QString& title, const QString& text) = 0;
  // Yes/No (or the buttons given); returns the button pressed.
  virtual QMessageBox::StandardButton question(QWidget* parent, const QString& title, const QString& text,
                                               QMessageBox::StandardButtons buttons = QMessageBox::Yes |
                                                                                      QMessageBox::No) = 0;
};

// The real dialogs: QFileDialog and QMessageBox.
class QtDialogProvider : public DialogProvider {
 public:
  QString openFileName(QWidget* parent, const QString& caption, const QString& dir,
                       const QString& filter) override;
  QString saveFileName(QWidget* parent, const QString& caption, const QString& dir,
                       const QString& filter) override;
  void error(QWidget* parent, const QString& title, const QString& text) override;
  void information(QWidget* parent, const QString& title, const QString& text) override;
  QMessageBox::StandardButton question(QWidget* parent, const QString& title, const QString& text,
                                       QMessageBox::StandardButtons buttons) override;
};

// For tests: file dialogs and questions return queued answers (empty / the
// default button when the queue is empty), messages are recorded, nothing is shown.
class QueuedDialogProvider : public DialogProvider {
 public:
  struct Message {
    QString kind;  // "error", "information" or "question"
    QString title, text;
  };
  void queueFileName(const QString& name) { fileNames_.append(name); }
  void queueAnswer(QMessageBox::StandardButton b) { answers_.append(b); }
  const QVector<Message>& messages() const { return messages_; }
  // Captions of the file dialogs asked for, in order.
  const QStringList& fileDialogs() const { return fileDialogs_; }
  void clear() { messages_.clear(), fileDialogs_.clear(), fileNames_.clear(), answers_.clear(); }

  QString openFileName(QWidget* parent, const QString& caption, const QString& dir,
                       const QString& filter) override;
  QString saveFileName(QWidget* parent, const QString& caption, const QString& dir,
                       const QString& filter) override;
  void error(QWidget* parent, const QString& title, const QString& text) override;
  void information(QWidget* parent, const QString& title, const QString& text) override;
  QMessageBox::StandardButton question(QWidget* parent, const QString& title, const QString& text,
                                       QMessageBox::StandardButtons buttons) override;

 private:
  QString nextFileName(const QString& caption);
  QStringList fileNames_, fileDialogs_;
  QVector<QMessageBox::StandardButton> answers_;
  QVector<Message> messages_;
};

}  // namespace rinscal::ui
