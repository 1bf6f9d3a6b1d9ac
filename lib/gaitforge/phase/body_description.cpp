#include "gaitforge/phase/body_description.h"

#include "gaitforge/core/error.h"
#include "gaitforge/model/legged_body_settings.h"

namespace gaitforge {

LeggedBodySpec bodySpecOf(const study::BodyDescription& body) {
  LeggedBodySpec spec = bodyTorsoTable().read(body.torso);
  for (const study::LegDescription& description : body.legs) {
    LegSpec leg = legTable().read(description.settings);
    leg.name = description.name;
    spec.legs.push_back(std::move(leg));
  }
  return spec;
}

LeggedBodySpec bodySpecOf(const study::PhaseSpec& phase, const LeggedBodySpec& fallback) {
  return phase.body ? bodySpecOf(*phase.body) : fallback;
}

bool sameBody(const LeggedBodySpec& a, const LeggedBodySpec& b) {
  if (bodyTorsoTable().write(a) != bodyTorsoTable().write(b) || a.legs.size() != b.legs.size())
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
  } catch (const Error& e) {
    return std::pair{std::string(), std::string(e.what())};
  }
  return std::nullopt;
}

}  // namespace gaitforge
