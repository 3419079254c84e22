#pragma once
/// \file config.hpp
/// Every physical and numerical setting of a run, in SI units: the single source of truth that the
/// scene file fills and the solver reads. Defaults are the ones documented in README.md ("Scenes").
#include "isph/core/kernel.hpp"
#include "isph/core/prescribed_motion.hpp"
#include "isph/core/words.hpp"
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace isph {

enum class LinearSolver { CG, BiCGSTAB, Cholmod, Umfpack };
/// Whether the solver iterates to a tolerance (the others factorise).
constexpr bool is_iterative(LinearSolver s) {
  return s == LinearSolver::CG || s == LinearSolver::BiCGSTAB;
}
/// amg: one BoomerAMG V-cycle (hypre) per CG iteration.
enum class Preconditioner { Jacobi, IncompleteCholesky, IncompleteLU, AMG };
/// The corrector's pressure gradient: the paper's symmetric form (Eq. 29, momentum-conserving) or
/// the kernel-corrected difference form (first-order consistent; the default, see docs/method.md).
enum class PressureGradient { Corrected, Symmetric };
/// The PPE's velocity divergence: the difference form of Eq. 28 throughout, or split into the
/// velocity's linear reconstruction in that form and the remainder in the sum form (the adjoint
/// of the corrector's difference-form gradient), which damps the free surface's noise instead of
/// feeding it (docs/method.md, "The PPE's divergence").
enum class PressureDivergence { Difference, Split };

struct PressureSettings {
  LinearSolver solver = LinearSolver::CG;
  Preconditioner preconditioner = Preconditioner::AMG;
  /// The iterative solvers stop when the density change a step that the solve leaves, dt^2 times
  /// its residual (RMS over the unknowns), is below it (docs/method.md, "The PPE's stopping
  /// criterion"; 1e-6 was measured too loose).
  double density_error = 1e-7;
  int max_iterations = 2000; ///< an iterative solve that reaches it without converging is a blow-up
  double gamma = 0.02;       ///< density-invariance relaxation of Eq. 18, 0 <= gamma <= 1
  double surface_threshold = 0.9; ///< beta: free surface where sum_j V_j W_ij < beta
  PressureGradient gradient = PressureGradient::Corrected;
  PressureDivergence divergence = PressureDivergence::Difference;
  /// Free-surface flows: negative pressures (which pull particles together at a surge front,
  /// the tensile instability) are set to 0 after the solve. Not applied in closed domains.
  bool clamp_negative = true;
  /// When the AMG hierarchy (preconditioner amg) is built anew; between setups a solve reuses it
  /// on its own matrix (docs/performance.md).
  int amg_max_solves = 20;         ///< a hierarchy serves at most this many solves
  double amg_iteration_rise = 0.5; ///< set up again once a solve needs (1 + rise) x the first's + 1
};

struct TurbulenceSettings {
  bool enabled = true;
  double cs = 0.2;            ///< Smagorinsky constant (Eq. 6)
  double length_over_h = 3.0; ///< filter width Delta / h; 3 = the kernel support, as in the paper
  bool wall_function = true;  ///< law-of-the-wall friction on no-slip walls (wall_viscosity())
};

/// Fickian particle shifting (Lind et al. 2012, J. Comput. Phys. 231:1499): each step moves fluid
/// particles by dr = -D grad C, D = coefficient h |v| dt, down the gradient of the particle
/// concentration C = sum_j V_j W_ij, so that the distribution stays near-isotropic (projection
/// methods otherwise let particles line up along streamlines and open voids).
struct ShiftingSettings {
  bool enabled = true;
  double coefficient = 2.0; ///< A in D = A h |v| dt (Lind et al.: 1-6)
  double tensile = 0.2;     ///< R in the anti-clustering factor 1 + R (W_ij / W(dx))^4
  double max_over_dx = 0.1; ///< |dr| <= max_over_dx dx per step
};

/// The coupling of elastic soil and water (couple_to_water, coupling.hpp): the fixed point
/// between the projection and the soil's response to its load, each step.
struct CouplingSettings {
  double tolerance = 0.01; ///< stop when the velocity mismatch <= tolerance |g| dt (9.81 if g = 0)
  int max_iterations = 30; ///< beyond it, a mismatch over 10 tolerances is a blow-up
  double relaxation = 0.1; ///< relaxation of the first iterate
  int history = 8;         ///< iterates kept by the quasi-Newton update
  double cfl = 1.0;        ///< dt <= cfl h / c_p (c_p the soil's P-wave speed)
};

/// Contact of the free rigid bodies with walls, fixed structures, the elastic soil and each other
/// (contact.hpp): a spring and dashpot per pair of particles closer than dx, with Coulomb
/// friction. The spring is set from the step, not from a modulus: the body's contact period is
/// period_steps steps, so that the explicit contact is resolved whatever the body's mass.
struct ContactSettings {
  double friction = 0.5;      ///< Coulomb friction coefficient [-]
  double period_steps = 10.0; ///< contact period of a body on its contacts, in time steps
  double damping = 1.0; ///< damping ratio (1: critical, the body comes to rest without bounce)
};

struct TimeSettings {
  double end = 1.0;              ///< simulated end time [s]
  double output_interval = 0.05; ///< time between output frames [s]
  double cfl = 0.4;              ///< dt <= cfl h / max|v|
  double viscous = 0.125;        ///< dt <= viscous rho h^2 / mu (explicit viscosity)
  double force = 0.05; ///< dt <= force sqrt(h / max|a|): per-step displacement by body force dt^2 a
                       ///< <= force^2 h (0.25, the WCSPH value, lets still water in a tank drift)
  double dt_max = 1e-2; ///< upper bound [s]
  double dt_min = 1e-8; ///< a step below it is a blow-up [s]
  /// a fluid particle faster than this many times the fastest that a fall from the fluid's
  /// initial top to the domain's floor can give, sqrt(v0^2 + 2 g H), is a blow-up
  double speed_limit = 5.0;
};

struct NeighbourSettings {
  int reorder_every = 20; ///< Morton reordering after this many steps without (0: never)
};

/// One material (rest density, molecular viscosity).
struct Material {
  std::string name = "water";
  double density = 1000.0;   ///< [kg/m^3]
  double viscosity = 1.0e-3; ///< dynamic viscosity [Pa s]
};

/// How the soil deforms (Section 2.2): a Bingham fluid with a Mohr-Coulomb yield stress
/// (Eq. 19-21), a Newtonian fluid of the post-yield viscosity (a reference for tests), or a Hooke
/// elastic solid (Section 2.2.3, elastic.hpp).
enum class SoilModel { Bingham, Newtonian, Elastic };

/// Hooke's law of the elastic soil (Eq. 24-26) and Monaghan's artificial viscosity (Eq. 39-40).
/// How the elastic soil's stress starts (ElasticSolid::prestress_geostatic).
enum class InitialStress {
  Geostatic,  ///< in equilibrium with its weight and the water at rest on it
  SelfWeight, ///< with its own weight only: the water's load comes on at t = 0
  None        ///< stress-free: the soil settles under its weight from t = 0
};

struct Elasticity {
  double youngs_modulus = 1.0e6;               ///< E [Pa]
  double poisson_ratio = 0.3;                  ///< nu (the paper writes lambda)
  double artificial_viscosity = 0.1;           ///< alpha of Eq. 39-40, the linear term
  double artificial_viscosity_quadratic = 0.0; ///< beta of Eq. 39-40
  InitialStress initial_stress = InitialStress::Geostatic;

  double bulk_modulus() const { return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)); }
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

/// The soil's material. The paper gives the density ratio (1.54) only; the rest are the
/// user's (defaults documented in docs/method.md, "Soil").
struct Soil {
  SoilModel model = SoilModel::Bingham;
  double density = 1540.0;       ///< saturated bulk density [kg/m^3]
  double viscosity = 0.1;        ///< post-yield (plastic) viscosity mu_so [Pa s] (Eq. 19)
  double viscosity_max = 1000.0; ///< cap mu_smax of the Bingham viscosity [Pa s] (Eq. 21)
  double cohesion = 0.0;         ///< c [Pa] (Eq. 20)
  double friction_angle = 30.0;  ///< phi [degrees] (Eq. 20)
  Elasticity elastic;            ///< the elastic model's moduli
};

/// Fictitious suspension layers between water and soil (Section 2.2.2, Eq. 22-23, after Ulrich et
/// al.): particles whose support holds both (soil fraction 0 < c < 1) take a Chezy viscosity
/// rho_s C_f |v|^2 / |S| + mu_T, blended into the water's and the soil's viscosities at the edges.
struct SuspensionSettings {
  bool enabled = true;
  double friction = 0.01; ///< Chezy friction coefficient C_f [-] (the paper gives none)
};

/// The viscous part of the predictor (Eq. 12-13): explicit (dt limited by viscous h^2 rho / mu), or
/// implicit (backward Euler, a sparse solve per component; no viscous dt limit, needed at the
/// Bingham cap). auto: implicit where there is soil.
enum class ViscousSolve { Auto, Explicit, Implicit };

struct ViscositySettings {
  ViscousSolve solve = ViscousSolve::Auto;
  double tolerance = 1e-8; ///< relative residual of the implicit solve
  int max_iterations = 500;
};

/// A sponge at a flume's end (waves/damping_zone.hpp): along axis `axis`, from the coordinate
/// `from` (no damping) to `to` (full), either way.
struct DampingZone {
  int axis = 0;
  double from = 0.0, to = 1.0; ///< [m]
  double strength = 10.0;      ///< the relaxation rate at the zone's end [1/s]
};

struct SimulationConfig {
  int dim = 2;
  double dx = 0.01;       ///< initial particle spacing [m]
  double h_over_dx = 1.0; ///< smoothing length h = h_over_dx * dx
  KernelType kernel = KernelType::Quintic;
  std::array<double, 3> gravity{0.0, -9.81, 0.0}; ///< body acceleration [m/s^2]
  std::array<double, 3> domain_lo{0, 0, 0};
  std::array<double, 3> domain_hi{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
  Material water;
  Soil soil;
  /// Structure density (the paper's 2800 kg/m^3); its other properties come with the rigid bodies.
  Material structure{"structure", 2800.0, 0.0};
  /// The scene bodies (indices as in Particles::body) of structures free to move (rigid.hpp);
  /// the other structures are fixed boundaries.
  std::vector<int> free_bodies;
  /// The walls and structures that move as they are told (prescribed_motion.hpp), one motion a
  /// scene body.
  std::vector<PrescribedMotion> prescribed;
  /// Sponges that absorb the waves at a flume's end (damping_zone.hpp).
  std::vector<DampingZone> damping;
  PressureSettings pressure;
  TurbulenceSettings turbulence;
  ViscositySettings viscosity;
  SuspensionSettings suspension;
  ShiftingSettings shifting;
  CouplingSettings coupling;
  ContactSettings contact;
  TimeSettings time;
  NeighbourSettings neighbours;

  double h() const { return h_over_dx * dx; }
  /// The kernel's support radius [m].
  double support() const { return support_over_h(kernel) * h(); }
  /// The vertical: the axis of gravity's largest component (the last axis without gravity).
  int vertical_axis() const {
    int up = dim - 1;
    for (int a = 0; a < dim; ++a)
      if (std::abs(gravity[a]) > std::abs(gravity[up])) up = a;
    return up;
  }
  /// Whether up, the side gravity points away from, is the high end of vertical_axis() (so too
  /// without gravity): where a container is open, spray goes and the domain is left open.
  bool up_is_high() const { return gravity[vertical_axis()] <= 0.0; }
};

/// Throws ConfigError naming the first impossible value.
void validate(const SimulationConfig& cfg);

// The words of each enum above (words.hpp).
template <>
struct Words<KernelType> {
  static constexpr std::array<std::pair<const char*, KernelType>, 2> table{
      {{"quintic", KernelType::Quintic}, {"wendland", KernelType::WendlandC2}}};
};
template <>
struct Words<LinearSolver> {
  static constexpr std::array<std::pair<const char*, LinearSolver>, 4> table{
      {{"cg", LinearSolver::CG},
       {"bicgstab", LinearSolver::BiCGSTAB},
       {"cholmod", LinearSolver::Cholmod},
       {"umfpack", LinearSolver::Umfpack}}};
};
template <>
struct Words<Preconditioner> {
  static constexpr std::array<std::pair<const char*, Preconditioner>, 4> table{
      {{"jacobi", Preconditioner::Jacobi},
       {"ic", Preconditioner::IncompleteCholesky},
       {"ilu", Preconditioner::IncompleteLU},
       {"amg", Preconditioner::AMG}}};
};
template <>
struct Words<PressureGradient> {
  static constexpr std::array<std::pair<const char*, PressureGradient>, 2> table{
      {{"corrected", PressureGradient::Corrected}, {"symmetric", PressureGradient::Symmetric}}};
};
template <>
struct Words<PressureDivergence> {
  static constexpr std::array<std::pair<const char*, PressureDivergence>, 2> table{
      {{"difference", PressureDivergence::Difference}, {"split", PressureDivergence::Split}}};
};
template <>
struct Words<SoilModel> {
  static constexpr std::array<std::pair<const char*, SoilModel>, 3> table{
      {{"bingham", SoilModel::Bingham},
       {"newtonian", SoilModel::Newtonian},
       {"elastic", SoilModel::Elastic}}};
};
template <>
struct Words<InitialStress> {
  static constexpr std::array<std::pair<const char*, InitialStress>, 3> table{
      {{"geostatic", InitialStress::Geostatic},
       {"self_weight", InitialStress::SelfWeight},
       {"none", InitialStress::None}}};
};
template <>
struct Words<ViscousSolve> {
  static constexpr std::array<std::pair<const char*, ViscousSolve>, 3> table{
      {{"auto", ViscousSolve::Auto},
       {"explicit", ViscousSolve::Explicit},
       {"implicit", ViscousSolve::Implicit}}};
};

} // namespace isph
