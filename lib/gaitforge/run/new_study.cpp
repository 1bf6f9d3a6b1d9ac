#include "gaitforge/run/new_study.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/decimal_number.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/core/text_format.h"
#include "gaitforge/phase/urdf/phase.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/study/parser.h"

namespace gaitforge {

namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.141592653589793;
constexpr double kFrequencyHz = 2.0;
constexpr double kFroude = 0.05;            // a slow trot: V = sqrt(Fr g h)
constexpr double kGravity = 9.81;         // every model's (sim/mechanism.cpp)
constexpr double kSwingOfRange = 0.125;     // the widest swing, of the joint's range
constexpr double kUnlimitedSwing = 0.5;     // rad (or m) for a joint without position limits
constexpr double kNoVelocityLimit = 20.0;   // rad/s (or m/s) where the URDF gives none

// A TOML basic string: names from a URDF are untrusted text, escaped whole.
std::string tomlString(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string tomlNames(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + tomlString(names[i]);
  return out + "]";
}

// The study's name: the robot's, as letters, digits and '_'.
std::string studyName(const std::string& robot) {
  std::string name;
  for (const char c : robot) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return (name.empty() ? "robot" : name) + "_starter";
}

std::string defaultPattern(std::size_t feet) {
  return feet == 4 ? "trot" : feet == 6 ? "tripod" : "alternating";
}

// The [phase.robot] table and its posture, for both phases.
std::string robotTable(const std::string& file, const std::vector<std::string>& feet,
                       const std::map<std::string, double>& posture,
                       const std::vector<std::string>& joint_order) {
  std::ostringstream out;
  out << "\n[phase.robot]\nfile = " << tomlString(file) << "\nfeet = " << tomlNames(feet)
      << "\n\n[phase.robot.posture]   # each joint's start, rad (m for a slider)\n";
  for (const std::string& joint : joint_order)
    out << tomlString(joint) << " = " << formatNumber(posture.at(joint)) << "\n";
  return out.str();
}

}  // namespace

std::vector<std::string> parseNameList(const std::string& text, const std::string& option) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, comma - start);
    if (name.empty())
      throw InputError(option + ": an empty name in '" + text + "' (write NAME,NAME,...)");
    names.push_back(name);
    start = comma + 1;
  }
  return names;
}

std::vector<std::pair<std::string, double>> parsePostureList(const std::string& text) {
  std::vector<std::pair<std::string, double>> posture;
  for (const std::string& item : parseNameList(text, "--posture")) {
    const std::size_t eq = item.find('=');
    std::string problem;
    const std::optional<double> q =
        eq == std::string::npos ? std::nullopt : parseDecimal(item.substr(eq + 1), &problem);
    if (eq == 0 || !q)
      throw InputError("--posture: '" + item + "' is not JOINT=RAD" +
                       (problem.empty() ? "" : " (" + problem + ")"));
    posture.emplace_back(item.substr(0, eq), *q);
  }
  return posture;
}

std::string starterStudyText(const NewStudyRequest& request) {
  study::RobotUse use;
  use.file = request.urdf;
  use.text = readTextFile(request.urdf, "URDF file", study::kMaxUrdfBytes);
  use.feet = request.feet;
  const UrdfRobot robot = parseUrdfText(use.text, use.file);
  // The start posture: the URDF's zero pose clamped into the limits, then --posture.
  std::vector<std::string> joints;
  for (const UrdfJoint* j : robot.drivableJoints()) {
    joints.push_back(j->name);
    use.posture[j->name] = j->has_position_limits ? std::clamp(0.0, j->lower, j->upper) : 0.0;
  }
  for (const auto& [joint, q] : request.posture) {
    if (!use.posture.count(joint))
      throw InputError(request.urdf, 0, 0, "--posture names '" + joint +
                                               "', which is not a moving joint of the robot");
    use.posture[joint] = q;
  }
  const std::string pattern =
      request.pattern.empty() ? defaultPattern(request.feet.size()) : request.pattern;
  const UrdfRobotModel model = buildUrdfRobotModel(use, pattern);  // refuses what cannot run
  // The right legs mirror the left where the legs pair up joint for joint (phase/urdf/robot.h):
  // half the genes, and a gait that cannot turn by its legs' differing.
  std::optional<UrdfRobotModel> mirrored;
  try {
    mirrored = buildUrdfRobotModel(use, pattern, true);
  } catch (const InputError&) {
  }
  const std::vector<std::string> gene_joints =
      mirrored ? mirrored->geneJointNames() : model.geneJointNames();
  const std::string symmetry =
      std::string("symmetry = ") + (mirrored ? "\"mirrored\"" : "\"none\"") +
      (mirrored ? "   # each right leg the mirror image of its left partner: the genes are the "
                  "left legs'\n"
                : "       # the legs do not pair up joint for joint\n");
  const Mechanism& m = *model.body.mechanism;
  m.system.realize(m.initialState(), SimTK::Stage::Position);
  const double height = model.body.root.getBodyOriginLocation(m.initialState())[1];
  const double speed = std::sqrt(kFroude * kGravity * height);
  const double omega = 2 * kPi * kFrequencyHz;

  const fs::path out_dir = fs::absolute(request.out).parent_path();
  const std::string file = fs::absolute(request.urdf).lexically_relative(out_dir).generic_string();
  const std::string robot_table = robotTable(file, request.feet, use.posture, joints);

  std::ostringstream s;
  s << "# A starter study for the URDF robot '" << robot.name << "' (" << request.urdf
    << "),\n# written by `gaitforge new-study` (doc/urdf.md \"A starter study\"): "
    << robot.drivableJoints().size() << " driven joints,\n# " << request.feet.size()
    << " feet, total mass " << fmt::format("{:.3f}", model.body.total_mass) << " kg.\n"
    << "# Phase 1 stands from the start posture (one speed pulse per joint); phase 2 walks an\n"
    << "# open-loop " << pattern << " from where it stood, each joint at one sine speed in its "
    << "foot's place of the\n# pattern. Every value below is a first guess to edit: the "
    << "frequency, the speed aimed at\n# (a Froude number of " << kFroude
    << " at the standing height of\n# " << fmt::format("{:.3f}", height)
    << " m), the gene ranges (an angle swings at most an eighth of its joint's range,\n# within "
    << "its velocity limit).\n\n"
    << "[study]\nname = " << tomlString(studyName(robot.name)) << "\n"
    << "description = " << tomlString("The URDF robot " + robot.name + " stands, then walks an open-loop " + pattern)
    << "\nseeds = [1, 2, 3]\ntarget_fitness = 0.8\n\n"
    << "[budget]\nquick = 100     # a try: one generation\nfull = 3000     # 30 generations of 100\n";

  // Phase 1: stand.
  s << "\n[[phase]]\nname = \"standing\"\nmodel = \"urdf\"\ncost = \"stand\"\nduration = 2.0\n"
    << robot_table << "\n[phase.options]\n" << symmetry
    << "\n[phase.simulation]\nintegrator = \"RungeKuttaMerson\"\naccuracy = 1e-3\n"
    << "output_rate = 100.0\n";
  for (const std::string& joint : gene_joints) {
    s << "\n[[phase.gene]]\nname = " << tomlString(joint + "_a")
      << "\nmin = -1.0\nmax = 1.0\nunit = \"rad/s\"\n"
      << "\n[[phase.gene]]\nname = " << tomlString(joint + "_t1")
      << "\nmin = 0.1\nmax = 0.5\nunit = \"s\"\n"
      << "\n[[phase.gene]]\nname = " << tomlString(joint + "_t2")
      << "\nmin = 0.1\nmax = 1.0\nunit = \"s\"\n";
  }

  // Phase 2: the periodic gait.
  s << "\n[[phase]]\nname = \"walk\"\nmodel = \"urdf\"\ncost = \"periodic_gait\"\n"
    << "duration = 10.0\nstart_from = \"standing\"\n"
    << robot_table << "\n[phase.options]\nfrequency = " << formatNumber(kFrequencyHz)
    << "\nreference_speed = " << fmt::format("{:.3f}", speed)
    << "\ngait_pattern = " << tomlString(pattern)
    << "\nmax_tilt_deg = 30.0\ntouchdown_weight = 2.0\nheading_weight = 1.0\n" << symmetry
    << "\n[phase.simulation]\nintegrator = \"RungeKuttaMerson\"\naccuracy = 1e-3\n"
    << "output_rate = 100.0\n";
  for (const std::string& joint : gene_joints) {
    const UrdfJoint& j = *robot.joint(joint);
    const bool slider = j.kind == UrdfJoint::Kind::Prismatic;
    const double swing =
        j.has_position_limits ? kSwingOfRange * (j.upper - j.lower) : kUnlimitedSwing;
    const double velocity = j.velocity > 0 ? j.velocity : kNoVelocityLimit;
    const double amplitude = std::min(velocity, omega * swing);
    s << "\n[[phase.gene]]\nname = " << tomlString(joint + "_amplitude")
      << "\nmin = " << fmt::format("{:.3f}", -amplitude) << "\nmax = "
      << fmt::format("{:.3f}", amplitude) << "\nunit = " << (slider ? "\"m/s\"" : "\"rad/s\"")
      << "\n\n[[phase.gene]]\nname = " << tomlString(joint + "_phase")
      << "\nmin = -3.14159\nmax = 3.14159\nunit = \"rad\"\n";
  }

  s << "\n[[optimizer]]\nname = \"ga\"\npopulation = 100\ngenerations = 30\nelites = 5\n"
    << "\n[[optimizer]]\nname = \"cmaes\"\n"
    << "\n[[optimizer]]\nname = \"nlopt:GN_CRS2_LM\"\n";
  return s.str();
}

std::string writeStarterStudy(const NewStudyRequest& request) {
  const std::string text = starterStudyText(request);
  const std::string path = fs::absolute(request.out).string();
  if (fs::exists(fs::symlink_status(path)))
    throw InputError(request.out + ": exists; a starter study is written only as a new file");
  writeFileAtomically(path, text);
  try {
    study::parseStudyFile(path, catalog());
  } catch (const InputError& e) {
    fs::remove(path);  // a starter that does not read back is this program's mistake
    throw Error(std::string("new-study wrote a study that does not read back: ") + e.what());
  }
  return path;
}

}  // namespace gaitforge
