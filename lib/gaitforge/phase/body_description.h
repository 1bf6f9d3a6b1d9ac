#pragma once
// A body file's checked values (study::BodyDescription) as the body they describe, and what
// keeps them from building one: the bridge between the study layer, which reads body files
// without Simbody, and the model layer that builds them (model/legged_body.h).
#include <optional>
#include <string>
#include <utility>

#include "gaitforge/model/legged_body.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

LeggedBodySpec bodySpecOf(const study::BodyDescription& body);
// The body a phase names, or `fallback` (the model's own) when it names none.
LeggedBodySpec bodySpecOf(const study::PhaseSpec& phase, const LeggedBodySpec& fallback);
// Whether two bodies are the same in every value their files can give.
bool sameBody(const LeggedBodySpec& a, const LeggedBodySpec& b);

// The first leg whose values cannot build it (a rest posture it cannot reach from the hip
// height, a scapula shorter than its offset), by name, and why; then the body's own problems
// (leg "" ). Nothing when the body builds.
std::optional<std::pair<std::string, std::string>> bodyProblem(const LeggedBodySpec& spec);

}  // namespace gaitforge
