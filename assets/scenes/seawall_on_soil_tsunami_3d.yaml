# A solitary wave on the paper's seawall (seawall_on_soil_tsunami_2d.yaml), in 3D at a coarse
# resolution: the 0.2 m wide flume closed across by its side walls, the free structures (6 degrees
# of freedom) on the Bingham bed, water 0.14 m deep in front of the wall, a piston across the
# flume moved along Goring's path for a solitary wave of H = 0.07 m (H/d = 0.5) 4 m from the wall.
# `isph compare` ranks the three designs under this wave (seawall_, extended_structure_,
# wedge_on_soil_tsunami_3d.yaml); docs/compare_designs.md.
dimension: 3
dx: 0.02
gravity: [0, 0, -9.81]
domain: {lo: [-3.12, -0.16, -0.12], hi: [2.12, 0.16, 1.0]}
materials:
  water: {density: 1000, viscosity: 1.0e-3}
  soil: {model: bingham, density: 1540, viscosity: 0.1, viscosity_max: 1.0e5, cohesion: 0,
         friction_angle: 30}
  structure: {density: 2800}
bodies:
  # The meshes are drawn with y up; rotate them so that z is up and y runs across the flume.
  - {name: seawall, kind: structure, motion: free,
     mesh: {file: ../meshes/seawall.stl, rotate: [90, 0, 0], translate: [1.2, 0, 0.06]}}
  - {name: flume, kind: container, inner: {lo: [-3.0, -0.1, 0], hi: [2.0, 0.1, 0.5]}, open_top: true}
  - {name: seaward_floor, kind: wall, box: {lo: [-3.0, -0.1, 0], hi: [-0.5, 0.1, 0.06]}}
  - {name: bed, kind: soil, box: {lo: [-0.5, -0.1, 0], hi: [2.0, 0.1, 0.06]}}
  - {name: sea, kind: water, box: {lo: [-2.8, -0.1, 0.06], hi: [1.2, 0.1, 0.2]}}
wavemaker:
  paddle: {lo: [-2.88, -0.1, 0.06], hi: [-2.8, 0.1, 0.45]}
  wave: solitary
  height: 0.07
time: {end: 5.0, output_interval: 0.05, cfl: 0.2}
metrics: {structure: seawall, behind: [1.35, 2.0]}
render: {color: phase, width: 1600, height: 600}
