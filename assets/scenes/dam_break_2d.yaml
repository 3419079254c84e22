# Dry dam break of Martin & Moyce (1952): a water column a x 2a (a = 2.25 in = 0.05715 m) on a dry
# floor, released at t = 0. The tank is 8a long so that the surge meets the far wall only after the
# tabulated range of the experiment.
dimension: 2
dx: 0.0014288        # a / 40
h_over_dx: 1.0
kernel: quintic
gravity: [0, -9.81]
domain: {lo: [-0.01, -0.01], hi: [0.4672, 1.0]}   # room for splashes above the tank
materials:
  water: {density: 1000, viscosity: 1.0e-3}
bodies:
  - {name: tank, kind: container, inner: {lo: [0, 0], hi: [0.4572, 0.4572]}, open_top: true}
  - {name: column, kind: water, box: {lo: [0, 0], hi: [0.05715, 0.1143]}}
time: {end: 0.6, output_interval: 0.01, cfl: 0.2}
pressure: {solver: cg, preconditioner: amg, density_error: 1.0e-10, gamma: 0.02}
turbulence: {enabled: true, cs: 0.2, length_over_h: 3}
render: {color: velocity, range: [0, 2.5], width: 1280, height: 720}   # renders/<run>/frame_NNNNN.png
# Sensors on the far wall (x = 8a), as the wall-pressure experiments place them: probes.csv.
probes:
  interval: 0.001
  pressure:
    - {name: wall_y005, at: [0.4572, 0.005], size: 0.004, normal: [-1, 0]}
    - {name: wall_y020, at: [0.4572, 0.020], size: 0.004, normal: [-1, 0]}
  gauges:
    - {name: level_x020, at: [0.20]}
  loads:
    - {name: far_wall, body: 0, region: {lo: [0.4572, 0.0], hi: [0.4672, 0.4572]}, about: [0.4572, 0]}
