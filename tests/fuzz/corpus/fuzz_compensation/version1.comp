# rinscal-compensation 1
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
gyro_inverse = 0.999965001224957 0 0 -0.0009797379418366111 1.0000620038442385 0 0.0007808572529640571 -0.0031825251627212864 0.9999120077433186
gyro_bias_rad_s = -9.47810746569143e-08 8.169110526695678e-08 1.9402243518003625e-07
accel_inverse = 1.0000481883393564 -0.002678465013735078 -0.0021060922410147563 -0.0004657548403952733 0.9999273362810681 0.001637060302045574 -0.0009215949169403681 -0.0017799129439238488 0.9999710253214547
accel_bias_m_s2 = 0.004047694787499999 -0.007980063370999999 0.006816798548000001
accel_quadratic_s2_per_m = -5.66044469824048e-07 2.2426618672023574e-06 3.1053417833816847e-06
inner_lever_arm_m = 0.005 -0.003000000000000001 0.008000000000000002
outer_lever_arm_m = 0.03200000000000001 -0.05100000000000001 0.075
