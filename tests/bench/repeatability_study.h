#pragma once

// rinscal-bench repeatability [--seeds N] [--rate HZ] [--meas-velocity-sigma
// M_S] [--meas-position-sigma M]: session-to-session repeatability of the
// calibration against its own sigma (repeatability_study.cpp); the
// measurement noise, when given (> 0), replaces the default's.
int repeatability_study(int sessions, double rate_hz, double meas_velocity_sigma_m_s,
                        double meas_position_sigma_m, double base_vibration_m_s);
