# The extended structure (seawall with a foundation slab behind it, seed paper Fig. 9) in the
# flume, hit by the same surge as seawall_2d.yaml.
dimension: 2
dx: 0.01
gravity: [0, -9.81]
domain: {lo: [-0.12, -0.12], hi: [2.12, 1.5]}   # high: the splash off the wall's foot rises above 0.9 m
materials:
  structure: {density: 2800}
bodies:
  - {name: extended_structure, kind: structure,
     mesh: {file: ../meshes/extended_structure.stl, translate: [1.2, 0, 0]}}
  - {name: flume, kind: wall, mesh: {file: ../meshes/flume.stl}}
  - {name: reservoir, kind: water, box: {lo: [0, 0], hi: [0.5, 0.3]}}
time: {end: 1.0, output_interval: 0.02, cfl: 0.2}
