# 2D dam break with pressure sensors on the far wall (the set-up of Colagrossi & Landrini 2003 and
# of the SPHERIC benchmark's 2D cases): a water column H = 0.6 m high and 2H wide against the back
# wall of a tank 5.366H long, released at t = 0. Sensors on the far wall at y = 0.01H, 0.05H, 0.1H,
# 0.2H and 0.27H (point sensors); p* = p / (rho g H) against t* = t sqrt(g / H) in probes.csv.
dimension: 2
dx: 0.015            # H / 40
gravity: [0, -9.81]
bodies:
  - {name: tank, kind: container, inner: {lo: [0, 0], hi: [3.2196, 1.8]}, open_top: true}
  - {name: column, kind: water, box: {lo: [0, 0], hi: [1.2, 0.6]}}
time: {end: 1.75, output_interval: 0.025}   # t* = 7.1
render: {color: pressure, range: [0, 12000]}
probes:
  interval: 0.001
  pressure:
    - {name: y001H, at: [3.2196, 0.006]}
    - {name: y005H, at: [3.2196, 0.030]}
    - {name: y010H, at: [3.2196, 0.060]}
    - {name: y020H, at: [3.2196, 0.120]}
    - {name: y027H, at: [3.2196, 0.162]}
  gauges:
    - {name: level_x0, at: [0.0075]}
  loads:
    - {name: far_wall, body: 0, region: {lo: [3.2196, 0], hi: [3.3, 1.8]}, about: [3.2196, 0]}
