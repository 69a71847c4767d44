# The sweep suite: one door (oak, matte lever) on a dense approach grid — distance 0.6–2.0 m in
# 8 steps, yaw ±50° in 11, lateral ±0.3 m in 3, two seeds per pose (528 views) — to map where
# the chain works. Its heat maps (heatmap_oak_lever_sweep_recall.png, ..._fp.png) show recall and
# false positives over distance × yaw.
suite: sweep
seed: 11
sensor: xtion
model: default
scenarios:
  - name: oak_lever_sweep
    scene: oak_lever_matte
    approach:
      sweep: {distance_m: [0.6, 2.0, 8], lateral_m: [-0.3, 0.3, 3], yaw_deg: [-50, 50, 11]}
    head: look_at_handle
    repeats: 2
    gates:
      max_fp_rate: 0.01
