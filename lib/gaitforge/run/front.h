#pragma once
// A run's front: the non-dominated evaluations of a problem with objectives (opt/pareto_archive.h),
// each simulated once more, unrecorded, for the figures it is read by (speed, cost of
// transport, the trot rule: phase/quadruped/phase.cpp's scored_* metrics), written to
// RUN/front.csv. Its hypervolume (report/hypervolume.h) goes into best.json as
// front_hypervolume, for compare's tables.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/opt/optimizer.h"
#include "gaitforge/run/phase_problem.h"

namespace gaitforge {

struct FrontRow {
  FrontPoint point;
  std::vector<std::pair<std::string, double>> metrics;  // of its run again; empty for analytic
};

// Each point of `front` run again on `problem`'s workers (null: analytic, no metrics), in
// order.
std::vector<FrontRow> frontRows(PhaseProblem* problem, const std::vector<FrontPoint>& front);

// evaluation, fitness, objective_1.., the metrics every row has (in the first row's order),
// then the genes by name; "" for an empty front.
std::string frontCsv(const std::vector<Gene>& genes, const std::vector<FrontRow>& rows);

// A study's front of one phase: the rows of every run's front.csv that no row of any run
// dominates in objective_1 and objective_2 (of equal rows the first stays), with a first
// column `run` naming the run ("nsga2/seed-1"), ordered by objective_1, descending. `files`:
// (run name, front.csv path), in the order a tie should keep. "" when no file has a row.
// Throws InputError naming a file whose header differs from the first's.
std::string studyFrontCsv(const std::vector<std::pair<std::string, std::string>>& files);

// The hypervolume of a two-objective front above the reference point (failure_fitness,
// failure_fitness): what a failed evaluation scores in each objective, so that only a point
// better than failing adds. Empty for other objective counts or a non-finite reference.
std::optional<double> frontHypervolume(const std::vector<FrontPoint>& front,
                                       double failure_fitness);

}  // namespace gaitforge
