// gaitforge: evolve gaits in Simbody simulations and compare optimizers on the same cost.
// The program only parses its arguments and calls the library.
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <regex>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/results_root.h"
#include "gaitforge/report/contrast.h"
#include "gaitforge/report/plots.h"
#include "gaitforge/report/results_page.h"
#include "gaitforge/report/time_series_export.h"
#include "gaitforge/report/animation.h"
#include "gaitforge/run/body_export.h"
#include "gaitforge/run/new_study.h"
#include "gaitforge/distributed/cluster.h"
#include "gaitforge/run/compare.h"
#include "gaitforge/run/distributed_compare.h"
#include "gaitforge/run/distributed_run.h"
#include "gaitforge/run/evaluate.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/run/replay.h"
#include "gaitforge/run/results_folder.h"
#include "gaitforge/run/runner.h"
#include "gaitforge/sim/simulation_guard.h"  // Interrupted
#include "gaitforge/study/catalog_markdown.h"
#include "gaitforge/study/parser.h"
#include "gaitforge/study/trials_file.h"

namespace {

// Exit statuses: 0 success, 1 a run failed, 2 bad input (nothing was run or written),
// 130 stopped by Ctrl-C (finished runs and the interrupted one are written).
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

std::atomic<bool> g_stop{false};

// The first Ctrl-C (or SIGTERM) asks the run to stop: evaluations in flight end at their next
// integrator step and what exists is written. A second one exits at once.
extern "C" void onInterrupt(int) {
  if (g_stop.exchange(true)) _exit(kExitInterrupted);
}

// Threads or jobs beyond a small multiple of the cores only cost memory and scheduling, and
// tens of thousands exhaust the process table.
int maxWorkers() {
  return 4 * std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void checkWorkers(const char* option, int value) {
  if (value > maxWorkers())
    throw gaitforge::InputError(std::string(option) + " " + std::to_string(value) +
                                " is more than this machine can use: at most " +
                                std::to_string(maxWorkers()) + " (4 per core), or 0 for one per core");
}

// Seeds are 0 to 2^63 - 1, written in decimal: "-1" or "2^64" must not wrap around.
std::uint64_t parseSeed(const std::string& text) {
  static const std::regex digits("[0-9]{1,19}");
  if (std::regex_match(text, digits)) {
    const unsigned long long value = std::stoull(text);
    if (value <= 9223372036854775807ull) return value;
  }
  throw gaitforge::InputError("--seed " + text +
                              ": must be a whole number from 0 to 9223372036854775807 (2^63 - 1)");
}

// `path` made absolute against the working folder the program started in ("" stays ""). The
// paths a command is given are resolved so once, before any work: simbody-cmaes makes a scratch
// folder the process's working folder while Simbody's c-cmaes runs (simopt/simbody_cmaes.cpp),
// and a relative path that another thread used meanwhile (a comparison's tables, a run's files,
// a hand-over read) would resolve inside it: "cannot write two/summary.md" on rank 0 of an MPI
// comparison.
std::string absolutePath(const std::string& path) {
  return path.empty() ? path : std::filesystem::absolute(path).string();
}

// Set once the ranks of an MPI job start talking to each other.
bool g_ranks_talking = false;

// Ends the program on an error. Alone, or in an MPI job before its ranks talk (every rank
// reads the same study and arguments, and meets the same error), with the message (printed by
// rank 0 only) and `status`; once the ranks talk, the whole job, since the others would wait
// for this one forever.
int fail(const std::string& message, int status) {
  if (g_ranks_talking) gaitforge::distributed::abortJob(message, status);
  if (gaitforge::distributed::isRoot()) std::cerr << "error: " << message << "\n";
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  // MPI opens only when an MPI launcher started the program (doc/distributed.md).
  const gaitforge::distributed::ClusterSession cluster(argc, argv);
  CLI::App app{"gaitforge: evolve legged gaits in Simbody and compare optimizers"};
  app.require_subcommand(1);
  // Which Simbody the program was linked against matters for speed (doc/performance.md).
  app.set_version_flag("--version", "gaitforge " GAITFORGE_VERSION "\n" GAITFORGE_SIMBODY_BUILD "\n" GAITFORGE_MPI_BUILD);

  std::string study_path;
  gaitforge::RunRequest request;
  std::string seed_text;
  CLI::App* run = app.add_subcommand("run", "optimize every phase of a study file");
  run->add_option("study", study_path, "study file (TOML)")->required();
  run->add_option("--out", request.out_dir, "results folder")->required();
  auto* seed_option =
      run->add_option("--seed", seed_text, "run only this seed, 0 to 2^63 - 1 (default: the study's)");
  run->add_option("--threads", request.threads, "worker threads (0 = one per core)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--budget", request.budget, "evaluation budget of the study")
      ->check(CLI::IsMember({"quick", "full"}));
  run->add_flag("--resume", request.resume,
                "continue the runs an earlier run into --out left unfinished (stopped or killed),"
                " keep its finished ones");

  gaitforge::CompareRequest compare_request;
  CLI::App* compare = app.add_subcommand(
      "compare", "run every optimizer of a study over every seed and compare them");
  compare->add_option("study", study_path, "study file (TOML)")->required();
  compare->add_option("--out", compare_request.out_dir, "results folder")->required();
  compare->add_option("--jobs", compare_request.jobs, "runs side by side (0 = one per core)")
      ->check(CLI::NonNegativeNumber);
  compare->add_option("--budget", compare_request.budget, "evaluation budget of the study")
      ->check(CLI::IsMember({"quick", "full"}));
  compare->add_flag("--resume", compare_request.resume,
                    "keep the finished runs of an earlier comparison of the same study in --out and "
                    "continue the unfinished ones");

  std::string phase_name, gene_text, start_file, evaluate_out, trials_file;
  CLI::App* evaluate = app.add_subcommand(
      "evaluate", "simulate one phase once with the given genes and print its fitness and metrics");
  evaluate->add_option("study", study_path, "study file (TOML)")->required();
  evaluate->add_option("--phase", phase_name, "the study's phase to simulate")->required();
  evaluate->add_option("--genes", gene_text, "gene values in the study's order: a,b,c,...")
      ->required();
  evaluate->add_option("--start", start_file,
                       "handover.json to start from (instead of the phase's start_file; needed "
                       "for a phase with start_from)");
  evaluate->add_option("--out", evaluate_out,
                       "also write evaluation.json, timeseries.csv and handover.json here "
                       "(with --trials: trials.csv)");
  evaluate->add_option("--trials", trials_file,
                       "instead of one run, replay the genes under each robustness trial of "
                       "this file (pushes, slopes, bumps, friction) and print, per trial, "
                       "survival, speed and heading");

  std::string export_dir, export_format = "csv";
  CLI::App* export_cmd = app.add_subcommand(
      "export", "write the best run's time series of each phase to RESULTS_DIR/export/");
  export_cmd->add_option("results", export_dir, "results folder of a run or comparison")
      ->required();
  export_cmd->add_option("--format", export_format,
                         "csv (the run's timeseries.csv) or sto (OpenSim Storage, angles in "
                         "degrees)")
      ->check(CLI::IsMember({"csv", "sto"}));

  std::string report_dir, report_out;
  CLI::App* report_cmd = app.add_subcommand(
      "report", "write one self-contained HTML page of a results folder: its tables, plots and "
                "a 3D replay of the best run (doc/results-page.md)");
  report_cmd->add_option("results", report_dir, "results folder of a run or comparison")
      ->required();
  report_cmd->add_option("--out", report_out, "the page (default RESULTS/report.html)");
  std::string report_reference;
  report_cmd->add_option("--reference", report_reference,
                         "a run folder shown beside the results, labelled as the full-budget "
                         "reference (tests/data/reference/flagship_trot: the flagship trot)");

  std::string plot_dir;
  CLI::App* plot_cmd = app.add_subcommand(
      "plot", "draw the figures of a results folder (PNG beside their data, via gnuplot)");
  plot_cmd->add_option("results", plot_dir, "results folder of a run or comparison")->required();

  std::string animate_dir;
  gaitforge::AnimationOptions animation;
  CLI::App* animate_cmd = app.add_subcommand(
      "animate", "draw each run's best individual as an animated GIF at real time (side and top "
                 "views, feet coloured by contact), RUN/animation.gif; at most " +
                     std::to_string(gaitforge::kMaxAnimationFrames) +
                     " frames (4 minutes at 25 fps)");
  animate_cmd->add_option("results", animate_dir, "results folder of a run or comparison")
      ->required();
  animate_cmd->add_option("--fps", animation.fps, "frames per second: 10, 20, 25 or 50");
  animate_cmd->add_option("--view", animation.view_m, "width of each view, m (default 0.8)");

  gaitforge::ReplayRequest replay_request;
  CLI::App* replay_cmd = app.add_subcommand(
      "replay", "show the best run of a results folder in Simbody's visualizer");
  replay_cmd->add_option("results", replay_request.results_dir, "results folder")->required();
  replay_cmd->add_option("--phase", replay_request.phase, "which phase's best run (default: first)");
  replay_cmd->add_option("--speed", replay_request.speed,
                         "simulated seconds per real second (default 1: real time)")
      ->check(CLI::PositiveNumber);

  std::string contrast_a, contrast_b, contrast_phase;
  CLI::App* contrast_cmd = app.add_subcommand(
      "contrast", "the same phase's runs of two results folders side by side: median fitness, "
                  "cost of transport, the gait rule kept, and rank-sum p");
  contrast_cmd->add_option("first", contrast_a, "results folder")->required();
  contrast_cmd->add_option("second", contrast_b, "results folder")->required();
  contrast_cmd->add_option("--phase", contrast_phase, "which phase (default: the one there is)");

  std::string urdf_body, urdf_out;
  CLI::App* export_urdf_cmd = app.add_subcommand(
      "export-urdf", "write a body file (studies/bodies/) as URDF, for any URDF viewer or "
                     "simulator (doc/urdf.md)");
  export_urdf_cmd->add_option("body", urdf_body, "body file")->required()->check(CLI::ExistingFile);
  export_urdf_cmd->add_option("--out", urdf_out, "the URDF file to write")->required();

  std::string new_urdf, new_feet, new_pattern, new_posture, new_out;
  CLI::App* new_study_cmd = app.add_subcommand(
      "new-study", "write a starter study for a URDF robot: it stands, then walks an open-loop "
                   "gait pattern (doc/urdf.md)");
  new_study_cmd->add_option("--urdf", new_urdf, "the robot's URDF file")
      ->required()
      ->check(CLI::ExistingFile);
  new_study_cmd->add_option("--feet", new_feet, "its foot links, each with a sphere collision: "
                                                "LINK,LINK,...")
      ->required();
  new_study_cmd->add_option("--pattern", new_pattern,
                            "the gait pattern (trot, pace, bound, walk, tripod, ripple, wave, "
                            "tetrapod, alternating); default trot for 4 feet, tripod for 6");
  new_study_cmd->add_option("--posture", new_posture,
                            "the start posture, JOINT=RAD,...; default the URDF's zero pose "
                            "clamped into the joints' limits");
  new_study_cmd->add_option("--out", new_out, "the study file to write (not an existing one)")
      ->required();

  CLI::App* catalog_cmd = app.add_subcommand(
      "catalog", "print every model, cost, gene, option and optimizer setting a study can name");

  // CLI11 would say only "A subcommand is required" for a misspelt one.
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      known = known || sub->get_name() == argv[1];
    }
    if (!known) {
      std::cerr << "error: unknown subcommand '" << argv[1] << "'; valid subcommands: " << names
                << "\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : kExitBadInput;
  }

  try {
    // Before any command's work: every long operation below is given &g_stop.
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    for (std::string* path : {&study_path, &request.out_dir, &compare_request.out_dir, &start_file,
                              &evaluate_out, &trials_file})
      *path = absolutePath(*path);
    if (gaitforge::distributed::size() > 1 && !*run && !*compare)
      throw gaitforge::InputError(
          "only run and compare spread over the processes of an MPI job: start '" +
          app.get_subcommands().front()->get_name() + "' without mpirun");
    if (*catalog_cmd) {
      std::cout << gaitforge::study::catalogMarkdown(gaitforge::catalog());
      return 0;
    }
    if (*new_study_cmd) {
      gaitforge::NewStudyRequest r;
      r.urdf = new_urdf;
      r.feet = gaitforge::parseNameList(new_feet, "--feet");
      r.pattern = new_pattern;
      if (!new_posture.empty()) r.posture = gaitforge::parsePostureList(new_posture);
      r.out = new_out;
      std::cout << gaitforge::writeStarterStudy(r) << "\n";
      return 0;
    }
    if (*export_urdf_cmd) {
      const std::string urdf = gaitforge::bodyFileAsUrdf(urdf_body);  // refused before writing
      gaitforge::writeFileAtomically(absolutePath(urdf_out), urdf);
      std::cout << absolutePath(urdf_out) << "\n";
      return 0;
    }
    if (*contrast_cmd) {
      std::cout << gaitforge::contrastMarkdown(
          {contrast_a, gaitforge::runsOfPhase(contrast_a, contrast_phase)},
          {contrast_b, gaitforge::runsOfPhase(contrast_b, contrast_phase)});
      return 0;
    }
    if (*replay_cmd) {
      gaitforge::replayBestRun(replay_request, std::cerr, &g_stop);
      return 0;
    }
    // The folder a command writes into is the root of its writes: no link inside it is
    // followed (core/results_root.h; run, compare and evaluate claim theirs as ResultsFolder).
    std::optional<gaitforge::ResultsRoot> root;
    if (*animate_cmd) root.emplace(animate_dir, /*create=*/false);
    if (*plot_cmd) root.emplace(plot_dir, /*create=*/false);
    if (*export_cmd) root.emplace(export_dir, /*create=*/false);
    if (*report_cmd && report_out.empty()) root.emplace(report_dir, /*create=*/false);
    if (*report_cmd) {
      std::cout << gaitforge::writeResultsPage(report_dir, report_out, report_reference) << "\n";
      return 0;
    }
    if (*animate_cmd) {
      for (const auto& path : gaitforge::animateResults(animate_dir, animation, &g_stop))
        std::cout << path << "\n";
      return g_stop.load() ? kExitInterrupted : 0;
    }
    if (*plot_cmd) {
      for (const auto& path : gaitforge::plotResults(plot_dir, &g_stop)) std::cout << path << "\n";
      return g_stop.load() ? kExitInterrupted : 0;
    }
    if (*export_cmd) {
      for (const auto& path : gaitforge::exportBestTimeSeries(export_dir, export_format, &g_stop))
        std::cout << path << "\n";
      return g_stop.load() ? kExitInterrupted : 0;
    }
    // Everything is validated before anything runs or any folder is created.
    checkWorkers("--threads", request.threads);
    checkWorkers("--jobs", compare_request.jobs);
    if (*seed_option) request.seed = parseSeed(seed_text);
    if (*run || *compare) gaitforge::journalLimit();  // a bad GAITFORGE_JOURNAL_LIMIT, refused
    const auto spec = gaitforge::study::parseStudyFile(study_path, gaitforge::catalog());
    // In an MPI job, rank 0 alone claims the results folder and writes results; the others
    // serve it (run/distributed_run.h, run/distributed_compare.h).
    namespace mpi = gaitforge::distributed;
    const bool spread = mpi::size() > 1 && (*run || *compare);
    g_ranks_talking = spread;
    if (spread && !mpi::isRoot()) {
      if (*compare) root.emplace(compare_request.out_dir);  // these ranks write run folders too
      if (*run) gaitforge::serveEvaluations(spec, request.threads, &g_stop);
      else gaitforge::runDistributedComparison(spec, compare_request, &g_stop, std::cerr);
      return g_stop.load() ? kExitInterrupted : 0;
    }
    std::optional<gaitforge::EvaluationService> evaluation_service;
    if (spread && *run) evaluation_service.emplace(spec, &g_stop);
    // The results folder is claimed (created, locked, test-written) before the first
    // evaluation, so that a run never ends by finding it cannot keep its results.
    std::optional<gaitforge::ResultsFolder> folder;
    if (*run) folder.emplace(request.out_dir);
    if (*compare) folder.emplace(compare_request.out_dir);
    std::vector<double> gene_values;
    std::vector<gaitforge::TrialSpec> trials;
    if (*evaluate) {
      gene_values = gaitforge::parseGeneList(gene_text);
      gaitforge::checkEvaluation(spec, phase_name, gene_values, start_file);
      if (!trials_file.empty()) trials = gaitforge::study::readTrialsFile(trials_file);
      if (evaluate->count("--out") > 0) folder.emplace(evaluate_out);
    }

    // An evaluation that Ctrl-C cuts short throws Interrupted: nothing of it is printed or
    // written.
    if (*evaluate && !trials.empty()) {
      const auto outcomes =
          gaitforge::evaluateTrials(spec, phase_name, gene_values, start_file, trials, &g_stop);
      if (!evaluate_out.empty())
        gaitforge::writeFileAtomically(
            (std::filesystem::path(evaluate_out) / "trials.csv").string(),
            gaitforge::trialsCsv(outcomes));
      std::cout << gaitforge::trialsTable(outcomes);
      return 0;
    }
    if (*evaluate) {
      const auto result =
          gaitforge::evaluateGenes(spec, phase_name, gene_values, start_file, &g_stop);
      if (!evaluate_out.empty()) gaitforge::writeEvaluationFolder(evaluate_out, result);
      std::cout << gaitforge::evaluationJson(result).dump(2) << "\n";
      return result.outcome.evaluation.countsAsFailed() ? kExitFailure : 0;
    }
    if (*compare) {
      const auto runs =
          spread ? gaitforge::runDistributedComparison(spec, compare_request, &g_stop, std::cerr)
                 : gaitforge::runComparison(spec, compare_request, &g_stop, std::cerr);
      std::cout << gaitforge::summaryMarkdown(spec, compare_request.budget, runs);
    } else {
      const auto runs = gaitforge::runStudy(spec, request, &g_stop, std::cerr);
      std::cout << "study " << spec.name << ", budget " << request.budget << ", results in "
                << request.out_dir << "\n"
                << gaitforge::formatSummary(runs);
    }
    return g_stop.load() ? kExitInterrupted : 0;
  } catch (const gaitforge::Interrupted& e) {
    return fail(e.what(), kExitInterrupted);
  } catch (const gaitforge::InputError& e) {
    return fail(e.what(), kExitBadInput);
  } catch (const std::exception& e) {
    return fail(e.what(), kExitFailure);
  }
}
