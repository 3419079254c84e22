# 2D section of the dam break of Lobovsky et al. (2014), H = 300 mm: a water column 0.6 m long and
# 0.3 m high against the upstream wall of a tank 1.61 m long, released at t = 0. Pressure sensors
# on the downstream wall at y = 3, 30 and 80 mm (the experiment's sensors 1, 3 and 4), averaged
# over a face of 10 mm as in dam_break_lobovsky_3d.yaml; every step a row (impacts: the impulse).
# J. Fluids Struct. 48:407-434 (2014), doi:10.1016/j.jfluidstructs.2014.03.009.
dimension: 2
dx: 0.0075           # H / 40
gravity: [0, -9.81]
bodies:
  # Walls 1.6 m high, so that the run-up jet falls back into the tank.
  - {name: tank, kind: container, inner: {lo: [0, 0], hi: [1.61, 1.6]}, open_top: true}
  - {name: column, kind: water, box: {lo: [0, 0], hi: [0.6, 0.3]}}
time: {end: 1.3, output_interval: 0.02}   # t sqrt(g / H) = 7.4
render: {enabled: false}
probes:
  interval: 0
  pressure:
    - {name: p1, at: [1.61, 0.003], size: 0.01, normal: [-1, 0]}
    - {name: p3, at: [1.61, 0.030], size: 0.01, normal: [-1, 0]}
    - {name: p4, at: [1.61, 0.080], size: 0.01, normal: [-1, 0]}
  gauges:
    - {name: level_x1000, at: [1.0]}
