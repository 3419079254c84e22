// Checkpoints (Simulation::save / restore, state_archive.hpp) and the blow-up watch
// (Simulation::check_health). A run restored from the state saved at step k and stepped on must be
// the run that was never stopped, bit for bit: the whole state of both is compared byte for byte
// after the same number of steps. The watch must stop a run on each unphysical state with a
// diagnosis that says where and what to try.
#include "isph/core/state_archive.hpp"
#include "scene_support.hpp"
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <optional>

namespace {

template <int D>
std::string state_of(const isph::Simulation<D>& sim) {
  isph::StateWriter w;
  sim.save(w);
  return w.bytes();
}

/// Steps `a` to step `stop` and saves it, steps it on to `end`; a second simulation of the same
/// scene restored from the saved state and stepped to `end` must hold the same bytes.
template <int D>
void expect_bit_for_bit(const std::string& scene, const std::vector<std::string>& overrides,
                        int stop, int end) {
  auto a = testing_support::scene_simulation<D>(scene, overrides);
  while (a->steps() < stop)
    a->step();
  const std::string saved = state_of(*a);
  while (a->steps() < end)
    a->step();

  auto b = testing_support::scene_simulation<D>(scene, overrides);
  isph::StateReader r(saved, "saved state");
  b->restore(r);
  EXPECT_TRUE(r.done());
  EXPECT_EQ(b->steps(), stop);
  while (b->steps() < end)
    b->step();
  EXPECT_EQ(b->time(), a->time());
  const std::string sa = state_of(*a), sb = state_of(*b);
  ASSERT_EQ(sa.size(), sb.size());
  std::size_t first = 0;
  while (first < sa.size() && sa[first] == sb[first])
    ++first;
  EXPECT_EQ(first, sa.size()) << "the states differ from byte " << first << " of " << sa.size();
  // The run moved between the checkpoint and the end (the comparison is not of a still state).
  EXPECT_NE(saved, sa);
}

TEST(Checkpoint, WaterRunRestoredFromAStepGoesOnBitForBit) {
  expect_bit_for_bit<2>("dam_break_2d.yaml", {"dx=0.004"}, 23, 70);
}

TEST(Checkpoint, SoilAndFreeStructureRunRestoredGoesOnBitForBit) {
  // Bingham soil, suspension layer, a free seawall on it: the rigid body's pose and load, the
  // neighbour lists' build positions and the Morton reordering all carry over.
  expect_bit_for_bit<2>("seawall_on_soil_2d.yaml", {"dx=0.02"}, 31, 90);
}

TEST(Checkpoint, ElasticSoilRunRestoredGoesOnBitForBit) {
  expect_bit_for_bit<2>("seawall_on_elastic_hump_2d.yaml", {"dx=0.02"}, 7, 25);
}

TEST(Checkpoint, StateOfAnotherSceneOrTruncatedIsRefused) {
  auto water = testing_support::scene_simulation<2>("dam_break_2d.yaml", {"dx=0.004"});
  water->step();
  const std::string saved = state_of(*water);
  auto other = testing_support::scene_simulation<2>("seawall_on_soil_2d.yaml", {"dx=0.02"});
  isph::StateReader r(saved, "ck");
  try {
    other->restore(r);
    FAIL() << "restored a state of another particle count";
  } catch (const isph::StateError& e) {
    EXPECT_NE(std::string(e.what()).find("particle count"), std::string::npos) << e.what();
  }
  const std::string cut = saved.substr(0, saved.size() / 2);
  isph::StateReader half(cut, "ck");
  auto same = testing_support::scene_simulation<2>("dam_break_2d.yaml", {"dx=0.004"});
  EXPECT_THROW(same->restore(half), isph::StateError);
}

TEST(Checkpoint, FileIsCheckedWhole) {
  const auto dir = std::filesystem::temp_directory_path() / "isph_checkpoint_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "checkpoint.isph";
  const std::string payload(1000, 'x');
  isph::write_state_file(file, payload);
  EXPECT_EQ(isph::read_state_file(file), payload);
  EXPECT_FALSE(std::filesystem::exists(dir / "checkpoint.isph.tmp"));
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto write = [&](const std::string& b) { std::ofstream(file, std::ios::binary) << b; };
  const auto message = [&] {
    try {
      isph::read_state_file(file);
    } catch (const isph::StateError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string flipped = bytes;
  flipped[flipped.size() - 10] ^= 1;
  write(flipped);
  EXPECT_NE(message().find("checksum"), std::string::npos) << message();
  write(bytes.substr(0, bytes.size() - 1));
  EXPECT_NE(message().find("truncated"), std::string::npos) << message();
  write("dimension: 2\n");
  EXPECT_NE(message().find("not an isph checkpoint"), std::string::npos) << message();
  std::filesystem::remove_all(dir);
}

/// The BlowUp message of the first 300 steps of `sim` after `spoil` changed it; "" if none.
template <int D, class Spoil>
std::string blow_up(isph::Simulation<D>& sim, Spoil spoil) {
  spoil(sim.particles());
  try {
    for (int k = 0; k < 300; ++k)
      sim.step();
  } catch (const isph::BlowUp& e) {
    return e.what();
  }
  return "";
}

std::size_t first_water(const isph::Particles<2>& P) {
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == isph::Phase::Water) return i;
  return 0;
}

TEST(BlowUpWatch, NaNStopsTheRunNamingTheParticle) {
  auto sim = testing_support::scene_simulation<2>("dam_break_2d.yaml", {"dx=0.004"});
  const auto m = blow_up(*sim, [](isph::Particles<2>& P) {
    P.v[first_water(P)][0] = std::numeric_limits<double>::quiet_NaN();
  });
  EXPECT_NE(m.find("NaN or Inf"), std::string::npos) << m;
  EXPECT_NE(m.find("step 1, t = "), std::string::npos) << m;
  EXPECT_NE(m.find("lower time.cfl"), std::string::npos) << m;
  // The NaN spreads to the neighbours within the step: any of them may be named.
  EXPECT_NE(m.find("particle id "), std::string::npos) << m;
}

// The diagnosis of dam_break_2d.yaml (dx = 0.004) with its first water particle moved to x (where
// given) and set going at v, and that particle's id.
std::pair<std::string, std::uint32_t> spoil_one(std::optional<isph::Vec<2>> x, isph::Vec<2> v) {
  auto sim = testing_support::scene_simulation<2>("dam_break_2d.yaml", {"dx=0.004"});
  std::uint32_t id = 0;
  const auto m = blow_up(*sim, [&](isph::Particles<2>& P) {
    const std::size_t i = first_water(P);
    id = P.id[i];
    if (x) P.x[i] = *x;
    P.v[i] = v;
  });
  return {m, id};
}

// Out of a side of the domain (through a wall, or a domain too small) is a blow-up; out of the
// open top, removal (Removal.*). Above the tank, just inside the domain's right side, moving out.
TEST(BlowUpWatch, ParticleLeavingTheDomainIsNamed) {
  const auto [m, id] = spoil_one(isph::Vec<2>(0.4671, 0.6), {2.0, 0.0});
  EXPECT_NE(m.find("left the domain"), std::string::npos) << m;
  EXPECT_NE(m.find(fmt::format("particle id {} ", id)), std::string::npos) << m;
}

// A fluid particle faster than time.speed_limit (5) times sqrt(v0^2 + 2 g H), here 1.56 m/s
// (a fall from the top row of the column, 0.112 m up, to the domain's floor 0.01 m below the
// tank's).
TEST(BlowUpWatch, FluidFasterThanAFallCouldMakeIt) {
  const auto [m, id] = spoil_one(std::nullopt, {300.0, 0.0});
  EXPECT_NE(m.find("faster than time.speed_limit = 5 times 1.56 m/s"), std::string::npos) << m;
  EXPECT_NE(m.find(fmt::format("particle id {} ", id)), std::string::npos) << m;
}

TEST(BlowUpWatch, PressureSolverNotConverging) {
  auto sim = testing_support::scene_simulation<2>(
      "dam_break_2d.yaml",
      {"dx=0.004", "pressure.preconditioner=jacobi", "pressure.max_iterations=2"});
  const auto m = blow_up(*sim, [](isph::Particles<2>&) {});
  EXPECT_NE(m.find("pressure Poisson equation not converging"), std::string::npos) << m;
  EXPECT_NE(m.find("pressure.solver: cholmod"), std::string::npos) << m;
}

TEST(BlowUpWatch, TimeStepBelowItsFloor) {
  // Gravity allows 0.05 sqrt(h / g) = 1.0e-3 s, above the floor; the surge's speed soon
  // brings the CFL step 0.2 h / |v| under it.
  auto sim =
      testing_support::scene_simulation<2>("dam_break_2d.yaml", {"dx=0.004", "time.dt_min=9e-4"});
  const auto m = blow_up(*sim, [](isph::Particles<2>&) {});
  EXPECT_NE(m.find("time step fell below time.dt_min"), std::string::npos) << m;
}

} // namespace
