#!/bin/sh
# Regenerates the README's images in renders/readme/ with `isph run` and `isph render` (about 10
# minutes on 2 cores, half of it the 3D run): the 2D Louvain erosional dam break at t = 0.25, 0.5,
# 0.75 and 1 s (phases, with the free surface, the bed and the initial bed drawn over them), the
# free seawall on the Bingham bed (seed paper model 1) at t = 0.5 and 1.5 s (speed), its mesh at
# its pose, and the same in 3D (the water's and the bed's surfaces, phase colours). The
# cameras are the automatic ones (the flume up to the top of the flow).
# Run from the repository root after building: ./scripts/readme-images.sh
set -eu
ISPH=${ISPH:-./build/apps/isph}
"$ISPH" run assets/scenes/louvain_2d.yaml --out runs/readme/louvain_2d --set render.enabled=false --quiet
"$ISPH" render runs/readme/louvain_2d --frames 5:20:5 --size 1280x240 --out renders/readme/louvain_2d
"$ISPH" run assets/scenes/seawall_on_soil_2d.yaml --out runs/readme/seawall_on_soil_2d \
  --set render.enabled=false --quiet
"$ISPH" render runs/readme/seawall_on_soil_2d --frames 10:30:20 --color velocity --profiles \
  --size 1280x400 --out renders/readme/seawall_on_soil_2d
"$ISPH" run assets/scenes/seawall_on_soil_3d.yaml --out runs/readme/seawall_on_soil_3d \
  --set render.enabled=false --quiet
"$ISPH" render runs/readme/seawall_on_soil_3d --frames 10:30:20 --size 1280x480 \
  --out renders/readme/seawall_on_soil_3d
ls -l renders/readme/*/*.png
