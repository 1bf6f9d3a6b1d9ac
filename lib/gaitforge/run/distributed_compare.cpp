#include "gaitforge/run/distributed_compare.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <future>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/distributed/cluster.h"
#include "gaitforge/distributed/wire.h"
#include "gaitforge/run/checkpoint.h"  // fingerprint
#include "gaitforge/run/distributed_run.h"  // putJobIdentity, checkJobIdentity
#include "gaitforge/run/handover.h"
#include "gaitforge/run/results_folder.h"

namespace gaitforge {

namespace {

namespace mpi = distributed;

// Message tags: a rank asks for a run, rank 0 answers, a rank says its run is done.
enum Tag : int { kAsk = 11, kAnswer = 12, kDone = 13 };
// What rank 0 answers.
enum Answer : std::uint8_t { kRun = 1, kWait = 2, kOver = 3 };

// How long a rank told to wait leaves rank 0 alone, and how often a rank looks at its slots
// and messages: small against any run.
constexpr auto kWaitBeforeAsking = std::chrono::milliseconds(50);
constexpr auto kLoopPause = std::chrono::milliseconds(2);

struct Slot {
  std::size_t task;
  std::future<RunRecord> record;
};

int slotCount(const CompareRequest& request) {
  return request.jobs > 0 ? request.jobs
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

bool ready(const Slot& slot) {
  return slot.record.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

// The run goes on in its own thread. What it captures by reference (the study, the request,
// the stream) lives in main; the task itself is copied, as the list of tasks belongs to the
// caller.
Slot startRun(const study::StudySpec& spec, const CompareRequest& request,
              const std::vector<ComparisonTask>& tasks, std::size_t index,
              std::vector<HandoverStep> prelude, const std::atomic<bool>* stop,
              std::ostream& progress) {
  return {index, std::async(std::launch::async, [&spec, &request, task = tasks[index],
                                                 prelude = std::move(prelude), stop,
                                                 &progress] {
            return runComparisonTask(spec, request, task, prelude, stop, progress);
          })};
}

std::vector<FinishedRun> scheduleRuns(const study::StudySpec& spec, const CompareRequest& request,
                                      std::atomic<bool>* stop, std::ostream& progress,
                                      std::vector<Slot>& local) {
  const std::vector<ComparisonTask> tasks = comparisonTasks(spec);
  prepareComparisonFolder(spec, request, tasks, progress);
  progress << fmt::format("compare over MPI: {} ranks, {} runs side by side on each\n",
                          mpi::size(), slotCount(request))
           << std::flush;
  std::vector<FinishedRun> runs;
  HandoverBook book;
  int ranks_told_over = 0;
  auto folderOf = [&](const ComparisonTask& task) {
    return runFolder(request.out_dir, task.phase->name, task.optimizer->name, task.seed);
  };
  auto record = [&](FinishedRun run, const std::optional<Handover>& handover) {
    const BestRun& b = run.best;
    if (handover) book.add(b.phase, b.optimizer, b.seed, *handover);
    runs.push_back(std::move(run));
    progress << comparisonProgressLine(runs.back().best, runs.size(), tasks.size())
             << std::flush;
    writeComparisonTables(spec, request, runs);
  };

  for (const auto& phase : spec.phases) {
    std::deque<std::size_t> pending;
    for (std::size_t i = 0; i < tasks.size(); ++i)
      if (tasks[i].phase == &phase) pending.push_back(i);
    // No rank runs more than its share of the phase at once, so that the first ranks to ask
    // (rank 0 first of all) do not take every run while other ranks sit idle.
    const int share = static_cast<int>((pending.size() + mpi::size() - 1) / mpi::size());
    std::vector<int> running(static_cast<std::size_t>(mpi::size()), 0);  // per rank but 0
    long handed_out = 0;  // runs on other ranks not yet reported done
    // The next run to hand out; kept runs (resume) are taken as they are on the way.
    auto next = [&]() -> std::optional<std::size_t> {
      while (!pending.empty()) {
        if (stop && stop->load()) {
          pending.clear();
          break;
        }
        const std::size_t i = pending.front();
        pending.pop_front();
        if (request.resume) {
          std::optional<Handover> handover;
          std::optional<FinishedRun> kept =
              keptRun(spec, request.budget, folderOf(tasks[i]), &handover, progress);
          if (kept) {
            if (handover) book.add(kept->best.phase, kept->best.optimizer, kept->best.seed,
                                   *handover);
            runs.push_back(std::move(*kept));
            continue;
          }
        }
        return i;
      }
      return std::nullopt;
    };
    for (;;) {
      for (auto it = local.begin(); it != local.end();) {
        if (!ready(*it)) {
          ++it;
          continue;
        }
        const RunRecord done = it->record.get();
        it = local.erase(it);
        record(finishedRunOf(done), done.handover);
      }
      while (static_cast<int>(local.size()) < std::min(slotCount(request), share)) {
        const std::optional<std::size_t> i = next();
        if (!i) break;
        const ComparisonTask& task = tasks[*i];
        local.push_back(startRun(spec, request, tasks, *i,
                                 book.preludeFor(*task.phase, task.optimizer->name, task.seed),
                                 stop, progress));
      }
      while (const std::optional<mpi::Message> ask = mpi::poll(kAsk)) {
        // A rank that had its Ctrl-C stops the comparison, as rank 0's own would.
        if (mpi::WireReader(ask->bytes).get<std::uint8_t>() != 0) stop->store(true);
        mpi::WireWriter answer;
        const std::size_t asker = static_cast<std::size_t>(ask->from);
        std::optional<std::size_t> i;
        if (running[asker] < share) i = next();
        if (i) {
          const ComparisonTask& task = tasks[*i];
          answer.put<std::uint8_t>(kRun)
              .put<std::uint64_t>(*i)
              .put(preludeJson(book.preludeFor(*task.phase, task.optimizer->name, task.seed))
                       .dump());
          putJobIdentity(answer, fingerprint(spec.source));
          ++handed_out;
          ++running[asker];
        } else if (stop->load()) {
          answer.put<std::uint8_t>(kOver);
          ++ranks_told_over;
        } else {
          answer.put<std::uint8_t>(kWait);
        }
        mpi::send(ask->from, kAnswer, answer.bytes());
      }
      while (const std::optional<mpi::Message> done = mpi::poll(kDone)) {
        --handed_out;
        --running[static_cast<std::size_t>(done->from)];
        mpi::WireReader in(done->bytes);
        const auto i = in.get<std::uint64_t>();
        const bool ok = in.get<std::uint8_t>() != 0;
        const std::string why = in.getString();
        GF_CHECK(i < tasks.size(), "rank " << done->from << " finished run " << i
                                           << " of only " << tasks.size());
        const std::string folder = folderOf(tasks[i]);
        GF_CHECK(ok, "rank " << done->from << ": run " << folder << " failed: " << why);
        std::optional<Handover> handover;
        try {
          FinishedRun run = readRunFolder(folder, &handover);
          if (run.best.stopped_early) stop->store(true);  // that rank had its Ctrl-C
          record(std::move(run), handover);
        } catch (const Error& e) {
          throw Error(fmt::format("rank {} ran {}, but rank 0 cannot read it back ({}): is the "
                                  "results folder on a file system every rank shares?",
                                  done->from, folder, e.what()));
        }
      }
      if (pending.empty() && local.empty() && handed_out == 0) break;
      std::this_thread::sleep_for(kLoopPause);
    }
  }
  // Once more with every run: runs kept on the way (resume) do not rewrite the tables.
  if (!runs.empty()) writeComparisonTables(spec, request, runs);
  // Every other rank is told the comparison is over the next time it asks.
  while (ranks_told_over < mpi::size() - 1) {
    if (const std::optional<mpi::Message> ask = mpi::poll(kAsk)) {
      mpi::send(ask->from, kAnswer, mpi::WireWriter().put<std::uint8_t>(kOver).bytes());
      ++ranks_told_over;
    } else {
      std::this_thread::sleep_for(kLoopPause);
    }
  }
  return runs;
}

void takeRuns(const study::StudySpec& spec, const CompareRequest& request,
              const std::atomic<bool>* stop, std::ostream& progress, std::vector<Slot>& local) {
  const std::vector<ComparisonTask> tasks = comparisonTasks(spec);
  bool over = false;
  auto ask_after = std::chrono::steady_clock::now();
  for (;;) {
    for (auto it = local.begin(); it != local.end();) {
      if (!ready(*it)) {
        ++it;
        continue;
      }
      mpi::WireWriter done;
      done.put<std::uint64_t>(it->task);
      try {
        it->record.get();
        done.put<std::uint8_t>(1).put(std::string());
      } catch (const std::exception& e) {
        done.put<std::uint8_t>(0).put(std::string(e.what()));
      }
      it = local.erase(it);
      mpi::send(0, kDone, done.bytes());
    }
    if (over && local.empty()) return;
    // After this rank's Ctrl-C it asks once more, saying so, and is told the comparison is
    // over (rank 0 stops handing out runs to anyone).
    const bool stopping = stop && stop->load();
    if (!over && (static_cast<int>(local.size()) < slotCount(request) || stopping) &&
        std::chrono::steady_clock::now() >= ask_after) {
      mpi::send(0, kAsk, mpi::WireWriter().put<std::uint8_t>(stopping ? 1 : 0).bytes());
      const std::string answer = mpi::receive(0, kAnswer);
      mpi::WireReader in(answer);
      const auto what = in.get<std::uint8_t>();
      if (what == kRun) {
        const auto i = in.get<std::uint64_t>();
        GF_CHECK(i < tasks.size(), "rank 0 handed out run " << i << " of only " << tasks.size());
        auto prelude = preludeFromJson(nlohmann::json::parse(in.getString()));
        checkJobIdentity(in, spec);
        local.push_back(startRun(spec, request, tasks, i, std::move(prelude), stop, progress));
        continue;  // another free slot asks at once
      }
      if (what == kOver) over = true;
      else ask_after = std::chrono::steady_clock::now() + kWaitBeforeAsking;
    }
    std::this_thread::sleep_for(kLoopPause);
  }
}

}  // namespace

std::vector<FinishedRun> runDistributedComparison(const study::StudySpec& spec,
                                                  const CompareRequest& request,
                                                  std::atomic<bool>* stop,
                                                  std::ostream& progress) {
  // The runs in flight outlive the handlers below: a rank that fails ends the whole job at
  // once (finished runs are on disk, the others keep their checkpoints) instead of waiting
  // for its other runs to end.
  std::vector<Slot> local;
  try {
    if (mpi::isRoot()) return scheduleRuns(spec, request, stop, progress, local);
    takeRuns(spec, request, stop, progress, local);
  } catch (const InputError& e) {
    mpi::abortJob(e.what(), 2);
  } catch (const std::exception& e) {
    mpi::abortJob(e.what());
  }
  return {};
}

}  // namespace gaitforge
