#include "usv/parallel/data_parallel.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <vector>

#ifdef USV_WITH_MPI
#include <mpi.h>
#endif

namespace usv::parallel {

namespace {

// mpirun (Open MPI), and the PMI launchers of other MPIs, tell a process its place
// through the environment. Without them the process was started alone: no MPI_Init, so
// a plain `usv train` never waits for or warns about a missing MPI runtime.
bool started_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

std::size_t total_size(const nn::ParameterList<float>& parameters, bool grads) {
  std::size_t n = 0;
  for (const auto& p : parameters) n += static_cast<std::size_t>((grads ? p.grad : p.value)->size());
  return n;
}

#ifdef USV_WITH_MPI
void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}
#endif

}  // namespace

World& World::get() {
  static World world;
  return world;
}

World::World() {
#ifdef USV_WITH_MPI
  if (!started_by_mpirun()) return;
  int already = 0;
  MPI_Initialized(&already);
  if (!already) {
    check(MPI_Init(nullptr, nullptr), "MPI_Init");
    initialised_ = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
  if (started_by_mpirun())
    throw std::runtime_error(
        "started by mpirun, but this build has no MPI: install libopenmpi-dev and rebuild "
        "(tools/build.sh)");
#endif
}

World::~World() {
#ifdef USV_WITH_MPI
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (initialised_ && !finalised) MPI_Finalize();
#endif
}

void World::abort_all(int code) const {
  std::cout.flush();
  std::cerr.flush();
#ifdef USV_WITH_MPI
  if (initialised_ || size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::_Exit(code);
}

std::string World::describe() const {
  if (size_ == 1) return "1 process";
  return "rank " + std::to_string(rank_) + " of " + std::to_string(size_);
}

void World::average_gradients(const nn::ParameterList<float>& parameters) {
  if (size_ == 1) return;
#ifdef USV_WITH_MPI
  std::vector<float> buffer(total_size(parameters, true));
  std::size_t at = 0;
  for (const auto& p : parameters) {
    std::copy(p.grad->data(), p.grad->data() + p.grad->size(), buffer.data() + at);
    at += static_cast<std::size_t>(p.grad->size());
  }
  check(MPI_Allreduce(MPI_IN_PLACE, buffer.data(), static_cast<int>(buffer.size()), MPI_FLOAT,
                      MPI_SUM, MPI_COMM_WORLD),
        "MPI_Allreduce of the gradients");
  const float scale = 1.0f / static_cast<float>(size_);
  at = 0;
  for (const auto& p : parameters) {
    float* g = p.grad->data();
    for (Eigen::Index i = 0; i < p.grad->size(); ++i) g[i] = buffer[at + static_cast<std::size_t>(i)] * scale;
    at += static_cast<std::size_t>(p.grad->size());
  }
#endif
}

void World::broadcast_parameters(const nn::ParameterList<float>& parameters) {
  if (size_ == 1) return;
#ifdef USV_WITH_MPI
  std::vector<float> buffer(total_size(parameters, false));
  std::size_t at = 0;
  for (const auto& p : parameters) {
    std::copy(p.value->data(), p.value->data() + p.value->size(), buffer.data() + at);
    at += static_cast<std::size_t>(p.value->size());
  }
  check(MPI_Bcast(buffer.data(), static_cast<int>(buffer.size()), MPI_FLOAT, 0, MPI_COMM_WORLD),
        "MPI_Bcast of the parameters");
  at = 0;
  for (const auto& p : parameters) {
    std::copy(buffer.data() + at, buffer.data() + at + p.value->size(), p.value->data());
    at += static_cast<std::size_t>(p.value->size());
  }
#endif
}

void World::broadcast_bytes(std::string& bytes) {
  if (size_ == 1) return;
#ifdef USV_WITH_MPI
  long long n = rank_ == 0 ? static_cast<long long>(bytes.size()) : 0;
  check(MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast of a size");
  bytes.resize(static_cast<std::size_t>(n));
  // MPI counts are ints: pieces of at most 1 GiB.
  constexpr long long kPiece = 1LL << 30;
  for (long long at = 0; at < n; at += kPiece) {
    check(MPI_Bcast(bytes.data() + at, static_cast<int>(std::min(kPiece, n - at)), MPI_BYTE, 0,
                    MPI_COMM_WORLD),
          "MPI_Bcast of bytes");
  }
#endif
}

bool World::same_on_every_rank(const nn::ParameterList<float>& parameters) {
  if (size_ == 1) return true;
  // FNV-1a over the values' bytes: equal values give equal sums, and a rank whose values
  // differ in any bit is all but certain to give another.
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& p : parameters) {
    const auto* b = reinterpret_cast<const unsigned char*>(p.value->data());
    for (std::size_t i = 0; i < static_cast<std::size_t>(p.value->size()) * sizeof(float); ++i)
      h = (h ^ b[i]) * 1099511628211ull;
  }
  std::uint64_t leader = h;
#ifdef USV_WITH_MPI
  check(MPI_Bcast(&leader, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast of a checksum");
#endif
  return all(h == leader);
}

double World::sum(double value) {
#ifdef USV_WITH_MPI
  if (size_ > 1)
    check(MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
#endif
  return value;
}

long long World::sum(long long value) {
#ifdef USV_WITH_MPI
  if (size_ > 1)
    check(MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD),
          "MPI_Allreduce");
#endif
  return value;
}

bool World::all(bool value) {
#ifdef USV_WITH_MPI
  if (size_ > 1) {
    int v = value ? 1 : 0;
    check(MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
    return v != 0;
  }
#endif
  return value;
}

std::uint64_t rank_seed(std::uint64_t seed, int rank) {
  if (rank == 0) return seed;
  // splitmix64 of seed and rank: streams far apart for neighbouring ranks.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(rank);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

bool built_with_mpi() {
#ifdef USV_WITH_MPI
  return true;
#else
  return false;
#endif
}

}  // namespace usv::parallel
