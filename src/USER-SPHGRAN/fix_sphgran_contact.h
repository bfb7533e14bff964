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
FixStyle(sphgran/contact,FixSPHGranContact);
// clang-format on
#else

#ifndef LMP_FIX_SPHGRAN_CONTACT_H
#define LMP_FIX_SPHGRAN_CONTACT_H

#include "fix.h"

#include <vector>

namespace SPHGRAN {
struct ColourReference;
struct CubicSpline2D;
struct ContactModel;
class CentredResultants;
struct Vec2;
}    // namespace SPHGRAN

namespace LAMMPS_NS {

// Boundary particles from the colour function (Eq. 37-39) and the penalty
// contact between boundary particles of different disks (Eq. 36, 40-43).
class FixSPHGranContact : public Fix {
 public:
  FixSPHGranContact(class LAMMPS *, int, char **);
  ~FixSPHGranContact() override;

  int setmask() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  double memory_usage() override;

  // one row per touching pair of SPH particles of the last step, each pair
  // once over all ranks: disks, force on disk_j from disk_i, midpoint
  struct ParticleContact {
    tagint disk_i, disk_j;
    double fx, fy, x, y;
  };
  const std::vector<ParticleContact> &particle_contacts();

  // the particle contacts of all ranks summed per pair of disks (a < b), on
  // rank 0 (empty on the others); collective. Force on b from a, and the
  // force-weighted mean of the particle-pair midpoints. Gathered once per
  // force evaluation, however many computes ask (this and disk_centres).
  struct DiskContact {
    tagint a, b;
    double fx, fy, x, y;
  };
  const std::vector<DiskContact> &disk_contacts();
  // centroid x, y and particle count of each disk (index = molecule ID, 0
  // unused) from unwrapped positions, on all ranks; collective
  const std::vector<double> &disk_centres();
  // centre of mass x, y and mass of each disk (index = molecule ID, 0
  // unused) from unwrapped positions, on all ranks; collective
  const std::vector<double> &disk_mass_centres();
  // x_i - the centre of mass of its disk (minimum image), for resultant centres
  SPHGRAN::Vec2 offset_from_centre(int i, const std::vector<double> &centres) const;

  // the rim points (rim_points N), for fix sphgran/wall: N, the rim
  // segments of the last build (4 atoms each: prev, a, b, next; a owned,
  // the others local or ghost) and each owned atom's share of a particle's
  // energy (1, or 1 / (N + 1) on a rim with points)
  const SPHGRAN::ContactModel &contact_model() const { return *model; }
  const std::vector<int> &rim_segments() const { return segment_atoms; }
  double energy_share_of(int i) const { return on_segments ? energy_share[i] : 1.0; }

 private:
  double threshold;                // colour below this marks a boundary particle
  double cos_critical;             // cos of the critical angle of Eq. 41
  int interior;                    // boundary particles also meet the other disk's interior ones
  SPHGRAN::ContactModel *model;    // the law, its rim points, Eq. 43's contact length
  // the pair style's kernels (kernel_table) and their row length, from init()
  const SPHGRAN::CubicSpline2D *kernels;
  int kernel_row;
  // post_force calls so far, and the one each output gather was made for
  bigint evaluation, gathered_contacts, gathered_centres;
  std::vector<DiskContact> disk_contact_cache;
  std::vector<double> disk_centre_cache;
  const SPHGRAN::CubicSpline2D &kernel_of(int itype, int jtype) const;
  bool on_segments;     // the model's rim segments carry the contact
  int every;            // steps between boundary re-detections
  double **boundary;    // per atom: flag (0/1), outward normal x, y
  class PairSPHGranElastic *pair;
  class NeighList *list;
  std::vector<double> detection_sq;    // Eq. 40 distance squared, per type pair
  std::vector<ParticleContact> contacts;
  // particle contacts, boundary particles, largest penetration / d0, and the
  // couple of the pair forces (the rate at which they change the total
  // angular momentum; 0 for central forces)
  double stats[4];
  int detect_now;

  // colour law (sphgran_contact.h): per disk (index = molecule ID) its
  // colour, slope and particle diameter d at d/2 outside its outline; per
  // atom, up to NSLOT (disk ID, force coefficient c) of the disks it is
  // inside, and its deepest penetration of any; the pairs of the full
  // neighbour list between different disks that can touch before the next
  // build (build_foreign_pairs)
  static constexpr int NSLOT = 4;
  static constexpr int DEEPEST = 2 * NSLOT;    // a last column: the deepest penetration / d
  static constexpr int SLOT_COLUMNS = 2 * NSLOT + 1;
  // rim segments are skipped where both ends are this far out (in d)
  static constexpr double RIM_SKIP = 0.15;
  std::vector<double> reference_colour, reference_slope, reference_diameter;
  SPHGRAN::ColourReference reference_of(tagint disk) const;
  double **slots;
  std::vector<char> inside_any;    // per atom and ghost: 1 where its slots hold a disk
  void flag_inside_any();
  double *candidate;    // 1 where the particle may be inside another disk before the next build
  std::vector<int> foreign_first, foreign_j;
  std::vector<double> foreign_dw_over_r;    // per foreign pair of a candidate: pass 1's kernel
  int comm_mode;
  bigint contacts_step;       // the step the colour law's contacts were recorded for
  int foreign_pairs_stale;    // set by init(): the pairs are built at the next post_force
  std::vector<double> stage_r_squared, stage_inv_h, stage_alpha_d, stage_w, stage_dw_over_r;

  // rim points (sphgran_contact.h, catmull_rom_weights): N per pair of
  // neighbouring rim particles; per segment its four particles (prev, a, b,
  // next, local or ghost) and the foreign particles near it, sorted by disk
  double rim_reach;               // the farthest a rim neighbour may be; the list's extension
  double largest_spacing;         // of all particle types
  std::vector<int> rim_census;    // per disk: has particles here, has rim particles here
  double
      *energy_share;    // per atom: 1, or 1 / (N + 1) on a rim with points (0 with the outline law)
  double **rim_force;     // per atom and ghost: the points' forces, until the reverse comm
  double **rim_normal;    // per atom and ghost, at builds: on the rim (0/1), outward normal
  std::vector<int> segment_atoms, segment_first, segment_j;

  struct Point {
    double x, y, vx, vy;
  };
  template <class Visit>
  void foreign_colours(const Point &point, const int *carriers, int count, Visit &&visit);
  void detect_rim();
  tagint largest_disk_id();
  bigint disks_without_rim();
  void check_compact_disks();
  void build_rim_segments();
  void rim_point_forces(double &ncontacts, double &couple, double &deepest);
  template <bool RECORD> void rim_point_pass(double &ncontacts, double &couple, double &deepest);

  // outline law (sphgran_contact.h, penetrating_nodes): per segment, the
  // rim particles of each foreign disk it may touch before the next build,
  // in the order of that disk's outline (counter-clockwise), in segment_j
  // (each chain its length, then its particles)
  void outline_chains(int a, int b);
  struct ChainCandidate {
    int j;
    tagint disk;
    double distance_sq, along;
  };
  std::vector<ChainCandidate> near_rim, chain_rim;    // outline_chains' scratch, kept between calls
  void post_force_outline();
  // deepest_pair (when not null): the two disks of the deepest overlap
  void outline_forces(double &ncontacts, double &couple, double &deepest, tagint *deepest_pair);
  // resultant centres: the outline law's loads of a step, centred at its end
  SPHGRAN::CentredResultants *resultants = nullptr;
  std::vector<double> mass_centres;
  bigint gathered_mass_centres = -1;    // the evaluation mass_centres are of
  void gather_disk_means(bool by_mass, std::vector<double> &means);

  void detect_boundary();
  void update_normals();
  void post_force_normal();
  void post_force_colour();
  void build_foreign_pairs();
  // atom's force coefficient in a disk (0 where it is not inside it)
  double slot_coefficient(int atom_index, tagint disk) const;
  // pass1_dw_over_r: B's (dW/dr)/r of the pair from pass 1, or nullptr
  bool colour_pair_force(int i, int j, double c_i, double c_j, double &fx, double &fy,
                         const double *pass1_dw_over_r) const;
  void record_colour_contacts();
  bool reference_colours();
  void warn_overlapping_disks(double deepest_start, const tagint *disks);
};

}    // namespace LAMMPS_NS

#endif
#endif
