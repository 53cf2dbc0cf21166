#pragma once
// Data-parallel training over MPI: `mpirun -np N usv train ...` starts N processes
// (ranks), each with its own envs and random streams; before every optimiser step each
// gradient is replaced by its mean over the ranks (one MPI_Allreduce), so all ranks take
// the same step and their networks stay identical. The engine is Open MPI (Debian's
// libopenmpi-dev), found at configure time; a build without it, or a process not started
// by mpirun, is a world of one rank and never calls MPI.
#include <cstdint>
#include <string>

#include "usv/nn/tensor.hpp"

namespace usv::parallel {

class World {
 public:
  // The process's world, set up on first use (MPI_Init when mpirun started it).
  static World& get();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool parallel() const { return size_ > 1; }
  // "rank 1 of 2" or "1 process", for logs.
  std::string describe() const;

  // Every rank's gradients become their mean over the ranks (the parameters' grad
  // tensors, packed into one buffer for one collective call). Collective: every rank
  // calls it with parameters of the same shapes, in the same order.
  void average_gradients(const nn::ParameterList<float>& parameters);
  // Rank 0's parameter values on every rank (networks start identical even when a
  // rank's initialisation would differ). Collective.
  void broadcast_parameters(const nn::ParameterList<float>& parameters);
  // Rank 0's bytes on every rank (a checkpoint's files, which only rank 0's host has).
  // Collective.
  void broadcast_bytes(std::string& bytes);
  // True on every rank when every rank's parameter values are rank 0's, bit for bit (a
  // checksum of each rank's values against rank 0's). Collective.
  bool same_on_every_rank(const nn::ParameterList<float>& parameters);
  // The sum over ranks. Collective.
  double sum(double value);
  long long sum(long long value);
  // The lowest value any rank gives (true on every rank if all passed true). Collective.
  bool all(bool value);
  // Ends every rank with `code` (MPI_Abort). A rank that fails alone must take the others
  // with it: they would wait for it in the next collective call, and the run would hang.
  [[noreturn]] void abort_all(int code) const;

  World(const World&) = delete;
  World& operator=(const World&) = delete;

 private:
  World();
  ~World();
  int rank_ = 0;
  int size_ = 1;
  bool initialised_ = false;
};

// The seed of rank `rank`'s copy of a random stream: rank 0 keeps `seed` itself, so a
// one-rank run gives the bytes of a run without mpirun.
std::uint64_t rank_seed(std::uint64_t seed, int rank);

// True when built with MPI (USV_WITH_MPI).
bool built_with_mpi();

}  // namespace usv::parallel
