#pragma once
// `gaitforge new-study --urdf ROBOT.urdf --feet LINK,...`: a commented starter study for any
// URDF robot that runs as written (doc/urdf.md "A starter study"):
// - a standing phase (cost stand, 2 s) from the start posture: --posture, or the URDF's zero
//   pose clamped into each joint's limits;
// - an open-loop periodic gait from where it stood (cost periodic_gait, 10 s) in the pattern
//   chosen (--pattern; trot for four feet, tripod for six, alternating otherwise), at 2 Hz,
//   aimed at the speed of a Froude number of 0.05 at the standing height;
// - one amplitude and one phase gene per driven joint, the amplitude's range so that the
//   angle swings at most an eighth of the joint's range and its speed stays within the
//   velocity limit;
// - the optimizers GA, CMA-ES and NLopt's GN_CRS2_LM.
#include <string>
#include <utility>
#include <vector>

namespace gaitforge {

struct NewStudyRequest {
  std::string urdf;                     // the URDF file, as given
  std::vector<std::string> feet;        // links with a sphere collision
  std::string pattern;                  // "" = by the number of feet (see the top)
  std::vector<std::pair<std::string, double>> posture;  // joint -> its start coordinate
  std::string out;                      // the study file to write
};

// The command line's lists: "a,b,c" (each name non-empty), and "JOINT=RAD,..." (each value a
// decimal number). Throw InputError naming the item.
std::vector<std::string> parseNameList(const std::string& text, const std::string& option);
std::vector<std::pair<std::string, double>> parsePostureList(const std::string& text);

// The starter study's text for `request`, its URDF path written relative to the folder of
// request.out. Throws InputError naming the URDF file and element for a robot it cannot build
// (a foot without a sphere, a joint it lacks, a posture outside a limit) or a pattern its feet
// cannot take.
std::string starterStudyText(const NewStudyRequest& request);

// Writes starterStudyText(request) to request.out (atomically; an existing file is refused and
// kept) and reads it back as a study; returns the path written.
std::string writeStarterStudy(const NewStudyRequest& request);

}  // namespace gaitforge
