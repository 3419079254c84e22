// Run output read back: what FrameWriter writes (particles.h5, particles.xmf) is what
// read_frame() returns, field by field, and the profile of a frame read back is the store's.
#include "isph/io/frame_reader.hpp"
#include "isph/io/output.hpp"
#include "isph/io/profiles.hpp"
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>

namespace {

namespace fs = std::filesystem;

TEST(Output, FrameReadBackFieldByField) {
  isph::Particles<2> P;
  for (int k = 0; k < 6; ++k)
    P.add({0.1 * k, 0.05 * k}, {1.0 * k, -1.0}, 1.0, k < 3 ? 1000.0 : 1540.0,
          k < 3 ? isph::Phase::Water : isph::Phase::ElasticSoil, static_cast<std::uint16_t>(k % 2));
  P.stress[4] << -100.0, 25.0, 25.0, -300.0; // xx, xy; yx, yy
  std::vector<double> c{0, 0.1, 0.2, 1, 1, 1};
  const fs::path dir = fs::temp_directory_path() / "isph_output_test";
  fs::remove_all(dir);
  {
    isph::FrameWriter w(dir);
    w.write(P, 0.0, c);
    w.write(P, 0.5); // no concentration given
  }
  const auto f = isph::read_frame(dir / "particles.h5", 0);
  ASSERT_EQ(f.x.size(), 6u);
  EXPECT_EQ(f.x[5][0], 0.5);
  EXPECT_EQ(f.v[2][0], 2.0);
  EXPECT_EQ(f.id[3], 3u);
  EXPECT_EQ(f.body[3], 1u);
  EXPECT_EQ(f.phase[4], static_cast<int>(isph::Phase::ElasticSoil));
  EXPECT_EQ(f.concentration, c);
  // Voigt order xx, yy, zz, xy, yz, xz (ParaView's Tensor6); zz = 0 in 2D.
  EXPECT_EQ(f.stress[4], (std::array<double, 6>{-100, -300, 0, 25, 0, 0}));
  const auto g = isph::read_frame(dir / "particles.h5", 1);
  EXPECT_TRUE(g.concentration.empty());
  EXPECT_EQ(g.time, 0.5);
  std::ifstream in(dir / "particles.xmf");
  const std::string xmf((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(xmf.find("AttributeType=\"Tensor6\""), std::string::npos);
  EXPECT_NE(xmf.find("frames/frame_00000.h5:/concentration"), std::string::npos);
  EXPECT_EQ(xmf.find("frames/frame_00001.h5:/concentration"), std::string::npos);
}

TEST(Output, ProfileOfAFrameIsTheStores) {
  isph::Particles<2> P;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j)
      P.add({(i + 0.5) * 0.05, (j + 0.5) * 0.05}, {0, 0}, 1.0, 1000.0,
            j < 3 ? isph::Phase::Soil : (j < 7 + i % 3 ? isph::Phase::Water : isph::Phase::Wall));
  const fs::path dir = fs::temp_directory_path() / "isph_output_profile";
  fs::remove_all(dir);
  {
    isph::FrameWriter w(dir);
    w.write(P, 0.0);
  }
  const auto f = isph::read_frame(dir / "particles.h5", 0);
  const auto a = isph::height_profile(P, 0.0, 1.0, 0.1, 0.05);
  const auto b = isph::height_profile(f, 0.0, 1.0, 0.1, 0.05);
  EXPECT_EQ(a.surface, b.surface);
  EXPECT_EQ(a.bed, b.bed);
  EXPECT_EQ(a.water, b.water);
  EXPECT_NEAR(a.surface[0], 0.40, 1e-12); // the bin pools columns of 7 and 8 fluid rows
  EXPECT_NEAR(a.surface[1], 0.45, 1e-12); // of 9 and 7
  EXPECT_NEAR(a.bed[3], 0.15, 1e-12);
}

} // namespace

namespace {

TEST(Output, ResumedAfterACheckpointKeepsItsFramesAndRows) {
  isph::Particles<2> P;
  for (int k = 0; k < 4; ++k)
    P.add({0.1 * k, 0.0}, {0.0, 0.0}, 1.0, 1000.0, isph::Phase::Water);
  const fs::path dir = fs::temp_directory_path() / "isph_output_resume_test";
  fs::remove_all(dir);
  std::uint64_t kept_bytes = 0;
  {
    isph::FrameWriter w(dir);
    isph::DiagnosticsLog d(dir / "diagnostics.csv");
    for (int k = 0; k < 4; ++k) {
      isph::StepStats s;
      s.step = k + 1;
      d.row(s);
      d.flush();
      if (k == 1) kept_bytes = d.bytes(); // the checkpoint after two frames
      P.x[0][0] = k;
      w.write(P, 0.1 * k);
    }
  }
  ASSERT_EQ(isph::frame_times(dir / "particles.h5").size(), 4u);
  {
    isph::FrameWriter w(dir, 2); // frames 2 and 3 came after the checkpoint
    isph::DiagnosticsLog d(dir / "diagnostics.csv", kept_bytes);
    EXPECT_EQ(w.frames(), 2);
    P.x[0][0] = 42.0;
    w.write(P, 0.25);
    isph::StepStats s;
    s.step = 7;
    d.row(s);
  }
  const auto times = isph::frame_times(dir / "particles.h5");
  ASSERT_EQ(times.size(), 3u);
  EXPECT_DOUBLE_EQ(times[2], 0.25);
  EXPECT_DOUBLE_EQ(isph::read_frame(dir / "particles.h5", 2).x[0][0], 42.0);
  EXPECT_DOUBLE_EQ(isph::read_frame(dir / "particles.h5", 1).x[0][0], 1.0);
  std::ifstream xmf(dir / "particles.xmf");
  const std::string text{std::istreambuf_iterator<char>(xmf), {}};
  EXPECT_EQ(text.find("frame_00003"), std::string::npos);
  EXPECT_NE(text.find("<Time Value=\"0.25\"/>"), std::string::npos);
  std::ifstream csv(dir / "diagnostics.csv");
  std::vector<std::string> steps;
  for (std::string line; std::getline(csv, line);)
    steps.push_back(line.substr(0, line.find(',')));
  EXPECT_EQ(steps, (std::vector<std::string>{"step", "1", "2", "7"})); // the header first
  EXPECT_THROW(isph::FrameWriter(dir, 9), std::runtime_error);         // frames it does not have
  EXPECT_THROW(isph::DiagnosticsLog(dir / "diagnostics.csv", 1u << 20), std::runtime_error);
  fs::remove_all(dir);
}

} // namespace
