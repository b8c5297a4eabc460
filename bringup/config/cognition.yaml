# conbe-cognition: the cognitive process of thesis §4.2 (lines 1205-1512).
# Joins `motivation` and `features/hand` of the same hand-camera frame exactly (on the frame seq),
# builds the 7 SOM inputs of Table 4.3, evaluates the behavior map and the emotion map, and publishes
# `factors` (affective e[6], behavioral b[9] of (4-27, 4-28), both BMUs, the normalised input).
# Decisions the thesis leaves open: docs/cognition.md. Relative paths are relative to this file.

# --- training patterns (Appendix A), CSV with a header; see components/cognition/data/
# Table A.1: one row per behavior of Table 4.2.
behavior_patterns: ../../components/cognition/data/behavior_patterns.csv
# Table A.2: one row per emotion of Table 4.2.
emotion_patterns: ../../components/cognition/data/emotion_patterns.csv

# --- saved maps (conbe-som --save-behavior/--save-emotion). Empty: train at start-up from the
# patterns and the seed below (about 30 ms for both 30x30 maps). Give both or neither.
behavior_map_file: ""
emotion_map_file: ""

# --- the SOM (Table 4.4, eqs. 2-12..2-19)
# lattice rows and columns, nodes; Table 4.4: 30 x 30.
map_rows: 30
map_cols: 30
# lattice: rectangular (Table 4.4) or hexagonal.
topology: rectangular
# T of Table 4.4 and (2-14), in EPOCHS (every pattern once per epoch, shuffled): 200 x 9 = 1800
# updates of the behavior map, 200 x 6 = 1200 of the emotion map. t advances 1/N per update.
epochs: 200
# eta_0 of (2-19), dimensionless; Table 4.4.
eta0: 0.08
# sigma_0 of (2-13), lattice units (nodes); Table 4.4: 15 = half the map. lambda = T / ln(sigma_0) (2-14).
sigma0: 15.0
# tau of (2-19), epochs; the thesis gives none: our choice tau = T, so eta ends at eta_0 / e.
tau_epochs: 200.0
# training seed (std::mt19937_64 with our own distributions): behavior map seed, emotion map seed + 1.
seed: 1
# skip lattice rows whose eta*h of (2-18) is below this; dimensionless; 0 = exact (2-18).
neighbourhood_floor: 0.0
# adjacency of the topographic error (2-21): lattice = 4-neighbourhood (6 on hexagonal), moore = 8.
te_adjacency: lattice

# --- the factors (4-27, 4-28): the mean, over the nodes labelled with a class, of each node's weight
# w_i(x) = exp(-||x - w_i||^2 / (2 rho^2)) for the current input x. rho in normalised input units.
similarity_width: 0.2

# Moti_flag / Moti_slope_flag of Table 4.3 are 1 unless the value is negative; |value| up to this band
# counts as zero, i.e. not negative (unit of the value: dimensionless / 1/s). The robot at rest
# (motivation 0, slope 0) then reads Look around (green) / Neutral, as the thesis's runs start.
flag_zero_band: 1.0e-6

# --- min-max normalisation (4-26) of the raw inputs of Table 4.3: [min, max] maps to [0, 1];
# values outside saturate at 0 or 1.
# |motivation(t)| of (4-19), dimensionless; 2 x total dopamine at rest (the step response peaks near 1).
motivation_range: [0.0, 3.0]
# |d motivation / dt|, 1/s; Tables A.1/A.2 use slope values <= 0.02, so a wide range keeps them small.
motivation_slope_range: [0.0, 50.0]
# green pixel ratio of the hand camera, pixels / image pixels; the ball 50 cm away covers 0.027,
# 20 cm 0.21, held at 10 cm 0.54 (4-8, 4-9 at 80x60) -> Look around .. Catch of Table A.1.
green_ratio_range: [0.0, 0.6]
# blue pixel ratio; the blue object 30 cm away covers 0.11 (Blue 0.27: Alert/Fear), 15 cm 0.31 (0.78: Avoid/Disgust).
blue_ratio_range: [0.0, 0.4]
# flesh pixel ratio; x_max of (4-25) is the largest flesh share a person gives the hand camera: a face at
# arm's length covers about 4 % of it (issue 12: 0.044), i.e. Flesh 0.29, past Table A.1's flesh classes'
# 0.2, so the person phase of Experiment II reads Interest (flesh) (with [0, 0.5] it read 0.09, nearest
# to Look around (green)'s 0.01). Table A.1's 0.2 is a face covering 3 % of the image.
flesh_ratio_range: [0.0, 0.15]

# --- topics
# colour features joined with motivation: the hand camera, whose frames the dopamine and motivation
# chain follows (Dopamine.idl: "per hand-camera frame"), so both carry the same FrameRef.seq.
features_topic: features/hand
# motivation (4-19), one per hand-camera frame.
motivation_topic: motivation
# output, Qos::Pipeline.
factors_topic: factors
# frames kept waiting for their partner in the exact join, per side; frames; older ones are dropped and counted.
max_pending_frames: 64
