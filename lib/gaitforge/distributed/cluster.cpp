#include "gaitforge/distributed/cluster.h"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "gaitforge/core/error.h"

#ifdef GAITFORGE_WITH_MPI
#include <mpi.h>
#endif

namespace gaitforge::distributed {

namespace {

// Set by each launcher for the processes it starts: Open MPI's mpirun, PMI (MPICH's hydra,
// Slurm's srun --mpi=pmi2) and PMIx (srun --mpi=pmix, Open MPI 4 and later).
bool startedByLauncher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMI_RANK", "PMIX_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

int g_rank = 0;
int g_size = 1;

}  // namespace

#ifdef GAITFORGE_WITH_MPI

namespace {

bool g_open = false;  // MPI_Init_thread succeeded and MPI_Finalize is due

// Waiting without spinning a core: a few hundred microseconds of yielding (an answer is often
// that close), then short sleeps, then 1 ms sleeps for long waits (a rank waiting for the
// root's next batch while the root records its best run).
class PoliteWait {
 public:
  void pause() {
    const auto waited = std::chrono::steady_clock::now() - start_;
    if (waited < std::chrono::microseconds(300)) std::this_thread::yield();
    else if (waited < std::chrono::milliseconds(20))
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    else std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

void await(MPI_Request& request, MPI_Status* status = MPI_STATUS_IGNORE) {
  PoliteWait wait;
  for (;;) {
    int done = 0;
    MPI_Test(&request, &done, status);
    if (done) return;
    wait.pause();
  }
}

}  // namespace

bool mpiBuilt() { return true; }

ClusterSession::ClusterSession(int& argc, char**& argv) {
  if (!startedByLauncher()) return;
  // Only the thread that opened MPI calls it (run/distributed_*.cpp), so FUNNELED suffices.
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    std::cerr << "error: this MPI library offers no MPI_THREAD_FUNNELED\n";
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  g_open = true;
}

ClusterSession::~ClusterSession() {
  if (g_open) MPI_Finalize();
  g_open = false;
  g_rank = 0;
  g_size = 1;
}

void broadcast(std::string& bytes) {
  if (g_size == 1) return;
  std::uint64_t length = bytes.size();
  MPI_Request request;
  MPI_Ibcast(&length, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD, &request);
  await(request);
  bytes.resize(length);
  if (length == 0) return;
  GF_CHECK(length <= static_cast<std::uint64_t>(INT32_MAX),
           "a broadcast of " << length << " bytes is more than MPI can send at once");
  MPI_Ibcast(bytes.data(), static_cast<int>(length), MPI_BYTE, 0, MPI_COMM_WORLD, &request);
  await(request);
}

void send(int to, int tag, const std::string& bytes) {
  GF_CHECK(bytes.size() <= static_cast<std::size_t>(INT32_MAX), "a message is too long");
  MPI_Request request;
  MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD,
            &request);
  await(request);
}

namespace {

std::string receiveProbed(MPI_Status& status) {
  int length = 0;
  MPI_Get_count(&status, MPI_BYTE, &length);
  std::string bytes(static_cast<std::size_t>(length), '\0');
  MPI_Recv(bytes.data(), length, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

}  // namespace

std::string receive(int from, int tag) {
  // Probe first: the message's length is not known before it arrives.
  PoliteWait wait;
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(from, tag, MPI_COMM_WORLD, &arrived, &status);
    if (arrived) return receiveProbed(status);
    wait.pause();
  }
}

std::optional<Message> poll(int tag) {
  int arrived = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, tag, MPI_COMM_WORLD, &arrived, &status);
  if (!arrived) return std::nullopt;
  Message message;
  message.from = status.MPI_SOURCE;
  message.tag = status.MPI_TAG;
  message.bytes = receiveProbed(status);
  return message;
}

void abortJob(const std::string& message, int status) {
  std::cerr << "error: rank " << g_rank << " of " << g_size << ": " << message << std::endl;
  if (g_open) MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

#else  // built without MPI: one rank, nothing to send

bool mpiBuilt() { return false; }

ClusterSession::ClusterSession(int&, char**&) {
  if (startedByLauncher())
    std::cerr << "warning: started by an MPI launcher, but this gaitforge was built without "
                 "MPI: every process runs the whole job alone\n";
}
ClusterSession::~ClusterSession() = default;

void broadcast(std::string&) {}
void send(int, int, const std::string&) {
  throw Error("gaitforge was built without MPI: there is no other rank to send to");
}
std::string receive(int, int) {
  throw Error("gaitforge was built without MPI: there is no other rank to receive from");
}
std::optional<Message> poll(int) { return std::nullopt; }

void abortJob(const std::string& message, int status) {
  std::cerr << "error: " << message << std::endl;
  std::exit(status);
}

#endif

int rank() { return g_rank; }
int size() { return g_size; }

}  // namespace gaitforge::distributed
