#pragma once
// Geometry of the 3-D gimbal view, as pure functions: the actor transforms for
// given gimbal angles and the attitude letters. The VTK widget only copies
// these into vtkTransforms, so they are tested without a display.

#include <array>
#include <string>

#include "rinscal/gimbal/path.h"

namespace rinscal::ui {

// Row-major 4x4 homogeneous transform (the element order vtkMatrix4x4 uses),
// mapping actor coordinates to the scene frame n (ENU, metres).
using Matrix4 = std::array<double, 16>;

Matrix4 make_matrix4(const Mat3& R, const Vec3& p = Vec3::Zero());
Mat3 rotation_of(const Matrix4& m);
Vec3 translation_of(const Matrix4& m);

struct GimbalPose {
  Matrix4 base;        // marble/base slab: C_n_b, at the rotation centre
  Matrix4 outer_ring;  // C_n_b Rx(outer): turns about the base x axis
  Matrix4 inner_ring;  // C_n_b Rx(outer) Rz(inner) = C_n_I: turns about the IMU z axis
  Matrix4 imu;         // C_n_I, at the rotation centre + C_n_I l (outer lever arm)
  Mat3 C_n_I;
  Vec3 imu_centre_n;    // where the IMU centre is, relative to the rotation centre (m, n)
  std::string letters;  // IMU x, y, z in E N U / W S D, e.g. "UWS"
};

// docs/design.md §3: C_b_I = Rx(outer) Rz(inner), C_n_I = C_n_b C_b_I. The outer
// lever arm l_I (IMU centre relative to the rotation centre, in I, metres)
// moves the IMU block off the centre, to scale.
GimbalPose gimbal_pose(double outer_deg, double inner_deg, const Mat3& C_n_b = Mat3::Identity(),
                       const Vec3& l_I_m = Vec3::Zero());

// The step being executed or last executed at t: the last step with
// start_s <= t, -1 before the first one. Its row in the path table.
int step_at_time(const RotationPath& path, double t_s);
// When step `step` has finished (its start + duration); 0 for -1.
double time_after_step(const RotationPath& path, int step);

// The text overlay of the view: time, angles and the letters.
std::string gimbal_overlay_text(double t_s, double outer_deg, double inner_deg, const std::string& letters);

}  // namespace rinscal::ui

namespace rinscal::ui {
Matrix4 multiply(const Matrix4& a, const Matrix4& b);  // a * b
}  // namespace rinscal::ui
