#pragma once
// The keys of a body file (doc/bodies.md): its [torso] table bound to LeggedBodySpec, and each
// [[leg]] (with the [limb] table every leg starts from) bound to LegSpec, one row per field as
// everywhere else (settings/settings_table.h), so that the catalog, the file's checks, the
// hand-over record and the built body all read the same table. The feet meet the ground on
// the friction-spring contact, the model every study runs on (doc/models.md).
#include <algorithm>
#include <string>
#include <vector>

#include "gaitforge/model/legged_body.h"
#include "gaitforge/settings/settings_table.h"

namespace gaitforge {

inline constexpr const char* kMassRuleMeaning =
    "with design genes on lengths: every mass as written (fixed), or each link's and the "
    "torso's in proportion to its length, as written at the middle of the length's range "
    "(density)";

inline const SettingsTable<LeggedBodySpec>& bodyTorsoTable() {
  using S = LeggedBodySpec;
  using Range = SettingRange;
  static const SettingsTable<S> table =
      SettingsTable<S>("torso")
          .number("length", &S::torso_length, Range::closed(0.02, 5), "m",
                  "the torso box along X, from its back end to its front end (legs at "
                  "position -1 and +1)")
          .number("width", &S::torso_width, Range::closed(0.01, 5), "m",
                  "the torso box along Z: the left and right legs' joints are this far apart")
          .number("height", &S::torso_height, Range::closed(0.001, 1), "m", "the torso box along Y")
          .number("mass", &S::torso_mass, Range::closed(0.001, 1000), "kg", "the torso's mass")
          .number("hip_height", &S::hip_height, Range::closed(0, 5), "m",
                  "every scapula-body joint's height above the ground at rest; 0 = the rest "
                  "height of the first leg in the fore posture")
          .choice("mass_rule", &S::masses_follow_lengths, {{"fixed", false}, {"density", true}},
                  kMassRuleMeaning);
  return table;
}

// The [torso] of a body whose one limb hangs from a support instead (the single forelimb of
// thesis section 3.3): the support takes the torso's place, so only the mass rule applies.
inline const SettingsTable<LeggedBodySpec>& supportTorsoTable() {
  using S = LeggedBodySpec;
  static const SettingsTable<S> table = SettingsTable<S>("torso").choice(
      "mass_rule", &S::masses_follow_lengths, {{"fixed", false}, {"density", true}},
      kMassRuleMeaning);
  return table;
}

inline const SettingsTable<LegSpec>& legTable() {
  using S = LegSpec;
  using Range = SettingRange;
  auto limb = [](double ForelimbSpec::*member) {
    return [member](S& s) -> double& { return s.limb.*member; };
  };
  auto pad = [](double GroundContactMaterial::*member) {
    return [member](S& s) -> double& { return s.limb.contact.material.*member; };
  };
  static const SettingsTable<S> table = [&] {
    SettingsTable<S> t("leg");
    t.choice("group", &S::group,
             {{"front", std::string("front")}, {"middle", std::string("middle")},
              {"hind", std::string("hind")}},
             "the legs a design gene or a gait pattern takes together")
        .choice("side", &S::side, {{"left", -1}, {"right", +1}},
                "the torso side the leg hangs from (left and right legs are mirror images)")
        .number("position", &S::position, Range::closed(-1, 1), "",
                "where along the torso the scapula-body joint sits: -1 its back end, +1 its "
                "front end")
        .choice("posture", &S::posture, {{"fore", LegPosture::Fore}, {"hind", LegPosture::Hind}},
                "the rest posture: the forelimb's fold (humerus_rest_deg, forearm_rest_deg) or "
                "the hind limb's of eq. 6.1-6.3 (theta_a_deg, theta_b_deg) from the hip height")
        .number("theta_a_deg", [](S& s) -> double& { return s.hind.theta_a_deg; },
                Range::closed(-80, 80), "degrees",
                "hind posture: the scapula link turned this far towards the vertical (eq. 6.1)")
        .number("theta_b_deg", [](S& s) -> double& { return s.hind.theta_b_deg; },
                Range::closed(-80, 80), "degrees",
                "hind posture: the elbow-foot link from the vertical, foot forward (eq. 6.2)")
        .choice<ScapulaJoint>(
            "scapula_joint", [](S& s) -> ScapulaJoint& { return s.limb.scapula_joint; },
                {{"pitch", ScapulaJoint::Pitch}, {"roll_pitch_yaw", ScapulaJoint::RollPitchYaw}},
                "the scapula-body joint: a pitch pin, or roll, yaw and pitch (the quadruped's)")
        .number("scapula_length", limb(&ForelimbSpec::scapula_length), Range::closed(0.01, 2),
                "m", "l: the scapula from the scapula-body joint A to the shoulder B, in 3-D")
        .number("slant_deg", limb(&ForelimbSpec::slant_deg), Range::open(0, 90), "degrees",
                "theta: the scapula's slant below the horizontal in the sagittal plane")
        .number("lateral_offset", limb(&ForelimbSpec::lateral_offset), Range::closed(0.001, 1),
                "m", "d: the shoulder B outboard of A (Table 3.1)")
        .number("humerus_length", limb(&ForelimbSpec::humerus_length), Range::closed(0.01, 2),
                "m", "L2: shoulder to elbow")
        .number("forearm_length", limb(&ForelimbSpec::forearm_length), Range::closed(0.01, 2),
                "m", "L3: elbow to the suspension's top")
        .number("link_width", limb(&ForelimbSpec::link_width), Range::closed(0.001, 0.5), "m",
                "L4: every link's cross-section")
        .number("link_depth", limb(&ForelimbSpec::link_depth), Range::closed(0.001, 0.5), "m",
                "L5: every link's cross-section")
        .number("scapula_mass", limb(&ForelimbSpec::scapula_mass), Range::closed(0.001, 100),
                "kg", "m1")
        .number("humerus_mass", limb(&ForelimbSpec::humerus_mass), Range::closed(0.001, 100),
                "kg", "m2")
        .number("forearm_mass", limb(&ForelimbSpec::forearm_mass), Range::closed(0.001, 100),
                "kg", "m3")
        .number("foot_mass", limb(&ForelimbSpec::foot_mass), Range::closed(0.001, 100), "kg",
                "the sphere foot (paw and lower limb; the thesis gives none)")
        .number("foot_radius", limb(&ForelimbSpec::foot_radius), Range::closed(0.001, 0.5), "m",
                "the sphere foot's radius")
        .number("spring_rest_length", limb(&ForelimbSpec::spring_rest_length),
                Range::closed(0.001, 1), "m", "the suspension from the forearm's end to the foot")
        .number("spring_stiffness", limb(&ForelimbSpec::spring_stiffness), Range::closed(1, 1e7),
                "N/m", "the suspension's spring")
        .number("spring_damping", limb(&ForelimbSpec::spring_damping), Range::closed(0, 1e5),
                "N·s/m", "the suspension's damper")
        .number("spring_min_fraction", limb(&ForelimbSpec::spring_min_fraction),
                Range::open(0, 1), "", "the bump stop when compressed, of the rest length")
        .number("spring_max_fraction", limb(&ForelimbSpec::spring_max_fraction),
                Range::aboveUpTo(1, 10), "", "the bump stop when extended, of the rest length")
        .number("humerus_rest_deg", limb(&ForelimbSpec::humerus_rest_deg), Range::open(-90, 90),
                "degrees", "fore posture: shoulder-elbow link from the vertical, + forward")
        .number("forearm_rest_deg", limb(&ForelimbSpec::forearm_rest_deg), Range::open(-90, 90),
                "degrees", "fore posture: elbow-foot link from the vertical, + back")
        .number("pad_stiffness", pad(&GroundContactMaterial::stiffness), Range::closed(1e3, 1e12),
                "Pa", "the foot pad's plane-strain modulus on the ground")
        .number("pad_dissipation", pad(&GroundContactMaterial::dissipation), Range::closed(0, 50),
                "s/m", "the foot pad's Hunt-Crossley dissipation")
        .number("friction_static", pad(&GroundContactMaterial::friction_static),
                Range::closed(0, 5), "", "the pad's static friction coefficient")
        .number("friction_dynamic", pad(&GroundContactMaterial::friction_dynamic),
                Range::closed(0, 5), "", "the pad's sliding friction coefficient")
        .number("slip_speed", pad(&GroundContactMaterial::slip_speed), Range::aboveUpTo(0, 1),
                "m/s", "friction is static below this slip speed, dynamic well above it")
        .number("tangential_stiffness", pad(&GroundContactMaterial::tangential_stiffness),
                Range::aboveUpTo(0, 1e8), "N/m", "the sticking pad's friction spring")
        .number("tangential_damping", pad(&GroundContactMaterial::tangential_damping),
                Range::closed(0, 1e5), "N·s/m", "in parallel with the friction spring")
        .rule("friction_dynamic", [](const S& s) {
          return s.limb.contact.material.friction_dynamic > s.limb.contact.material.friction_static
                     ? "the sliding friction must not exceed the static"
                     : "";
        });
    return t;
  }();
  return table;
}

// The leg keys that say where a leg hangs on a torso and how it rests there, as against its
// limb's own design (every other key of legTable()).
inline bool isLegPlacementKey(const std::string& key) {
  return key == "group" || key == "side" || key == "position" || key == "posture" ||
         key == "theta_a_deg" || key == "theta_b_deg";
}

// legTable()'s schema with the limb's design keys only: a limb on a support
// (supportTorsoTable()) is placed by the support, and rests in the forelimb's posture.
inline SettingsSchema limbDesignSchema() {
  SettingsSchema schema = legTable().schema();
  auto& rows = schema.settings;
  rows.erase(std::remove_if(rows.begin(), rows.end(),
                            [](const SettingInfo& info) { return isLegPlacementKey(info.key); }),
             rows.end());
  return schema;
}

}  // namespace gaitforge
