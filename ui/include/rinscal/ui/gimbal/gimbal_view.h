#pragma once
// The 3-D gimbal view (VTK in a QVTKOpenGLNativeWidget) and its playback bar.
// Without a usable OpenGL context (QT_QPA_PLATFORM=offscreen) the view shows
// a placeholder and creates no VTK object (docs/design.md §8).

#include <QImage>
#include <QWidget>
#include <memory>

#include "rinscal/math/rotation.h"

class QLabel;
class QSlider;
class QComboBox;
class QToolButton;
class QTimer;

namespace rinscal::ui {

class PlaybackController;

class GimbalView : public QWidget {
  Q_OBJECT

 public:
  explicit GimbalView(QWidget* parent = nullptr);
  ~GimbalView() override;

  // A context of OpenGL 3.2 or later can be created and made current
  // (checked once, on a QOffscreenSurface).
  static bool openGLUsable();
  bool hasScene() const;

  void setBaseAttitude(const Mat3& C_n_b);
  void setOuterLeverArm(const Vec3& l_I_m);  // drawn to scale; zero hides it

  const std::string& letters() const { return letters_; }
  const std::string& overlayText() const { return overlay_; }
  // Renders now and returns the frame (null without a scene).
  QImage grabFrame();

 public Q_SLOTS:
  // Angles at time t from any source: path playback now, live encoders later.
  void setGimbalAngles(double t, double outerDeg, double innerDeg);

 private:
  void updateScene();
  struct Scene;
  std::unique_ptr<Scene> scene_;
  QLabel* placeholder_ = nullptr;
  QTimer* renderTimer_ = nullptr;
  Mat3 C_n_b_ = Mat3::Identity();
  Vec3 l_I_m_ = Vec3::Zero();
  double t_ = 0.0, outer_ = 0.0, inner_ = 0.0;
  std::string letters_, overlay_;
};

// The view with play/pause, speed and a time slider, driven by a PlaybackController.
class GimbalPanel : public QWidget {
  Q_OBJECT

 public:
  explicit GimbalPanel(QWidget* parent = nullptr);
  GimbalView* view() { return view_; }
  PlaybackController* controller() { return controller_; }
  QSize sizeHint() const override { return {380, 520}; }

 private:
  void showTime(double t_s);
  GimbalView* view_;
  PlaybackController* controller_;
  QToolButton* play_;
  QComboBox* speed_;
  QSlider* slider_;
  QLabel* time_;
};

}  // namespace rinscal::ui
