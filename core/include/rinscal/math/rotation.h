#pragma once
// Rotations with frame-named arguments (docs/design.md §3): C_a_b maps b to a,
// q_a_b is the same rotation as a unit quaternion, phi_a_b the rotation vector.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rinscal {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// (v x): skew(v) * u == v.cross(u).
Mat3 skew(const Vec3& v);

// Elementary rotations; columns are the rotated axes in the original frame,
// so Rx(90 deg) * e_y == e_z.
Mat3 rot_x(double angle_rad);
Mat3 rot_y(double angle_rad);
Mat3 rot_z(double angle_rad);

// Exponential map: the DCM of a rotation by |phi| about phi/|phi|.
Mat3 dcm_from_rotvec(const Vec3& phi);
// Logarithm, valid for angles in [0, pi].
Vec3 rotvec_from_dcm(const Mat3& C);
Quat quat_from_rotvec(const Vec3& phi);
Vec3 rotvec_from_quat(const Quat& q);

// Base attitude in ENU from heading (clockwise from north), pitch (nose up)
// and roll (right wing down), all in rad: C_n_b = Rz(-heading) Rx(pitch) Ry(roll).
Mat3 dcm_n_b_from_hpr(double heading_rad, double pitch_rad, double roll_rad);
// Inverse of dcm_n_b_from_hpr: (heading in [0, 2pi), pitch, roll).
Vec3 hpr_from_dcm_n_b(const Mat3& C_n_b);

// Nearest orthonormal matrix (Frobenius norm), for re-orthonormalising.
Mat3 orthonormalized(const Mat3& C);

}  // namespace rinscal
