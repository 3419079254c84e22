# seawall_on_soil_2d.yaml with the seawall anchored (motion: fixed): the design that cannot move,
# for isph compare against the free seawall, the extended structure and the wedge.
dimension: 2
dx: 0.01
gravity: [0, -9.81]
domain: {lo: [-0.12, -0.12], hi: [2.12, 1.5]}   # high: the splash over the wall rises above 0.6 m
materials:
  water: {density: 1000, viscosity: 1.0e-3}
  # viscosity_max: the Bingham cap, 100 times the Louvain case's, so that the unyielded soil under
  # the wall creeps slowly (still ~9 mm/s under the free wall before the surge: docs/method.md, "Structures").
  soil: {model: bingham, density: 1540, viscosity: 0.1, viscosity_max: 1.0e5, cohesion: 0,
         friction_angle: 30}
  structure: {density: 2800}
bodies:
  - {name: seawall, kind: structure, motion: fixed,
     mesh: {file: ../meshes/seawall.stl, translate: [1.2, 0.06, 0]}}
  - {name: flume, kind: wall, mesh: {file: ../meshes/flume.stl}}
  # The flume's end walls raised to 1 m: the overtopping water runs up the far end and would
  # spill over its 0.4 m top (and out of the domain).
  - {name: end_raised, kind: wall, box: {lo: [2.0, 0.4], hi: [2.1, 1.0]}}
  - {name: start_raised, kind: wall, box: {lo: [-0.1, 0.4], hi: [0, 1.0]}}
  - {name: bed, kind: soil, box: {lo: [0, 0], hi: [2.0, 0.06]}}
  - {name: reservoir, kind: water, box: {lo: [0, 0.06], hi: [0.5, 0.36]}}
time: {end: 1.5, output_interval: 0.05, cfl: 0.2}
metrics: {structure: seawall, behind: [1.35, 2.0]}
render: {color: phase, width: 1280, height: 400}
