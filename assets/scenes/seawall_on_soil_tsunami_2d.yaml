# A solitary wave instead of a dam break: the paper's seawall (seawall_on_soil_2d.yaml), free on its Bingham bed, in a flume
# lengthened 3 m seaward with a rigid floor level with the soil, water 0.14 m deep in front of
# the wall (freeboard 0.06 m), and a piston at the flume's start moved along Goring's path for a
# solitary wave of H = 0.07 m (H/d = 0.5): the wave runs 4 m, overtops the wall and scours the
# soil behind it (x > 1.35). `isph compare` ranks the three designs under this wave
# (seawall_, extended_structure_, wedge_on_soil_tsunami_2d.yaml); docs/compare_designs.md.
dimension: 2
dx: 0.01
gravity: [0, -9.81]
domain: {lo: [-3.12, -0.12], hi: [2.12, 1.2]}
materials:
  water: {density: 1000, viscosity: 1.0e-3}
  soil: {model: bingham, density: 1540, viscosity: 0.1, viscosity_max: 1.0e5, cohesion: 0,
         friction_angle: 30}
  structure: {density: 2800}
bodies:
  - {name: seawall, kind: structure, motion: free,
     mesh: {file: ../meshes/seawall.stl, translate: [1.2, 0.06, 0]}}
  - {name: flume, kind: container, inner: {lo: [-3.0, 0], hi: [2.0, 1.0]}, open_top: true}
  - {name: seaward_floor, kind: wall, box: {lo: [-3.0, 0], hi: [-0.5, 0.06]}}
  - {name: bed, kind: soil, box: {lo: [-0.5, 0], hi: [2.0, 0.06]}}
  - {name: sea, kind: water, box: {lo: [-2.8, 0.06], hi: [1.2, 0.2]}}
wavemaker:
  paddle: {lo: [-2.84, 0.06], hi: [-2.8, 0.5]}
  wave: solitary
  height: 0.07
time: {end: 5.0, output_interval: 0.05, cfl: 0.2}
metrics: {structure: seawall, behind: [1.35, 2.0]}
render: {color: phase, width: 1600, height: 400}
