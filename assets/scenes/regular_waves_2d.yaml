# Regular waves from a piston wavemaker in a flume 0.3 m deep (wavemaker: the paddle and its
# motion are made from the wave asked for: Biesel's stroke, ramped in over two periods), absorbed
# by a damping zone over the last 3 m. Gauges at one, two and three wavelengths (L = 1.77 m) from
# the paddle, each of the last two with three more a quarter wavelength apart, which separate the
# incident wave from a reflected one. The flume is 20 m long so that nothing reflected at the
# sponge (from x = 17 m) is back at the gauges before t = 26 s: the wave train, whose energy runs
# at the group velocity (1.12 m/s), is whole at the farthest gauge from t = 10 s.
dimension: 2
dx: 0.01
# The PPE's density-invariance gamma 0.05, not the default 0.02, and its divergence split: with
# them the free surface's rows grow less noise under waves (docs/method.md, "The density-invariance
# term at the free surface", "The PPE's divergence").
pressure: {gamma: 0.05, divergence: split}
gravity: [0, -9.81]
domain: {lo: [-0.06, -0.06], hi: [20.06, 0.8]}
bodies:
  - {name: flume, kind: container, inner: {lo: [0, 0], hi: [20.0, 0.7]}, open_top: true}
  - {name: water, kind: water, box: {lo: [0.2, 0], hi: [20.0, 0.3]}}
wavemaker:
  paddle: {lo: [0.16, 0], hi: [0.2, 0.6]}
  kind: piston
  wave: regular
  height: 0.05
  period: 1.2
damping:
  - {from: 17.0, to: 20.0, strength: 20}
time: {end: 26.0, output_interval: 0.1}
render: {color: velocity, range: [0, 0.4]}
probes:
  interval: 0.01
  gauges:
    - {name: eta_1L, at: [1.97]}
    - {name: eta_2L, at: [3.74]}
    - {name: eta_2L_q1, at: [4.18]}   # a quarter, a half and three quarters of L on
    - {name: eta_2L_q2, at: [4.63]}
    - {name: eta_2L_q3, at: [5.07]}
    - {name: eta_3L, at: [5.51]}
    - {name: eta_3L_q1, at: [5.95]}
    - {name: eta_3L_q2, at: [6.40]}
    - {name: eta_3L_q3, at: [6.84]}
    - {name: eta_sponge, at: [18.0]}
  loads:
    - {name: paddle, body: wavemaker, region: {lo: [-0.06, -0.06], hi: [0.5, 0.8]}, about: [0.2, 0]}
