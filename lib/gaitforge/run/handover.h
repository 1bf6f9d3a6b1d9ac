#pragma once
// Phase hand-over: a phase that starts where earlier phases ended (study key start_from or
// start_file). A hand-over is the chain of phases that led to a state, each with its spec and
// the genes it ran, plus the state itself (q, u) as a record. The later phase re-simulates the
// chain on its own model (so a pitch-only standing phase can hand over to a roll-pitch-yaw
// walking model, whose extra joints simply stay still) and checks nothing else: the chain is
// the hand-over, the state is for reading and for tests.
//
// Every simulated run whose phase supports hand-over writes DIR/<phase>/<optimizer>/seed-N/
// handover.json: the steps of its own prelude, then itself with its best genes.
#include <string>
#include <vector>

#include <SimTKcommon.h>
#include <nlohmann/json.hpp>

#include "gaitforge/phase/descriptor.h"  // HandoverStep
#include "gaitforge/study/study.h"

namespace gaitforge {

struct Handover {
  std::vector<HandoverStep> steps;  // oldest first; the last one ended in the state below
  double time = 0.0;                // simulated time of the last step's end, s
  std::vector<double> q, u;         // that state's generalized coordinates and speeds
};

// The hand-over of a phase that ran `genes` after `prelude` and ended in `end`.
Handover handoverAfter(const std::vector<HandoverStep>& prelude, const study::PhaseSpec& phase,
                       const std::vector<double>& genes, const SimTK::State& end);

nlohmann::json handoverJson(const Handover& handover);
// A hand-over's chain alone (its "steps"), e.g. sent to the other ranks of an MPI job;
// preludeFromJson checks it as readHandoverFile does, throwing InputError without a position.
nlohmann::json preludeJson(const std::vector<HandoverStep>& prelude);
std::vector<HandoverStep> preludeFromJson(const nlohmann::json& steps);

// A hand-over file is read as strictly as a study file: every recorded step's phase through
// the catalog the parser uses (model, cost, its genes and their ranges), its duration within
// the study's bounds (study/phase_reader.h), its simulation settings and options through
// their settings tables (ranges, choices, rules); unknown keys refused; the step's genes
// within their recorded ranges; the final state's q and u finite and exactly as many as the
// last step's model has. A refusal is an InputError at the file, line and column of the value
// (core/json_position.h), before anything is simulated. Files over 16 MiB are refused unread.
Handover readHandoverFile(const std::string& path);
// The same from a hand-over's text; `where` names it in errors.
Handover handoverFromJson(const std::string& text, const std::string& where);

}  // namespace gaitforge
