#pragma once

// rinscal-bench thermal [--seeds N] [--rate HZ]: the campaign of issue 31 on
// independent data (thermal_study.cpp).
int thermal_study(int campaigns, double rate_hz);
