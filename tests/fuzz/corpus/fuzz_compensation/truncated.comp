# rinscal-compensation 2
thermal_reference_c = 1e308
thermal_range_c = 0 1
