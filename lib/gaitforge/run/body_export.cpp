#include "gaitforge/run/body_export.h"

#include <filesystem>

#include "gaitforge/core/error.h"
#include "gaitforge/model/legged_body.h"
#include "gaitforge/model/urdf_export.h"
#include "gaitforge/phase/body_description.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/study/body_file.h"

namespace gaitforge {

namespace {

const study::ModelInfo& leggedBodyModel() {
  for (const study::ModelInfo& info : catalog().models)
    if (info.name == "quadruped") return info;
  throw Error("export-urdf: no quadruped model in the catalog");
}

// The robot's name: the file's stem where it is a plain name (it lands in an XML attribute).
std::string robotName(const std::string& path) {
  const std::string stem = std::filesystem::path(path).stem().string();
  bool plain = !stem.empty();
  for (char c : stem)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
  return plain ? stem : "body";
}

}  // namespace

std::string bodyFileAsUrdf(const std::string& body_path) {
  // A design gene's value in the description is its range's middle (study/study.h).
  const study::BodyDescription body = study::readBodyFile(body_path, leggedBodyModel());
  const LeggedBody built = buildLeggedBody(bodySpecOf(body));
  return urdfOf(*built.mechanism, robotName(body_path));
}

}  // namespace gaitforge
