# rinscal-compensation 2
# Correction of each IMU sample, SI units, vectors in the IMU frame I:
#   w = gyro_inverse * (w~ - gyro_bias_rad_s)
#   f = accel_inverse * (f~ - accel_bias_m_s2 - accel_quadratic_s2_per_m .* f.^2 - f_inner)
#   f_inner_j = -(|w|^2 - w_j^2) * inner_lever_arm_m_j   (size effect, j = x, y, z)
# w~ (rad/s), f~ (m/s^2): sensor outputs with nominal scale factors applied; w, f: corrected.
# f appears on both sides through the small quadratic term: compute f without it, then
# put that f into the term and repeat twice (the term is ~1e-4 m/s^2: error < 1e-15 m/s^2).
# For increments over dt: dtheta = gyro_inverse * (dtheta~ - gyro_bias_rad_s * dt), and the
# same for dv with the accelerometer terms times dt, using w = dtheta / dt, f = dv / dt.
# gyro_inverse = (I + Sg + Mg)^-1 and accel_inverse = (I + Sa + Ma)^-1, row by row.
# outer_lever_arm_m: the IMU centre relative to the gimbal rotation centre, in I;
# p_centre = p_IMU - C_n_I * outer_lever_arm_m.
# accel_delay_s (optional, absent: 0): the accelerometers sample d late against the gyros;
# after the corrections above, f += d * (f x w) (dv += d * (dv x dtheta) / dt).
# Thermal model. The keys below without a suffix hold at thermal_reference_c; T is the IMU
# temperature (degC), d = T - thermal_reference_c. Either coefficients: each vector
#   X(T) = X + d X_per_c + d^2 X_per_c2,
# and the matrices forward, I + S + M, then inverted:
#   gyro_inverse(T) = (gyro_inverse^-1 + d gyro_matrix_per_c + d^2 gyro_matrix_per_c2)^-1,
# the same for accel; or a table: each table_row is T, then the 34 numbers of the keys
# above in their order (accel_delay_s included), rows ascending in T: interpolate each number
# linearly between rows, and hold the end rows beyond them.
# thermal_range_c: the temperatures the model was fitted over; beyond them it extrapolates.
thermal_reference_c = 20
thermal_range_c = 0 40
gyro_inverse = 0.9999725007562292 0 0 -0.0009797408805617823 1.00005750330644 0 0.0007808677799956 -0.0031825299340339053 0.9999180067234488
gyro_bias_rad_s = -2.402251789897751e-07 1.907741835166024e-07 1.2130038301360586e-07
accel_inverse = 1.0000631900048766 -0.0026785253088443144 -0.002106108071928576 -0.0004657653088299463 0.9999348352879572 0.001637060316315298 -0.0009216018237065889 -0.0017799129064132871 0.999963525819574
accel_bias_m_s2 = 0.004341894287499999 -0.008127163120999998 0.006375499298000001
accel_quadratic_s2_per_m = -5.66044469824048e-07 2.2426618672023574e-06 3.1053417833816847e-06
inner_lever_arm_m = 0.005 -0.003000000000000001 0.008000000000000002
outer_lever_arm_m = 0.03200000000000001 -0.05100000000000001 0.075
gyro_matrix_per_c = 4.999999999999999e-07 0 0 0 -3e-07 0 0 0 4e-07
gyro_bias_rad_s_per_c = 9.69627362219072e-09 -7.272205216643041e-09 4.84813681109536e-09
accel_matrix_per_c = 9.999999999999997e-07 0 0 0 5.000000000000001e-07 0 0 0 -4.999999999999999e-07
accel_bias_m_s2_per_c = -1.9613299999999984e-05 9.806649999999985e-06 2.9419950000000013e-05
accel_quadratic_s2_per_m_per_c = 0 0 0
inner_lever_arm_m_per_c = 0 0 0
outer_lever_arm_m_per_c = 0 0 0
gyro_matrix_per_c2 = 0 0 0 0 0 0 0 0 0
gyro_bias_rad_s_per_c2 = 0 0 0
accel_matrix_per_c2 = 0 0 0 0 0 0 0 0 0
accel_bias_m_s2_per_c2 = 0 0 0
accel_quadratic_s2_per_m_per_c2 = 0 0 0
inner_lever_arm_m_per_c2 = 0 0 0
outer_lever_arm_m_per_c2 = 0 0 0
