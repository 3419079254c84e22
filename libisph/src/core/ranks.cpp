#include "isph/core/ranks.hpp"

namespace isph {

Ranks::Ranks(MPI_Comm comm) : comm_(comm) {
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &size_);
}

double Ranks::reduce(double local, MPI_Op op) const {
  double out = local;
  MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, op, comm_);
  return out;
}

long Ranks::sum(long local) const {
  long out = local;
  MPI_Allreduce(&local, &out, 1, MPI_LONG, MPI_SUM, comm_);
  return out;
}

bool Ranks::any(bool local) const {
  int in = local, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, comm_);
  return out != 0;
}

void Ranks::sum_in_place(std::vector<double>& values) const {
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM,
                comm_);
}

std::string Ranks::first_text(const std::string& local) const {
  int mine = local.empty() ? size() : rank(), from = size();
  MPI_Allreduce(&mine, &from, 1, MPI_INT, MPI_MIN, comm_);
  if (from == size()) return {};
  int length = static_cast<int>(local.size());
  MPI_Bcast(&length, 1, MPI_INT, from, comm_);
  std::string text = rank() == from ? local : std::string(length, ' ');
  MPI_Bcast(text.data(), length, MPI_CHAR, from, comm_);
  return text;
}

} // namespace isph
