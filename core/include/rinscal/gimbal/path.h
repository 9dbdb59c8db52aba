#pragma once
// Rotation paths of the dual-axis gimbal (paper Table 2) and their JSON
// format "rinscal-path/1" (docs/formats.md).

#include <optional>
#include <string>
#include <vector>

#include "rinscal/math/rotation.h"

namespace rinscal {

enum class GimbalAxis { Inner, Outer };

// One rotation: from start_s, turn one axis by angle_deg with a trapezoidal
// rate profile (accelerate at accel_deg_s2 up to rate_deg_s, cruise, brake).
// Degrees, as gimbal commands and encoders speak; the kinematics convert to SI.
struct RotationStep {
  double start_s = 0.0;
  GimbalAxis axis = GimbalAxis::Outer;
  double angle_deg = 0.0;     // signed
  double rate_deg_s = 0.0;    // > 0, cruise rate
  double accel_deg_s2 = 0.0;  // > 0
  bool operator==(const RotationStep& o) const;
};

struct GimbalLimits {
  double max_rate_deg_s;
  double max_accel_deg_s2;
};
GimbalLimits default_gimbal_limits();  // 60 deg/s, 200 deg/s^2

struct RotationPath {
  std::string name;
  std::vector<RotationStep> steps;  // ordered by start time
  double end_s = 0.0;               // end of the session (last dwell included)
  bool operator==(const RotationPath& o) const {
    return name == o.name && steps == o.steps && end_s == o.end_s;
  }
};

// Duration of a step's motion: |A|/w + w/a when the cruise rate is reached,
// 2 sqrt(|A|/a) (triangular profile) when it is not.
double step_duration_s(const RotationStep& step);

struct PathProblem {
  int step = -1;      // step index, -1 for the whole path
  std::string field;  // "start_s", "angle_deg", "rate_deg_s", "accel_deg_s2", "end_s" or ""
  std::string message;
};
// Everything wrong with the path, in step order; empty when it is valid.
// session_s, when given, is the length of the recording the path must fit.
std::vector<PathProblem> validate(const RotationPath& path, const GimbalLimits& limits,
                                  std::optional<double> session_s = std::nullopt);

// The path cut to end_s: the steps that finish by then, the session ending
// at end_s (a shorter run of a long modulation path, e.g. --duration).
RotationPath truncated(const RotationPath& path, double end_s);

// Gimbal angles (outer, inner) in deg after steps [0, count).
std::pair<double, double> gimbal_angles_after(const RotationPath& path, int count);

// C_b_I = Rx(theta_outer) Rz(theta_inner) (docs/design.md §3).
Mat3 dcm_b_I(double outer_rad, double inner_rad);
Mat3 dcm_b_I_deg(double outer_deg, double inner_deg);

// Where the IMU x, y, z axes point in n, as three letters of E W N S U D
// (e.g. "EUS"); C_n_I = C_n_b C_b_I. Axes are assumed near the n axes.
std::string attitude_letters(const Mat3& C_n_I);

// Letters after each step (index 0 is the attitude before any rotation),
// for the base attitude C_n_b.
std::vector<std::string> attitude_letters_per_step(const RotationPath& path,
                                                   const Mat3& C_n_b = Mat3::Identity());

// JSON "rinscal-path/1". Parse errors throw PathError with a message naming the field.
struct PathError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
RotationPath path_from_json(const std::string& text);
std::string path_to_json(const RotationPath& path);
RotationPath load_path(const std::string& filename);  // errors name the file
void save_path(const RotationPath& path, const std::string& filename);

// The paper's Table 2 (20 deg/s, 1800 s), as shipped in resources/paths/table2.json.
RotationPath table2_path();

}  // namespace rinscal
