#pragma once
// The ranks of a distributed run (MPI, Debian's OpenMPI) behind one small interface, so that the
// rest of the engine reads the same with and without MPI. A process is distributed only when an
// MPI launcher started it (mpirun sets OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK): `seiche run`
// started by hand, the tests and every other command stay one process and never touch MPI. A build
// without MPI (SEICHE_WITH_MPI unset) is always one rank.

#include <cstdint>
#include <string>
#include <vector>

namespace seiche::parallel {

class Comm {
 public:
  // The process's ranks: one rank until init() has started MPI.
  static Comm& world();

  // Starts MPI when the process was launched by an MPI launcher (and the build has MPI); else
  // nothing. Returns whether MPI was started.
  bool init(int* argc, char*** argv);
  // Ends MPI (after every rank's last collective call); nothing when init() did not start it.
  void finalize();
  // Ends every rank of the run at once (after an error on one rank, whose peers would otherwise
  // wait in their next collective call for ever).
  [[noreturn]] void abort(int code);

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool distributed() const { return size_ > 1; }
  bool root() const { return rank_ == 0; }

  // Collective reductions (every rank calls them, in the same order).
  double max(double v) const;
  double min(double v) const;
  double sum(double v) const;
  std::uint64_t sum(std::uint64_t v) const;
  std::uint64_t max(std::uint64_t v) const;
  bool any(bool v) const;
  void max(double* v, int n) const;  // elementwise, in place
  void sum(double* v, int n) const;  // elementwise, in place
  void sum(std::int64_t* v, int n) const;  // elementwise, in place (exact)
  std::uint64_t exclusive_sum(std::uint64_t v) const;  // the sum over the lower ranks (0 on the root)
  void broadcast(std::vector<char>& bytes) const;  // the root's bytes on every rank

  // Personalised exchange: send[r] goes to rank r, recv[r] is what rank r sent here (sizes
  // exchanged first; only non-empty messages travel).
  void exchange(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv) const;
  // What exchange() has sent to other ranks from this rank: bytes and messages (the halo's
  // traffic; the gathers of outputs are not counted).
  std::uint64_t sent_bytes() const { return sent_bytes_; }
  std::uint64_t sent_messages() const { return sent_messages_; }
  // The collective operations (reductions, broadcasts, gathers, exchange's size exchange) called.
  std::uint64_t collectives() const { return collectives_; }
  // The root receives every rank's bytes in rank order (its own first); other ranks get nothing.
  void gather(const std::vector<char>& mine, std::vector<char>& all) const;
  // The message of the lowest rank that has one (empty where none has), on every rank.
  std::string first_message(const std::string& local) const;
  void barrier() const;

 private:
  int rank_ = 0, size_ = 1;
  bool started_ = false;
  mutable std::uint64_t sent_bytes_ = 0, sent_messages_ = 0, collectives_ = 0;
};

// Whether an MPI launcher started this process (what init() would act on).
bool launched_by_mpi();
// Whether the build has MPI.
bool built_with_mpi();
// The MPI library's name and version ("Open MPI v4.1.4"), or "none".
std::string mpi_library();

}  // namespace seiche::parallel
