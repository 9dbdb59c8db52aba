// The VTK gimbal view renders (Xvfb only: Debian's VTK needs an X server).
#include <QApplication>
#include <QDir>
#include <QtTest>

#include "rinscal/gimbal/path.h"
#include "rinscal/ui/gimbal/gimbal_view.h"
#include "rinscal/ui/window/main_window.h"

using namespace rinscal;
using namespace rinscal::ui;

namespace {

QString screenshotPath(const QString& name) {
  const QString dir = qEnvironmentVariable("RINSCAL_SCREENSHOT_DIR", QDir::tempPath());
  return QDir(dir).filePath(name);
}

int distinctColours(const QImage& img) {
  QSet<QRgb> colours;
  for (int y = 0; y < img.height(); y += 3)
    for (int x = 0; x < img.width(); x += 3) colours.insert(img.pixel(x, y));
  return colours.size();
}

// Pixels that differ noticeably inside rect.
int changedPixels(const QImage& a, const QImage& b, const QRect& rect) {
  int n = 0;
  for (int y = rect.top(); y <= rect.bottom(); ++y)
    for (int x = rect.left(); x <= rect.right(); ++x) {
      const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
      if (qAbs(p.red() - q.red()) + qAbs(p.green() - q.green()) + qAbs(p.blue() - q.blue()) > 60) ++n;
    }
  return n;
}

}  // namespace

class TestGimbalView : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void rendersTheStartAndStep4() {
    QVERIFY(GimbalView::openGLUsable());
    GimbalView view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY(view.hasScene());
    view.setGimbalAngles(0.0, 0.0, 0.0);
    const QImage start = view.grabFrame().convertToFormat(QImage::Format_RGB32);
    QVERIFY(!start.isNull());
    QVERIFY2(distinctColours(start) > 50, qPrintable(QString::number(distinctColours(start))));
    QCOMPARE(view.letters(), std::string("ENU"));

    const RotationPath path = table2_path();
    const auto [outer, inner] = gimbal_angles_after(path, 4);
    view.setGimbalAngles(path.steps[3].start_s + step_duration_s(path.steps[3]), outer, inner);
    QCOMPARE(view.letters(), std::string("UWS"));
    QVERIFY(view.overlayText().find("UWS") != std::string::npos);
    const QImage step4 = view.grabFrame().convertToFormat(QImage::Format_RGB32);
    QCOMPARE(step4.size(), start.size());
    QVERIFY(start.save(screenshotPath(QStringLiteral("gimbal_start_xvfb.png"))));
    QVERIFY(step4.save(screenshotPath(QStringLiteral("gimbal_step4_xvfb.png"))));

    // The IMU block and its arrows sit around the image centre (the camera
    // looks at the rotation centre): that is where the frames differ.
    const QRect centre(start.width() * 3 / 8, start.height() * 3 / 8, start.width() / 4, start.height() / 4);
    const int changed = changedPixels(start, step4, centre);
    QVERIFY2(changed > centre.width() * centre.height() / 20, qPrintable(QString::number(changed)));
    // The bottom-right corner (base and background) does not move; the time overlay is bottom-left.
    const QRect corner(start.width() * 9 / 10, start.height() * 9 / 10, start.width() / 10 - 1,
                       start.height() / 10 - 1);
    QVERIFY(changedPixels(start, step4, corner) < corner.width() * corner.height() / 50);
  }

  void drawsTheOuterLeverArm() {
    GimbalView view;
    view.resize(480, 360);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setGimbalAngles(0.0, 0.0, 0.0);
    const QImage none = view.grabFrame().convertToFormat(QImage::Format_RGB32);
    view.setOuterLeverArm(Vec3(0.06, 0.0, 0.04));
    const QImage lever = view.grabFrame().convertToFormat(QImage::Format_RGB32);
    QVERIFY(changedPixels(none, lever, none.rect()) > 100);
  }
};

int main(int argc, char** argv) {
  rinscal::ui::prepareApplication();
  QApplication app(argc, argv);
  TestGimbalView t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_gimbal_view.moc"
