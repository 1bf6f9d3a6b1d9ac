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

// The limb of a body file's first leg, for a model that hangs one limb from a support (the
// single forelimb): the leg's placement keys are not read.
ForelimbSpec supportedLimbOf(const study::BodyDescription& body);

// The body with its design genes (body.design) at `values`, in that order: each gene's key set
// on the torso, on every leg ([limb]) or on its group's legs; with mass_rule density, each
// length's mass (a link's, the torso's for its length, width and height) scaled by the length
// over its range's middle. The result has no design genes left.
study::BodyDescription withDesign(const study::BodyDescription& body,
                                  const std::vector<double>& values);
// The body a phase names, or `fallback` (the model's own) when it names none.
LeggedBodySpec bodySpecOf(const study::PhaseSpec& phase, const LeggedBodySpec& fallback);
// Whether two bodies are the same in every value their files can give.
bool sameBody(const LeggedBodySpec& a, const LeggedBodySpec& b);

// The first leg whose values cannot build it (a rest posture it cannot reach from the hip
// height, a scapula shorter than its offset), by name, and why; then the body's own problems
// (leg "" ). Nothing when the body builds.
std::optional<std::pair<std::string, std::string>> bodyProblem(const LeggedBodySpec& spec);

}  // namespace gaitforge
