# wedge_on_soil_2d.yaml (seed paper Fig. 10) in 3D at a coarse resolution, as seawall_on_soil_3d.yaml:
# the wedge (PLY, a second free body) on the bed against the wall's toe, x = 1.0..1.2 m.
dimension: 3
dx: 0.02
gravity: [0, 0, -9.81]
materials:
  water: {density: 1000, viscosity: 1.0e-3}
  soil: {model: bingham, density: 1540, viscosity: 0.1, viscosity_max: 1.0e5, cohesion: 0,
         friction_angle: 30}
  structure: {density: 2800}
bodies:
  # The meshes are drawn with y up; rotate them so that z is up and y runs across the flume.
  - {name: seawall, kind: structure, motion: free,
     mesh: {file: ../meshes/seawall.stl, rotate: [90, 0, 0], translate: [1.2, 0, 0.06]}}
  - {name: wedge, kind: structure, motion: free,
     mesh: {file: ../meshes/wedge.ply, rotate: [90, 0, 0], translate: [1.0, 0, 0.06]}}
  - {name: flume, kind: wall, mesh: {file: ../meshes/flume.stl, rotate: [90, 0, 0]}}
  - {name: side_lo, kind: wall, box: {lo: [-0.1, -0.2, -0.1], hi: [2.1, -0.1, 0.4]}}
  - {name: side_hi, kind: wall, box: {lo: [-0.1, 0.1, -0.1], hi: [2.1, 0.2, 0.4]}}
  - {name: bed, kind: soil, box: {lo: [0, -0.1, 0], hi: [2.0, 0.1, 0.06]}}
  - {name: reservoir, kind: water, box: {lo: [0, -0.1, 0.06], hi: [0.5, 0.1, 0.36]}}
time: {end: 1.5, output_interval: 0.05, cfl: 0.2}
metrics: {structure: seawall, behind: [1.35, 2.0]}
