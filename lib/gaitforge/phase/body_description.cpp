#include "gaitforge/phase/body_description.h"

#include <map>

#include "gaitforge/core/error.h"
#include "gaitforge/model/legged_body_settings.h"
#include "gaitforge/model/legged_body_urdf.h"

namespace gaitforge {

LeggedBodySpec bodySpecOf(const study::BodyDescription& body) {
  LeggedBodySpec spec = bodyTorsoTable().read(body.torso);
  for (const study::LegDescription& description : body.legs) {
    LegSpec leg = legTable().read(description.settings);
    leg.name = description.name;
    spec.legs.push_back(std::move(leg));
  }
  spec.urdf_file = body.urdf_file;
  spec.urdf_text = body.urdf_text;
  return spec;
}

ForelimbSpec supportedLimbOf(const study::BodyDescription& body) {
  GF_CHECK(!body.legs.empty(), "body: no leg to hang from the support");
  return legTable().read(body.legs.front().settings).limb;
}

study::BodyDescription withDesign(const study::BodyDescription& body,
                                  const std::vector<double>& values) {
  GF_CHECK(values.size() == body.design.size(),
           "body: " << values.size() << " values for " << body.design.size() << " design genes");
  study::BodyDescription out = body;
  out.design.clear();
  const bool density = bodyTorsoTable().read(body.torso).masses_follow_lengths;
  // The mass that follows each length under constant density.
  static const std::map<std::string, std::string> kLegMass = {
      {"scapula_length", "scapula_mass"},
      {"humerus_length", "humerus_mass"},
      {"forearm_length", "forearm_mass"}};
  for (std::size_t g = 0; g < values.size(); ++g) {
    const study::DesignGene& gene = body.design[g];
    const double value = values[g];
    const double scale = value / ((gene.min + gene.max) / 2);
    if (gene.scope == "torso") {
      out.torso.numbers[gene.key] = value;
      if (density && (gene.key == "length" || gene.key == "width" || gene.key == "height"))
        out.torso.numbers["mass"] *= scale;
      continue;
    }
    for (study::LegDescription& leg : out.legs) {
      if (gene.scope != "limb" && leg.settings.choices.at("group") != gene.scope) continue;
      leg.settings.numbers[gene.key] = value;
      const auto mass = kLegMass.find(gene.key);
      if (density && mass != kLegMass.end()) leg.settings.numbers[mass->second] *= scale;
    }
  }
  return out;
}

LeggedBodySpec bodySpecOf(const study::PhaseSpec& phase, const LeggedBodySpec& fallback) {
  return phase.body ? bodySpecOf(*phase.body) : fallback;
}

bool sameBody(const LeggedBodySpec& a, const LeggedBodySpec& b) {
  if (bodyTorsoTable().write(a) != bodyTorsoTable().write(b) || a.legs.size() != b.legs.size() ||
      a.urdf_text != b.urdf_text)
    return false;
  for (std::size_t i = 0; i < a.legs.size(); ++i)
    if (a.legs[i].name != b.legs[i].name ||
        legTable().write(a.legs[i]) != legTable().write(b.legs[i]))
      return false;
  return true;
}

std::optional<std::pair<std::string, std::string>> bodyProblem(const LeggedBodySpec& spec) {
  for (const LegSpec& leg : spec.legs) {
    try {
      leg.limb.validate();
      spec.restPosture(leg);
    } catch (const Error& e) {
      return std::pair{leg.name, std::string(e.what())};
    }
  }
  try {
    spec.validate();
    // A URDF that lacks what the legs need, built once here so that it is refused at reading.
    if (!spec.urdf_text.empty()) buildLeggedBodyFromUrdf(spec);
  } catch (const Error& e) {
    return std::pair{std::string(), std::string(e.what())};
  }
  return std::nullopt;
}

}  // namespace gaitforge
