#include <QApplication>
#include <QDir>
#include <QMenuBar>
#include <QStatusBar>
#include <QTimer>
#include <QtTest>

#include "rinscal/ui/main_window.h"

using rinscal::ui::MainWindow;

class TestMainWindow : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void hasTheDesignedMenus() {
    MainWindow w;
    QStringList titles;
    for (QAction* a : w.menuBar()->actions()) titles << a->text().remove(QLatin1Char('&'));
    QCOMPARE(titles, (QStringList{QStringLiteral("File"), QStringLiteral("Session"), QStringLiteral("Device"),
                                  QStringLiteral("Help")}));
    QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("Source")));
  }

  void showsAndWritesAScreenshot() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QPixmap shot = w.grab();
    QVERIFY(!shot.isNull());
    QCOMPARE(shot.size(), w.size());
    // Not blank: a window with menus and text has many distinct colours.
    const QImage img = shot.toImage();
    QSet<QRgb> colours;
    for (int y = 0; y < img.height(); y += 4)
      for (int x = 0; x < img.width(); x += 4) colours.insert(img.pixel(x, y));
    QVERIFY2(colours.size() > 3, qPrintable(QStringLiteral("%1 colours").arg(colours.size())));
    const QString dir = qEnvironmentVariable("RINSCAL_SCREENSHOT_DIR", QDir::tempPath());
    const QString tag = qEnvironmentVariable("RINSCAL_SCREENSHOT_TAG", QStringLiteral("default"));
    const QString file = QDir(dir).filePath(QStringLiteral("main_window_%1.png").arg(tag));
    QVERIFY(shot.save(file));
    QVERIFY(QFileInfo(file).size() > 1000);
  }

  void quitActionClosesTheWindow() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* quit = w.findChild<QAction*>(QStringLiteral("actionQuit"));
    QVERIFY(quit);
    QCOMPARE(quit->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Q));
    quit->trigger();
    QVERIFY(!w.isVisible());
  }
};

int main(int argc, char** argv) {
  rinscal::ui::prepareApplication();
  QApplication app(argc, argv);
  TestMainWindow t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_main_window.moc"
