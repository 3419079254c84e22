#!/usr/bin/env python3
"""Prints every frame of an isph run with h5py: its name, time [s] and particle count.

particles.h5 lists the frames as /frame_NNNNN, each an HDF5 external link to the file
frames/frame_NNNNN.h5 (datasets position, velocity, pressure, ... in its root, attribute time).
h5py follows such a link when a frame is opened by name, as below, but visit() and visititems()
do not follow external links: a walk of particles.h5 that way finds no frames. Iterate the root
group's names, as here, or open frames/frame_NNNNN.h5 directly (read_frame_file below).

Usage: read_frames.py RUN_DIR      (Debian: apt install python3-h5py)
"""
import pathlib
import sys

import h5py


def frames(run_dir):
    """Yields (name, time, particle count) of each frame, through particles.h5's links."""
    with h5py.File(pathlib.Path(run_dir) / "particles.h5", "r") as index:
        for name in sorted(index):  # frame_00000, frame_00001, ...
            frame = index[name]  # follows the link into frames/<name>.h5
            yield name, float(frame.attrs["time"]), frame["position"].shape[0]


def read_frame_file(run_dir, number):
    """Frame `number` read from its own file: (time, positions as an N x 3 numpy array)."""
    path = pathlib.Path(run_dir) / "frames" / f"frame_{number:05d}.h5"
    with h5py.File(path, "r") as f:
        return float(f.attrs["time"]), f["position"][()]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run_dir = sys.argv[1]
    count = 0
    for name, time, particles in frames(run_dir):
        print(f"{name}: t = {time:.6g} s, {particles} particles")
        count += 1
    if count == 0:
        sys.exit(f"{run_dir}/particles.h5 lists no frames")
    time, x = read_frame_file(run_dir, count - 1)
    print(f"frames/frame_{count - 1:05d}.h5: t = {time:.6g} s, {x.shape[0]} particles")


if __name__ == "__main__":
    main()
