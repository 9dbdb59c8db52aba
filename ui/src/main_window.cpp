#include "rinscal/ui/main_window.h"

#include <QAction>
#include <QApplication>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

#include "rinscal/version.h"

namespace rinscal::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("MainWindow"));
  setWindowTitle(QStringLiteral("RINScal"));
  setWindowIcon(QIcon(QStringLiteral(":/icons/rinscal.svg")));
  resize(1200, 760);
  createMenus();
  auto* placeholder = new QLabel(tr("No session. Open a log or a rotation path to begin."), this);
  placeholder->setAlignment(Qt::AlignCenter);
  setCentralWidget(placeholder);
  statusBar()->showMessage(tr("Source: none    Unit: none"));
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->setObjectName(QStringLiteral("menuFile"));
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setObjectName(QStringLiteral("actionQuit"));
  // Spelled out: some platform themes (offscreen among them) map QKeySequence::Quit to nothing.
  quit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q));

  menuBar()->addMenu(tr("&Session"))->setObjectName(QStringLiteral("menuSession"));
  menuBar()->addMenu(tr("&Device"))->setObjectName(QStringLiteral("menuDevice"));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->setObjectName(QStringLiteral("menuHelp"));
  help->addAction(tr("&About RINScal"), this, &MainWindow::showAbout);
}

void MainWindow::showAbout() {
  QMessageBox::about(this, tr("About RINScal"),
                     tr("<h3>RINScal %1</h3><p>Self-calibration workstation for dual-axis "
                        "rotational inertial navigation systems.</p><p>Revision %2</p><pre>%3</pre>")
                         .arg(QString::fromLatin1(kVersion), QString::fromLatin1(kGitRevision),
                              libraryVersions().toHtmlEscaped()));
}

}  // namespace rinscal::ui
