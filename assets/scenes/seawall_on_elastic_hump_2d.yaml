# Seed paper Section 4.2, model 2: the seawall standing free on an elastic soil hump (a raised
# cosine 0.6 m long and 0.08 m high on the flume floor, assets/meshes/soil_hump.stl), hit by the
# dam-break surge. The hump is a Hooke solid (E = 5 MPa) in geostatic equilibrium with its weight
# at t = 0; the wall rests on it through contact (contact.hpp), the water loads both.
dimension: 2
dx: 0.01
gravity: [0, -9.81]
domain: {lo: [-0.12, -0.12], hi: [2.12, 1.5]}   # high: the splash over the wall rises above 0.6 m
materials:
  water: {density: 1000, viscosity: 1.0e-3}
  soil: {model: elastic, density: 1540, youngs_modulus: 5.0e6, poisson_ratio: 0.3}
  structure: {density: 2800}
bodies:
  - {name: seawall, kind: structure, motion: free,
     mesh: {file: ../meshes/seawall.stl, translate: [1.225, 0.08, 0]}}
  - {name: flume, kind: wall, mesh: {file: ../meshes/flume.stl}}
  # The flume's end walls raised to 1 m: the overtopping water runs up the far end and would
  # spill over its 0.4 m top (and out of the domain).
  - {name: end_raised, kind: wall, box: {lo: [2.0, 0.4], hi: [2.1, 1.0]}}
  - {name: start_raised, kind: wall, box: {lo: [-0.1, 0.4], hi: [0, 1.0]}}
  - {name: hump, kind: soil, mesh: {file: ../meshes/soil_hump.stl, translate: [1.0, 0, 0]}}
  - {name: reservoir, kind: water, box: {lo: [0, 0], hi: [0.5, 0.3]}}
time: {end: 1.5, output_interval: 0.05, cfl: 0.2}
metrics: {structure: seawall, behind: [1.375, 2.0]}
render: {color: phase, width: 1280, height: 400}
