# Louvain erosional dam break in 3D (the seed paper's Section 4.1 runs it in 3D): the 2D scene's
# flume (louvain_2d.yaml) as a slab 0.1 m wide between side walls (the experiment's width is not
# given in the sources; louvain_setup.md). y is up, as in 2D, so that the profiles read alike; z is
# across the flume. At dx = 0.01 it is a coarse run (10 particles over the water depth, docs/method.md).
dimension: 3
dx: 0.01
h_over_dx: 1.0
kernel: quintic
gravity: [0, -9.81, 0]
domain: {lo: [-0.04, -0.04, -0.04], hi: [2.04, 0.4, 0.14]}
materials:
  water: {density: 1000, viscosity: 1.0e-3}
  soil: {model: bingham, density: 1540, viscosity: 0.1, viscosity_max: 1000, cohesion: 0,
         friction_angle: 38}
bodies:
  - {name: flume, kind: container, inner: {lo: [0, 0, 0], hi: [2.0, 0.2, 0.1]}, open_top: true}
  - {name: bed, kind: soil, box: {lo: [0, 0, 0], hi: [2.0, 0.06, 0.1]}}
  - {name: reservoir, kind: water, box: {lo: [0, 0.06, 0], hi: [1.0, 0.16, 0.1]}}
time: {end: 1.0, output_interval: 0.05, cfl: 0.2}
pressure: {solver: cg, preconditioner: amg, density_error: 1.0e-10, gamma: 0.02}
turbulence: {enabled: true, cs: 0.2, length_over_h: 3}
profiles: {times: [0.25, 0.5, 0.75, 1.0]}
