# A wedge in front of the seawall (seed paper Fig. 10): the wedge (a PLY file) rises towards the
# wall.
dimension: 2
dx: 0.01
gravity: [0, -9.81]
domain: {lo: [-0.12, -0.12], hi: [2.12, 1.5]}   # high: the splash off the wall's foot rises above 0.9 m
bodies:
  - {name: seawall, kind: structure, mesh: {file: ../meshes/seawall.stl, translate: [1.2, 0, 0]}}
  - {name: wedge, kind: structure,
     mesh: {file: ../meshes/wedge.ply, translate: [1.0, 0, 0]}}
  - {name: flume, kind: wall, mesh: {file: ../meshes/flume.stl}}
  - {name: reservoir, kind: water, box: {lo: [0, 0], hi: [0.5, 0.3]}}
time: {end: 1.0, output_interval: 0.02, cfl: 0.2}
