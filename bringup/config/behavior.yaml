# conbe-behavior: the behavior selection of thesis §4.3.2 (4-32..4-34).
# Subscribes `emotion` and `factors` (joined exactly on the frame sequence number), publishes
# `behavior` (Behavior_{k+1} and the selected behavior) and `behavior/matrix` (the current C), latched.

# markov: Behavior_{k+1} = C Emotion_{k+1} (4-32), C updated from the factors (4-34).
# direct: "without Markov model" (§4.5.2, Verification II): the probabilities are b / sum(b).
mode: markov

# argmax: select the most likely behavior; sample: a seeded draw from Behavior_{k+1}.
selection: argmax

# seed of the sampler (selection: sample).
seed: 2

# gain g of (b_X - e_j) in (4-34), dimensionless; 1 is the thesis's equation. Our default 2, for the
# same reason as emotion.yaml's: at g = 1 a diffuse Emotion_{k+1} mixes the negative emotions'
# columns into liking phases (alert while approaching the green ball); see docs/expression.md.
factor_gain: 2.0

# none: the factors as cognition gives them; minmax: b and e each stretched per frame to [0, 1] by the
# thesis's min-max normalisation (4-25, 4-26) before (4-34). Our default minmax (issue 12): an input far
# from every pattern of Table A.1 (two objects in view, a falling motivation) gives factors of ~1e-5 to
# 1e-3 whose differences in (4-34) vanish, and C stays q' (Alert (blue) was picked with the green ball
# nearer); stretched, the behavior nearest to the input still leads. (The emotion keeps none: see
# emotion.yaml and docs/expression.md.)
factor_scaling: minmax

# true: a behavior directed at an object (interest/approach/catch green, alert/avoid blue, interest/alert
# flesh) is selectable only while its colour is in the hand camera (its pixel ratio of Table 4.3 > 0):
# Table 4.2 names each behavior by its object and §4.1.1.3 performs the liking (disliking) behavior
# when the robot recognizes the green (blue) object. Look around (green/blue) is the search and stays
# selectable, except look around of one colour while only the other is in view. Issue 12: without it a
# diffuse Emotion_{k+1} selected Alert (blue) during a slow approach of the green ball.
object_gate: true

# frames (per input) kept while waiting for the partner of the exact join on seq.
join_capacity: 64

# q'1..q'54, the initial C of (4-33), dimensionless: q_prime.<emotion>.<behavior> = c_{behavior/emotion},
# the probability of selecting <behavior> while feeling <emotion>. Each <emotion> block is one column
# of C and must sum to 1 (the thesis numbers them column by column, q'1..q'9 = Neutral). The thesis
# gives no values; ours follow Experiment II (§4.4.2):
#   neutral:   searching: look around (green/blue) and interest (flesh), some interest (green);
#   hope:      interest (green) and approach;
#   happiness: approach and catch, interest (green);
#   sadness:   look around (blue) and alert (blue);
#   fear:      alert (blue, flesh) and avoid;
#   disgust:   avoid and alert (blue).
q_prime:
  neutral:   {look_around_green: 0.22, interest_green: 0.14, approach_green: 0.04, catch_green: 0.02, interest_flesh: 0.20, look_around_blue: 0.18, alert_blue: 0.08, avoid_blue: 0.04, alert_flesh: 0.08}
  hope:      {look_around_green: 0.10, interest_green: 0.30, approach_green: 0.26, catch_green: 0.06, interest_flesh: 0.12, look_around_blue: 0.05, alert_blue: 0.04, avoid_blue: 0.02, alert_flesh: 0.05}
  happiness: {look_around_green: 0.04, interest_green: 0.20, approach_green: 0.26, catch_green: 0.36, interest_flesh: 0.08, look_around_blue: 0.02, alert_blue: 0.02, avoid_blue: 0.01, alert_flesh: 0.01}
  sadness:   {look_around_green: 0.06, interest_green: 0.03, approach_green: 0.01, catch_green: 0.01, interest_flesh: 0.05, look_around_blue: 0.36, alert_blue: 0.28, avoid_blue: 0.10, alert_flesh: 0.10}
  fear:      {look_around_green: 0.02, interest_green: 0.02, approach_green: 0.01, catch_green: 0.01, interest_flesh: 0.03, look_around_blue: 0.18, alert_blue: 0.36, avoid_blue: 0.22, alert_flesh: 0.15}
  disgust:   {look_around_green: 0.02, interest_green: 0.01, approach_green: 0.01, catch_green: 0.01, interest_flesh: 0.02, look_around_blue: 0.08, alert_blue: 0.30, avoid_blue: 0.45, alert_flesh: 0.10}
