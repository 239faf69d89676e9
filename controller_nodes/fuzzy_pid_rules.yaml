# Fuzzy gain scheduler of the seed 002 Method 2 baseline (LOS + fuzzy PID, ref. [40] family):
# controller_nodes/fuzzy_pid.py loads and validates this file (parameter rules_file; empty = this file).
#
# Inference: zero-order Takagi-Sugeno (singleton consequents), product AND, weighted-average
# defuzzification (the centroid of the singletons).  Inputs are the normalised rate error
# e = (nu_d - nu) / e_scale and its rate ec = d/dt(nu_d - nu) / ec_scale, both clipped to [-1, 1].
# Outputs dKp, dKi, dKd in [-1, 1]; the law uses K = K0 + K_range * dK.
#
# The rule tables follow the gain-scheduling heuristics of Zhao, Tomizuka and Isaka (IEEE Trans.
# SMC 1993, "Fuzzy gain scheduling of PID controllers"), written even-symmetric in (e, ec) (the
# rules see |e| and whether e and ec have the same sign, so a positive and a negative error are
# treated alike): Kp large for a large |e| and larger while the error grows (e ec > 0), smaller
# while it shrinks; Ki small for a large |e| (no wind-up, little overshoot) and largest at e = ec = 0
# (steady state); Kd small for a large |e|, larger near the set point with a large |ec| (damps the
# overshoot).  Rows: e label, columns: ec label, both in the order of `labels`.
inference: sugeno
labels: [NB, NM, NS, ZO, PS, PM, PB]
# triangular membership functions [left foot, peak, right foot] on [-1, 1] (shoulders at the ends)
input_sets:
  NB: [-1.0, -1.0, -0.6667]
  NM: [-1.0, -0.6667, -0.3333]
  NS: [-0.6667, -0.3333, 0.0]
  ZO: [-0.3333, 0.0, 0.3333]
  PS: [0.0, 0.3333, 0.6667]
  PM: [0.3333, 0.6667, 1.0]
  PB: [0.6667, 1.0, 1.0]
# singleton value of each output label
output_values: {NB: -1.0, NM: -0.6667, NS: -0.3333, ZO: 0.0, PS: 0.3333, PM: 0.6667, PB: 1.0}
rules:
  kp:
    - [PB, PB, PB, PM, PM, PS, PS]   # e = NB
    - [PB, PM, PM, PS, PS, ZO, ZO]   # e = NM
    - [PM, PS, PS, ZO, ZO, NS, NS]   # e = NS
    - [PS, ZO, NS, NM, NS, ZO, PS]   # e = ZO
    - [NS, NS, ZO, ZO, PS, PS, PM]   # e = PS
    - [ZO, ZO, PS, PS, PM, PM, PB]   # e = PM
    - [PS, PS, PM, PM, PB, PB, PB]   # e = PB
  ki:
    - [NB, NB, NB, NB, NB, NB, NB]   # e = NB
    - [NM, NM, NM, NS, NS, ZO, ZO]   # e = NM
    - [NS, NS, ZO, ZO, PS, PS, PS]   # e = NS
    - [ZO, PS, PM, PB, PM, PS, ZO]   # e = ZO
    - [PS, PS, PS, ZO, ZO, NS, NS]   # e = PS
    - [ZO, ZO, NS, NS, NM, NM, NM]   # e = PM
    - [NB, NB, NB, NB, NB, NB, NB]   # e = PB
  kd:
    - [NS, NS, NS, NS, NS, NS, NS]   # e = NB
    - [ZO, ZO, NS, NS, NS, ZO, ZO]   # e = NM
    - [PS, PS, ZO, ZO, ZO, PS, PM]   # e = NS
    - [PM, PS, ZO, ZO, ZO, PS, PM]   # e = ZO
    - [PM, PS, ZO, ZO, ZO, PS, PS]   # e = PS
    - [ZO, ZO, NS, NS, NS, ZO, ZO]   # e = PM
    - [NS, NS, NS, NS, NS, NS, NS]   # e = PB
