#pragma once
// The processes of one job started by mpirun or srun, numbered 0 … size-1 (MPI's ranks), and
// the few ways they talk. Rank 0 is the root: it owns the optimizer and the results folder
// (doc/distributed.md). A program built without MPI, or started without a launcher, is one
// rank of a cluster of size 1, and nothing here sends anything.
//
// Messages are byte strings (distributed/wire.h packs them). Every wait polls and sleeps, so
// an idle rank leaves its core to the ranks that compute (MPI's own blocking calls spin).
// Only the thread that opened the ClusterSession may call these functions.
#include <optional>
#include <string>

namespace gaitforge::distributed {

// True when this program was built with MPI.
bool mpiBuilt();

// Opens MPI for the life of the object when the program was started by an MPI launcher
// (mpirun, mpiexec or srun set their rank in the environment); otherwise does nothing. At
// most one per process.
class ClusterSession {
 public:
  ClusterSession(int& argc, char**& argv);
  ~ClusterSession();
  ClusterSession(const ClusterSession&) = delete;
  ClusterSession& operator=(const ClusterSession&) = delete;
};

int rank();  // 0 without MPI
int size();  // 1 without MPI
inline bool isRoot() { return rank() == 0; }

// Rank 0's `bytes` to every rank (collective: every rank calls it, in the same order).
void broadcast(std::string& bytes);

// Point-to-point, for claiming parts of a batch (run/distributed_run.h) and handing out whole
// runs (run/distributed_compare.h). `tag` tells the kinds of message apart.
void send(int to, int tag, const std::string& bytes);
struct Message {
  int from = 0;
  int tag = 0;
  std::string bytes;
};
// The next message with `tag` from `from`, waiting for it.
std::string receive(int from, int tag);
// A message with `tag` from any rank if one has arrived, without waiting.
std::optional<Message> poll(int tag);

// Ends the whole job at once, every rank, with `message` on this rank's stderr (naming it).
[[noreturn]] void abortJob(const std::string& message, int status = 1);

}  // namespace gaitforge::distributed
