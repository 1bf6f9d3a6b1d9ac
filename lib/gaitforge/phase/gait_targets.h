#pragma once
// The settings the cart's phases and the quadruped's share: the target of the height terms,
// the frequency of the periodic joint speeds and the target forward speed (thesis sections
// 4.3, 5.2, 6.2.3), added to a phase's settings table as the same three rows.
#include "gaitforge/settings/settings_table.h"

namespace gaitforge {

template <typename S>
void addGaitTargetRows(SettingsTable<S>& table, double S::*standing_height,
                       double S::*frequency_hz, double S::*reference_speed) {
  table
      .number("standing_height", standing_height, SettingRange::closed(0.05, 0.5), "m",
              "target height of the scapula-body joints (sections 5.2, 6.2.3: 0.24)")
      .number("frequency", frequency_hz, SettingRange::closed(0.01, 10), "Hz",
              "of the periodic joint speeds (sections 4.3, 5.2, 6.2.3: 0.8)")
      .number("reference_speed", reference_speed, SettingRange::closed(0.001, 2), "m/s",
              "target forward speed (sections 5.2, 6.2.3: 0.15)");
}

}  // namespace gaitforge
