/* -*- c++ -*- ----------------------------------------------------------
   USER-SPHGRAN: SPH disks for granular packings (2D).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sphgran/phi,ComputeSPHGranPhi);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPHGRAN_PHI_H
#define LMP_COMPUTE_SPHGRAN_PHI_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

// Packing fraction of the disks in the container spanned by the walls: from
// the nominal disk areas and from the deformed SPH volumes.
class ComputeSPHGranPhi : public Compute {
 public:
  ComputeSPHGranPhi(class LAMMPS *, int, char **);
  ~ComputeSPHGranPhi() override;

  void init() override;
  void compute_vector() override;

 private:
  std::string wall_id;
  class FixSPHGranWall *wall;
  class PairSPHGranElastic *pair;
};

}    // namespace LAMMPS_NS

#endif
#endif
