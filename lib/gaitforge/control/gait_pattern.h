#pragma once
// Gait patterns for any number of legs (doc/bodies.md "Gait patterns"): when in the cycle each
// leg starts its support half, as a fraction of the cycle, from where the legs sit on the
// body. Pure: no Simbody. A leg is placed by its row along the body (0 = the front-most place
// of legs, counting back) and its side; a body's legs are left-right pairs, one pair per row.
//
// With K rows, N = 2K legs, row k counted from the front and b = K - 1 - k from the back, and
// s = 0 for a left leg, 1 for a right one, each leg's offset (mod 1):
//   alternating  ((k + s + 1) mod 2) / 2   neighbours along a side and across the body half a
//                                          cycle apart: a quadruped's trot (front right with
//                                          hind left first, as the thesis's Table 6.1), a
//                                          hexapod's tripod, an octopod's alternating tetrapod;
//   pace         (1 - s) / 2               the legs of a side together, the right side first;
//   bound        k / 2 for K = 2           the front pair, then the hind pair;
//   wave         b / N + s / 2             one leg at a time, back to front along the left
//                                          side, then along the right (a quadruped's lateral-
//                                          sequence walk: left hind, left fore, right hind,
//                                          right fore, a quarter cycle apart);
//   ripple       b / 3 + 2 s / 3 for K = 3 the hexapod's tetrapod: three pairs a third of the
//                                          cycle apart, each a leg and its diagonal neighbour
//                                          one row ahead on the other side.
// The names a study writes: trot, pace, bound and walk for four legs; tripod, ripple and wave
// for six; tetrapod and wave for eight; pace and wave for any other number of pairs; and
// alternating for any, which is the trot, the tripod or the tetrapod (patternsFor()).
#include <string>
#include <utility>
#include <vector>

namespace gaitforge {

struct LegPlace {
  int row = 0;        // 0 = the front-most row
  bool right = false;
};

// Every pattern name a study may write, as a settings table's choices (name -> name), in the
// order listed above.
const std::vector<std::pair<std::string, std::string>>& patternChoices();

// The pattern names a body of these legs takes, in the order listed above; empty when its
// legs are not left-right pairs one per row.
std::vector<std::string> patternsFor(const std::vector<LegPlace>& legs);

// Each leg's offset in [0, 1) under `pattern` (one of patternsFor(legs)); throws
// gaitforge::Error naming the valid patterns otherwise.
std::vector<double> patternOffsets(const std::string& pattern, const std::vector<LegPlace>& legs);

// The legs grouped by equal offset (within 1e-9 of the cycle), each group's legs in order, the
// groups in order of their offsets: the feet that should land together.
std::vector<std::vector<int>> patternGroups(const std::vector<double>& offsets);

}  // namespace gaitforge
