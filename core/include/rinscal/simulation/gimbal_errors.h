#pragma once
// A real gimbal against the nominal one of gimbal.h, whose kinematics the
// calibration and the logs assume:
// - the inner axis is off perpendicular to the outer axis by a small angle
//   gamma, leaning towards the outer axis (to +x of the outer frame for
//   gamma > 0; a lean about the outer axis keeps it perpendicular and is only
//   another zero of the outer encoder). The IMU z axis stays on the inner axis, so the IMU truly
//   moves as C_b_I = Rx(outer) Ry(gamma) Rz(inner): the nominal attitude
//   turned by gamma about the outer frame's y axis, which is Rz(-inner) e_y in I;
// - each encoder reads (1 + scale) times its axis's angle, and the angles are
//   logged encoder_delay late: the angle logged at t is that of t - delay.

#include "rinscal/gimbal/gimbal.h"

namespace rinscal {

struct GimbalErrors {
  double inner_non_orthogonality_rad = 0.0;  // gamma
  double outer_encoder_scale = 0.0;          // ratio
  double inner_encoder_scale = 0.0;          // ratio
  double encoder_delay_s = 0.0;
};

// How the IMU moves at t_s on the gimbal of `errors` driven along `nominal`:
// the axis motions of nominal, the attitude, rate and angular acceleration of
// the non-orthogonal gimbal (nominal.at(t_s) itself when gamma is 0).
GimbalMotion gimbal_motion(const GimbalTrajectory& nominal, const GimbalErrors& errors, double t_s);

// The encoder angles logged at t_s.
struct EncoderAngles {
  double outer_rad = 0.0, inner_rad = 0.0;
};
EncoderAngles encoder_angles(const GimbalTrajectory& nominal, const GimbalErrors& errors, double t_s);

}  // namespace rinscal
