# A solitary wave (H / d = 0.2 over d = 0.3 m) from a piston moved along Goring's path
# (wavemaker: wave: solitary), running over a flat bed to a vertical wall 20 depths away.
# Gauges at 5, 10 and 15 depths from the paddle; its speed should be sqrt(g (d + H)) = 1.88 m/s.
dimension: 2
dx: 0.01
gravity: [0, -9.81]
domain: {lo: [-0.06, -0.06], hi: [6.56, 1.0]}
bodies:
  - {name: flume, kind: container, inner: {lo: [0, 0], hi: [6.5, 0.9]}, open_top: true}
  - {name: water, kind: water, box: {lo: [0.2, 0], hi: [6.5, 0.3]}}
wavemaker:
  paddle: {lo: [0.16, 0], hi: [0.2, 0.6]}
  wave: solitary
  height: 0.06
time: {end: 5.0, output_interval: 0.05}
render: {color: velocity, range: [0, 0.8]}
probes:
  interval: 0.005
  gauges:
    - {name: eta_5d, at: [1.7]}
    - {name: eta_10d, at: [3.2]}
    - {name: eta_15d, at: [4.7]}
    - {name: eta_wall, at: [6.49]}
