#include "isph/bodies/coupling.hpp"
#include "isph/core/ranks.hpp"
#include <Eigen/QR>

namespace isph {

template <int D>
CouplingStats couple_to_water(const std::vector<CoupledPartner<D>*>& partners,
                              const Particles<D>& P, const Vec<D>& gravity, double dt,
                              const CouplingSettings& s, double tolerance,
                              std::vector<Vec<D>>& v_star, const CoupledProjection<D>& project,
                              const Ranks* ranks) {
  const std::size_t n = P.size();
  CouplingStats out;
  std::vector<std::size_t> moving;
  for (CoupledPartner<D>* p : partners) {
    out.substeps += p->predict(P, gravity, dt);
    const std::vector<std::size_t> slots = p->slots(P);
    moving.insert(moving.end(), slots.begin(), slots.end());
  }
  const Eigen::Index m = static_cast<Eigen::Index>(moving.size()) * D;
  // Over several ranks the least squares see every rank's rows, rank after rank.
  std::vector<int> rows_of(ranks ? ranks->size() : 1, static_cast<int>(m)),
      first_of(rows_of.size());
  if (ranks) {
    const int mine = static_cast<int>(m);
    MPI_Allgather(&mine, 1, MPI_INT, rows_of.data(), 1, MPI_INT, ranks->comm());
  }
  for (std::size_t r = 1; r < rows_of.size(); ++r)
    first_of[r] = first_of[r - 1] + rows_of[r - 1];
  const auto everyones_rows = [&](const Eigen::VectorXd& mine) {
    if (!ranks) return mine;
    Eigen::VectorXd all(first_of.back() + rows_of.back());
    MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(),
                   rows_of.data(), first_of.data(), MPI_DOUBLE, ranks->comm());
    return all;
  };
  std::vector<Vec<D>> force(n, Vec<D>::Zero()), v_end(n, Vec<D>::Zero());
  const auto answer = [&] {
    for (const CoupledPartner<D>* p : partners)
      p->velocity(v_end);
    Eigen::VectorXd x(m);
    for (std::size_t k = 0; k < moving.size(); ++k)
      x.template segment<D>(k * D) = v_end[moving[k]];
    return x;
  };
  // x: the velocity the projection sees (its wall velocity); answer() after respond(): what the
  // partners do under the load of that projection; the step is done when they agree.
  Eigen::VectorXd x = answer();
  std::vector<Eigen::VectorXd> outputs, residuals;
  for (int k = 0; k < s.max_iterations; ++k) {
    for (std::size_t q = 0; q < moving.size(); ++q)
      v_star[moving[q]] = x.template segment<D>(q * D);
    const bool walls_changed = project(k, moving, force);
    for (CoupledPartner<D>* p : partners)
      out.substeps += p->respond(P, gravity, force, dt);
    ++out.iterations;
    const Eigen::VectorXd result = answer(), r = result - x;
    double worst = 0.0;
    for (Eigen::Index q = 0; q < m; q += D)
      worst = std::max(worst, r.template segment<D>(q).norm());
    out.residual = ranks ? ranks->max(worst) : worst;
    worst = out.residual;
    if (worst <= tolerance) break;
    if (walls_changed) outputs.clear(), residuals.clear();
    outputs.push_back(result);
    residuals.push_back(r);
    if (outputs.size() == 1) {
      x += s.relaxation * r;
      continue;
    }
    // The inverse Jacobian of the residual from the differences of the last iterates, by least
    // squares.
    const int last = static_cast<int>(outputs.size()) - 1;
    const int columns = std::min(last, s.history);
    const Eigen::Index rows = ranks ? first_of.back() + rows_of.back() : m;
    Eigen::MatrixXd V(rows, columns), W(m, columns);
    for (int col = 0; col < columns; ++col) {
      V.col(col) = everyones_rows(residuals[last - col] - residuals[last - col - 1]);
      W.col(col) = outputs[last - col] - outputs[last - col - 1];
    }
    const Eigen::VectorXd alpha = V.colPivHouseholderQr().solve(everyones_rows(-r));
    x = result + W * alpha;
  }
  return out;
}

template CouplingStats couple_to_water<2>(const std::vector<CoupledPartner<2>*>&,
                                          const Particles<2>&, const Vec<2>&, double,
                                          const CouplingSettings&, double, std::vector<Vec<2>>&,
                                          const CoupledProjection<2>&, const Ranks*);
template CouplingStats couple_to_water<3>(const std::vector<CoupledPartner<3>*>&,
                                          const Particles<3>&, const Vec<3>&, double,
                                          const CouplingSettings&, double, std::vector<Vec<3>>&,
                                          const CoupledProjection<3>&, const Ranks*);

} // namespace isph
