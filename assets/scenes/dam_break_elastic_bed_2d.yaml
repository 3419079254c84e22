# A dam break over an elastic soil bed (materials.soil.model: elastic, coupled both ways with the
# water): a water column 0.3 m x 0.3 m released over a 0.1 m layer of soft soil (E = 1 MPa) in a
# 1 m flume. The soil starts in equilibrium with its weight and the water at rest on it
# (initial_stress: geostatic); the step is limited to coupling.cfl h / c_p (c_p = 29.6 m/s here).
dimension: 2
dx: 0.01
domain: {lo: [-0.05, -0.05], hi: [1.05, 1.6]}   # high: the surge runs up the far wall above 0.9 m
materials:
  water: {density: 1000, viscosity: 1.0e-3}
  soil: {model: elastic, density: 1540, youngs_modulus: 1.0e6, poisson_ratio: 0.3,
         initial_stress: geostatic}
bodies:
  - {name: flume, kind: container, inner: {lo: [0, 0], hi: [1.0, 0.9]}, open_top: true}
  - {name: bed, kind: soil, box: {lo: [0, 0], hi: [1.0, 0.1]}}
  - {name: column, kind: water, box: {lo: [0, 0.1], hi: [0.3, 0.4]}}
time: {end: 1.0, output_interval: 0.05}
coupling: {cfl: 1.0}
render: {color: phase, width: 1280, height: 960}
