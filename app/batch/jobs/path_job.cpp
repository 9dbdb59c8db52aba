// rinscal --batch --show-path [--path FILE]: the path, the attitude letters after each step.

#include <cstdio>

#include "batch.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/gimbal/path.h"

namespace rinscal::app {

void print_path(const RotationPath& path) {
  const auto letters = attitude_letters_per_step(path);
  std::printf("Rotation path: %s (ends at %.0f s)\n", path.name.c_str(), path.end_s);
  std::printf("%4s %9s %6s %9s %10s %12s %10s %9s\n", "step", "start_s", "axis", "angle_deg", "rate_deg_s",
              "accel_deg_s2", "duration_s", "attitude");
  std::printf("%4d %9.1f %6s %9s %10s %12s %10s %9s\n", 0, 0.0, "-", "-", "-", "-", "-", letters[0].c_str());
  for (std::size_t i = 0; i < path.steps.size(); ++i) {
    const RotationStep& s = path.steps[i];
    std::printf("%4zu %9.1f %6s %+9.1f %10.1f %12.1f %10.2f %9s\n", i + 1, s.start_s,
                s.axis == GimbalAxis::Inner ? "inner" : "outer", s.angle_deg, s.rate_deg_s, s.accel_deg_s2,
                step_duration_s(s), letters[i + 1].c_str());
  }
}

int runShowPath(const Options& options) {
  print_path(options.isSet("path") ? load_path(options.text("path")) : table2_path());
  return kAccepted;
}

}  // namespace rinscal::app
