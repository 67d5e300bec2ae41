#include "seiche/parallel/comm.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#ifdef SEICHE_WITH_MPI
#include <mpi.h>
#endif

namespace seiche::parallel {

Comm& Comm::world() {
  static Comm c;
  return c;
}

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

#ifdef SEICHE_WITH_MPI

bool built_with_mpi() { return true; }

std::string mpi_library() {
  char name[MPI_MAX_LIBRARY_VERSION_STRING];
  int len = 0;
  MPI_Get_library_version(name, &len);
  std::string s(name, static_cast<std::size_t>(len));
  const std::size_t cut = s.find_first_of(",\n");
  return cut == std::string::npos ? s : s.substr(0, cut);
}

bool Comm::init(int* argc, char*** argv) {
  if (started_ || !launched_by_mpi()) return false;
  int provided = 0;
  // Funneled: OpenMP threads inside a rank, MPI called from its main thread only.
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  started_ = true;
  return true;
}

void Comm::finalize() {
  if (!started_) return;
  MPI_Finalize();
  started_ = false;
}

void Comm::abort(int code) {
  if (started_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

namespace {
template <class T>
T reduce(T v, MPI_Datatype type, MPI_Op op, bool started, std::uint64_t& calls) {
  if (!started) return v;
  T out{};
  ++calls;
  MPI_Allreduce(&v, &out, 1, type, op, MPI_COMM_WORLD);
  return out;
}
}  // namespace

double Comm::max(double v) const { return reduce(v, MPI_DOUBLE, MPI_MAX, started_, collectives_); }
double Comm::min(double v) const { return reduce(v, MPI_DOUBLE, MPI_MIN, started_, collectives_); }
double Comm::sum(double v) const { return reduce(v, MPI_DOUBLE, MPI_SUM, started_, collectives_); }
std::uint64_t Comm::sum(std::uint64_t v) const { return reduce(v, MPI_UINT64_T, MPI_SUM, started_, collectives_); }
std::uint64_t Comm::max(std::uint64_t v) const { return reduce(v, MPI_UINT64_T, MPI_MAX, started_, collectives_); }
bool Comm::any(bool v) const { return reduce(v ? 1 : 0, MPI_INT, MPI_MAX, started_, collectives_) != 0; }

void Comm::max(double* v, int n) const {
  if (started_) {
    ++collectives_;
    MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  }
}
void Comm::sum(double* v, int n) const {
  if (started_) {
    ++collectives_;
    MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  }
}
void Comm::sum(std::int64_t* v, int n) const {
  if (started_) {
    ++collectives_;
    MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  }
}

std::uint64_t Comm::exclusive_sum(std::uint64_t v) const {
  if (!started_) return 0;
  std::uint64_t below = 0;
  ++collectives_;
  MPI_Exscan(&v, &below, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  return rank_ == 0 ? 0 : below;  // MPI leaves the root's undefined
}

void Comm::broadcast(std::vector<char>& bytes) const {
  if (!started_) return;
  std::uint64_t n = bytes.size();
  ++collectives_;
  MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  bytes.resize(n);
  if (n) {
    ++collectives_;
    MPI_Bcast(bytes.data(), static_cast<int>(n), MPI_BYTE, 0, MPI_COMM_WORLD);
  }
}

void Comm::exchange(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv) const {
  recv.assign(static_cast<std::size_t>(size_), {});
  if (!started_) {
    recv[0] = send[0];
    return;
  }
  std::vector<std::uint64_t> out(static_cast<std::size_t>(size_)), in(static_cast<std::size_t>(size_));
  for (int r = 0; r < size_; ++r) out[static_cast<std::size_t>(r)] = send[static_cast<std::size_t>(r)].size();
  ++collectives_;
  MPI_Alltoall(out.data(), 1, MPI_UINT64_T, in.data(), 1, MPI_UINT64_T, MPI_COMM_WORLD);
  std::vector<MPI_Request> req;
  for (int r = 0; r < size_; ++r) {
    const auto k = static_cast<std::size_t>(r);
    recv[k].resize(in[k]);
    if (r == rank_) {
      recv[k] = send[k];
      continue;
    }
    if (in[k]) {
      req.emplace_back();
      MPI_Irecv(recv[k].data(), static_cast<int>(in[k]), MPI_BYTE, r, 7, MPI_COMM_WORLD, &req.back());
    }
  }
  for (int r = 0; r < size_; ++r) {
    const auto k = static_cast<std::size_t>(r);
    if (r == rank_ || send[k].empty()) continue;
    sent_bytes_ += send[k].size();
    ++sent_messages_;
    req.emplace_back();
    MPI_Isend(send[k].data(), static_cast<int>(send[k].size()), MPI_BYTE, r, 7, MPI_COMM_WORLD, &req.back());
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
}

void Comm::gather(const std::vector<char>& mine, std::vector<char>& all) const {
  all.clear();
  if (!started_) {
    all = mine;
    return;
  }
  const int n = static_cast<int>(mine.size());
  std::vector<int> sizes(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
  ++collectives_;
  MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  int total = 0;
  if (rank_ == 0)
    for (int r = 0; r < size_; ++r) {
      offsets[static_cast<std::size_t>(r)] = total;
      total += sizes[static_cast<std::size_t>(r)];
    }
  if (rank_ == 0) all.resize(static_cast<std::size_t>(total));
  ++collectives_;
  MPI_Gatherv(mine.data(), n, MPI_BYTE, all.data(), sizes.data(), offsets.data(), MPI_BYTE, 0, MPI_COMM_WORLD);
}

std::string Comm::first_message(const std::string& local) const {
  if (!started_) return local;
  const int mine = local.empty() ? size_ : rank_;
  int first = size_;
  ++collectives_;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size_) return {};
  std::uint64_t n = rank_ == first ? local.size() : 0;
  ++collectives_;
  MPI_Bcast(&n, 1, MPI_UINT64_T, first, MPI_COMM_WORLD);
  std::string out(n, '\0');
  if (rank_ == first) out = local;
  if (n) {
    ++collectives_;
    MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, first, MPI_COMM_WORLD);
  }
  return out;
}

void Comm::barrier() const {
  if (started_) MPI_Barrier(MPI_COMM_WORLD);
}

#else  // one process, always

bool built_with_mpi() { return false; }
std::string mpi_library() { return "none"; }
bool Comm::init(int*, char***) { return false; }
void Comm::finalize() {}
void Comm::abort(int code) { std::exit(code); }
double Comm::max(double v) const { return v; }
double Comm::min(double v) const { return v; }
double Comm::sum(double v) const { return v; }
std::uint64_t Comm::sum(std::uint64_t v) const { return v; }
std::uint64_t Comm::max(std::uint64_t v) const { return v; }
bool Comm::any(bool v) const { return v; }
void Comm::max(double*, int) const {}
void Comm::sum(double*, int) const {}
void Comm::sum(std::int64_t*, int) const {}
std::uint64_t Comm::exclusive_sum(std::uint64_t) const { return 0; }
void Comm::broadcast(std::vector<char>&) const {}
void Comm::exchange(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv) const {
  recv.assign(1, send[0]);
}
void Comm::gather(const std::vector<char>& mine, std::vector<char>& all) const { all = mine; }
std::string Comm::first_message(const std::string& local) const { return local; }
void Comm::barrier() const {}

#endif

}  // namespace seiche::parallel
