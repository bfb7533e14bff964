/* -*- c++ -*- ----------------------------------------------------------
   USER-SPHGRAN: SPH disks for granular packings (2D).
   Mean coordination number with rattlers removed (isostatic counting:
   a rattler has fewer than d+1 = 3 contacts in 2D, removed iteratively).
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_COORDINATION_H
#define LMP_SPHGRAN_COORDINATION_H

#include <utility>
#include <vector>

namespace SPHGRAN {

struct Coordination {
  double mean = 0.0, mean_without_rattlers = 0.0, rattler_fraction = 0.0, contacts = 0.0;
};

// contacts: pairs of disk indices in [0, ndisks), each contact once
inline Coordination coordination(int ndisks, const std::vector<std::pair<int, int>> &contacts,
                                 int min_contacts)
{
  Coordination c;
  if (ndisks == 0) return c;
  std::vector<int> degree(ndisks, 0);
  for (const auto &p : contacts) {
    degree[p.first]++;
    degree[p.second]++;
  }
  c.contacts = (double) contacts.size();
  c.mean = 2.0 * contacts.size() / ndisks;

  std::vector<char> rattler(ndisks, 0);
  bool changed = true;
  while (changed) {
    changed = false;
    for (int d = 0; d < ndisks; d++)
      if (!rattler[d] && degree[d] < min_contacts) {
        rattler[d] = 1;
        changed = true;
        for (const auto &p : contacts) {
          if (p.first == d && !rattler[p.second]) degree[p.second]--;
          if (p.second == d && !rattler[p.first]) degree[p.first]--;
        }
      }
  }
  int remaining = 0, remaining_contacts = 0;
  for (int d = 0; d < ndisks; d++) remaining += !rattler[d];
  for (const auto &p : contacts) remaining_contacts += !rattler[p.first] && !rattler[p.second];
  c.rattler_fraction = 1.0 - (double) remaining / ndisks;
  c.mean_without_rattlers = remaining ? 2.0 * remaining_contacts / remaining : 0.0;
  return c;
}

}    // namespace SPHGRAN

#endif
