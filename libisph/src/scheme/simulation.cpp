#include "isph/scheme/simulation.hpp"
#include "isph/bodies/contact.hpp"
#include "isph/core/operators.hpp"
#include "isph/core/ordered_sum.hpp"
#include "isph/core/seconds_since.hpp"
#include "isph/pressure/water_load.hpp"
#include "isph/scheme/particle_shifting.hpp"
#include "isph/soil/bingham.hpp"
#include "isph/soil/suspension.hpp"
#include "isph/viscosity/implicit_viscosity.hpp"
#include "isph/viscosity/viscosity.hpp"
#include "isph/waves/damping_zone.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

namespace isph {

template <int D>
Simulation<D>::Simulation(const SimulationConfig& cfg, Particles<D> particles, MPI_Comm comm)
    : cfg_(cfg), kernel_(cfg.kernel, D, cfg.h()), particles_(std::move(particles)),
      ppe_(cfg.pressure), lattice_sum_(lattice_kernel_sum(kernel_, cfg.dx)),
      half_space_(kernel_, cfg.dx) {
  validate(cfg_);
  if (cfg_.dim != D)
    throw ConfigError(fmt::format("simulation built for {}D, scene is {}D", D, cfg_.dim));
  for (int a = 0; a < D; ++a) {
    domain_.lo[a] = cfg_.domain_lo[a];
    domain_.hi[a] = cfg_.domain_hi[a];
    domain_.periodic[a] = cfg_.periodic[a];
    gravity_[a] = cfg_.gravity[a];
  }
  ppe_.set_gravity(gravity_);
  int ranks = 1;
  if (comm != MPI_COMM_NULL) MPI_Comm_size(comm, &ranks);
  // The ghost layer's skin is h: a migration every h / 2 of the fastest particle's travel.
  if (ranks > 1)
    ranks_ = std::make_unique<DistributedParticles<D>>(comm, kernel_.support(), 4.0 * kernel_.h());
  for (auto& x : particles_.x)
    domain_.wrap(x);
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (particles_.phase[i] == Phase::Water)
      particles_.mu[i] = cfg_.water.viscosity;
    else if (particles_.phase[i] == Phase::Soil)
      particles_.mu[i] = cfg_.soil.viscosity;
  const auto has = [&](Phase ph) {
    const bool here =
        std::find(particles_.phase.begin(), particles_.phase.end(), ph) != particles_.phase.end();
    return ranks_ ? ranks_->any(here) : here;
  };
  has_soil_ = has(Phase::Soil);
  rigid_ = RigidBodies<D>(ranks_ ? everyones(comm, free_body_particles()) : particles_,
                          cfg_.free_bodies, cfg_.structure.density, cfg_.dx);
  rigid_.distribute(ranks_.get());
  prescribed_ = PrescribedBodies<D>(particles_, cfg_.prescribed);
  check_prescribed();
  coupled_ = has(Phase::Water) && (has(Phase::ElasticSoil) || !rigid_.empty());
  // A free body or the elastic soil moves by the pressure integrated over its surface, which the
  // density criterion does not bound: their projection is solved ten times tighter (docs/method.md,
  // "The PPE's stopping criterion").
  if (coupled_) ppe_.set_density_error(0.1 * cfg_.pressure.density_error);
  interface_.present = has(Phase::Water) && has_soil_;
  implicit_viscosity_ = cfg_.viscosity.solve == ViscousSolve::Implicit ||
                        (cfg_.viscosity.solve == ViscousSolve::Auto && has_soil_);
  scheme_ = {implicit_viscosity_ ? &Simulation::predict_implicit : &Simulation::predict_explicit,
             coupled_ ? &Simulation::coupled_projection : &Simulation::plain_projection,
             coupled_ ? &Simulation::commit_coupled_solids : &Simulation::move_solids_alone};
  interface_.water_density = cfg_.water.density;
  if (ranks_) {
    check_distributable();
    migrate();
    ppe_.distribute(ranks_.get());
  }
  free_fall_speed_ = free_fall_speed();
  interface_.soil_density = cfg_.soil.density;
  // Over several ranks every rank holds the whole solid, built from every rank's share of it.
  const Particles<D> solid_members =
      ranks_ ? everyones(comm,
                         ElasticSolid<D>::members(particles_, owned(), domain_, kernel_.support()))
             : Particles<D>();
  solid_ = ElasticSolid<D>(ranks_ ? solid_members : particles_, kernel_, domain_,
                           {cfg_.soil.elastic, cfg_.soil.density});
  solid_.distribute(ranks_.get());
  update_neighbours();
  const InitialStress start = cfg_.soil.elastic.initial_stress;
  if (start != InitialStress::None && solid_.solid_count() > 0)
    solid_.prestress_geostatic(
        particles_, gravity_, cfg_.dx,
        coupled_ && start == InitialStress::Geostatic ? rest_load() : std::vector<Vec<D>>{});
}

template <int D>
double Simulation<D>::free_fall_speed() const {
  const auto& P = particles_;
  const int up = cfg_.vertical_axis();
  const double g = gravity_.norm();
  const bool high = cfg_.up_is_high();
  double v0 = 0.0, fall = 0.0;
  for (std::size_t i = 0; i < owned(); ++i) {
    if (!is_fluid(P.phase[i])) continue;
    v0 = std::max(v0, P.v[i].norm());
    // The most the fluid at i can fall: to the domain's side gravity points to.
    fall = std::max(fall, high ? P.x[i][up] - domain_.lo[up] : domain_.hi[up] - P.x[i][up]);
  }
  v0 = max_over_ranks(v0);
  fall = max_over_ranks(fall);
  // A moving wall drives the water as fast as it moves.
  return std::sqrt(v0 * v0 + 2.0 * g * fall) + prescribed_.fastest(cfg_.time.end);
}

template <int D>
Particles<D> Simulation<D>::free_body_particles() const {
  const auto& P = particles_;
  std::vector<std::uint32_t> slots;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == Phase::Structure && on_free_body(i))
      slots.push_back(static_cast<std::uint32_t>(i));
  return P.gather(slots);
}

template <int D>
std::vector<Vec<D>> Simulation<D>::rest_load() {
  auto& P = particles_;
  const std::size_t n = P.size();
  const SphContext<D> c = context();
  // The projection of water at rest: v* = v + g dt (the pressure does not depend on dt then).
  const double dt = cfg_.time.dt_max;
  std::vector<Vec<D>> v_star(P.v);
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(P.phase[i])) v_star[i] += dt * gravity_;
  density_and_free_surface(c);
  ppe_.solve(c, v_star, dt);
  std::vector<Vec<D>> load(n, Vec<D>::Zero());
  for (std::size_t i = 0; i < n; ++i)
    if (P.phase[i] == Phase::ElasticSoil) load[i] = water_load(c, i) / P.m[i];
  return load;
}

template <int D>
void Simulation<D>::density_and_free_surface(const SphContext<D>& c) {
  auto& P = particles_;
  const double beta = cfg_.pressure.surface_threshold;
  if (!rigid_.empty()) {
    suction_.resize(P.size());
    ppe_.keep_suction(&suction_);
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!is_fluid(P.phase[i])) continue;
    // Eq. 27 with several materials: rho0_i times the number density, over a full support's.
    // It sees every wall, dry or not: a dry wall is still there, and leaving it out would turn
    // the PPE's density-invariance term into suction along it.
    double number = c.volume(i) * c.kernel.W(0.0);
    c.for_each_pair(i, [&](const Pair<D>& q) { number += c.volume(q.j) * q.W; });
    P.rho[i] = P.rho0[i] * number / c.full_support_sum;
    const bool surface = number / c.full_support_sum < beta;
    P.pressure_condition[i] = surface ? PressureCondition::FreeSurface : PressureCondition::Solved;
    if (rigid_.empty()) continue;
    suction_[i] = 0;
    if (surface) continue;
    // Fluid pinched between a free body and another boundary, in a gap narrower than 1.8 dx
    // (the sum of its distances to the nearest particle of each), holds less than one particle
    // layer: its pressure is not resolved there, and it is held at p = 0, as under a body sealed
    // on the floor (docs/method.md, "Rules beside free bodies").
    double to_body = 1e300, to_other = 1e300;
    int body = -1;
    c.for_each_pair(i, [&](const Pair<D>& q) {
      if (is_fluid(P.phase[q.j])) return;
      const int b = rigid_.body_of(q.j);
      if (b >= 0 && (body < 0 || b == body)) {
        body = b;
        to_body = std::min(to_body, q.r);
      } else {
        to_other = std::min(to_other, q.r);
      }
    });
    if (to_body + to_other < 1.8 * cfg_.dx) P.pressure_condition[i] = PressureCondition::NarrowGap;
    // Beside a free body the soil keeps its suction, so that it follows a tilting slab up; the
    // water does not, or it is pulled into a box moving through it (docs/method.md, "Rules beside
    // free bodies").
    suction_[i] = body >= 0 && P.phase[i] == Phase::Soil;
  }
}

template <int D>
void Simulation<D>::update_neighbours() {
  if (neighbours_.current(particles_.x)) return;
  travel_ += travel_since_build();
  build_neighbours(particles_.x);
}

template <int D>
std::vector<std::uint8_t> Simulation<D>::movers() const {
  const auto& P = particles_;
  std::vector<std::uint8_t> m(P.size());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < P.size(); ++i)
    m[i] = is_fluid(P.phase[i]) || P.phase[i] == Phase::ElasticSoil || on_free_body(i) ||
           prescribed_.carries(P.body[i]);
  return m;
}

template <int D>
bool Simulation<D>::on_free_body(std::size_t i) const {
  const auto& bodies = cfg_.free_bodies;
  return std::find(bodies.begin(), bodies.end(), particles_.body[i]) != bodies.end();
}

template <int D>
double Simulation<D>::travel_since_build() const {
  const auto& P = particles_;
  const auto& built = neighbours_.built_at();
  if (built.size() != P.size() || dormant_ == 0) return 0.0;
  // Only what is not dormant moves; the dormant tail is fixed walls.
  const std::size_t active = P.size() - dormant_;
  double most = 0.0;
#pragma omp parallel for reduction(max : most) schedule(static)
  for (std::size_t i = 0; i < active; ++i)
    most = std::max(most, domain_.separation(P.x[i], built[i]).norm());
  return most;
}

template <int D>
double Simulation<D>::wake_distance() const {
  return cfg_.neighbours.reorder_every * cfg_.time.cfl * kernel_.h();
}

template <int D>
std::vector<std::uint32_t> Simulation<D>::wet_first_order() {
  auto order = NeighbourList<D>::morton_order(particles_.x, domain_, kernel_.support());
  dormant_ = 0;
  if (ranks_) return order; // over ranks every particle takes part (docs/performance.md)
  // Fixed walls and structures with nothing that moves (water, soil, a free body) within the
  // kernel's support and the distance the fluid may travel before the next partition take no part
  // in the step: they go last, with no pairs and no PPE row, until the fluid comes near.
  const std::vector<std::uint8_t> moving = movers();
  const std::vector<std::uint8_t> far = NeighbourList<D>::none_within(
      particles_.x, moving, domain_, kernel_.support() + wake_distance());
  const auto part = std::stable_partition(order.begin(), order.end(),
                                          [&](std::uint32_t i) { return moving[i] || !far[i]; });
  dormant_ = static_cast<std::size_t>(order.end() - part);
  return order;
}

template <int D>
void Simulation<D>::build_neighbours(const std::vector<Vec<D>>& x) {
  // Fixed boundary particles' pairs among themselves are read by no operator (the walls' rows,
  // normals and velocities look at the fluid; contact at a free body's particles): left out,
  // they were most of the 3D lists (walls are 68 % of the 3D dam break's particles).
  const auto& P = particles_;
  boundary_.resize(P.size());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < P.size(); ++i)
    boundary_[i] = is_fluid(P.phase[i]) ? 0 : on_free_body(i) ? 2 : 1;
  neighbours_.build(x, domain_, kernel_, &boundary_, P.size() - dormant_);
}

template <int D>
void Simulation<D>::reorder_if_due() {
  const int every = cfg_.neighbours.reorder_every;
  if (every <= 0) return;
  // Counted in steps, not in list rebuilds: a measurement between steps (probes, body loads)
  // rebuilds the lists too, and must not move the renumbering. Early when the fluid has travelled
  // the distance that keeps the dormant walls out of its reach.
  if (steps_since_reorder_ < every && travel_ + travel_since_build() < wake_distance()) {
    ++steps_since_reorder_;
    return;
  }
  particles_.permute(wet_first_order());
  steps_since_reorder_ = 0;
  travel_ = 0.0;
  build_neighbours(particles_.x);
}

template <int D>
void Simulation<D>::save(StateWriter& w) const {
  std::vector<Vec<D>> built = neighbours_.built_at();
  const Particles<D> gathered =
      ranks_ ? on_root(ranks_->comm(), particles_, owned(), &built) : Particles<D>();
  const Particles<D>& P = ranks_ ? gathered : particles_;
  w.section("simulation");
  w.value(D);
  w.value<std::uint64_t>(P.size());
  w.value(time_), w.value(steps_), w.value(steps_since_reorder_);
  w.value<std::uint64_t>(dormant_), w.value(travel_);
  w.value<std::uint64_t>(removed_), w.value(removed_mass_);
  P.for_each_field([&](const auto& field) { w.array(field); });
  w.array(built);
  solid_.save(w);
  rigid_.save(w);
  ppe_.save(w);
}

template <int D>
void Simulation<D>::restore(StateReader& r) {
  r.expect("simulation");
  if (r.value<int>() != D) throw StateError(r.fmt("saved from a run of another dimension"));
  const std::size_t seeded = ranks_ ? static_cast<std::size_t>(ranks_->total()) : particles_.size();
  const auto n = r.value<std::uint64_t>();
  r.value(time_), r.value(steps_), r.value(steps_since_reorder_);
  dormant_ = ranks_ ? 0 : r.value<std::uint64_t>();
  if (ranks_) r.value<std::uint64_t>();
  r.value(travel_);
  removed_ = r.value<std::uint64_t>();
  r.value(removed_mass_);
  if (n + removed_ != seeded)
    throw StateError(r.fmt(fmt::format("saved with another particle count than the scene's {}: "
                                       "not a checkpoint of this scene",
                                       seeded)));
  Particles<D> saved;
  saved.for_each_field([&](auto& field) { r.array(field, n, "a particle field"); });
  std::vector<Vec<D>> built;
  r.array(built, n, "the neighbour lists' positions");
  if (ranks_) {
    restore_owned(saved);
  } else {
    particles_ = std::move(saved);
    // The lists as they were: where they were built decides whether the next step rebuilds them
    // (and so when the next Morton reorder comes), as in the saved run.
    build_neighbours(built);
  }
  solid_.restore(r);
  rigid_.restore(r);
  ppe_.restore(r, particles_.id);
}

template <int D>
void Simulation<D>::restore_owned(const Particles<D>& saved) {
  // Each rank takes the saved state of the particles it owns, which then go to the ranks whose
  // regions hold them (a partition anew, on any rank count).
  // The scene's particles the run removed (remove_escaped) are not in it.
  const std::vector<std::uint32_t> slot = slots_by_id(saved);
  std::vector<std::uint32_t> mine, kept;
  for (std::size_t i = 0; i < owned(); ++i) {
    const std::uint32_t id = particles_.id[i];
    if (id >= slot.size() || slot[id] == kAbsentSlot) continue;
    mine.push_back(slot[id]);
    kept.push_back(static_cast<std::uint32_t>(i));
  }
  ranks_->keep_owned(particles_, kept);
  particles_ = saved.gather(mine);
  migrate();
  build_neighbours(particles_.x);
}

template <int D>
double Simulation<D>::choose_dt(const std::vector<Vec<D>>& acc, double dt_cap) const {
  const auto& P = particles_;
  double vmax = 0.0, amax = 0.0, numax = 0.0;
  const std::size_t n = owned();
#pragma omp parallel for reduction(max : vmax, amax, numax) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid(P.phase[i])) continue;
    vmax = std::max(vmax, P.v[i].norm());
    amax = std::max(amax, acc[i].norm());
    if (!implicit_viscosity_) numax = std::max(numax, (P.mu[i] + P.mu_t[i]) / P.rho0[i]);
  }
  vmax = max_over_ranks(vmax), amax = max_over_ranks(amax), numax = max_over_ranks(numax);
  const double h = kernel_.h();
  const auto& t = cfg_.time;
  double dt = t.dt_max;
  if (vmax > 0.0) dt = std::min(dt, t.cfl * h / vmax);
  if (amax > 0.0) dt = std::min(dt, t.force * std::sqrt(h / amax));
  if (numax > 0.0) dt = std::min(dt, t.viscous * h * h / numax);
  // With elastic soil the step must resolve the soil's surface rows, whose own period is about
  // 2 pi dx / c_p, since the load is held over the step (docs/method.md, "Elastic soil and
  // water").
  if (coupled_ && solid_.solid_count() > 0)
    dt = std::min(dt, cfg_.coupling.cfl * h / solid_.material().wave_speed());
  if (!rigid_.empty()) dt = std::min(dt, contact_dt());
  // Land on dt_cap (an output time) in equal steps, as many as the limit asks: the step then
  // changes by a step's share at most, never abruptly before an output. The projection divides
  // by dt (the wall rows' target, the density term by dt^2), and a step cut short to land on a
  // frame kicked still water: in a 3D tank two steps of 0.66 dt started 7 mm/s a step at its
  // edges' water line (docs/method.md, "The step's length").
  return dt_cap / std::ceil(dt_cap / dt * (1.0 - 1e-12));
}

template <int D>
double Simulation<D>::coupling_tolerance(double dt) const {
  const double g = gravity_.norm();
  return cfg_.coupling.tolerance * (g > 0.0 ? g : 9.81) * dt;
}

template <int D>
double Simulation<D>::contact_dt() const {
  const double g = gravity_.norm();
  const double dt = cfg_.time.dt_max;
  return g > 0.0 ? std::min(dt, cfg_.time.force * std::sqrt(kernel_.h() / g)) : dt;
}

template <int D>
StepStats Simulation<D>::step(double dt_cap) {
  if (!(dt_cap > 0.0))
    throw std::invalid_argument(fmt::format("Simulation::step: dt_cap = {:g} s at t = {:g} s; a "
                                            "step must go forward in time",
                                            dt_cap, time_));
  const auto t0 = std::chrono::steady_clock::now();
  StepStats s;
  find_neighbours();
  s.neighbour_seconds = seconds_since(t0);
  if (interface_.present) locate_interface(context(), half_space_, interface_, ranks_.get());
  const SphContext<D> c = context();
  const WallVelocities<D> wall_v = viscosities(c);
  const bool log_law = cfg_.turbulence.enabled && cfg_.turbulence.wall_function;
  double dt = 0.0;
  std::vector<Vec<D>> v_star = (this->*scheme_.predict)(c, wall_v, log_law, dt_cap, dt, s);
  const std::vector<Vec<D>> held = held_forces(c, wall_v.no_slip, log_law);
  project(c, v_star, held, dt, s);
  correct_and_move(c, v_star, dt);
  move_solids(held, dt, s);
  time_ += dt;
  ++steps_;
  s.step = steps_;
  s.time = time_;
  s.dt = dt;
  const bool migrated = remove_escaped();
  summarise(s);
  check_health(s);
  if (!migrated) synchronise_ranks(); // timed with the step (the ghosts' refresh or a migration)
  s.wall_seconds = seconds_since(t0);
  s.other_seconds = s.wall_seconds - s.neighbour_seconds - s.ppe.assemble_seconds -
                    s.ppe.solve_seconds - s.viscous.seconds;
  return s;
}

template <int D>
void Simulation<D>::find_neighbours() {
  if (!ranks_) reorder_if_due(); // over ranks, at each migration
  update_neighbours();
  rigid_.locate(particles_);
  prescribed_.locate(particles_);
}

template <int D>
WallVelocities<D> Simulation<D>::viscosities(const SphContext<D>& c) {
  auto& P = particles_;
  WallVelocities<D> wall_v = wall_velocities(c);
  share(wall_v.slip), share(wall_v.no_slip);
  water_viscosity(c, wall_v.slip, cfg_.water, cfg_.turbulence);
  if (has_soil_) soil_viscosity(c, wall_v.no_slip, cfg_.soil);
  if (interface_.present && cfg_.suspension.enabled)
    suspension_viscosity(c, wall_v.no_slip, interface_, cfg_);
  share(P.mu), share(P.mu_t);
  return wall_v;
}

template <int D>
std::vector<Vec<D>> Simulation<D>::predict_explicit(const SphContext<D>& c,
                                                    const WallVelocities<D>& wall_v, bool log_law,
                                                    double dt_cap, double& dt, StepStats&) {
  auto& P = particles_;
  const std::size_t n = P.size();
  std::vector<Vec<D>> acc(n, Vec<D>::Zero());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(P.phase[i]))
      acc[i] = viscous_acceleration(c, wall_v.no_slip, i, log_law, cfg_.dx) + gravity_;
  dt = choose_dt(acc, dt_cap);
  std::vector<Vec<D>> v_star = P.v;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(P.phase[i])) v_star[i] += dt * acc[i];
  share(v_star);
  return v_star;
}

template <int D>
std::vector<Vec<D>> Simulation<D>::predict_implicit(const SphContext<D>& c,
                                                    const WallVelocities<D>&, bool log_law,
                                                    double dt_cap, double& dt, StepStats& s) {
  auto& P = particles_;
  const std::size_t n = P.size();
  std::vector<Vec<D>> acc(n, Vec<D>::Zero());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(P.phase[i])) acc[i] = gravity_;
  dt = choose_dt(acc, dt_cap);
  std::vector<Vec<D>> v_star;
  s.viscous =
      implicit_predictor(c, gravity_, dt, log_law, cfg_.dx, cfg_.viscosity, v_star, ranks_.get());
  share(v_star);
  return v_star;
}

template <int D>
void Simulation<D>::project(const SphContext<D>& c, std::vector<Vec<D>>& v_star,
                            const std::vector<Vec<D>>& held, double dt, StepStats& s) {
  // The moving walls at the step's end: the wall rows stop the water relative to them as they
  // will be, which carries their acceleration (docs/method.md, "Walls that move").
  prescribed_.velocity(time_ + dt, v_star);
  density_and_free_surface(c);
  share(particles_.pressure_condition);
  if (!rigid_.empty()) share(suction_);
  (this->*scheme_.project)(c, v_star, held, dt, s);
}

template <int D>
void Simulation<D>::plain_projection(const SphContext<D>& c, std::vector<Vec<D>>& v_star,
                                     const std::vector<Vec<D>>&, double dt, StepStats& s) {
  s.ppe = ppe_.solve(c, v_star, dt);
}

template <int D>
void Simulation<D>::correct_and_move(const SphContext<D>& c, const std::vector<Vec<D>>& v_star,
                                     double dt) {
  auto& P = particles_;
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(P.phase[i])) P.v[i] = v_star[i] + pressure_step(c, i, dt);
  damp(cfg_.damping, P, n, dt); // the sponges at a flume's end
  // Shifting (from the distribution at x_n, with this step's free surface) rides on the move.
  const std::vector<Vec<D>> shift = cfg_.shifting.enabled
                                        ? particle_shift(c, cfg_.shifting, cfg_.dx, dt)
                                        : std::vector<Vec<D>>(n, Vec<D>::Zero());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid(P.phase[i])) continue;
    P.x[i] += dt * P.v[i] + shift[i];
    domain_.wrap(P.x[i]);
  }
}

template <int D>
void Simulation<D>::move_solids(const std::vector<Vec<D>>& held, double dt, StepStats& s) {
  (this->*scheme_.move_solids)(held, dt, s);
  rigid_.commit(particles_);
  prescribed_.place(particles_, time_ + dt);
}

template <int D>
void Simulation<D>::move_solids_alone(const std::vector<Vec<D>>& held, double dt, StepStats& s) {
  auto& P = particles_;
  s.solid_substeps = solid_.advance(P, gravity_, dt);
  rigid_.predict(P, gravity_, dt);
  rigid_.respond(P, gravity_, held, dt);
}

template <int D>
void Simulation<D>::commit_coupled_solids(const std::vector<Vec<D>>&, double, StepStats&) {
  solid_.commit(particles_);
}

template <int D>
void Simulation<D>::summarise(StepStats& s) const {
  const auto& P = particles_;
  const std::size_t own = owned();
  // Kinetic energy, fluid mass, soil mass, soil particles, in an order of any thread count's.
  const Eigen::Vector4d sums = ordered_sum(own, Eigen::Vector4d::Zero().eval(), [&](std::size_t i) {
    const bool soil = P.phase[i] == Phase::Soil || P.phase[i] == Phase::ElasticSoil;
    const bool fluid = is_fluid(P.phase[i]);
    return Eigen::Vector4d(fluid ? 0.5 * P.m[i] * P.v[i].squaredNorm() : 0.0, fluid ? P.m[i] : 0.0,
                           soil ? P.m[i] : 0.0, soil ? 1.0 : 0.0);
  });
  double vmax = 0.0;
#pragma omp parallel for reduction(max : vmax) schedule(static)
  for (std::size_t i = 0; i < own; ++i)
    if (is_fluid(P.phase[i])) vmax = std::max(vmax, P.v[i].norm());
  s.particles = static_cast<std::size_t>(sum_over_ranks(static_cast<double>(own)));
  s.dormant = dormant_;
  s.max_speed = max_over_ranks(vmax);
  s.kinetic_energy = sum_over_ranks(sums[0]);
  s.total_mass = sum_over_ranks(sums[1]);
  s.soil_mass = sum_over_ranks(sums[2]);
  s.soil_particles = static_cast<std::size_t>(sum_over_ranks(sums[3]));
  s.removed_particles = removed_;
  s.removed_mass = removed_mass_;
}

template <int D>
bool Simulation<D>::left_through_top(std::size_t i, int up, bool high) const {
  const auto& P = particles_;
  if (!is_fluid(P.phase[i]) || !P.x[i].allFinite()) return false;
  for (int a = 0; a < D; ++a) {
    const double x = P.x[i][a];
    if (a != up && !(x >= domain_.lo[a] && x <= domain_.hi[a])) return false;
    if (a == up && !(high ? x > domain_.hi[a] : x < domain_.lo[a])) return false;
  }
  return true;
}

template <int D>
bool Simulation<D>::remove_escaped() {
  auto& P = particles_;
  const int up = cfg_.vertical_axis();
  if (domain_.periodic[up]) return false;
  const bool high = cfg_.up_is_high();
  double mass = 0.0;
  std::size_t here = 0;
  for (std::size_t i = 0; i < owned(); ++i)
    if (left_through_top(i, up, high)) ++here, mass += P.m[i];
  const auto count = static_cast<std::size_t>(sum_over_ranks(static_cast<double>(here)));
  if (count == 0) return false;
  removed_ += count;
  removed_mass_ += sum_over_ranks(mass);
  // The owned particles that stay (on one rank every particle is owned; over ranks the ghosts go).
  std::vector<std::uint32_t> keep;
  keep.reserve(owned() - here);
  for (std::size_t i = 0; i < owned(); ++i)
    if (!left_through_top(i, up, high)) keep.push_back(static_cast<std::uint32_t>(i));
  if (ranks_) {
    ranks_->keep_owned(P, keep);
    migrate();
  } else {
    travel_ += travel_since_build(); // by slot, before the slots move (update_neighbours)
    P = P.gather(keep);              // in order: the dormant walls stay the store's tail
  }
  build_neighbours(P.x);
  return true;
}

template <int D>
void Simulation<D>::synchronise_ranks() {
  if (!ranks_) return;
  if (!ranks_->migration_due(particles_)) {
    ranks_->share(particles_);
    return;
  }
  migrate();
}

template <int D>
void Simulation<D>::migrate() {
  // A fixed boundary particle costs a step about a tenth of a fluid one (no pairs among the
  // fixed ones, a PPE row only where it faces fluid); balanced by counts, the 3D dam break's
  // walls (68 % of its particles) left one rank with all the water (docs/parallel.md).
  const auto cost = [](Phase ph) { return is_fluid(ph) ? 1.0f : 0.1f; };
  ranks_->migrate(
      particles_,
      [&](Particles<D>& owned) {
        if (cfg_.neighbours.reorder_every > 0)
          owned.permute(NeighbourList<D>::morton_order(owned.x, domain_, kernel_.support()));
      },
      cost);
}

template <int D>
void Simulation<D>::check_prescribed() const {
  const auto& P = particles_;
  for (std::size_t k = 0; k < cfg_.prescribed.size(); ++k) {
    const int body = cfg_.prescribed[k].body;
    const auto on_it = [&](std::size_t i) { return P.body[i] == body; };
    bool any = false, fluid = false;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (on_it(i)) any = true, fluid = fluid || is_fluid(P.phase[i]);
    if (ranks_) any = ranks_->any(any), fluid = ranks_->any(fluid);
    const bool free =
        std::find(cfg_.free_bodies.begin(), cfg_.free_bodies.end(), body) != cfg_.free_bodies.end();
    if (!any || fluid || free)
      throw ConfigError(fmt::format("bodies.{}.motion", body),
                        fmt::format("a prescribed motion moves a wall or a structure that is not "
                                    "free; this body is {}",
                                    !any    ? "not in the scene"
                                    : fluid ? "fluid"
                                            : "free"));
  }
  if (const auto exit = prescribed_.first_exit(domain_, cfg_.time.end)) {
    std::string at;
    for (int a = 0; a < D; ++a)
      at += fmt::format("{}{:.4g}", a ? ", " : "", exit->where[a]);
    throw ConfigError(fmt::format("bodies.{}.motion", cfg_.prescribed[exit->body].body),
                      fmt::format("the prescribed motion takes the body out of the domain at t = "
                                  "{:.4g} s (to [{}]); give a 'domain' that holds its whole path "
                                  "to time.end",
                                  exit->time, at));
  }
}

template <int D>
void Simulation<D>::check_distributable() const {
  std::vector<std::string> missing;
  for (int a = 0; a < D; ++a)
    if (domain_.periodic[a]) missing.push_back("periodic boundaries");
  if (!cfg_.prescribed.empty()) missing.push_back("walls with a prescribed motion");
  const auto& ps = cfg_.pressure;
  if (ps.solver != LinearSolver::CG ||
      (ps.preconditioner != Preconditioner::AMG && ps.preconditioner != Preconditioner::Jacobi))
    missing.push_back("a pressure solver other than cg with amg or jacobi");
  if (missing.empty()) return;
  std::string list;
  for (const auto& m : missing)
    list += (list.empty() ? "" : ", ") + m;
  throw ConfigError(fmt::format("not yet on several MPI ranks (docs/parallel.md): {}; run this "
                                "scene on one rank",
                                list));
}

template <int D>
Vec<D> Simulation<D>::pressure_step(const SphContext<D>& c, std::size_t i, double dt) const {
  return -dt * (cfg_.pressure.gradient == PressureGradient::Symmetric
                    ? pressure_acceleration(c, particles_.p, i)
                    : corrected_pressure_acceleration(c, particles_.p, i));
}

template <int D>
std::vector<Vec<D>> Simulation<D>::held_forces(const SphContext<D>& c,
                                               const std::vector<Vec<D>>& v_no_slip, bool log_law) {
  std::vector<Vec<D>> f(particles_.size(), Vec<D>::Zero());
  if (rigid_.empty()) return f;
  const std::vector<std::size_t> slots = rigid_.slots(particles_);
  std::vector<double> drag(particles_.size(), 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < slots.size(); ++k)
    f[slots[k]] = viscous_reaction(c, v_no_slip, slots[k], log_law, cfg_.dx, drag[slots[k]]);
  // The drag is taken implicitly where the fluid's viscous term is (with soil); with explicit
  // viscosity both sides take it at v_n, which keeps action and reaction equal.
  if (!implicit_viscosity_) std::fill(drag.begin(), drag.end(), 0.0);
  rigid_.set_drag(drag);
  add_contact_forces(c, rigid_, cfg_.contact, cfg_.dx, contact_dt(), f);
  return f;
}

template <int D>
std::vector<double> Simulation<D>::soil_concentration() const {
  const auto& P = particles_;
  std::vector<double> c(P.size(), 0.0);
  const bool mixed = interface_.present && interface_.soil_fraction.size() == P.size();
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool soil = P.phase[i] == Phase::Soil || P.phase[i] == Phase::ElasticSoil;
    c[i] = mixed && is_fluid(P.phase[i]) ? interface_.soil_fraction[i] : (soil ? 1.0 : 0.0);
  }
  return c;
}

template <int D>
Vec<D> Simulation<D>::body_force(int body, bool water_only) {
  return body_load(context(), body, water_only);
}

template <int D>
void Simulation<D>::coupled_projection(const SphContext<D>& c, std::vector<Vec<D>>& v_star,
                                       const std::vector<Vec<D>>& held, double dt, StepStats& s) {
  const auto project = [&](int k, const std::vector<std::size_t>& moving,
                           std::vector<Vec<D>>& force) {
    share(v_star); // the moving walls' velocities, set at the owned slots
    // The walls held at p = 0 may change in the first iterations (the soil's surface rows wet or
    // dry), which restarts the quasi-Newton history; then they are kept, so that it converges.
    // The set must follow the moving soil and body (docs/method.md, "The wall condition's rules").
    const PressureStats st = ppe_.solve(c, v_star, dt, k < 3 ? ActiveSet::Update : ActiveSet::Keep);
    s.ppe.iterations += st.iterations;
    s.ppe.solves += st.solves;
    s.ppe.amg_setups += st.amg_setups;
    s.ppe.matrix_products += st.matrix_products;
    s.ppe.assemble_seconds += st.assemble_seconds;
    s.ppe.solve_seconds += st.solve_seconds;
    s.ppe.unknowns = st.unknowns;
    s.ppe.residual = st.residual;
    s.ppe.converged = st.converged;
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < moving.size(); ++q)
      force[moving[q]] = water_load(c, moving[q]) + held[moving[q]];
    return st.active_set_changed;
  };
  const CouplingStats cs =
      couple_to_water<D>({&solid_, &rigid_}, particles_, gravity_, dt, cfg_.coupling,
                         coupling_tolerance(dt), v_star, project, ranks_.get());
  s.coupling_iterations = cs.iterations;
  s.coupling_residual = cs.residual;
  s.solid_substeps = cs.substeps;
}

template <int D>
void Simulation<D>::check_health(const StepStats& s) const {
  const auto& P = particles_;
  const auto where = [&](std::size_t i) {
    std::string pos;
    for (int a = 0; a < D; ++a)
      pos += fmt::format("{}{:.4g}", a ? ", " : "", P.x[i][a]);
    return fmt::format("particle id {} at ({}) with |v| = {:.3g} m/s", P.id[i], pos, P.v[i].norm());
  };
  const auto context = fmt::format("step {}, t = {:.6g} s, dt = {:.3g} s", s.step, s.time, s.dt);
  // The state first: a NaN makes the solvers fail too, and is the cause to report.
  std::size_t nan = 0, escaped = 0, fast = 0, first_nan = 0, first_escaped = 0, first_fast = 0;
  const double speed_limit = cfg_.time.speed_limit * free_fall_speed_;
  for (std::size_t i = 0; i < owned(); ++i) {
    if (!is_fluid(P.phase[i]) && P.phase[i] != Phase::ElasticSoil && rigid_.body_of(i) < 0)
      continue;
    if (!P.x[i].allFinite() || !P.v[i].allFinite() || !std::isfinite(P.p[i])) {
      if (nan++ == 0) first_nan = i;
    } else if (is_fluid(P.phase[i]) && speed_limit > 0.0 && P.v[i].norm() > speed_limit) {
      if (fast++ == 0) first_fast = i;
    } else if (!domain_.contains(P.x[i]) && escaped++ == 0) {
      first_escaped = i;
    }
  }
  // Over several ranks: the counts of all, the first particle of the lowest rank that has one.
  const auto first_over_ranks = [&](std::size_t& count, std::size_t first) {
    const std::string here = count > 0 ? where(first) : std::string();
    if (!ranks_) return here;
    count = static_cast<std::size_t>(ranks_->sum(static_cast<long>(count)));
    return ranks_->first_text(here);
  };
  const std::string nan_at = first_over_ranks(nan, first_nan);
  const std::string escaped_at = first_over_ranks(escaped, first_escaped);
  const std::string fast_at = first_over_ranks(fast, first_fast);
  if (nan > 0)
    throw BlowUp(fmt::format("{}: NaN or Inf in {} particle(s), the first {}; lower time.cfl or "
                             "check the scene",
                             context, nan, nan_at));
  if (fast > 0)
    throw BlowUp(fmt::format(
        "{}: {} fluid particle(s) faster than time.speed_limit = {:g} times {:.3g} m/s (the "
        "fastest start and a fall from the fluid's top to the domain's floor, and the fastest "
        "moving wall), the first {}; "
        "lower time.cfl or refine dx",
        context, fast, cfg_.time.speed_limit, free_fall_speed_, fast_at));
  if (escaped > 0)
    throw BlowUp(
        fmt::format("{}: {} particle(s) left the domain, the first {}; enlarge `domain` or check "
                    "that walls enclose the fluid (wall layers must cover the kernel support)",
                    context, escaped, escaped_at));
  if (s.dt < cfg_.time.dt_min)
    throw BlowUp(
        fmt::format("{}: time step fell below time.dt_min = {:.3g} s (max |v| = {:.3g} m/s); "
                    "the flow is becoming singular: refine dx or lower time.cfl",
                    context, cfg_.time.dt_min, s.max_speed));
  if (!s.ppe.converged)
    throw BlowUp(
        fmt::format("{}: pressure Poisson equation not converging (it leaves a density change "
                    "of {:.3g} a step after {} iterations, pressure.density_error {:.3g}); try "
                    "pressure.solver: cholmod, a larger pressure.max_iterations, or a smaller "
                    "time.cfl",
                    context, s.ppe.residual, s.ppe.iterations, cfg_.pressure.density_error));
  if (coupled_ && s.coupling_iterations >= cfg_.coupling.max_iterations &&
      s.coupling_residual > 10.0 * coupling_tolerance(s.dt))
    throw BlowUp(fmt::format(
        "{}: the coupling of the water and what moves with it (elastic soil, free structures) "
        "is not converging (velocity mismatch "
        "{:.3g} m/s after {} iterations); try a smaller coupling.cfl or a larger "
        "coupling.max_iterations",
        context, s.coupling_residual, s.coupling_iterations));
}

template class Simulation<2>;
template class Simulation<3>;

} // namespace isph
