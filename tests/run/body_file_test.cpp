// Body files (study/body_file.h, doc/bodies.md) read against the quadruped's body tables of the
// real catalog: the thesis quadruped's file is the body the code builds by default, a mistake
// is refused at its line, the values reach the built model, and a hand-over keeps the body.
#include "gaitforge/study/body_file.h"

#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/model/legged_body_settings.h"
#include "gaitforge/phase/body_description.h"
#include "gaitforge/phase/quadruped/genes.h"
#include "gaitforge/phase/quadruped/phase.h"
#include "gaitforge/run/handover.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/sim/recorder.h"
#include "gaitforge/sim/simulation.h"
#include "gaitforge/study/parser.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

const fs::path kThesisBody =
    fs::path(GAITFORGE_SOURCE_DIR) / "studies/bodies/thesis_quadruped.toml";

const study::ModelInfo& quadrupedInfo() {
  for (const auto& info : catalog().models)
    if (info.name == "quadruped") return info;
  throw Error("no quadruped in the catalog");
}

// The thesis body's legs with one line changed: `replace` in place of `find`.
std::string thesisBodyWith(const std::string& find, const std::string& replace) {
  std::string text = readTextFile(kThesisBody.string(), "body file", 1 << 20);
  const std::size_t at = text.find(find);
  if (at == std::string::npos) throw Error("no '" + find + "' in the thesis body file");
  return text.replace(at, find.size(), replace);
}

int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  return at == std::string::npos
             ? -1
             : 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

void expectRefusedAt(const std::string& text, int line, const std::string& needle) {
  try {
    study::parseBodyText(text, "body.toml", quadrupedInfo());
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "body.toml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

// The shipped standing study shortened to 0.2 s and naming `body` (relative to `path`),
// written to `path` and read.
study::StudySpec shortStandingStudy(const fs::path& path, const std::string& body) {
  std::string study = readTextFile(
      (fs::path(GAITFORGE_SOURCE_DIR) / "studies/thesis/ch6_quadruped_stand.toml").string());
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"duration = 2.0", "duration = 0.2"},
        {"body = \"../bodies/thesis_quadruped.toml\"", "body = \"" + body + "\""}}) {
    if (study.find(from) == std::string::npos) throw Error("no '" + from + "' in the study");
    study.replace(study.find(from), from.size(), to);
  }
  writeFileAtomically(path.string(), study);
  return study::parseStudyFile(path.string(), catalog());
}

TEST(BodyFile, TheThesisQuadrupedsFileIsTheBodyTheCodeBuilds) {
  const LeggedBodySpec file =
      bodySpecOf(study::readBodyFile(kThesisBody.string(), quadrupedInfo()));
  const LeggedBodySpec code = thesisQuadrupedBody();
  EXPECT_TRUE(sameBody(file, code));
  ASSERT_EQ(file.legs.size(), 4u);
  EXPECT_EQ(file.legs[2].name, "hind_left");
  EXPECT_EQ(file.legs[2].posture, LegPosture::Hind);
  EXPECT_EQ(file.legs[2].side, -1);
  EXPECT_EQ(file.legs[2].limb.scapula_joint, ScapulaJoint::RollPitchYaw);  // from [limb]
  // sameBody compares every value: one changed leg value makes another body.
  LeggedBodySpec other = code;
  other.legs[3].limb.humerus_length += 1e-9;
  EXPECT_FALSE(sameBody(other, code));
}

TEST(BodyFile, RefusesMistakesAtTheirLine) {
  std::string text = thesisBodyWith("length = 0.3", "lenght = 0.3");
  expectRefusedAt(text, lineOf(text, "lenght"), "valid keys: length, width");
  text = thesisBodyWith("length = 0.3", "length = 9.0");
  expectRefusedAt(text, lineOf(text, "length = 9"), "length");
  text = thesisBodyWith("side = \"left\"\nposition = 1.0", "side = \"up\"\nposition = 1.0");
  expectRefusedAt(text, lineOf(text, "\"up\""), "left, right");
  text = thesisBodyWith("name = \"front_right\"", "name = \"front_left\"");
  expectRefusedAt(text, lineOf(text, "name = \"front_left\"\ngroup = \"front\"\nside = \"right\""),
                  "named twice");
  text = thesisBodyWith("scapula_joint = \"roll_pitch_yaw\"", "scapula_joint = \"ball\"");
  expectRefusedAt(text, lineOf(text, "\"ball\""), "pitch, roll_pitch_yaw");
  expectRefusedAt("[torso]\nlength = 0.3\n", 1, "at least one leg");
}

TEST(BodyFile, RefusesAPostureALegCannotReachNamingTheLeg) {
  // From 0.4 m the hind legs' chain of eq. 6.1-6.3 cannot close on the ground.
  const std::string text = thesisBodyWith("hip_height = 0.0", "hip_height = 0.4");
  expectRefusedAt(text, lineOf(text, "name = \"hind_left\"") - 1, "hind_left");
}

TEST(BodyFile, RefusesABodyTheQuadrupedsPhasesCannotRun) {
  // Four legs out of the quadruped's order: refused at the leg.
  std::string text = thesisBodyWith("name = \"hind_right\"\ngroup = \"hind\"\nside = \"right\"",
                                    "name = \"hind_right\"\ngroup = \"hind\"\nside = \"left\"");
  expectRefusedAt(text, lineOf(text, "name = \"hind_right\"") - 1, "must be the hind right one");
  // Three legs are no left-right pairs: refused as a whole, at the file's top.
  text = text.substr(0, text.find("[[leg]]\nname = \"hind_right\""));
  expectRefusedAt(text, 1, "not left-right pairs");
  // No hind leg: the standing terms have nothing to compare.
  text = thesisBodyWith("group = \"hind\"\nside = \"left\"", "group = \"middle\"\nside = \"left\"");
  const std::string right = "group = \"hind\"\nside = \"right\"";
  text.replace(text.find(right), right.size(), "group = \"middle\"\nside = \"right\"");
  expectRefusedAt(text, 1, "no leg in group 'hind'");
}

// The hexapod's and octopod's files build bodies of six and eight thesis limbs that stand on
// all their feet: held still for a second, the feet carry the whole weight, m g, and the
// torso stays level.
TEST(BodyFile, TheHexapodAndOctopodStandOnAllTheirFeet) {
  for (const auto& [file, legs] : {std::pair<std::string, std::size_t>{"hexapod", 6},
                                   {"octopod", 8}}) {
    QuadrupedSpec spec;
    spec.body = bodySpecOf(study::readBodyFile(
        (fs::path(GAITFORGE_SOURCE_DIR) / ("studies/bodies/" + file + ".toml")).string(),
        quadrupedInfo()));
    ASSERT_EQ(spec.body.legs.size(), legs) << file;
    const Quadruped body = buildQuadruped(spec);
    const Mechanism& m = *body.mechanism;
    int mobilities = 0;
    for (const DrivenJoint& joint : m.joints) mobilities += joint.motion->mobilities();
    EXPECT_EQ(mobilities, static_cast<int>(5 * legs)) << file;  // roll, yaw, pitch; 2 pitch
    const double mass = 0.1 * static_cast<double>(legs) / 2 + 0.95 * static_cast<double>(legs);
    EXPECT_NEAR(m.matter.calcSystemMass(m.initialState()), mass, 1e-12) << file;
    SimTK::State end;
    IntegratorSettings accurate;
    accurate.accuracy = 1e-6;
    ASSERT_FALSE(simulate(m, 1.0, accurate, {}, &end).failed()) << file;
    m.system.realize(end, SimTK::Stage::Velocity);
    double carried = 0.0;
    for (const Forelimb& leg : body.legs) {
      const double load = m.ground.normalForce(end, static_cast<std::size_t>(leg.foot_index));
      EXPECT_GT(load, 0.05 * mass * 9.81 / static_cast<double>(legs)) << file << " " << leg.name;
      carried += load;
    }
    EXPECT_NEAR(carried, mass * 9.81, 1e-2) << file;
    EXPECT_LT(std::abs(body.frontHeight(end) - body.hindHeight(end)), 2e-3) << file;
    EXPECT_LT(body.torso.getBodyOriginVelocity(end).norm(), 1e-2) << file;
  }
}

// A value of the file reaches the built model: 0.5 kg more torso is 0.5 kg more quadruped.
TEST(BodyFile, ItsValuesBuildTheModel) {
  const std::string text = thesisBodyWith("mass = 0.2", "mass = 0.7");
  QuadrupedSpec spec;
  spec.body = bodySpecOf(study::parseBodyText(text, "body.toml", quadrupedInfo()));
  const Quadruped heavy = buildQuadruped(spec);
  const Quadruped thesis = buildQuadruped(QuadrupedSpec{});
  const double m_heavy = heavy.mechanism->matter.calcSystemMass(heavy.mechanism->initialState());
  const double m_thesis = thesis.mechanism->matter.calcSystemMass(thesis.mechanism->initialState());
  EXPECT_NEAR(m_thesis, 4.0, 1e-12);
  EXPECT_NEAR(m_heavy - m_thesis, 0.5, 1e-12);
}

// A study's phase names the file relative to itself; the hand-over it writes records the
// body's values, and reading them back gives the same body.
TEST(BodyFile, AStudyNamesItAndAHandOverKeepsIt) {
  const fs::path dir = fs::temp_directory_path() / "gaitforge_body_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "bodies");
  fs::copy_file(kThesisBody, dir / "bodies/thesis.toml");
  const study::StudySpec spec = shortStandingStudy(dir / "stand.toml", "bodies/thesis.toml");
  ASSERT_TRUE(spec.phases[0].body.has_value());
  EXPECT_TRUE(sameBody(bodySpecOf(*spec.phases[0].body), thesisQuadrupedBody()));

  std::vector<double> genes;
  for (const Gene& gene : spec.phases[0].genes) genes.push_back((gene.min + gene.max) / 2);
  std::unique_ptr<Phase> phase = phaseFactory(spec.phases[0], {})();
  Recorder recorder(phase->prepare(genes));
  const PhaseOutcome outcome = phase->run(genes, &recorder);
  ASSERT_TRUE(outcome.final_state.has_value());
  const Handover handover = handoverAfter({}, spec.phases[0], genes, *outcome.final_state);
  const Handover back = handoverFromJson(handoverJson(handover).dump(), "handover.json");
  ASSERT_TRUE(back.steps[0].spec.body.has_value());
  EXPECT_TRUE(sameBody(bodySpecOf(*back.steps[0].spec.body), thesisQuadrupedBody()));
  EXPECT_EQ(back.steps[0].spec.body->legs[3].settings, spec.phases[0].body->legs[3].settings);

  // The same phase without the file runs the same body: the same fitness to the bit.
  study::PhaseSpec plain = spec.phases[0];
  plain.body.reset();
  EXPECT_EQ(phaseFactory(plain, {})()->run(genes, nullptr).evaluation.fitness,
            outcome.evaluation.fitness);
  fs::remove_all(dir);
}

// Design genes (doc/bodies.md): a number given as a range is a gene of the torso, of every leg
// ([limb]) or of a group's legs ([group.NAME]); its value in the description is the middle.
TEST(BodyFile, ARangeIsADesignGeneOfItsTable) {
  std::string text = thesisBodyWith("mass = 0.2", "mass = { min = 0.2, max = 1.2 }");
  text += "\n[group.hind]\nforearm_length = { min = 0.08, max = 0.12 }\n";
  const study::BodyDescription body = study::parseBodyText(text, "body.toml", quadrupedInfo());
  ASSERT_EQ(body.design.size(), 2u);
  EXPECT_EQ(body.design[0].name, "body_torso_mass");
  EXPECT_EQ(body.design[0].scope, "torso");
  EXPECT_EQ(body.design[0].min, 0.2);
  EXPECT_EQ(body.design[0].max, 1.2);
  EXPECT_EQ(body.design[0].unit, "kg");
  EXPECT_EQ(body.design[1].name, "body_hind_forearm_length");
  EXPECT_DOUBLE_EQ(body.torso.numbers.at("mass"), 0.7);
  EXPECT_DOUBLE_EQ(body.legs[2].settings.numbers.at("forearm_length"), 0.1);
  // withDesign sets each gene in its scope only: the hind legs' forearms, not the front's.
  const LeggedBodySpec built = bodySpecOf(withDesign(body, {0.3, 0.09}));
  EXPECT_EQ(built.torso_mass, 0.3);
  EXPECT_EQ(built.legs[0].limb.forearm_length, 0.1);
  EXPECT_EQ(built.legs[3].limb.forearm_length, 0.09);
}

TEST(BodyFile, RefusesARangeItCannotMakeAGene) {
  std::string text = thesisBodyWith("mass = 0.2", "mass = { min = 1.2, max = 0.2 }");
  expectRefusedAt(text, lineOf(text, "mass = {"), "min must be below its max");
  text = thesisBodyWith("length = 0.3", "length = { min = 0.3, max = 9.0 }");
  expectRefusedAt(text, lineOf(text, "length = {"), "max");
  text = thesisBodyWith("position = -1.0       # the torso's back end",
                        "position = { min = -1.0, max = 0.0 }");
  expectRefusedAt(text, lineOf(text, "position = {"), "a number");
  // A [limb] gene a leg also writes would not reach that leg.
  text = thesisBodyWith("scapula_joint = \"roll_pitch_yaw\"",
                        "scapula_joint = \"roll_pitch_yaw\"\n"
                        "humerus_length = { min = 0.08, max = 0.12 }");
  text = text.replace(text.find("theta_a_deg = 20.0    # eq. 6.1"), 0, "humerus_length = 0.1\n");
  expectRefusedAt(text, lineOf(text, "humerus_length = 0.1"),
                  "design gene body_limb_humerus_length");
}

// A phase whose body has design genes optimizes them with its own: each evaluation builds the
// design its genes give, masses follow the lengths under mass_rule = "density", and a design
// that cannot stand fails its evaluation with the reason.
TEST(BodyFile, APhaseBuildsEachDesignItsGenesGive) {
  const fs::path dir = fs::temp_directory_path() / "gaitforge_design_genes_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "bodies");
  std::string body = thesisBodyWith(
      "hip_height = 0.0", "hip_height = { min = 0.1, max = 0.4 }\nmass_rule = \"density\"");
  body = body.replace(body.find("scapula_joint"), 0,
                      "humerus_length = { min = 0.08, max = 0.12 }\n");
  writeFileAtomically((dir / "bodies/designed.toml").string(), body);
  const study::StudySpec spec =
      shortStandingStudy(dir / "designed.toml", "bodies/designed.toml");
  const study::PhaseSpec& phase = spec.phases[0];
  ASSERT_EQ(phase.genes.size(), 11u);  // the 9 hind pulses, then the body's two
  EXPECT_EQ(phase.genes[9].name, "body_torso_hip_height");
  EXPECT_EQ(phase.genes[10].name, "body_limb_humerus_length");

  std::vector<double> genes;
  for (const Gene& gene : phase.genes) genes.push_back((gene.min + gene.max) / 2);
  std::unique_ptr<Phase> run = phaseFactory(phase, {})();
  auto massAt = [&](double hip, double humerus) {
    genes[9] = hip;
    genes[10] = humerus;
    const Mechanism& m = run->prepare(genes);
    return m.matter.calcSystemMass(m.initialState());
  };
  // The forelimbs' rest height, so that the hind legs reach the ground.
  const double hip = ForelimbSpec{}.restHeight();
  // Density: each humerus weighs 0.25 kg at 0.10 m, the range's middle, 0.30 kg at 0.12 m.
  EXPECT_NEAR(massAt(hip, 0.10), 4.0, 1e-12);
  EXPECT_NEAR(massAt(hip, 0.12), 4.0 + 4 * 0.05, 1e-12);
  genes[9] = hip;
  genes[10] = 0.12;
  EXPECT_FALSE(run->run(genes, nullptr).evaluation.countsAsFailed());
  // From 0.38 m the hind legs cannot reach the ground (from 0.33 m on, measured): a failed
  // evaluation, saying why. The file's own middle, 0.25 m, stands.
  genes[9] = 0.38;
  const PhaseOutcome unbuildable = run->run(genes, nullptr);
  EXPECT_TRUE(unbuildable.evaluation.countsAsFailed());
  EXPECT_NE(unbuildable.status.failure.find("hind"), std::string::npos)
      << unbuildable.status.failure;

  // Its hand-over keeps the design genes and the design the genes chose.
  genes[9] = hip;
  Recorder recorder(run->prepare(genes));
  const PhaseOutcome outcome = run->run(genes, &recorder);
  ASSERT_TRUE(outcome.final_state.has_value());
  const Handover back = handoverFromJson(
      handoverJson(handoverAfter({}, phase, genes, *outcome.final_state)).dump(), "handover.json");
  ASSERT_TRUE(back.steps[0].spec.body.has_value());
  EXPECT_EQ(back.steps[0].spec.body->design.size(), 2u);
  EXPECT_EQ(back.steps[0].spec.genes.size(), 11u);
  fs::remove_all(dir);
}

const fs::path kHexapodBody = fs::path(GAITFORGE_SOURCE_DIR) / "studies/bodies/hexapod.toml";

// A short open-loop trot of `body` (the tripod on six legs), with the middle legs' own
// amplitudes when `middle` gives them (genes.h middleGeneNames), written beside its body and
// read.
study::StudySpec shortTrot(const fs::path& dir, const fs::path& body, const std::string& middle) {
  fs::create_directories(dir / "bodies");
  fs::copy_file(body, dir / "bodies/body.toml", fs::copy_options::overwrite_existing);
  std::string text =
      "[study]\nname = \"hexapod_middle\"\nseeds = [1]\n[budget]\nquick = 10\nfull = 10\n"
      "[[phase]]\nname = \"trot\"\nmodel = \"quadruped\"\ncost = \"trot\"\n"
      "body = \"bodies/body.toml\"\nduration = 0.4\n"
      "[phase.options]\nvalidation_duration = 0.4\n";
  for (const std::string& name : quadrupedGeneNames(QuadrupedTask::Trot))
    text += "[[phase.gene]]\nname = \"" + name + "\"\nmin = -4.0\nmax = 4.0\n";
  text += middle + "[[optimizer]]\nname = \"ga\"\npopulation = 10\n";
  writeFileAtomically((dir / "trot.toml").string(), text);
  return study::parseStudyFile((dir / "trot.toml").string(), catalog());
}

std::string geneEntries(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names)
    text += "[[phase.gene]]\nname = \"" + name + "\"\nmin = -4.0\nmax = 4.0\n";
  return text;
}

// A trot study may give the middle legs their own amplitudes: with them equal to the front
// genes the run is the run without them, to the bit; at zero the middle legs hold still
// while the others swing.
TEST(BodyFile, MiddleLegsRunTheirOwnGenesWhenAStudyNamesThem) {
  const fs::path dir = fs::temp_directory_path() / "gaitforge_middle_genes_test";
  fs::remove_all(dir);
  const study::StudySpec plain = shortTrot(dir, kHexapodBody, "");
  const study::StudySpec own = shortTrot(dir, kHexapodBody, geneEntries(middleGeneNames()));
  ASSERT_EQ(own.phases[0].genes.size(), 15u);
  const std::vector<double> front = {1.0, -0.5, 2.0, 0.3, 0.2};
  std::vector<double> genes = front;
  genes.insert(genes.end(), {0.8, 0.4, 1.5, 0.2, 0.1});  // the hind legs'
  std::vector<double> same = genes;
  same.insert(same.end(), front.begin(), front.end());
  EXPECT_EQ(phaseFactory(own.phases[0], {})()->run(same, nullptr).evaluation.fitness,
            phaseFactory(plain.phases[0], {})()->run(genes, nullptr).evaluation.fitness);

  std::vector<double> held = genes;
  held.insert(held.end(), 5, 0.0);
  std::unique_ptr<Phase> phase = phaseFactory(own.phases[0], {})();
  Recorder recorder(phase->prepare(held));
  const PhaseOutcome outcome = phase->run(held, &recorder);
  // A hand-over of it keeps the middle genes and reads back.
  ASSERT_TRUE(outcome.final_state.has_value());
  const Handover back = handoverFromJson(
      handoverJson(handoverAfter({}, own.phases[0], held, *outcome.final_state)).dump(),
      "handover.json");
  EXPECT_EQ(back.steps[0].spec.genes.back().name, middleGeneNames().back());
  EXPECT_EQ(back.steps[0].genes, held);
  auto swing = [&](const std::string& leg) {
    const std::vector<double> angle = recorder.channel(leg + "_scapula_pitch_angle_rad");
    const auto [low, high] = std::minmax_element(angle.begin(), angle.end());
    return *high - *low;
  };
  EXPECT_GT(swing("front_left"), 0.05);
  EXPECT_GT(swing("hind_right"), 0.05);
  EXPECT_LT(swing("middle_left"), 1e-9);
  EXPECT_LT(swing("middle_right"), 1e-9);
  fs::remove_all(dir);
}

// All five middle genes or none, and only on a body with middle legs: refused at the study's
// genes before anything runs.
TEST(BodyFile, RefusesMiddleGenesItCannotRun) {
  const fs::path dir = fs::temp_directory_path() / "gaitforge_middle_genes_refused_test";
  fs::remove_all(dir);
  auto refused = [&](const fs::path& body, const std::vector<std::string>& middle,
                     const std::string& needle) {
    try {
      shortTrot(dir, body, geneEntries(middle));
      ADD_FAILURE() << "accepted " << middle.size() << " middle genes on " << body;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), (dir / "trot.toml").string());
      const std::string text = readTextFile((dir / "trot.toml").string());
      EXPECT_EQ(e.line(), lineOf(text, "[[phase.gene]]")) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused(kHexapodBody, {middleGeneNames().begin(), middleGeneNames().begin() + 2},
          "names 2 of the middle legs' 5 genes");
  refused(kThesisBody, middleGeneNames(), "its body has no leg in the group \"middle\"");
  fs::remove_all(dir);
}

// A quadruped hand-over is re-simulated on the continuing phase's body, so a phase naming
// another body than its hand-over ran on is refused when the study is read: at start_from
// for an earlier phase, at start_file for a file.
TEST(BodyFile, RefusesAHandOverFromAnotherBodyAtItsLine) {
  const fs::path dir = fs::temp_directory_path() / "gaitforge_handover_body_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "bodies");
  fs::copy_file(kThesisBody, dir / "bodies/thesis.toml");
  fs::copy_file(kHexapodBody, dir / "bodies/hexapod.toml");
  const std::string stand = readTextFile(
      (fs::path(GAITFORGE_SOURCE_DIR) / "studies/thesis/ch6_quadruped_stand.toml").string());
  const std::size_t phase_at = stand.find("[[phase]]");
  const std::size_t optimizer_at = stand.find("[[optimizer]]");
  std::string first = stand.substr(phase_at, optimizer_at - phase_at);
  first.replace(first.find("../bodies/thesis_quadruped.toml"),
                std::string("../bodies/thesis_quadruped.toml").size(), "bodies/thesis.toml");
  std::string second = first;
  second.replace(second.find("name = \"standing\""), 17, "name = \"again\"");
  second.replace(second.find("bodies/thesis.toml"), 18, "bodies/hexapod.toml");
  second.replace(second.find("duration = 2.0"), 14, "duration = 2.0\nstart_from = \"standing\"");
  const std::string text =
      stand.substr(0, phase_at) + first + second + stand.substr(optimizer_at);
  auto refusedAt = [&](const std::string& study, const std::string& key,
                       const std::string& needle) {
    writeFileAtomically((dir / "study.toml").string(), study);
    try {
      study::parseStudyFile((dir / "study.toml").string(), catalog());
      ADD_FAILURE() << "accepted a hand-over from another body";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), lineOf(study, key)) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refusedAt(text, "start_from", "phase 'standing' ran on another body than this phase's");
  // The same body in both phases is a chain the study runs.
  std::string same = text;
  same.replace(same.find("bodies/hexapod.toml"), 19, "bodies/thesis.toml");
  writeFileAtomically((dir / "study.toml").string(), same);
  EXPECT_EQ(study::parseStudyFile((dir / "study.toml").string(), catalog()).phases.size(), 2u);
  // The stored thesis standing hand-over, continued on the hexapod.
  std::string from_file = first;
  from_file.replace(from_file.find("bodies/thesis.toml"), 18, "bodies/hexapod.toml");
  from_file.replace(from_file.find("duration = 2.0"), 14,
                    "duration = 2.0\nstart_file = \"" +
                        (fs::path(GAITFORGE_SOURCE_DIR) / "studies/thesis/handover/ch6_standing.json")
                            .string() +
                        "\"");
  refusedAt(stand.substr(0, phase_at) + from_file + stand.substr(optimizer_at), "start_file",
            "step 1 of hand-over file");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gaitforge
