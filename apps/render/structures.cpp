#include "structures.hpp"
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <string>

namespace render {

namespace fs = std::filesystem;

void write_structure_meshes(const fs::path& run_dir, const std::vector<BodyMesh>& meshes) {
  if (meshes.empty()) return;
  fs::create_directories(run_dir / "structures");
  for (const auto& m : meshes)
    geom::write_obj(run_dir / "structures" / fmt::format("body_{}.obj", m.body), m.mesh,
                    fmt::format("isph structure, scene body {}, as seeded at t = 0 [m]", m.body));
}

std::vector<BodyMesh> read_structure_meshes(const fs::path& run_dir) {
  std::vector<BodyMesh> out;
  const fs::path dir = run_dir / "structures";
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("body_", 0) != 0 || e.path().extension() != ".obj") continue;
    BodyMesh m;
    try {
      m.body = std::stoi(name.substr(5));
      m.mesh = geom::load_mesh(e.path());
    } catch (const std::exception& err) {
      throw std::runtime_error(fmt::format("{}: {}", e.path().string(), err.what()));
    }
    out.push_back(std::move(m));
  }
  std::sort(out.begin(), out.end(),
            [](const BodyMesh& a, const BodyMesh& b) { return a.body < b.body; });
  return out;
}

Pose body_pose(const isph::FrameData& first, const isph::FrameData& now, int body, bool planar) {
  Pose pose;
  if (first.id.empty() || now.id.empty() || first.body.empty()) return pose;
  std::uint32_t top = 0;
  for (const auto id : first.id)
    top = std::max(top, id);
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::vector<std::size_t> start(std::size_t(top) + 1, none);
  for (std::size_t i = 0; i < first.id.size(); ++i)
    if (first.body[i] == body) start[first.id[i]] = i;
  std::vector<Eigen::Vector3d> a, b;
  for (std::size_t j = 0; j < now.id.size(); ++j) {
    if (now.id[j] > top || start[now.id[j]] == none) continue;
    const auto& p = first.x[start[now.id[j]]];
    a.emplace_back(p[0], p[1], p[2]);
    b.emplace_back(now.x[j][0], now.x[j][1], now.x[j][2]);
  }
  if (a.empty()) return pose;
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < a.size(); ++k)
    ca += a[k], cb += b[k];
  ca /= double(a.size());
  cb /= double(b.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero(); // cross-covariance sum (a - ca)(b - cb)^T
  for (std::size_t k = 0; k < a.size(); ++k)
    H += (a[k] - ca) * (b[k] - cb).transpose();
  if (planar) {
    const double angle = std::atan2(H(0, 1) - H(1, 0), H(0, 0) + H(1, 1));
    pose.R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  } else {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
    pose.R = svd.matrixV() * d * svd.matrixU().transpose();
  }
  pose.t = cb - pose.R * ca;
  return pose;
}

} // namespace render
