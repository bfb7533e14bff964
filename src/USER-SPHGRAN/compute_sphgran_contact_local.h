/* -*- c++ -*- ----------------------------------------------------------
   USER-SPHGRAN: SPH disks for granular packings (2D).
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sphgran/contact/local,ComputeSPHGranContactLocal);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPHGRAN_CONTACT_LOCAL_H
#define LMP_COMPUTE_SPHGRAN_CONTACT_LOCAL_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

// One row per pair of touching disks: the SPH particle-pair forces of
// fix sphgran/contact summed over the contact, its point and branch vector.
class ComputeSPHGranContactLocal : public Compute {
 public:
  ComputeSPHGranContactLocal(class LAMMPS *, int, char **);
  ~ComputeSPHGranContactLocal() override;

  void init() override;
  void compute_local() override;
  double memory_usage() override;

 private:
  std::string fix_id;
  class FixSPHGranContact *contact;
  int nmax_rows;
  double **rows;

};

}    // namespace LAMMPS_NS

#endif
#endif
