# The USACE benchmark (Briggs et al. 1995; NTHMP benchmark 5), case A: a solitary wave of
# H / d0 = 0.039 over d0 = 0.218 m, driven by the laboratory's measured paddle trajectory, shoals
# over a composite beach (1:53, 1:150, 1:13) and runs up the vertical wall at x = 23.23 m without
# breaking (measured R / d0 = 0.13). H = 8.5 mm needs dx = 3 mm: some 310 k particles, hours on a
# workstation (docs/waves.md). Coordinates are the laboratory's (x from the paddle's rest
# position); the flume's first 9 m of constant depth are left out, the piston stands at x = 9 m
# (checked against the full flume only at dx = 0.02, where the numerical wave grows as it runs;
# docs/waves.md).
dimension: 2
dx: 0.003
gravity: [0, -9.81]
bodies:
  - {name: flume, kind: container, inner: {lo: [8.6, 0], hi: [23.23, 0.9]}, open_top: true}
  - name: beach
    kind: wall
    bed: [[15.04, 0.0], [19.40, 0.08226], [22.33, 0.10180], [23.23, 0.17103]]
  - {name: water, kind: water, box: {lo: [9.0, 0], hi: [23.23, 0.218]}}
wavemaker:
  paddle: {lo: [8.96, 0], hi: [9.0, 0.6]}
  wave: file
  file: {path: ../waves/usace_bp05/fdbk3abc.txt, time: 1, value: 2, start: 259.5, scale: 0.01}
time: {end: 18.0, output_interval: 0.05}
render: {color: velocity, range: [0, 0.3]}
probes:
  interval: 0.01
  gauges:
    - {name: g4, at: [12.64]}
    - {name: g5, at: [15.04]}
    - {name: g6, at: [17.22]}
    - {name: g7, at: [19.40]}
    - {name: g8, at: [20.86]}
    - {name: g9, at: [22.33]}
    - {name: g10, at: [22.80]}
  runup:
    - {name: wall, region: {lo: [23.0, 0.0], hi: [23.23, 0.9]}}
