#pragma once
/// \file simulation.hpp
/// The ISPH time step (Section 2.1.1, Fig. 1) over the shared particle store.
#include "isph/bodies/prescribed_bodies.hpp"
#include "isph/bodies/rigid.hpp"
#include "isph/core/config.hpp"
#include "isph/core/material_interface.hpp"
#include "isph/core/sph.hpp"
#include "isph/parallel/distributed_particles.hpp"
#include "isph/pressure/pressure_poisson.hpp"
#include "isph/scheme/step_stats.hpp"
#include "isph/soil/elastic.hpp"
#include "isph/viscosity/implicit_viscosity.hpp"
#include "isph/viscosity/viscosity.hpp"
#include <memory>

namespace isph {

/// A run: owns the particles, the neighbour lists, the PPE solver and the elastic soil.
template <int D>
class Simulation {
public:
  /// `particles`: on one rank every particle of the scene. With a communicator of several ranks
  /// (docs/parallel.md) each rank passes any share of them (the scene's particles once over all
  /// ranks); they are partitioned, and particles() is then this rank's owned particles followed
  /// by its ghosts (owned() of them its own). ConfigError for what does not yet run on several
  /// ranks.
  Simulation(const SimulationConfig& cfg, Particles<D> particles, MPI_Comm comm = MPI_COMM_NULL);

  /// Advances one step with dt no larger than dt_cap (used to land on output times).
  /// Throws BlowUp with a diagnosis when the state becomes unphysical; std::invalid_argument
  /// when dt_cap is not positive (a step backwards in time).
  StepStats step(double dt_cap = 1e300);

  double time() const { return time_; }
  long steps() const { return steps_; }
  /// The fluid particles removed as they left through the domain's open top (remove_escaped).
  std::size_t removed_particles() const { return removed_; }
  const Particles<D>& particles() const { return particles_; }
  /// The particles of particles() this rank owns, its first slots (all of them on one rank).
  std::size_t owned() const { return ranks_ ? ranks_->owned() : particles_.size(); }
  /// The ranks the run is spread over; null on one rank.
  const DistributedParticles<D>* ranks() const { return ranks_.get(); }
  /// The water's pressure force on the particles seeded from scene body `body` (fixed or free),
  /// summed from water_load() [N, or N/m in 2D]; with water_only, of the water alone (not the
  /// flowing soil's, which carries a structure standing on it).
  Vec<D> body_force(int body, bool water_only = false);
  /// The soil volume fraction c of each particle (Eq. 22; store-indexed): Shepard's ratio of the
  /// soil among its neighbours where water and soil meet (as of the last step), else 1 in the
  /// soil (flowing or elastic) and 0 elsewhere.
  std::vector<double> soil_concentration() const;
  /// The structures free to move (empty when the scene has none).
  const RigidBodies<D>& rigid_bodies() const { return rigid_; }
  Particles<D>& particles() { return particles_; }
  const Domain<D>& domain() const { return domain_; }
  const Kernel& kernel() const { return kernel_; }
  const SimulationConfig& config() const { return cfg_; }
  /// The SPH context at the current positions (the neighbour lists rebuilt if the particles
  /// moved since).
  SphContext<D> context() {
    update_neighbours();
    return {particles_, neighbours_,  kernel_,
            domain_,    lattice_sum_, interface_.present ? &interface_ : nullptr};
  }
  /// Everything that changes as the run goes (the particles in their current order, time, step
  /// counters, where the neighbour lists were built, the elastic soil, the free
  /// bodies), for a checkpoint. restore() into a Simulation built from the same scene puts it
  /// where save() was: the steps that follow are bit for bit those of the run saved (on any
  /// thread count). StateError when the state does not fit this scene.
  /// Over several ranks both are collective: save() writes on rank 0 (the others' `w` stays
  /// unused) every rank's owned particles in id order, and restore() on any number of ranks
  /// partitions the saved particles anew, so that the steps that follow agree with the saved
  /// run's to the PPE's tolerance, not bit for bit (docs/parallel.md, "Checkpoints").
  void save(StateWriter& w) const;
  void restore(StateReader& r);
  /// Brings the neighbour lists up to date with the current positions.
  void update_neighbours();

private:
  /// Renumbers the particles along the Morton curve every `neighbours.reorder_every` + 1 steps
  /// (at the start of a step only, so that no caller's indices change between steps).
  void reorder_if_due();
  /// The Morton order with the dormant walls last (dormant_ of them; docs/performance.md,
  /// "Walls that face no water").
  std::vector<std::uint32_t> wet_first_order();
  /// Whether particle i belongs to a body free to move (scene motion: free).
  bool on_free_body(std::size_t i) const;
  /// Whether each particle can move: fluid, elastic soil, a free body's.
  std::vector<std::uint8_t> movers() const;
  /// How far the farthest particle that is not dormant moved since the lists were built.
  double travel_since_build() const;
  /// How far the fluid may travel between two partitions: reorder_every steps at time.cfl.
  double wake_distance() const;
  /// Builds the neighbour lists at positions x (the particles' own, or a checkpoint's).
  void build_neighbours(const std::vector<Vec<D>>& x);
  double choose_dt(const std::vector<Vec<D>>& acc, double dt_cap) const;
  // The step's physics, in its order (step()):
  /// The Morton reorder when due, the neighbour lists, the free bodies' particles located.
  void find_neighbours();
  /// Each particle's viscosity this step: the water's with Smagorinsky's eddy viscosity (Eq. 6),
  /// the soil's Bingham law (Eq. 19-21), the suspension layers' (Eq. 22-23); the walls' velocities
  /// for the viscous terms.
  WallVelocities<D> viscosities(const SphContext<D>& c);
  /// The predictor (Eq. 12-13), explicit: the step dt chosen from the accelerations, then
  /// v* = v + dt (viscous + body force).
  std::vector<Vec<D>> predict_explicit(const SphContext<D>& c, const WallVelocities<D>& wall_v,
                                       bool log_law, double dt_cap, double& dt, StepStats& s);
  /// The predictor by backward Euler (implicit_viscosity.hpp): the step dt chosen from the body
  /// force, then the viscous solve for v*.
  std::vector<Vec<D>> predict_implicit(const SphContext<D>& c, const WallVelocities<D>& wall_v,
                                       bool log_law, double dt_cap, double& dt, StepStats& s);
  /// The projection (Eq. 18) at x_n, with the free surface from the kernel sum, plain or coupled
  /// (scheme_.project). The projection is done at x_n, not at x* = x_n + dt v*: at x* the fluid
  /// has moved against the fixed walls by dt^2 g, which puts spurious sources along them
  /// (docs/method.md, "Choices that differ").
  void project(const SphContext<D>& c, std::vector<Vec<D>>& v_star, const std::vector<Vec<D>>& held,
               double dt, StepStats& s);
  /// The projection of the water alone: the PPE's solve.
  void plain_projection(const SphContext<D>& c, std::vector<Vec<D>>& v_star,
                        const std::vector<Vec<D>>& held, double dt, StepStats& s);
  /// The corrector (Eq. 15), v_{n+1} = v* - dt grad p / rho, then x_{n+1} = x_n + dt v_{n+1} with
  /// the particle shift.
  void correct_and_move(const SphContext<D>& c, const std::vector<Vec<D>>& v_star, double dt);
  /// The elastic soil and the free bodies: with water, as they responded to the projection's
  /// load; without, the soil's explicit sub-steps over dt and the bodies under gravity and what is
  /// held.
  void move_solids(const std::vector<Vec<D>>& held, double dt, StepStats& s);
  /// Without water to couple to: the soil's explicit sub-steps over dt, the bodies under gravity
  /// and the forces `held`.
  void move_solids_alone(const std::vector<Vec<D>>& held, double dt, StepStats& s);
  /// After the coupled projection: the soil takes the state it responded with.
  void commit_coupled_solids(const std::vector<Vec<D>>& held, double dt, StepStats& s);
  /// sqrt(v0^2 + 2 g H) at the start (the fastest fluid particle's speed and the largest fall
  /// from a fluid particle to the domain's floor) plus the fastest a prescribed wall moves before
  /// time.end: time.speed_limit's scale.
  double free_fall_speed() const;
  /// Whether owned particle i is fluid that left the domain through its open top, the side
  /// `high` or low of the vertical axis `up` (the side gravity points away from), within the
  /// domain along the other axes.
  bool left_through_top(std::size_t i, int up, bool high) const;
  /// Removes the fluid that left through the open top, counted with its mass (as DualSPHysics
  /// excludes particles): spray that would only fall back; fluid out of any other side is a
  /// blow-up (check_health). Returns whether any went (over ranks: then the particles migrated).
  bool remove_escaped();
  /// The step's diagnostics: particles, kinetic energy, masses, the fastest fluid particle.
  void summarise(StepStats& s) const;
  /// Over several ranks: the owners' values of a per-slot field into the ghosts (nothing on one
  /// rank), after a phase that computed it, before one that reads it at neighbours.
  template <class T>
  void share(std::vector<T>& field) const {
    if (ranks_) ranks_->share(field);
  }
  /// Reductions over the ranks (the value itself on one rank).
  double max_over_ranks(double v) const { return ranks_ ? ranks_->max(v) : v; }
  double sum_over_ranks(double v) const { return ranks_ ? ranks_->sum(v) : v; }
  /// Over several ranks, at the end of a step: a migration when one is due, else the owners'
  /// fields into every ghost, so that between steps the store is as on one rank around every
  /// owned particle.
  void synchronise_ranks();
  /// Over several ranks: partitions the particles anew (DistributedParticles::migrate), the owned
  /// ones in Morton order where neighbours.reorder_every > 0.
  void migrate();
  /// The particles of the free bodies this rank holds.
  Particles<D> free_body_particles() const;
  /// restore() over several ranks: the owned particles take their saved state (`saved`: every
  /// particle's) and migrate to the ranks that now hold them.
  void restore_owned(const Particles<D>& saved);
  /// Refuses, over several ranks, what is not distributed yet (docs/parallel.md).
  void check_distributable() const;
  /// Refuses a prescribed motion of a body that is fluid, free or absent, or that leaves the
  /// domain before time.end (ConfigError of its body's key).
  void check_prescribed() const;
  void check_health(const StepStats& s) const;
  /// The corrector's velocity change -dt (grad p / rho)_i (Eq. 15).
  Vec<D> pressure_step(const SphContext<D>& c, std::size_t i, double dt) const;
  /// Each fluid particle's density rho0 sum_j V_j W_ij / sum_lattice (Eq. 27, several materials)
  /// and its pressure condition: on the free surface where that number density is below
  /// pressure.surface_threshold, in a narrow gap beside a free body, else solved for. Walls keep
  /// theirs (the PPE's active set).
  void density_and_free_surface(const SphContext<D>& c);
  /// The water's load per unit mass on each elastic-soil particle (store-indexed) with the water
  /// at rest: what the geostatic stress must carry besides the soil's weight.
  std::vector<Vec<D>> rest_load();
  /// The projection of the water with what moves with it (elastic soil, free structures), coupled
  /// by couple_to_water() (coupling.hpp) to within coupling.tolerance |g| dt: they are moving
  /// walls of the PPE, loaded by water_load() (water_load.hpp) and the forces `held` over the step.
  void coupled_projection(const SphContext<D>& c, std::vector<Vec<D>>& v_star,
                          const std::vector<Vec<D>>& held, double dt, StepStats& s);
  /// The forces on the free structures held over the step besides the water's pressure (and, in
  /// reaction, on the elastic soil they touch): the fluid's viscous force (viscous_reaction())
  /// and contact (contact.hpp), at x_n and v_n [N, or N/m in 2D], store-indexed; hands the
  /// viscous drag coefficients to the bodies (RigidBodies::set_drag).
  std::vector<Vec<D>> held_forces(const SphContext<D>& c, const std::vector<Vec<D>>& v_no_slip,
                                  bool log_law);
  /// The step the contact springs are set for (contact.hpp), and the largest step taken while
  /// bodies are free: the step gravity allows fluid at rest, time.force sqrt(h / |g|) (dt_max
  /// without gravity). A spring set from each step's own dt would shift a resting body's overlap
  /// (proportional to dt^2) whenever the step changes.
  double contact_dt() const;
  /// The coupling's velocity tolerance for a step dt: coupling.tolerance |g| dt (standard gravity
  /// without gravity) [m/s].
  double coupling_tolerance(double dt) const;

  SimulationConfig cfg_;
  std::unique_ptr<DistributedParticles<D>> ranks_; ///< null on one rank
  Domain<D> domain_;
  Kernel kernel_;
  Particles<D> particles_;
  NeighbourList<D> neighbours_;
  PressurePoisson<D> ppe_;
  std::vector<std::uint8_t> boundary_; ///< per particle: 0 fluid, 1 fixed boundary, 2 free body
  Vec<D> gravity_;
  double time_ = 0.0;
  long steps_ = 0;
  long steps_since_reorder_ = 1L << 30;
  std::size_t dormant_ = 0; ///< the last particles of the store, walls far from any fluid
  std::size_t removed_ = 0; ///< fluid particles that left through the open top (remove_escaped)
  double removed_mass_ = 0.0;
  double free_fall_speed_ = 0.0; ///< free_fall_speed() of the seeded case [m/s]
  double travel_ = 0.0;          ///< the farthest travel of a moving particle since the partition
  double lattice_sum_ = 1.0;
  bool has_soil_ = false;
  bool coupled_ = false;            ///< elastic soil and water: coupled_projection()
  bool implicit_viscosity_ = false; ///< the viscous predictor is solved (ViscousSolve)
  /// The scheme's variants, chosen once from the case (the constructor): the predictor, the
  /// projection and how the solids move after it.
  struct Scheme {
    decltype(&Simulation::predict_explicit) predict = &Simulation::predict_explicit;
    decltype(&Simulation::plain_projection) project = &Simulation::plain_projection;
    decltype(&Simulation::move_solids_alone) move_solids = &Simulation::move_solids_alone;
  } scheme_;
  HalfSpaceFraction half_space_;
  MaterialInterface<D> interface_;
  ElasticSolid<D> solid_; ///< the elastic soil, empty without one
  RigidBodies<D> rigid_;  ///< the structures free to move, empty without one
  PrescribedBodies<D> prescribed_; ///< the walls and structures moved as told, empty without one
  std::vector<std::uint8_t>
      suction_; ///< fluid beside a free body: p < 0 kept (density_and_free_surface)
};

} // namespace isph
