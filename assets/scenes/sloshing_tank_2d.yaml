# A tank of water shaken sideways (the container's motion: prescribed): x(t) = 0.01 m sin(2 pi t /
# 0.9 s), ramped in over 2 s, near the first sloshing mode's period (0.88 s for 0.15 m of water
# in a 0.4 m tank), so the sloshing grows. The tank's walls carry its velocity and acceleration.
dimension: 2
dx: 0.005
gravity: [0, -9.81]
domain: {lo: [-0.05, -0.03], hi: [0.45, 0.35]}
bodies:
  - name: tank
    kind: container
    inner: {lo: [0, 0], hi: [0.4, 0.3]}
    motion: prescribed
    prescribed:
      x: {sine: {amplitude: 0.01, period: 0.9, ramp: 2.0}}
  - {name: water, kind: water, box: {lo: [0, 0], hi: [0.4, 0.15]}}
time: {end: 6.0, output_interval: 0.05}
render: {color: velocity, range: [0, 0.5]}
probes:
  loads:
    - {name: tank, body: 0, region: {lo: [-0.05, -0.03], hi: [0.45, 0.35]}, about: [0.2, 0]}
