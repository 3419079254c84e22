# A dam-break surge against a trapezoidal seawall in the flume (2D, the section z = 0 of the
# meshes). The seawall is fixed for now (rigid-body motion comes with the structure model).
dimension: 2
dx: 0.01
h_over_dx: 1.0
kernel: quintic
gravity: [0, -9.81]
domain: {lo: [-0.12, -0.12], hi: [2.12, 1.5]}   # high: the splash off the wall's foot rises above 0.9 m
materials:
  water: {density: 1000, viscosity: 1.0e-3}
  structure: {density: 2800}
bodies:
  - {name: seawall, kind: structure, mesh: {file: ../meshes/seawall.stl, translate: [1.2, 0, 0]}}
  - {name: flume, kind: wall, mesh: {file: ../meshes/flume.stl}}
  - {name: reservoir, kind: water, box: {lo: [0, 0], hi: [0.5, 0.3]}}
time: {end: 1.0, output_interval: 0.02, cfl: 0.2}
pressure: {solver: cg, preconditioner: amg, density_error: 1.0e-10, gamma: 0.02}
