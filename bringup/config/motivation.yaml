# conbe-motivation (thesis §4.1.3, eq. 4-19): M'' + 2 zeta omega_n M' + omega_n^2 M = omega_n^2 * gain * D.
# The thesis gives neither omega_n nor zeta; these defaults make the motivation a smoothed, slightly
# underdamped copy of twice the total dopamine (settles in about 4 / (zeta omega_n) = 3 s).
omega_n_rad_s: 2.0        # rad/s; natural frequency of (4-19) (our choice)
zeta: 0.7                 # 1; damping ratio of (4-19): 4.6 % overshoot (our choice)
gain: 2.0                 # 1; the "2 x Total of dopamine" of (4-19): steady state = 2 x dopamine
input_topic: dopamine     # total dopamine
output_topic: motivation  # value, slope and their flags (Moti_flag, Moti_slope_flag of Table 4.3)
