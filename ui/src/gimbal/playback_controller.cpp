#include "rinscal/ui/gimbal/playback_controller.h"

#include <algorithm>
#include <tuple>

#include "rinscal/math/units.h"
#include "rinscal/ui/gimbal/gimbal_scene.h"

namespace rinscal::ui {

PlaybackController::PlaybackController(QObject* parent) : QObject(parent) {
  timer_.setInterval(40);  // 25 Hz redraw (docs/design.md §9.7)
  connect(&timer_, &QTimer::timeout, this, &PlaybackController::tick);
}

void PlaybackController::setPath(const RotationPath& path) {
  path_ = path;
  // The trajectory of an invalid path (zero rate, ...) is not defined: fall
  // back to the angles after each step, which are always defined.
  trajectoryValid_ = validate(path_, default_gimbal_limits()).empty();
  if (trajectoryValid_) trajectory_ = GimbalTrajectory(path_);
  t_s_ = std::clamp(t_s_, 0.0, std::max(0.0, path_.end_s));
  // The step is re-announced only when it changes: an edit must not move the
  // table's selection under the user's editor.
  emitState();
}

void PlaybackController::advance(double wall_s) {
  const double t = t_s_ + wall_s * speed_;
  if (t >= path_.end_s) {
    t_s_ = std::max(0.0, path_.end_s);
    pause();
  } else {
    t_s_ = t;
  }
  emitState();
}

void PlaybackController::play() {
  if (timer_.isActive()) return;
  if (t_s_ >= path_.end_s) t_s_ = 0.0;
  clock_.start();
  timer_.start();
  Q_EMIT playingChanged(true);
}

void PlaybackController::pause() {
  if (!timer_.isActive()) return;
  timer_.stop();
  Q_EMIT playingChanged(false);
}

void PlaybackController::togglePlay() { isPlaying() ? pause() : play(); }

void PlaybackController::setSpeed(double factor) { speed_ = std::clamp(factor, 1.0, 100.0); }

void PlaybackController::seek(double t_s) {
  t_s_ = std::clamp(t_s, 0.0, std::max(0.0, path_.end_s));
  emitState();
}

void PlaybackController::seekToStep(int step) { seek(step < 0 ? 0.0 : time_after_step(path_, step)); }

void PlaybackController::tick() {
  const double wall = clock_.restart() * 1e-3;
  advance(wall);
}

void PlaybackController::emitState() {
  double outer = 0.0, inner = 0.0;
  const int step = step_at_time(path_, t_s_);
  if (trajectoryValid_) {
    const GimbalMotion m = trajectory_.at(t_s_);
    outer = units::to_deg(m.outer.angle_rad);
    inner = units::to_deg(m.inner.angle_rad);
  } else {
    std::tie(outer, inner) = gimbal_angles_after(path_, step + 1);
  }
  Q_EMIT timeChanged(t_s_);
  Q_EMIT anglesChanged(t_s_, outer, inner);
  if (step != step_) {
    step_ = step;
    Q_EMIT stepChanged(step);
  }
}

}  // namespace rinscal::ui
