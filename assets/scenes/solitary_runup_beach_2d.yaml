# A solitary wave of H / d = 0.1 over d = 0.2 m, made by Goring's piston, runs 10 depths over a
# flat bed and up a plane beach of slope 1:5. Synolakis (1987) gives the highest run-up of a
# solitary wave that does not break, R / d = 2.831 sqrt(cot beta) (H / d)^(5/4) = 0.356
# (R = 71 mm), and the wave does not break on the way up while H / d < 0.818 (cot beta)^(-10/9)
# = 0.137. The run-up probe reads the water's edge on the beach (its elevation; R is it less d).
dimension: 2
dx: 0.005
# The PPE's density-invariance gamma 0.05, not the default 0.02: with it the free surface's rows
# grow less noise under waves (docs/method.md, "The density-invariance term at the free surface").
pressure: {gamma: 0.05}
gravity: [0, -9.81]
bodies:
  - {name: flume, kind: container, inner: {lo: [0, 0], hi: [4.0, 0.5]}, open_top: true}
  - {name: beach, kind: wall, beach: {start: 2.2, slope: "1:5"}}
  - {name: water, kind: water, box: {lo: [0.2, 0], hi: [4.0, 0.2]}}
wavemaker:
  paddle: {lo: [0.18, 0], hi: [0.2, 0.4]}
  wave: solitary
  height: 0.02
time: {end: 6.0, output_interval: 0.05}
render: {color: velocity, range: [0, 0.6]}
probes:
  interval: 0.005
  gauges:
    - {name: eta_5d, at: [1.2]}
    - {name: eta_toe, at: [2.2]}
  runup:
    - {name: runup, region: {lo: [2.2, 0.0], hi: [4.0, 0.5]}}
