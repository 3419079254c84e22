#pragma once
/// \file structures.hpp
/// The structures of a run drawn from their meshes: the meshes a run wrote at t = 0
/// (DIR/structures/body_<k>.obj) and each body's pose in a frame, fitted to its particles.
#include "geom/mesh.hpp"
#include "isph/io/frame_reader.hpp"
#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace render {

/// The mesh of scene body `body`, in metres, where it stood at t = 0.
struct BodyMesh {
  int body = 0;
  geom::TriangleMesh mesh;
};

/// Writes DIR/structures/body_<k>.obj for each mesh (what read_structure_meshes() reads).
void write_structure_meshes(const std::filesystem::path& run_dir, const std::vector<BodyMesh>& m);

/// The meshes in RUN_DIR/structures (empty when the run has none). Throws std::runtime_error
/// naming the file when one is unreadable.
std::vector<BodyMesh> read_structure_meshes(const std::filesystem::path& run_dir);

/// x_now = R x_first + t.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
};

/// The rigid motion that takes the particles of scene body `body` from frame `first` to frame
/// `now`, particles matched by id: the least-squares fit (Kabsch; a rotation about z in 2D),
/// exact for a rigid body's particles. The identity when the frames carry no ids or the body no
/// particles.
Pose body_pose(const isph::FrameData& first, const isph::FrameData& now, int body, bool planar);

} // namespace render
