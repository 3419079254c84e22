# Louvain erosional dam break (Fraccarollo & Capart 2002; seed paper Section 4.1, Fig. 3-4): a flume
# 2 m long with a saturated bed of PVC pellets 0.06 m thick along its whole length, water 0.1 m
# deep above the bed upstream of a gate at x = 1 m, removed at t = 0 (docs/method.md, "The Louvain
# erosional dam break", has the sources of every number). The soil is a Bingham fluid with a
# Mohr-Coulomb yield stress (phi = 38 deg, no cohesion); its post-yield viscosity, cap and Chezy
# coefficient are not given by the paper: docs/method.md has the choices and their effect.
dimension: 2
dx: 0.005            # 20 particles over the water depth; 0.0025 is one --set away (docs/method.md)
h_over_dx: 1.0
kernel: quintic
gravity: [0, -9.81]
domain: {lo: [-0.03, -0.03], hi: [2.03, 0.4]}
materials:
  water: {density: 1000, viscosity: 1.0e-3}
  soil: {model: bingham, density: 1540, viscosity: 0.1, viscosity_max: 1000, cohesion: 0,
         friction_angle: 38}
bodies:
  - {name: flume, kind: container, inner: {lo: [0, 0], hi: [2.0, 0.2]}, open_top: true}
  - {name: bed, kind: soil, box: {lo: [0, 0], hi: [2.0, 0.06]}}
  - {name: reservoir, kind: water, box: {lo: [0, 0.06], hi: [1.0, 0.16]}}
time: {end: 1.0, output_interval: 0.05, cfl: 0.2}
pressure: {solver: cg, preconditioner: amg, density_error: 1.0e-10, gamma: 0.02}
turbulence: {enabled: true, cs: 0.2, length_over_h: 3}
render: {color: phase, width: 1280, height: 360}
profiles: {times: [0.25, 0.5, 0.75, 1.0]}   # DIR/profiles: series.csv and t_0.250.csv ...
