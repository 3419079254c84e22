# The seed paper's model 2: a seawall standing on a soil hump in the flume. Here the soil is the
# default Bingham soil and the seawall a fixed structure; the paper's elastic hump under a free
# seawall needs contact between structures and soil (issue 5, not in yet).
dimension: 2
dx: 0.005
gravity: [0, -9.81]
materials:
  soil: {density: 1540}
  structure: {density: 2800}
bodies:
  - {name: seawall, kind: structure, mesh: {file: ../meshes/seawall.stl, translate: [1.225, 0.08, 0]}}
  - {name: flume, kind: wall, mesh: {file: ../meshes/flume.stl}}
  - {name: hump, kind: soil, mesh: {file: ../meshes/soil_hump.stl, translate: [1.0, 0, 0]}}
  - {name: reservoir, kind: water, box: {lo: [0, 0], hi: [0.5, 0.3]}}
# cfl 0.2: at the default 0.4 a soil particle off the hump left the domain at t = 0.73 s.
time: {end: 1.0, output_interval: 0.02, cfl: 0.2}
