/* -*- c++ -*- ----------------------------------------------------------
   USER-SPHGRAN: SPH disks for granular packings (2D).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sphgran/coord,ComputeSPHGranCoord);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPHGRAN_COORD_H
#define LMP_COMPUTE_SPHGRAN_COORD_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

// Mean coordination number of the disks, with and without rattlers.
class ComputeSPHGranCoord : public Compute {
 public:
  ComputeSPHGranCoord(class LAMMPS *, int, char **);
  ~ComputeSPHGranCoord() override;

  void init() override;
  void compute_vector() override;

 private:
  std::string fix_id;
  class FixSPHGranContact *contact;
  int min_contacts;
};


}    // namespace LAMMPS_NS

#endif
#endif
