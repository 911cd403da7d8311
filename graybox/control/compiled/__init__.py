"""MPPI's K x T rollout of a graybox model as one compiled call.

Data path: cost (the running cost and the planning step ``(s, u) -> (s_next, c)`` in CasADi)
-> lanes (its SX instructions as C on SIMD lanes, looped over K and T) -> library (compiled
into graybox's cache, called on tensors) -> rollout (a model's compiled rollout, the MPPI that
uses it). casadi_loop is the CasADi ``mapaccum``/``map`` candidate the benchmark compares.
inductor is the path of a network-only model too large for the lane code: torch's loop over
T, each step one ``torch.compile`` graph.
"""
