#pragma once
// A body file (doc/bodies.md): the torso and the legs of a body described as data.
//
//   [torso]
//   length = 0.3
//   [limb]                  # what every leg starts from: any leg key but name
//   scapula_joint = "roll_pitch_yaw"
//   [[leg]]
//   name = "front_left"
//   group = "front"
//   side = "left"
//   position = 1.0
//
// Read whole and checked before anything runs: an unknown key, a value of the wrong type or
// out of range, a missing or repeated leg name, and what the model says the values together
// cannot build (ModelInfo::body_problem: a rest posture a leg cannot reach) is an InputError
// at its file, line and column, naming the valid keys or the leg.
#include <cstddef>
#include <string>

#include "gaitforge/study/catalog.h"
#include "gaitforge/study/study.h"

namespace gaitforge::study {

// At most this many legs: beyond any animal or robot studied here, and a bound on what a file
// can make the program build.
constexpr std::size_t kMaxLegs = 32;

BodyDescription readBodyFile(const std::string& path, const ModelInfo& model);
BodyDescription parseBodyText(const std::string& text, const std::string& file_name,
                              const ModelInfo& model);

}  // namespace gaitforge::study
