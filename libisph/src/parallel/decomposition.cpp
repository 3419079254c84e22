#include "isph/parallel/decomposition.hpp"
#include "isph/core/exchange.hpp"
#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <zoltan.h>

namespace isph {

namespace {

/// Zoltan's answer to a query that failed: a clear error, not a crash later.
void check(int code, const char* what) {
  if (code != ZOLTAN_OK && code != ZOLTAN_WARN)
    throw std::runtime_error(std::string("Zoltan: ") + what + " failed (code " +
                             std::to_string(code) + ")");
}

/// The slots of `dest` sorted by destination rank (stable: each rank's in slot order) and the
/// count for each rank.
std::vector<std::uint32_t> by_destination(const std::vector<int>& dest, int ranks,
                                          std::vector<int>& count) {
  count.assign(ranks, 0);
  for (const int r : dest) {
    if (r < 0 || r >= ranks) throw std::invalid_argument("a destination that is no rank");
    ++count[r];
  }
  std::vector<std::uint32_t> order(dest.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return dest[a] < dest[b]; });
  return order;
}

/// Sends the particles of `slots` (grouped by destination: send_count[r] consecutive ones to rank
/// r) with every field, in the store's one order of its fields; returns those received, rank by
/// rank (recv_count[r] from rank r).
template <int D>
Particles<D> send_fields(MPI_Comm comm, const Particles<D>& P,
                         const std::vector<std::uint32_t>& slots,
                         const std::vector<int>& send_count, const std::vector<int>& recv_count) {
  const Particles<D> outgoing = P.gather(slots);
  Particles<D> in;
  for_each_field_pair(in, outgoing, [&](auto& to, const auto& from) {
    to = exchange_field(comm, from, send_count, recv_count);
  });
  return in;
}

} // namespace

template <int D>
Particles<D> exchange_particles(MPI_Comm comm, const Particles<D>& P,
                                const std::vector<int>& dest) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  if (dest.size() != P.size()) throw std::invalid_argument("exchange_particles: one rank each");
  std::vector<int> send_count;
  const std::vector<std::uint32_t> order = by_destination(dest, ranks, send_count);
  return send_fields(comm, P, order, send_count, receive_counts(comm, send_count));
}

template <int D>
struct Decomposition<D>::Zoltan {
  Zoltan_Struct* zz = nullptr;
};

namespace {

/// What the callbacks read: the store being partitioned and its particles' weights.
template <int D>
struct Partitioned {
  const Particles<D>* P;
  const std::vector<float>* weights;
};

template <int D>
int number_of_particles(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return static_cast<int>(static_cast<const Partitioned<D>*>(data)->P->size());
}

template <int D>
void particle_list(void* data, int, int, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids, int weight_dim,
                   float* weights, int* ierr) {
  const auto& in = *static_cast<const Partitioned<D>*>(data);
  for (std::size_t i = 0; i < in.P->size(); ++i) {
    gids[i] = in.P->id[i];
    lids[i] = static_cast<ZOLTAN_ID_TYPE>(i);
    if (weight_dim > 0) weights[i] = in.weights ? (*in.weights)[i] : 1.0f;
  }
  *ierr = ZOLTAN_OK;
}

template <int D>
int dimensions(void*, int* ierr) {
  *ierr = ZOLTAN_OK;
  return D;
}

template <int D>
void positions(void* data, int, int, int n, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int dim, double* xyz,
               int* ierr) {
  const auto& P = *static_cast<const Partitioned<D>*>(data)->P;
  for (int k = 0; k < n; ++k)
    for (int a = 0; a < dim; ++a)
      xyz[k * dim + a] = P.x[lids[k]][a];
  *ierr = ZOLTAN_OK;
}

} // namespace

template <int D>
Decomposition<D>::Decomposition(MPI_Comm comm, PartitionMethod method, double imbalance_tolerance)
    : comm_(comm), zoltan_(std::make_unique<Zoltan>()) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  float version = 0.0f;
  check(Zoltan_Initialize(0, nullptr, &version), "Zoltan_Initialize");
  zoltan_->zz = Zoltan_Create(comm_);
  if (!zoltan_->zz) throw std::runtime_error("Zoltan: Zoltan_Create failed");
  Zoltan_Struct* zz = zoltan_->zz;
  Zoltan_Set_Param(zz, "DEBUG_LEVEL", "0");
  Zoltan_Set_Param(zz, "LB_METHOD", method == PartitionMethod::RCB ? "RCB" : "HSFC");
  Zoltan_Set_Param(zz, "NUM_GID_ENTRIES", "1");
  Zoltan_Set_Param(zz, "NUM_LID_ENTRIES", "1");
  Zoltan_Set_Param(zz, "OBJ_WEIGHT_DIM", "1");
  Zoltan_Set_Param(zz, "RETURN_LISTS", "EXPORT");
  Zoltan_Set_Param(zz, "KEEP_CUTS", "1"); // for Zoltan_LB_Box_Assign
  Zoltan_Set_Param(zz, "IMBALANCE_TOL", std::to_string(imbalance_tolerance).c_str());
}

template <int D>
Decomposition<D>::~Decomposition() {
  if (zoltan_->zz) Zoltan_Destroy(&zoltan_->zz);
}

template <int D>
MigrationStats Decomposition<D>::partition(Particles<D>& owned, const std::vector<float>* weights) {
  if (weights && weights->size() != owned.size())
    throw std::invalid_argument("Decomposition::partition: one weight a particle");
  Zoltan_Struct* zz = zoltan_->zz;
  // The callbacks read the store being partitioned.
  Partitioned<D> in{&owned, weights};
  void* data = &in;
  Zoltan_Set_Num_Obj_Fn(zz, number_of_particles<D>, data);
  Zoltan_Set_Obj_List_Fn(zz, particle_list<D>, data);
  Zoltan_Set_Num_Geom_Fn(zz, dimensions<D>, data);
  Zoltan_Set_Geom_Multi_Fn(zz, positions<D>, data);
  int changes = 0, gid_entries = 0, lid_entries = 0, imports = 0, exports = 0;
  ZOLTAN_ID_PTR import_gids = nullptr, import_lids = nullptr, export_gids = nullptr,
                export_lids = nullptr;
  int *import_procs = nullptr, *import_parts = nullptr, *export_procs = nullptr,
      *export_parts = nullptr;
  check(Zoltan_LB_Partition(zz, &changes, &gid_entries, &lid_entries, &imports, &import_gids,
                            &import_lids, &import_procs, &import_parts, &exports, &export_gids,
                            &export_lids, &export_procs, &export_parts),
        "Zoltan_LB_Partition");
  std::vector<int> dest(owned.size(), rank_);
  for (int e = 0; e < exports; ++e)
    dest[export_lids[e]] = export_procs[e];
  Zoltan_LB_Free_Part(&import_gids, &import_lids, &import_procs, &import_parts);
  Zoltan_LB_Free_Part(&export_gids, &export_lids, &export_procs, &export_parts);

  MigrationStats st;
  st.sent = exports;
  const std::size_t before = owned.size();
  owned = exchange_particles(comm_, owned, dest);
  st.owned = static_cast<long>(owned.size());
  st.received = st.owned - static_cast<long>(before) + st.sent;
  long most = 0, total = 0;
  MPI_Allreduce(&st.owned, &most, 1, MPI_LONG, MPI_MAX, comm_);
  MPI_Allreduce(&st.owned, &total, 1, MPI_LONG, MPI_SUM, comm_);
  st.imbalance = total > 0 ? static_cast<double>(most) * size_ / static_cast<double>(total) : 1.0;
  return st;
}

template <int D>
std::vector<int> Decomposition<D>::ranks_touching(const Vec<D>& lo, const Vec<D>& hi) const {
  std::vector<int> procs(size_);
  int n = 0;
  const double zlo = D == 3 ? lo[D - 1] : 0.0, zhi = D == 3 ? hi[D - 1] : 0.0;
  check(Zoltan_LB_Box_Assign(zoltan_->zz, lo[0], lo[1], zlo, hi[0], hi[1], zhi, procs.data(), &n),
        "Zoltan_LB_Box_Assign");
  procs.resize(n);
  std::sort(procs.begin(), procs.end());
  return procs;
}

template <int D>
GhostLayer<D> Decomposition<D>::ghosts(const Particles<D>& owned, double width) const {
  std::vector<std::uint32_t> slots;
  std::vector<int> dest;
  const Vec<D> reach = Vec<D>::Constant(width);
  for (std::size_t i = 0; i < owned.size(); ++i)
    for (const int r : ranks_touching(owned.x[i] - reach, owned.x[i] + reach))
      if (r != rank_) {
        slots.push_back(static_cast<std::uint32_t>(i));
        dest.push_back(r);
      }
  // slots is in slot order, so sorted by destination it stays in slot order for each rank.
  GhostLayer<D> out;
  const std::vector<std::uint32_t> order = by_destination(dest, size_, out.send_count);
  const long first = first_numbers(comm_, static_cast<long>(owned.size()))[rank_];
  out.sent.resize(order.size());
  std::vector<long> numbers(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    out.sent[k] = slots[order[k]];
    numbers[k] = first + out.sent[k];
  }
  out.recv_count = receive_counts(comm_, out.send_count);
  out.global = exchange_field(comm_, numbers, out.send_count, out.recv_count);
  refresh(owned, out);
  return out;
}

template <int D>
void Decomposition<D>::refresh(const Particles<D>& owned, GhostLayer<D>& layer) const {
  layer.particles = send_fields(comm_, owned, layer.sent, layer.send_count, layer.recv_count);
}

template class Decomposition<2>;
template class Decomposition<3>;
template Particles<2> exchange_particles<2>(MPI_Comm, const Particles<2>&, const std::vector<int>&);
template Particles<3> exchange_particles<3>(MPI_Comm, const Particles<3>&, const std::vector<int>&);

} // namespace isph
