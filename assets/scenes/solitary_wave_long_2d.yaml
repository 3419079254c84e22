# The solitary wave of solitary_wave_2d.yaml (H / d = 0.2 over d = 0.3 m, Goring's piston) over a
# flat bed 65 depths long, at a coarse dx = d / 15: the crest should keep its height out to 50
# depths (a solitary wave over a flat, frictionless bed is permanent; a laminar bed boundary layer
# takes some 1.5 % of H over 50 depths, Keulegan 1948). Gauges at 5, 15, 30 and 50 depths.
dimension: 2
dx: 0.02
# The PPE's density-invariance gamma 0.05, not the default 0.02, and its divergence split: with
# them the free surface's rows grow less noise under waves (docs/method.md, "The density-invariance
# term at the free surface", "The PPE's divergence").
pressure: {gamma: 0.05, divergence: split}
gravity: [0, -9.81]
domain: {lo: [-0.06, -0.06], hi: [20.06, 1.0]}
bodies:
  - {name: flume, kind: container, inner: {lo: [0, 0], hi: [20.0, 0.9]}, open_top: true}
  - {name: water, kind: water, box: {lo: [0.2, 0], hi: [20.0, 0.3]}}
wavemaker:
  paddle: {lo: [0.12, 0], hi: [0.2, 0.6]}
  wave: solitary
  height: 0.06
time: {end: 11.0, output_interval: 0.1}
render: {color: velocity, range: [0, 0.8]}
probes:
  interval: 0.005
  gauges:
    - {name: eta_5d, at: [1.7]}
    - {name: eta_15d, at: [4.7]}
    - {name: eta_30d, at: [9.2]}
    - {name: eta_50d, at: [15.2]}
