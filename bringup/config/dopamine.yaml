# conbe-dopamine (thesis §4.1.2): parameters of the naturally occurring dopamine. Time is in seconds,
# from the hand camera's frame stamps. The stimulus variables themselves (omega_n, zeta, T_c of
# 4-10..4-18) are the thesis's equations, not parameters; see components/dopamine and docs/recognition.md.
movement_dist_m: 0.1               # m; "Movement dist" of (4-11, 4-12), the arm's movable range towards the object (not given by the thesis; 0.1 keeps zeta of (4-11) > 0 beyond 4 cm)
zeta_min: 0.05                     # 1; lower bound on zeta from (4-11), which goes <= 0 close up (our choice)
distance_change_threshold_cm: 1.0  # cm; feeling-distance change that counts as "distance changed" (§4.1.2.5, 4-13..4-16; our choice, above the pixel noise of (4-8, 4-9))
ball_min_fill: 0.7                 # 1; a ball's blob covers at least this of its circle of Figs. 4-8/4-9 ("if the green object is a ball", §4.1.2.5)
ball_max_fill: 1.1                 # 1; and at most this (a square covers 4/pi = 1.27)
ball_max_aspect: 1.2               # 1; max(w, h) / min(w, h) of a ball's bounding box
ball_min_area_px: 9                # px at 80x60; smaller blobs have no reliable shape
input_topic: features/hand         # the hand (web) camera's features: the feeling distance of §4.1.2.4 is measured by it
output_topic: dopamine             # positive, negative, total dopamine (the input of 4-19)
