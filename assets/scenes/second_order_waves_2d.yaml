# Regular waves of second order: H = 0.06 m, T = 2 s over 0.3 m (L = 3.26 m, kd = 0.58, Ursell's
# number 23.6, under Madsen's 26.3) from a piston moved with Madsen's second harmonic (order: 2),
# so that no free wave of twice the frequency runs beside Stokes' bound one. Without it
# (order: 1) the two beat along the flume over 2 pi / (K - 2k) = 8.7 m: the gauges every quarter
# metre from 1 m to 7 m read the second harmonic's height change between them. The free harmonic
# runs at its group velocity, 0.93 m/s: it has passed the farthest gauge by t = 12 s, when the
# window of the record starts. A sponge over the last 5 m (1.5 L).
dimension: 2
dx: 0.01
# As the other wave scenes: the free surface's rows grow less noise under waves with them
# (docs/method.md, "The density-invariance term at the free surface", "The PPE's divergence").
pressure: {gamma: 0.05, divergence: split}
gravity: [0, -9.81]
domain: {lo: [-0.06, -0.06], hi: [16.06, 0.8]}
bodies:
  - {name: flume, kind: container, inner: {lo: [0, 0], hi: [16.0, 0.7]}, open_top: true}
  - {name: water, kind: water, box: {lo: [0.2, 0], hi: [16.0, 0.3]}}
wavemaker:
  paddle: {lo: [0.16, 0], hi: [0.2, 0.6]}
  kind: piston
  wave: regular
  height: 0.06
  period: 2.0
  order: 2
damping:
  - {from: 11.0, to: 16.0, strength: 20}
time: {end: 20.0, output_interval: 0.1}
render: {color: velocity, range: [0, 0.4]}
probes:
  interval: 0.01
  gauges:
    - {name: eta_1.00, at: [1.00]}
    - {name: eta_1.25, at: [1.25]}
    - {name: eta_1.50, at: [1.50]}
    - {name: eta_1.75, at: [1.75]}
    - {name: eta_2.00, at: [2.00]}
    - {name: eta_2.25, at: [2.25]}
    - {name: eta_2.50, at: [2.50]}
    - {name: eta_2.75, at: [2.75]}
    - {name: eta_3.00, at: [3.00]}
    - {name: eta_3.25, at: [3.25]}
    - {name: eta_3.50, at: [3.50]}
    - {name: eta_3.75, at: [3.75]}
    - {name: eta_4.00, at: [4.00]}
    - {name: eta_4.25, at: [4.25]}
    - {name: eta_4.50, at: [4.50]}
    - {name: eta_4.75, at: [4.75]}
    - {name: eta_5.00, at: [5.00]}
    - {name: eta_5.25, at: [5.25]}
    - {name: eta_5.50, at: [5.50]}
    - {name: eta_5.75, at: [5.75]}
    - {name: eta_6.00, at: [6.00]}
    - {name: eta_6.25, at: [6.25]}
    - {name: eta_6.50, at: [6.50]}
    - {name: eta_6.75, at: [6.75]}
    - {name: eta_7.00, at: [7.00]}
