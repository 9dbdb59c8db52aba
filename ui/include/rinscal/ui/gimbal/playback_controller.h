#pragma once
// Plays a rotation path back in (scaled) time: angles from GimbalTrajectory,
// emitted as setGimbalAngles-style signals, and the current step. No display
// needed; the gimbal view and the path table listen to it.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include "rinscal/gimbal/gimbal.h"

namespace rinscal::ui {

class PlaybackController : public QObject {
  Q_OBJECT

 public:
  explicit PlaybackController(QObject* parent = nullptr);

  void setPath(const RotationPath& path);  // keeps the time (clamped)
  const RotationPath& path() const { return path_; }
  double time() const { return t_s_; }
  double duration() const { return path_.end_s; }
  double speed() const { return speed_; }
  bool isPlaying() const { return timer_.isActive(); }
  int currentStep() const { return step_; }
  // Advances by wall-clock seconds times the speed (what the timer does).
  void advance(double wall_s);

 public Q_SLOTS:
  void play();
  void pause();
  void togglePlay();
  void setSpeed(double factor);  // 1 to 100
  void seek(double t_s);
  void seekToStep(int step);  // the attitude after the step; -1: the start

 Q_SIGNALS:
  void anglesChanged(double t_s, double outerDeg, double innerDeg);
  void timeChanged(double t_s);
  void stepChanged(int step);
  void playingChanged(bool playing);

 private:
  void tick();
  void emitState();

  RotationPath path_;
  GimbalTrajectory trajectory_;
  bool trajectoryValid_ = false;
  double t_s_ = 0.0;
  double speed_ = 10.0;
  int step_ = -2;
  QTimer timer_;
  QElapsedTimer clock_;
};

}  // namespace rinscal::ui
