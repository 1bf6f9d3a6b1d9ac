#pragma once
// A robustness trial (issue 24): the conditions one replay of a gait runs under, a push on the
// torso, a sloped ground, bumps, another friction. A trials file (study/trials_file.h) lists
// them; `gaitforge evaluate --trials FILE` runs a gait through each. Every key and its range
// is in trialSettingsTable() below; doc/study-files.md "Trials files" shows a file.
#include <string>

#include "gaitforge/settings/settings_table.h"

namespace gaitforge {

struct TrialSpec {
  std::string name;
  double duration = 20.0;        // s
  // One push on the torso, a half sine of this impulse over push_duration (sim/body_pushes.h).
  double push_time = 5.0;        // s
  double push_forward = 0.0;     // N s along the walking direction (ground x)
  double push_sideways = 0.0;    // N s to the right (ground z)
  double push_duration = 0.1;    // s
  // The ground tilted: up along the walking direction, and right side down, as gravity turned.
  double slope_deg = 0.0;
  double cross_slope_deg = 0.0;
  // The feet's dynamic friction coefficient (the static one kept in proportion); 0 = the
  // model's own.
  double friction = 0.0;
  // Bumps across the path (sim/ground_contact.h GroundRidge): the first bump_start ahead of
  // where the run starts, then one every bump_spacing; height 0 = flat ground.
  double bump_height = 0.0;      // m
  double bump_width = 0.2;       // m
  double bump_start = 0.3;       // m
  double bump_spacing = 0.5;     // m
};

inline const SettingsTable<TrialSpec>& trialSettingsTable() {
  using S = TrialSpec;
  using Range = SettingRange;
  static const SettingsTable<S> table =
      SettingsTable<S>("trial")
          .number("duration", &S::duration, Range::closed(0.1, 600), "s", "the trial's length")
          .number("push_time", &S::push_time, Range::closed(0, 600), "s", "when the push starts")
          .number("push_forward", &S::push_forward, Range::closed(-10, 10), "N s",
                  "the push's impulse along the walking direction")
          .number("push_sideways", &S::push_sideways, Range::closed(-10, 10), "N s",
                  "the push's impulse to the right")
          .number("push_duration", &S::push_duration, Range::closed(0.001, 1), "s",
                  "how long the push lasts (a half sine)")
          .number("slope_deg", &S::slope_deg, Range::closed(-30, 30), "degrees",
                  "the ground's slope, up along the walking direction")
          .number("cross_slope_deg", &S::cross_slope_deg, Range::closed(-30, 30), "degrees",
                  "the ground's slope across it, right side down")
          .number("friction", &S::friction, Range::closed(0, 2), "",
                  "the feet's dynamic friction coefficient; 0 = the model's")
          .number("bump_height", &S::bump_height, Range::closed(0, 0.1), "m",
                  "bumps across the path; 0 = flat ground")
          .number("bump_width", &S::bump_width, Range::closed(0.01, 2), "m", "each bump's length")
          .number("bump_start", &S::bump_start, Range::closed(0, 100), "m",
                  "the first bump, ahead of the start")
          .number("bump_spacing", &S::bump_spacing, Range::closed(0.05, 100), "m",
                  "from one bump to the next")
          .rule("bump_spacing", [](const S& s) {
            return s.bump_height > 0 && s.bump_spacing < s.bump_width
                       ? std::string("bumps must not overlap: bump_spacing >= bump_width")
                       : std::string();
          });
  return table;
}

}  // namespace gaitforge
