/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: the USER-SPHGRAN developers
   USER-SPHGRAN: SPH disks for granular packings (2D).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sphgran/wall,FixSPHGranWall);
// clang-format on
#else

#ifndef LMP_FIX_SPHGRAN_WALL_H
#define LMP_FIX_SPHGRAN_WALL_H

#include "fix.h"

#include <string>
#include <utility>
#include <vector>

namespace SPHGRAN {
class CentredResultants;
struct ContactModel;
struct SurfaceMaterial;
struct Vec2;
}    // namespace SPHGRAN

namespace LAMMPS_NS {

// Rigid planar walls that push SPH particles through the contact law of
// fix sphgran/contact (sphgran_contact.h): by default the colour law with
// the wall as a rigid flat body (its colour field that of a half-plane),
// or (law mirror) Eq. 42-43 against the particle's mirror image.
class FixSPHGranWall : public Fix {
 public:
  FixSPHGranWall(class LAMMPS *, int, char **);
  ~FixSPHGranWall() override;

  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  // Eq. 44 from the wall forces: sigma_xx, sigma_yy, sigma_xy (tension
  // positive) of the container, and its area; collective
  void boundary_stress(double *sigma, double &area);
  // the container spanned by the walls (the box boundary where a wall is missing)
  double container_area() const;
  // sum over the particles the walls pushed in the last step of that push
  // (x) the centre of the particle's disk (centres indexed by molecule ID,
  // as FixSPHGranContact::disk_centres): xx, yy, xy symmetrised; collective
  void disk_centre_moments(const std::vector<double> &centres, double *moment);
  // the (disk, wall) pairs in contact in the last step, each once, on rank 0
  std::vector<std::pair<tagint, int>> touching_disks();

 private:
  static constexpr int NFACES = 4;    // xlo, xhi, ylo, yhi
  int active[NFACES];
  double constant_position[NFACES];
  std::string variable_name[NFACES];
  int variable_index[NFACES];
  double position[NFACES], previous[NFACES], speed[NFACES];
  int have_previous;
  // fix sphgran/contact's model (init), or without that fix the colour law
  // with this wall's area
  SPHGRAN::ContactModel *model;
  double own_area;    // the wall's area keyword (1 if not given)
  bool area_given;
  int mirror;    // law mirror instead of the colour law
  double wall_force[NFACES], wall_force_all[NFACES];
  double wall_moment[NFACES];    // sum of push times the coordinate along the wall
  struct Push {
    int atom, face;
    double fx, fy;
  };
  std::vector<Push> pushes;    // of the last step, for the contact-network stress
  int force_flag;
  class PairSPHGranElastic *pair;
  class FixSPHGranContact *contact;    // its rim points, where it has them
  std::vector<double> rim_force;       // x, y per atom and ghost, until the reverse comm

  void update_positions(bool first);
  void check_placement();
  double wall_push(const SPHGRAN::SurfaceMaterial &material, int face, double distance,
                   const SPHGRAN::Vec2 &velocity) const;
  void segment_pushes();
  // resultant centres (fix sphgran/contact): the pushes of a step, centred at its end
  SPHGRAN::CentredResultants *resultants = nullptr;
};

}    // namespace LAMMPS_NS

#endif
#endif
