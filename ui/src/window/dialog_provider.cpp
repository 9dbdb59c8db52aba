#include "rinscal/ui/window/dialog_provider.h"

#include <QFileDialog>

namespace rinscal::ui {

QString QtDialogProvider::openFileName(QWidget* parent, const QString& caption, const QString& dir,
                                       const QString& filter) {
  return QFileDialog::getOpenFileName(parent, caption, dir, filter);
}

QString QtDialogProvider::saveFileName(QWidget* parent, const QString& caption, const QString& dir,
                                       const QString& filter) {
  return QFileDialog::getSaveFileName(parent, caption, dir, filter);
}

void QtDialogProvider::error(QWidget* parent, const QString& title, const QString& text) {
  QMessageBox::critical(parent, title, text);
}

void QtDialogProvider::information(QWidget* parent, const QString& title, const QString& text) {
  QMessageBox::information(parent, title, text);
}

QMessageBox::StandardButton QtDialogProvider::question(QWidget* parent, const QString& title,
                                                       const QString& text,
                                                       QMessageBox::StandardButtons buttons) {
  return QMessageBox::question(parent, title, text, buttons);
}

QString QueuedDialogProvider::nextFileName(const QString& caption) {
  fileDialogs_.append(caption);
  return fileNames_.isEmpty() ? QString() : fileNames_.takeFirst();
}

QString QueuedDialogProvider::openFileName(QWidget*, const QString& caption, const QString&, const QString&) {
  return nextFileName(caption);
}

QString QueuedDialogProvider::saveFileName(QWidget*, const QString& caption, const QString&, const QString&) {
  return nextFileName(caption);
}

void QueuedDialogProvider::error(QWidget*, const QString& title, const QString& text) {
  messages_.append({QStringLiteral("error"), title, text});
}

void QueuedDialogProvider::information(QWidget*, const QString& title, const QString& text) {
  messages_.append({QStringLiteral("information"), title, text});
}

QMessageBox::StandardButton QueuedDialogProvider::question(QWidget*, const QString& title,
                                                           const QString& text,
                                                           QMessageBox::StandardButtons buttons) {
  messages_.append({QStringLiteral("question"), title, text});
  if (!answers_.isEmpty()) return answers_.takeFirst();
  return buttons.testFlag(QMessageBox::Yes) ? QMessageBox::Yes : QMessageBox::Ok;
}

}  // namespace rinscal::ui
