/* ----------------------------------------------------------------------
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
   Equation numbers refer to Tayeb, Mao & Zhang, IMECE2016-67553.
------------------------------------------------------------------------- */

#include "fix_sphgran_contact.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair_sphgran_elastic.h"
#include "sphgran_contact.h"
#include "sphgran_gather.h"
#include "sphgran_kernel.h"
#include "sphgran_resultant.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <utility>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SPHGRAN;
using MathConst::MY_PI;

namespace {
enum { FLAG = 0, NORMAL_X, NORMAL_Y, NBOUNDARY };

// pairs[first..] by disk, so that a point meets each foreign disk as one run
void sort_by_disk(std::vector<int> &pairs, int first, const tagint *molecule)
{
  std::stable_sort(pairs.begin() + first, pairs.end(), [molecule](int a, int b) {
    return molecule[a] < molecule[b];
  });
}
}    // namespace

/* ---------------------------------------------------------------------- */

FixSPHGranContact::FixSPHGranContact(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), threshold(0.875), cos_critical(std::cos(70.0 * MathConst::DEG2RAD)),
    interior(1), model(new ContactModel), kernels(nullptr), kernel_row(0), evaluation(0),
    gathered_contacts(-1), gathered_centres(-1), every(1), boundary(nullptr), pair(nullptr),
    list(nullptr), stats{0.0, 0.0, 0.0, 0.0}, detect_now(1), slots(nullptr), candidate(nullptr),
    comm_mode(0), contacts_step(-1), foreign_pairs_stale(1), rim_reach(0.0), largest_spacing(0.0),
    energy_share(nullptr), rim_force(nullptr), rim_normal(nullptr)
{
  if (strcmp(group->names[igroup], "all") != 0)
    error->all(FLERR, "Fix sphgran/contact acts between all disks: use group all");
  resultants = new CentredResultants;
  peratom_flag = 1;
  size_peratom_cols = NBOUNDARY;
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;
  virial_global_flag = virial_peratom_flag = 1;
  thermo_virial = 1;
  restart_global = 1;
  comm_forward = std::max((int) NBOUNDARY, SLOT_COLUMNS);
  comm_reverse = 2;

  // the default law: the outline law on the B-spline curve (a wall without
  // this fix keeps ContactModel's own default, the colour law, which needs
  // no rim segments)
  model->law = ContactModel::OUTLINE;
  bool sides_given = false, curve_given = false, resultant_given = false;
  int iarg = 3;
  // a keyword of two words: false for the first, true for the second
  auto one_of_two = [&](const char *first, const char *second, const char *message) {
    if (strcmp(arg[iarg + 1], first) == 0) return false;
    if (strcmp(arg[iarg + 1], second) != 0) error->all(FLERR, message, arg[iarg + 1]);
    return true;
  };
  while (iarg < narg) {
    if (iarg + 1 >= narg)
      error->all(FLERR, "Fix sphgran/contact: keyword {} needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "interior") == 0) {
      interior = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
      continue;
    }
    if (strcmp(arg[iarg], "normal") == 0) {
      if (strcmp(arg[iarg + 1], "colour") == 0)
        model->law = ContactModel::COLOUR;
      else if (strcmp(arg[iarg + 1], "average") == 0)
        model->law = ContactModel::AVERAGE;
      else if (strcmp(arg[iarg + 1], "central") == 0)
        model->law = ContactModel::CENTRAL;
      else if (strcmp(arg[iarg + 1], "outline") == 0)
        model->law = ContactModel::OUTLINE;
      else
        error->all(FLERR,
                   "Fix sphgran/contact: normal must be 'outline' (the overlap of the disks' "
                   "smooth outlines, the default), 'colour' (the gradient of the other disk's "
                   "colour field), 'average' (Eq. 41) or 'central' (along the line of the "
                   "particle centres), not {}",
                   arg[iarg + 1]);
      iarg += 2;
      continue;
    }
    if (strcmp(arg[iarg], "curve") == 0) {
      model->smoothing_curve = one_of_two(
          "circles", "bspline",
          "Fix sphgran/contact: curve must be 'bspline' (the rim particles' cubic B-spline, "
          "the default) or 'circles' (arcs through them), not {}");
      curve_given = true;
      iarg += 2;
      continue;
    }
    if (strcmp(arg[iarg], "sides") == 0) {
      model->both_sides = one_of_two(
          "one", "both",
          "Fix sphgran/contact: sides must be 'both' (both disks' segments integrate the "
          "overlap, each with half of the traction, the default) or 'one' (the segments of the "
          "disk of the lower ID, with all of it), not {}");
      sides_given = true;
      iarg += 2;
      continue;
    }
    if (strcmp(arg[iarg], "resultant") == 0) {
      model->centred_resultant = one_of_two(
          "nodes", "centres",
          "Fix sphgran/contact: resultant must be 'centres' (each contact's loads along the "
          "line of the disks' centres of mass, through both, the default) or 'nodes' (each "
          "node's force along its own line), not {}");
      resultant_given = true;
      iarg += 2;
      continue;
    }
    if (strcmp(arg[iarg], "rim_points") == 0) {
      model->rim_points = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (model->rim_points < 0 || model->rim_points > 15)
        error->all(FLERR,
                   "Fix sphgran/contact: rim_points must be 0-15 (points between "
                   "neighbouring rim particles; 2 is the measured choice)");
      iarg += 2;
      continue;
    }
    const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (strcmp(arg[iarg], "threshold") == 0) {
      if (value <= 0.0 || value >= 1.0)
        error->all(FLERR,
                   "Fix sphgran/contact: threshold must be in (0, 1); the paper uses 0.85-0.90");
      threshold = value;
    } else if (strcmp(arg[iarg], "critical_angle") == 0) {
      if (value <= 0.0 || value >= 180.0)
        error->all(FLERR, "Fix sphgran/contact: critical_angle must be in (0, 180) degrees");
      cos_critical = std::cos(value * MathConst::DEG2RAD);
    } else if (strcmp(arg[iarg], "area") == 0) {
      if (value <= 0.0)
        error->all(FLERR,
                   "Fix sphgran/contact: area (contact length per particle, in d0) must be > 0");
      model->area_factor = value;
    } else if (strcmp(arg[iarg], "every") == 0) {
      every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (every < 1) error->all(FLERR, "Fix sphgran/contact: every must be >= 1 step");
    } else {
      error->all(FLERR,
                 "Unknown fix sphgran/contact keyword: {} (expected threshold, critical_angle, "
                 "area, every, interior, normal, rim_points, curve, sides, resultant)",
                 arg[iarg]);
    }
    iarg += 2;
  }
  if (!curve_given) model->smoothing_curve = model->law == ContactModel::OUTLINE;
  if (!resultant_given) model->centred_resultant = model->law == ContactModel::OUTLINE;
  if (curve_given && model->smoothing_curve && model->law != ContactModel::OUTLINE)
    error->all(FLERR,
               "Fix sphgran/contact: curve bspline shapes the outline law's curve; use it "
               "with normal outline");
  if (sides_given && model->law != ContactModel::OUTLINE)
    error->all(FLERR,
               "Fix sphgran/contact: sides chooses which disks' segments carry the outline "
               "law; use it with normal outline");
  if (resultant_given && model->centred_resultant && model->law != ContactModel::OUTLINE)
    error->all(FLERR,
               "Fix sphgran/contact: resultant centres applies to the outline law; use it "
               "with normal outline");
  if (model->rim_points > 0 && model->law != ContactModel::COLOUR)
    error->all(FLERR,
               "Fix sphgran/contact: rim_points refines the colour law only; use it "
               "with normal colour");
  on_segments = model->on_segments();

  FixSPHGranContact::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  for (int i = 0; i < atom->nmax; i++)
    for (int c = 0; c < NBOUNDARY; c++) boundary[i][c] = 0.0;
}

/* ---------------------------------------------------------------------- */

inline const CubicSpline2D &FixSPHGranContact::kernel_of(int itype, int jtype) const
{
  return kernels[itype * kernel_row + jtype];
}

/* ---------------------------------------------------------------------- */

FixSPHGranContact::~FixSPHGranContact()
{
  atom->delete_callback(id, Atom::GROW);
  delete model;
  delete resultants;
  memory->destroy(boundary);
  memory->destroy(slots);
  memory->destroy(candidate);
  memory->destroy(energy_share);
  memory->destroy(rim_force);
  memory->destroy(rim_normal);
}

/* ---------------------------------------------------------------------- */

int FixSPHGranContact::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixSPHGranContact::init()
{
  pair = dynamic_cast<PairSPHGranElastic *>(force->pair_match("^sphgran/elastic", 0));
  if (!pair)
    error->all(FLERR,
               "Fix sphgran/contact requires pair_style sphgran/elastic: it takes the "
               "colour function, densities and sound speeds from it");
  if (modify->get_fix_by_style("^sphgran/contact$").size() > 1)
    error->all(FLERR,
               "Fix sphgran/contact: use one of them: each applies the whole contact law "
               "between every pair of disks, so two would double every contact force");
  if (model->law != ContactModel::OUTLINE) pair->request_colour();
  kernels = pair->kernel_table();
  kernel_row = atom->ntypes + 1;

  const int ntp1 = atom->ntypes + 1;
  detection_sq.assign(ntp1 * ntp1, 0.0);
  double cut = 0.0;
  for (int a = 1; a < ntp1; a++)
    for (int b = 1; b < ntp1; b++) {
      // the colour law sees each body's colour with that body's own kernel
      const double d = model->law == ContactModel::COLOUR
          ? std::max(kernel_of(a, a).support(), kernel_of(b, b).support())
          : contact_distance(pair->particle_spacing(a), pair->particle_spacing(b));
      detection_sq[a * ntp1 + b] = d * d;
      cut = std::max(cut, d);
    }
  largest_spacing = 0.0;
  for (int a = 1; a < ntp1; a++)
    largest_spacing = std::max(largest_spacing, pair->particle_spacing(a));
  rim_reach = 1.5 * largest_spacing;
  // the rim points' carriers are up to one rim spacing beyond the particles';
  // the outline law's chains two rim spacings beyond the nearest rim particle
  if (model->law == ContactModel::OUTLINE)
    cut = largest_spacing + 4.0 * rim_reach + 2.0 * neighbor->skin;
  if (model->law == ContactModel::COLOUR && model->rim_points > 0) cut += rim_reach;
  if (on_segments) comm->cutghostuser = std::max(comm->cutghostuser, cut + neighbor->skin);
  // forces go to owned atoms only (post_force comes after the reverse
  // communication of forces), so every rank sees each pair it owns a side
  // of; the colour law sums over all of a particle's foreign neighbours
  // with rim points the list reaches beyond the pair style's, and a
  // perpetual one would become the parent that LAMMPS trims the pair
  // style's half list from (with a zero cutoff in this version: an empty
  // list); an occasional list, built at each reneighbouring, is never one
  const bool own_build = on_segments;
  auto req = neighbor->add_request(
      this,
      (model->law == ContactModel::COLOUR || model->law == ContactModel::OUTLINE
           ? NeighConst::REQ_FULL
           : NeighConst::REQ_NEWTON_OFF) |
          (own_build ? NeighConst::REQ_OCCASIONAL : 0));
  req->set_cutoff(own_build ? cut + neighbor->skin : cut);
  detect_now = 1;
  foreign_pairs_stale = 1;
}

void FixSPHGranContact::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

void FixSPHGranContact::setup(int vflag)
{
  check_compact_disks();
  detect_now = 1;
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   each molecule must be one disk: its particles within its area's radius
   sqrt(sum V / pi) plus half its mean spacing of its centre (a ring disk's
   rim particles are half a spacing inside it). Two disks given one
   molecule ID (create_atoms with one ID, or set mol) would not touch each
   other under any law.
------------------------------------------------------------------------- */

void FixSPHGranContact::check_compact_disks()
{
  evaluation++;    // atoms may have moved since the last run's gathers
  const std::vector<double> &centres = disk_centres();
  const tagint ndisks = (tagint) centres.size() / 3 - 1;
  // per disk: the sums of volume and spacing (its count is in centres)
  std::vector<double> local(2 * (ndisks + 1), 0.0), sums(2 * (ndisks + 1));
  for (int i = 0; i < atom->nlocal; i++) {
    local[2 * atom->molecule[i]] += pair->volume(i);
    local[2 * atom->molecule[i] + 1] += pair->particle_spacing(atom->type[i]);
  }
  MPI_Allreduce(local.data(), sums.data(), (int) local.size(), MPI_DOUBLE, MPI_SUM, world);
  // the farthest particle of each disk over the radius it may reach
  std::vector<double> local_reach(ndisks + 1, 0.0), reach(ndisks + 1);
  for (int i = 0; i < atom->nlocal; i++) {
    const tagint disk = atom->molecule[i];
    double unwrapped[3];
    domain->unmap(atom->x[i], atom->image[i], unwrapped);
    const double dx = unwrapped[0] - centres[3 * disk], dy = unwrapped[1] - centres[3 * disk + 1];
    const double allowed =
        std::sqrt(sums[2 * disk] / MY_PI) + 0.5 * sums[2 * disk + 1] / centres[3 * disk + 2];
    local_reach[disk] = std::max(local_reach[disk], std::sqrt(dx * dx + dy * dy) / allowed);
  }
  MPI_Allreduce(local_reach.data(), reach.data(), (int) reach.size(), MPI_DOUBLE, MPI_MAX, world);
  for (tagint d = 1; d <= ndisks; d++)
    if (reach[d] > 1.0)
      error->all(FLERR,
                 "Fix sphgran/contact: molecule {} is not one compact disk: a particle lies {:.3g} "
                 "times its area's radius plus half a spacing from its centre; give each disk "
                 "its own molecule ID (create_atoms ... mol, one call per disk, or set mol) and "
                 "consistent image flags",
                 d, reach[d]);
}

/* ---------------------------------------------------------------------- */

ColourReference FixSPHGranContact::reference_of(tagint disk) const
{
  return {reference_colour[disk], reference_slope[disk], reference_diameter[disk]};
}

/* ----------------------------------------------------------------------
   Eq. 37: a particle whose colour sum (1 for a full kernel) is below the
   threshold is on the boundary (reading: relative to the full value 1)
------------------------------------------------------------------------- */

void FixSPHGranContact::detect_boundary()
{
  for (int i = 0; i < atom->nlocal; i++)
    boundary[i][FLAG] = pair->colour_of(i).value < threshold ? 1.0 : 0.0;
}

/* ----------------------------------------------------------------------
   Eq. 38-39: the outward normal of boundary particles, -grad psi / |grad psi|
------------------------------------------------------------------------- */

void FixSPHGranContact::update_normals()
{
  for (int i = 0; i < atom->nlocal; i++) {
    if (boundary[i][FLAG] == 0.0) {
      boundary[i][NORMAL_X] = boundary[i][NORMAL_Y] = 0.0;
      continue;
    }
    const auto &c = pair->colour_of(i);
    const double length = std::sqrt(c.gradient_x * c.gradient_x + c.gradient_y * c.gradient_y);
    boundary[i][NORMAL_X] = length > 0.0 ? -c.gradient_x / length : 0.0;
    boundary[i][NORMAL_Y] = length > 0.0 ? -c.gradient_y / length : 0.0;
  }
}

/* ---------------------------------------------------------------------- */

void FixSPHGranContact::post_force(int vflag)
{
  v_init(vflag);
  evaluation++;    // the gathers of the last evaluation are stale
  if (model->law == ContactModel::OUTLINE) {
    post_force_outline();
    return;
  }
  if (detect_now || update->ntimestep % every == 0) detect_boundary();
  detect_now = 0;
  update_normals();
  if (model->law == ContactModel::COLOUR)
    post_force_colour();
  else
    post_force_normal();
}

/* ----------------------------------------------------------------------
   Eq. 40-43 between particle pairs of different disks, along Eq. 41's
   normal or the line of the centres
------------------------------------------------------------------------- */

void FixSPHGranContact::post_force_normal()
{
  comm_mode = 0;
  comm->forward_comm(this, NBOUNDARY);

  double **x = atom->x, **f = atom->f, **vest = atom->vest;
  const tagint *molecule = atom->molecule, *tag = atom->tag;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int ntp1 = atom->ntypes + 1;

  contacts.clear();
  double ncontacts = 0.0, deepest = 0.0, nboundary = 0.0, couple = 0.0;
  for (int i = 0; i < nlocal; i++) nboundary += boundary[i][FLAG];

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const bool i_boundary = boundary[i][FLAG] != 0.0;
    if (!i_boundary && !interior) continue;
    const int itype = type[i];
    const double d_i = pair->particle_spacing(itype);
    const SurfaceMaterial material_i = pair->surface_material(i);
    const Vec2 n_i = {boundary[i][NORMAL_X], boundary[i][NORMAL_Y]};
    const int *jlist = firstneigh[i];

    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const bool j_boundary = boundary[j][FLAG] != 0.0;
      if (molecule[j] == molecule[i] || !(i_boundary || j_boundary)) continue;
      if (!(i_boundary && j_boundary) && !interior) continue;
      const int jtype = type[j];
      const double d_j = pair->particle_spacing(jtype);
      const Vec2 r_ij = {x[j][0] - x[i][0], x[j][1] - x[i][1]};
      const double rsq = dot(r_ij, r_ij);
      if (rsq >= detection_sq[itype * ntp1 + jtype]) continue;

      Vec2 n_av;
      const Vec2 n_j = {boundary[j][NORMAL_X], boundary[j][NORMAL_Y]};
      if (model->law == ContactModel::CENTRAL
              ? !central_normal(r_ij, n_av)
              : !contact_normal(i_boundary, j_boundary, n_i, n_j, r_ij, cos_critical, n_av))
        continue;
      const double depth = penetration(d_i, d_j, r_ij, n_av);
      if (depth <= 0.0) continue;
      const double rate =
          penetration_rate({vest[i][0], vest[i][1]}, {vest[j][0], vest[j][1]}, n_av);
      const SurfaceMaterial material_j = pair->surface_material(j);
      const double traction = ContactModel::traction(material_i, material_j, depth, rate);
      if (traction <= 0.0) continue;

      // Eq. 43 weighs the traction by A_i W_ij V_j; the mean of the i and j
      // weights gives one pair force along n_av, applied to both (linear
      // momentum exact)
      const double weight =
          model->pair_weight(material_i, material_j, kernel_of(itype, jtype).value(std::sqrt(rsq)));
      const double fx = traction * weight * n_av.x, fy = traction * weight * n_av.y;
      f[i][0] -= fx;
      f[i][1] -= fy;
      int owned[2] = {i, j};
      int nowned = 1;
      if (j < nlocal) {
        f[j][0] += fx;
        f[j][1] += fy;
        nowned = 2;
      }
      if (evflag) {
        // x_i - x_j times the force on i
        double v[6] = {r_ij.x * fx, r_ij.y * fy, 0.0, r_ij.x * fy, 0.0, 0.0};
        v_tally(nowned, owned, 2.0, v);
      }
      if (j < nlocal || tag[i] < tag[j]) {
        contacts.push_back(
            {molecule[i], molecule[j], fx, fy, x[i][0] + 0.5 * r_ij.x, x[i][1] + 0.5 * r_ij.y});
        ncontacts += 1.0;
        couple += r_ij.x * fy - r_ij.y * fx;    // x_i x (-f) + x_j x f
        deepest = std::max(deepest, depth / (0.5 * (d_i + d_j)));
      }
    }
  }
  stats[0] = ncontacts;
  stats[1] = nboundary;
  stats[2] = deepest;
  stats[3] = couple;
}

/* ----------------------------------------------------------------------
   the pairs of the full list between particles of different disks that the
   colour law can act on until the next build, each particle's sorted by
   disk. A particle i can only be inside another disk (p > 0) if a particle
   j of that disk is within d_i/2 + d_j (1.5 d0 for equal particles: the
   colour of a body at 1.5 d0 from its nearest particle is 0.12 in the flat
   limit, below the 0.19-0.26 of its outline); atoms that move at most
   skin/2 between builds keep any pair farther than that + skin out of it. Such "candidates" sum their
   colours; a pair is kept if either side is one.
------------------------------------------------------------------------- */

void FixSPHGranContact::build_foreign_pairs()
{
  double **x = atom->x;
  const tagint *molecule = atom->molecule;
  const int *type = atom->type;
  const int inum = list->inum;
  const int ntp1 = atom->ntypes + 1;
  const double skin = neighbor->skin;
  // a rim point between i and its neighbour is up to half a rim spacing from i
  const double point_reach = model->rim_points > 0 ? 0.5 * rim_reach : 0.0;
  if (model->rim_points > 0) detect_rim();
  for (int ii = 0; ii < inum; ii++) {
    const int i = list->ilist[ii];
    const double half_i = 0.5 * pair->particle_spacing(type[i]) + skin +
        (model->rim_points > 0 && rim_normal[i][0] != 0.0 ? point_reach : 0.0);
    const int *jlist = list->firstneigh[i];
    candidate[i] = 0.0;
    for (int jj = 0; jj < list->numneigh[i] && candidate[i] == 0.0; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (molecule[j] == molecule[i]) continue;
      const double reach = half_i + pair->particle_spacing(type[j]);
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1];
      if (dx * dx + dy * dy < reach * reach) candidate[i] = 1.0;
    }
  }
  comm_mode = 2;
  comm->forward_comm(this, 1);

  foreign_first.assign(inum + 1, 0);
  foreign_j.clear();
  for (int ii = 0; ii < inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const int first = (int) foreign_j.size();
    foreign_first[ii] = first;
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (molecule[j] == molecule[i] || (candidate[i] == 0.0 && candidate[j] == 0.0)) continue;
      // the list reaches farther with rim points; the particles' pairs do not
      const double reach = std::sqrt(detection_sq[type[i] * ntp1 + type[j]]) + skin;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1];
      if (model->rim_points == 0 || dx * dx + dy * dy < reach * reach) foreign_j.push_back(j);
    }
    sort_by_disk(foreign_j, first, molecule);
  }
  foreign_first[inum] = (int) foreign_j.size();
  if (model->rim_points > 0) build_rim_segments();
}

/* ----------------------------------------------------------------------
   rim particles and their outward normals for the rim points: Eq. 37-39
   within each particle's own disk, at the build (the pair style's colour
   is that of the last step, and of no step at the start of a run); then
   the rim segments a -> b of owned rim particles a and the foreign
   particles near each (rim points, sphgran_contact.h). Along the outline
   (counter-clockwise of a's outward normal) b is the nearest boundary
   particle of the same disk ahead of a, next the second, prev the nearest
   behind; "the same rim" means normals within 90 degrees and within
   rim_reach (twice that for next). Foreign particles are listed where a or b may
   touch another disk before the next build (fix sphgran/wall uses all
   segments); a rim particle with a complete segment carries 1 / (N + 1)
   of its energy, its points the rest.
------------------------------------------------------------------------- */

void FixSPHGranContact::detect_rim()
{
  double **x = atom->x;
  const tagint *molecule = atom->molecule;
  const int *type = atom->type;
  const int inum = list->inum;
  for (int ii = 0; ii < inum; ii++) {
    const int a = list->ilist[ii];
    const auto &pa = pair->particle(a);
    double colour = pa.volume * kernel_of(type[a], type[a]).value(0.0), gx = 0.0, gy = 0.0;
    const int *jlist = list->firstneigh[a];
    for (int jj = 0; jj < list->numneigh[a]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (molecule[j] != molecule[a]) continue;
      const double dx = x[a][0] - x[j][0], dy = x[a][1] - x[j][1];
      double w, dw_over_r;
      kernel_of(type[a], type[j]).evaluate(std::sqrt(dx * dx + dy * dy), w, dw_over_r);
      colour += pair->volume(j) * w;
      gx += pair->volume(j) * dw_over_r * dx;
      gy += pair->volume(j) * dw_over_r * dy;
    }
    const double length = std::sqrt(gx * gx + gy * gy);
    bool on_rim = colour < threshold && length > 0.0;
    const double nx = on_rim ? -gx / length : 0.0, ny = on_rim ? -gy / length : 0.0;
    // the outermost layer only: no particle of the disk half a spacing further out
    const double beyond = 0.5 * pair->particle_spacing(type[a]);
    for (int jj = 0; jj < list->numneigh[a] && on_rim; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (molecule[j] == molecule[a] &&
          (x[j][0] - x[a][0]) * nx + (x[j][1] - x[a][1]) * ny > beyond)
        on_rim = false;
    }
    rim_normal[a][0] = on_rim ? 1.0 : 0.0;
    rim_normal[a][1] = on_rim ? nx : 0.0;
    rim_normal[a][2] = on_rim ? ny : 0.0;
  }
  comm_mode = 3;
  comm->forward_comm(this, 3);
}

/* ----------------------------------------------------------------------
   the largest molecule ID over all ranks: per-disk arrays run 0..it
------------------------------------------------------------------------- */

tagint FixSPHGranContact::largest_disk_id()
{
  tagint local_max = 0, largest = 0;
  for (int i = 0; i < atom->nlocal; i++) local_max = std::max(local_max, atom->molecule[i]);
  MPI_Allreduce(&local_max, &largest, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  return largest;
}

/* ----------------------------------------------------------------------
   the number of disks none of whose particles detect_rim() put on the rim
------------------------------------------------------------------------- */

bigint FixSPHGranContact::disks_without_rim()
{
  const tagint ndisks = largest_disk_id();
  // per disk: its particles here, and its rim particles here
  rim_census.assign(2 * (ndisks + 1), 0);
  for (int i = 0; i < atom->nlocal; i++) {
    rim_census[2 * atom->molecule[i]] = 1;
    if (rim_normal[i][0] != 0.0) rim_census[2 * atom->molecule[i] + 1] = 1;
  }
  MPI_Allreduce(MPI_IN_PLACE, rim_census.data(), (int) rim_census.size(), MPI_INT, MPI_MAX, world);
  bigint rimless = 0;
  for (tagint disk = 1; disk <= ndisks; disk++)
    if (rim_census[2 * disk] && !rim_census[2 * disk + 1]) rimless++;
  return rimless;
}

void FixSPHGranContact::build_rim_segments()
{
  double **x = atom->x;
  const tagint *molecule = atom->molecule;
  const int *type = atom->type;
  const int inum = list->inum;
  const int ntp1 = atom->ntypes + 1;
  const double reach_sq = rim_reach * rim_reach;
  segment_atoms.clear();
  segment_first.assign(1, 0);
  segment_j.clear();
  for (int ii = 0; ii < inum; ii++) {
    const int a = list->ilist[ii];
    energy_share[a] = 1.0;
    if (rim_normal[a][0] == 0.0) continue;
    const double nx = rim_normal[a][1], ny = rim_normal[a][2];
    const int *jlist = list->firstneigh[a];
    int prev = -1, b = -1, next = -1;
    double s_prev = -std::numeric_limits<double>::max();
    double s_b = std::numeric_limits<double>::max(), s_next = s_b;
    for (int jj = 0; jj < list->numneigh[a]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (molecule[j] != molecule[a] || rim_normal[j][0] == 0.0) continue;
      if (nx * rim_normal[j][1] + ny * rim_normal[j][2] <= 0.0) continue;
      const double dx = x[j][0] - x[a][0], dy = x[j][1] - x[a][1];
      const double rsq = dx * dx + dy * dy;
      const double along = -dx * ny + dy * nx;    // along the tangent (-n_y, n_x)
      if (along > 0.0 && rsq < 4.0 * reach_sq) {
        if (along < s_b) {
          next = b;
          s_next = s_b;
          b = j;
          s_b = along;
        } else if (along < s_next) {
          next = j;
          s_next = along;
        }
      } else if (along < 0.0 && rsq < reach_sq && along > s_prev) {
        prev = j;
        s_prev = along;
      }
    }
    if (prev < 0 || b < 0 || next < 0) continue;
    const double dx = x[b][0] - x[a][0], dy = x[b][1] - x[a][1];
    if (dx * dx + dy * dy >= reach_sq) continue;
    energy_share[a] = model->law == ContactModel::OUTLINE ? 0.0 : 1.0 / (model->rim_points + 1);
    // every complete segment (the walls use them all); foreign particles only
    // where a or b may touch another disk
    segment_atoms.insert(segment_atoms.end(), {prev, a, b, next});
    if (model->law == ContactModel::OUTLINE) {
      outline_chains(a, b);
      segment_first.push_back((int) segment_j.size());
      continue;
    }
    if (candidate[a] == 0.0 && candidate[b] == 0.0) {
      segment_first.push_back((int) segment_j.size());
      continue;
    }
    // the foreign particles within a kernel support of any of the points
    // (within half the segment, plus 0.05 d of bulge, of its midpoint) until
    // the next build (a point moves at most 1.25 skin / 2, its weights'
    // absolute sum being at most 1.25)
    const double mid_x = 0.5 * (x[a][0] + x[b][0]), mid_y = 0.5 * (x[a][1] + x[b][1]);
    const double margin = 0.5 * std::sqrt(dx * dx + dy * dy) +
        0.05 * pair->particle_spacing(type[a]) + 1.25 * neighbor->skin;
    const int first = (int) segment_j.size();
    for (int jj = 0; jj < list->numneigh[a]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (molecule[j] == molecule[a]) continue;
      const double reach = std::sqrt(detection_sq[type[a] * ntp1 + type[j]]) + margin;
      const double ex = x[j][0] - mid_x, ey = x[j][1] - mid_y;
      if (ex * ex + ey * ey < reach * reach) segment_j.push_back(j);
    }
    sort_by_disk(segment_j, first, molecule);
    segment_first.push_back((int) segment_j.size());
  }
}

/* ----------------------------------------------------------------------
   each disk's colour and its radial slope at d/2 outside its outline
   (radius R = sqrt(sum V / pi), d its mean particle spacing), averaged over
   NSAMPLE directions; computed
   for disks that have none yet (a restart file brings them), from the
   positions at that time
------------------------------------------------------------------------- */

bool FixSPHGranContact::reference_colours()
{
  constexpr int NSAMPLE = 180;
  const tagint ndisks = largest_disk_id();
  if ((tagint) reference_colour.size() < ndisks + 1) {
    reference_colour.resize(ndisks + 1, 0.0);
    reference_slope.resize(ndisks + 1, 0.0);
    reference_diameter.resize(ndisks + 1, 0.0);
  }
  int local_missing = 0, missing = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (reference_slope[atom->molecule[i]] <= 0.0) local_missing = 1;
  MPI_Allreduce(&local_missing, &missing, 1, MPI_INT, MPI_MAX, world);
  if (!missing) return false;

  const std::vector<double> &centres = disk_centres();
  // per disk: area, and the sum and count of its particle spacings
  std::vector<double> local(3 * (ndisks + 1), 0.0), sums(3 * (ndisks + 1), 0.0);
  for (int i = 0; i < atom->nlocal; i++) {
    double *disk = &local[3 * atom->molecule[i]];
    disk[0] += pair->volume(i);
    disk[1] += pair->particle_spacing(atom->type[i]);
    disk[2] += 1.0;
  }
  MPI_Allreduce(local.data(), sums.data(), (int) local.size(), MPI_DOUBLE, MPI_SUM, world);
  std::vector<double> sample_radius(ndisks + 1, 0.0), diameter(ndisks + 1, 0.0);
  for (tagint d = 1; d <= ndisks; d++) {
    if (sums[3 * d + 2] == 0.0) continue;
    diameter[d] = sums[3 * d + 1] / sums[3 * d + 2];
    sample_radius[d] = std::sqrt(sums[3 * d] / MY_PI) + 0.5 * diameter[d];
  }

  std::fill(local.begin(), local.end(), 0.0);
  std::vector<Vec2> directions(NSAMPLE);
  for (int s = 0; s < NSAMPLE; s++)
    directions[s] = {std::cos(2.0 * MY_PI * s / NSAMPLE), std::sin(2.0 * MY_PI * s / NSAMPLE)};
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    const tagint disk = atom->molecule[i];
    if (reference_slope[disk] > 0.0) continue;
    const CubicSpline2D &kernel = kernel_of(atom->type[i], atom->type[i]);
    const double radius = sample_radius[disk];
    double unwrapped[3];
    domain->unmap(x[i], atom->image[i], unwrapped);
    for (const Vec2 &direction : directions) {
      const Vec2 offset = {centres[3 * disk] + radius * direction.x - unwrapped[0],
                           centres[3 * disk + 1] + radius * direction.y - unwrapped[1]};
      const double r = std::sqrt(dot(offset, offset));
      if (r >= kernel.support() || r <= 0.0) continue;
      local[3 * disk] += pair->volume(i) * kernel.value(r);
      local[3 * disk + 1] -= pair->volume(i) * kernel.derivative(r) * dot(direction, offset) / r;
    }
  }
  MPI_Allreduce(local.data(), sums.data(), (int) local.size(), MPI_DOUBLE, MPI_SUM, world);
  for (tagint d = 1; d <= ndisks; d++)
    if (reference_slope[d] <= 0.0 && sums[3 * d + 1] > 0.0) {
      reference_colour[d] = sums[3 * d] / NSAMPLE;
      reference_slope[d] = sums[3 * d + 1] / NSAMPLE;
      reference_diameter[d] = diameter[d];
    }
  tagint unresolved = 0, any_unresolved = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (reference_slope[atom->molecule[i]] <= 0.0) unresolved = atom->molecule[i];
  MPI_Allreduce(&unresolved, &any_unresolved, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (any_unresolved)
    error->all(FLERR,
               "Fix sphgran/contact: disk {} has no colour at its outline (its particles are "
               "not within the kernel support of a circle of its area around its centre); "
               "check that each molecule is one compact disk with consistent image flags",
               any_unresolved);
  return true;
}

/* ----------------------------------------------------------------------
   the colour law's force on owned atom i from atom j of another disk, from
   the coefficients of the last evaluation (c_i: i's in j's disk, c_j: j's
   in i's; slot_coefficient); false where there is none
------------------------------------------------------------------------- */

inline double FixSPHGranContact::slot_coefficient(int atom_index, tagint disk) const
{
  if (!inside_any[atom_index]) return 0.0;
  const double *s = slots[atom_index];
  for (int k = 0; k < NSLOT; k++)
    if (s[2 * k] == (double) disk) return s[2 * k + 1];
  return 0.0;
}

inline bool FixSPHGranContact::colour_pair_force(int i, int j, double c_i, double c_j, double &fx,
                                                 double &fy, const double *pass1_dw_over_r) const
{
  if (c_i == 0.0 && c_j == 0.0) return false;
  const auto &pi = pair->particle(i), &pj = pair->particle(j);
  // i's energy in B's colour takes B's kernel, j's in A's colour A's
  const double rx = pi.x - pj.x, ry = pi.y - pj.y;
  double w, dw_b = 0.0, dw_a = 0.0, scale;
  auto b_kernel = [&](double r) {    // B's kernel: pass 1's evaluation where there was one
    if (pass1_dw_over_r)
      dw_b = *pass1_dw_over_r;
    else
      kernel_of(pj.type, pj.type).evaluate(r, w, dw_b);
  };
  if (pi.type == pj.type) {    // one kernel: one evaluation
    b_kernel(pass1_dw_over_r ? 0.0 : std::sqrt(rx * rx + ry * ry));
    scale = -(c_i * pj.volume + c_j * pi.volume) * dw_b;
  } else {
    const double r = std::sqrt(rx * rx + ry * ry);
    if (c_i != 0.0) b_kernel(r);
    if (c_j != 0.0) kernel_of(pi.type, pi.type).evaluate(r, w, dw_a);
    scale = -(c_i * pj.volume * dw_b + c_j * pi.volume * dw_a);
  }
  if (scale == 0.0) return false;    // beyond both supports
  fx = scale * rx;                   // along x_i - x_j
  fy = scale * ry;
  return true;
}

/* ----------------------------------------------------------------------
   a point's colour in each foreign disk whose particles (carriers, sorted
   by disk) reach it: visit(disk, colour, rate, nearest, begin, end) per
   disk, with stage_w and stage_dw_over_r[begin..end) the kernels (the
   disk's own) of the run's carriers. rate is sum V_j grad W . (v - v_j).
------------------------------------------------------------------------- */

template <class Visit>
void FixSPHGranContact::foreign_colours(const Point &point, const int *carriers, int count,
                                        Visit &&visit)
{
  stage_r_squared.resize(count);
  stage_inv_h.resize(count);
  stage_alpha_d.resize(count);
  stage_w.resize(count);
  stage_dw_over_r.resize(count);
  for (int p = 0; p < count; p++) {
    const auto &pj = pair->particle(carriers[p]);
    const CubicSpline2D &kernel = kernel_of(pj.type, pj.type);    // B's colour
    const double dx = point.x - pj.x, dy = point.y - pj.y;
    stage_r_squared[p] = dx * dx + dy * dy;
    stage_inv_h[p] = kernel.inv_h;
    stage_alpha_d[p] = kernel.alpha_d;
  }
  // the kernels of all of the point's pairs in one vectorised loop
  evaluate_pairs(count, stage_r_squared.data(), stage_inv_h.data(), stage_alpha_d.data(),
                 stage_w.data(), stage_dw_over_r.data());
  for (int run = 0; run < count;) {
    const tagint disk = pair->particle(carriers[run]).molecule;
    double colour = 0.0, rate = 0.0, nearest_sq = std::numeric_limits<double>::max();
    int nearest = -1, p = run;
    for (; p < count; p++) {
      const int j = carriers[p];
      const auto &pj = pair->particle(j);
      if (pj.molecule != disk) break;
      if (stage_w[p] <= 0.0) continue;    // beyond the support
      const double v_dot_x =
          (point.vx - pj.vx) * (point.x - pj.x) + (point.vy - pj.vy) * (point.y - pj.y);
      colour += pj.volume * stage_w[p];
      rate += pj.volume * stage_dw_over_r[p] * v_dot_x;
      if (stage_r_squared[p] < nearest_sq) {
        nearest_sq = stage_r_squared[p];
        nearest = j;
      }
    }
    if (nearest >= 0) visit(disk, colour, rate, nearest, run, p);
    run = p;
  }
}

/* ----------------------------------------------------------------------
   the rim points' forces (sphgran_contact.h, catmull_rom_weights): each
   point's penetration of each foreign disk, as a particle's in pass 1, with
   1 / (N + 1) of the energy; the central force between the point and each
   carrier goes to the carrier and, by the weights, to the segment's four
   particles; ghosts' shares return to their owners by reverse comm. Each
   point is evaluated once, on the rank that owns its segment.
------------------------------------------------------------------------- */

void FixSPHGranContact::rim_point_forces(double &ncontacts, double &couple, double &deepest)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) rim_force[i][0] = rim_force[i][1] = 0.0;
  rim_point_pass<false>(ncontacts, couple, deepest);
  comm->reverse_comm(this);
  double **f = atom->f;
  for (int i = 0; i < nlocal; i++) {
    f[i][0] += rim_force[i][0];
    f[i][1] += rim_force[i][1];
  }
}

/* ----------------------------------------------------------------------
   the rim points' pair forces: RECORD false adds them to rim_force (and
   the virial, counts and couple), RECORD true appends them to contacts as
   the particle contacts' records, evaluated anew from the step's state
   (the same numbers) when an output asks for them
------------------------------------------------------------------------- */

template <bool RECORD>
void FixSPHGranContact::rim_point_pass(double &ncontacts, double &couple, double &deepest)
{
  const double share = 1.0 / (model->rim_points + 1);
  const int nsegments = (int) segment_first.size() - 1;
  for (int s = 0; s < nsegments; s++) {
    const int *parents = &segment_atoms[4 * s];
    int a = parents[1];
    // a point of the segment is no deeper than its ends' depths interpolated
    // to it plus the gap between the arc and the other outline (t (1 - t) L^2
    // (1/R_a + 1/R_b) / 2, 0.05 d at t = 1/3 with 61 particles) and the field's
    // ripple (0.01 d): beyond RIM_SKIP d out, it has no energy. An end that
    // sums no foreign colour (no depth) takes the other end's.
    double depth_a = slots[a][DEEPEST], depth_b = slots[parents[2]][DEEPEST];
    if (segment_first[s + 1] == segment_first[s] || std::max(depth_a, depth_b) < -RIM_SKIP)
      continue;
    if (depth_a == -std::numeric_limits<double>::max()) depth_a = depth_b;
    if (depth_b == -std::numeric_limits<double>::max()) depth_b = depth_a;
    const auto &pa = pair->particle(a);
    const double d_a = pair->particle_spacing(pa.type);
    const double touching_weight = kernel_of(pa.type, pa.type).value(d_a);
    const int *carriers = &segment_j[segment_first[s]];
    for (int k = 1; k <= model->rim_points; k++) {
      const double t = (double) k / (model->rim_points + 1);
      if ((1.0 - t) * depth_a + t * depth_b < -RIM_SKIP) continue;
      const auto material = pair->surface_material(a, parents[2], t);
      double beta[4];
      catmull_rom_weights(t, beta);
      Point point = {0.0, 0.0, 0.0, 0.0};
      for (int m = 0; m < 4; m++) {
        const auto &pm = pair->particle(parents[m]);
        point.x += beta[m] * pm.x;
        point.y += beta[m] * pm.y;
        point.vx += beta[m] * pm.vx;
        point.vy += beta[m] * pm.vy;
      }
      foreign_colours(
          point, carriers, segment_first[s + 1] - segment_first[s],
          [&](tagint disk, double colour, double rate, int nearest, int begin, int end) {
            const ColourReference ref = reference_of(disk);
            const double depth = colour_penetration(colour, ref, d_a);
            if (depth <= 0.0) return;
            deepest = std::max(deepest, depth / d_a);
            const double traction = ContactModel::traction(
                material, pair->surface_material(nearest), depth, rate / ref.slope);
            if (traction <= 0.0) return;
            const double c =
                share * model->colour_coefficient(traction, material, touching_weight, 0.5, ref);
            for (int p = begin; p < end; p++) {
              if (stage_w[p] <= 0.0) continue;
              const int j = carriers[p];
              const auto &pj = pair->particle(j);
              const double rx = point.x - pj.x, ry = point.y - pj.y;
              const double scale = -c * pj.volume * stage_dw_over_r[p];
              const double fx = scale * rx, fy = scale * ry;    // on the point, along x_point - x_j
              if (RECORD) {
                // force on disk_j from disk_i, at the midpoint
                contacts.push_back({pa.molecule, pj.molecule, -fx, -fy, 0.5 * (point.x + pj.x),
                                    0.5 * (point.y + pj.y)});
                continue;
              }
              rim_force[j][0] -= fx;
              rim_force[j][1] -= fy;
              for (int m = 0; m < 4; m++) {
                rim_force[parents[m]][0] += beta[m] * fx;
                rim_force[parents[m]][1] += beta[m] * fy;
              }
              if (evflag) {
                double v[6] = {rx * fx, ry * fy, 0.0, rx * fy, 0.0, 0.0};
                v_tally(1, &a, 1.0, v);
              }
              ncontacts += 1.0;
              couple += rx * fy - ry * fx;
            }
          });
    }
  }
}

/* ----------------------------------------------------------------------
   the outline law's chains for the owned segment a -> b: per foreign disk
   whose nearest rim particle may come within touching distance of the
   segment before the next build, its rim particles up to 2.5 rim spacings
   farther whose normals turn less than 150 degrees from the nearest's (the
   whole rim of a 7-particle disk but the far particle), in the order of its
   outline (counter-clockwise: by the angle through which the normal turns
   from the nearest's, which on a convex outline grows along it); appended
   to segment_j as its length and its particles (not chains of fewer than 4
   particles, nor, with sides one, those of disks of a lower ID)
------------------------------------------------------------------------- */

void FixSPHGranContact::outline_chains(int a, int b)
{
  double **x = atom->x;
  const tagint *molecule = atom->molecule;
  const double mid_x = 0.5 * (x[a][0] + x[b][0]), mid_y = 0.5 * (x[a][1] + x[b][1]);
  // (each of the two particles moves at most skin / 2 before the next build)
  const double touch = 0.5 * rim_reach + largest_spacing + neighbor->skin;
  const double reach = touch + 2.5 * rim_reach;
  std::vector<ChainCandidate> &near = near_rim;
  near.clear();
  const int *jlist = list->firstneigh[a];
  for (int jj = 0; jj < list->numneigh[a]; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    if (molecule[j] == molecule[a] || rim_normal[j][0] == 0.0) continue;
    const double dx = x[j][0] - mid_x, dy = x[j][1] - mid_y;
    const double rsq = dx * dx + dy * dy;
    if (rsq < reach * reach) near.push_back({j, molecule[j], rsq, 0.0});
  }
  std::sort(near.begin(), near.end(), [](const ChainCandidate &p, const ChainCandidate &q) {
    return p.disk != q.disk ? p.disk < q.disk : p.distance_sq < q.distance_sq;
  });
  for (size_t run = 0; run < near.size();) {
    size_t end = run;
    while (end < near.size() && near[end].disk == near[run].disk) end++;
    const int nearest = near[run].j;
    // sides one: a pair's overlap is integrated along the disk of the lower
    // ID only (the same choice on every rank)
    if (near[run].distance_sq < touch * touch &&
        (model->both_sides || near[run].disk > molecule[a])) {
      const double nx = rim_normal[nearest][1], ny = rim_normal[nearest][2];
      std::vector<ChainCandidate> &chain = chain_rim;
      chain.clear();
      for (size_t k = run; k < end; k++) {
        const int j = near[k].j;
        const double cosine = nx * rim_normal[j][1] + ny * rim_normal[j][2];
        const double sine = nx * rim_normal[j][2] - ny * rim_normal[j][1];
        if (cosine < -0.866) continue;
        chain.push_back(near[k]);
        chain.back().along = std::atan2(sine, cosine);
      }
      std::sort(chain.begin(), chain.end(), [](const ChainCandidate &p, const ChainCandidate &q) {
        return p.along < q.along;
      });
      if ((int) chain.size() > OUTLINE_MAX_CHAIN)
        error->one(FLERR,
                   "Fix sphgran/contact: a rim segment of disk {} meets {} rim particles of disk "
                   "{} (at most {}): the outline law needs disks of similar particle spacings",
                   molecule[a], chain.size(), near[run].disk, (int) OUTLINE_MAX_CHAIN);
      // a chain of fewer than 4 has no segment with both neighbours
      if (chain.size() < 4) {
        run = end;
        continue;
      }
      segment_j.push_back((int) chain.size());
      for (const ChainCandidate &link : chain) segment_j.push_back(link.j);
    }
    run = end;
  }
}

/* ----------------------------------------------------------------------
   the outline law: rim particles and segments at each build (as for rim
   points), then the segments' forces (outline_forces)
------------------------------------------------------------------------- */

void FixSPHGranContact::post_force_outline()
{
  // collective (it communicates): every rank builds at the same steps
  if (neighbor->ago == 0 || foreign_pairs_stale) {
    neighbor->build_one(list);
    detect_rim();
    for (int i = 0; i < atom->nlocal; i++)
      for (int c = 0; c < NBOUNDARY; c++) boundary[i][c] = rim_normal[i][c];
    build_rim_segments();
    // a rim particle without a segment would leave a gap in the outline
    // that another disk passes through unopposed
    bigint local_gaps = 0, gaps = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if (rim_normal[i][0] != 0.0 && energy_share[i] != 0.0) local_gaps++;
    MPI_Allreduce(&local_gaps, &gaps, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    // a disk without rim particles has no outline: others would pass through it
    const bigint rimless = disks_without_rim();
    if (rimless > 0)
      error->all(FLERR,
                 "Fix sphgran/contact: normal outline found {} disks without rim particles "
                 "(colour below threshold {}) at step {}: the particles' volumes m / rho are too "
                 "large for the threshold (check the masses against rho0) or the threshold is "
                 "too low (default 0.875)",
                 rimless, threshold, update->ntimestep);
    if (gaps > 0)
      error->all(FLERR,
                 "Fix sphgran/contact: normal outline found {} rim particles without two rim "
                 "neighbours within 1.5 d0 on each side (normals within 90 degrees) at step {}: "
                 "disks of fewer than 19 particles have too few for the outline law (the "
                 "default), or a disk came apart; use normal colour for such disks",
                 gaps, update->ntimestep);
  }
  foreign_pairs_stale = 0;
  double nboundary = 0.0;
  for (int i = 0; i < atom->nlocal; i++) nboundary += boundary[i][FLAG];
  // disks created inside each other are worth a warning at their first run
  // (the reference colours mark it, as for the colour law)
  const bool first_run = update->setupflag && reference_colours();
  double ncontacts = 0.0, couple = 0.0, deepest = 0.0;
  tagint deepest_pair[2] = {0, 0};
  outline_forces(ncontacts, couple, deepest, first_run ? deepest_pair : nullptr);
  if (first_run) warn_overlapping_disks(deepest, deepest_pair);
  stats[0] = ncontacts;
  stats[1] = nboundary;
  stats[2] = deepest;
  stats[3] = couple;
}

/* ----------------------------------------------------------------------
   each owned segment's overlap with each foreign disk's outline, integrated
   along the segment (sphgran_contact.h, penetrating_nodes) with the Eq.
   36/43 traction per unit length of area x d (sides both: every segment,
   with half; sides one: only a segment of the disk of the lower ID, with
   all of it): at each node the force
   on the segment's point x_t acts along the line from its nearest point
   x_u of the other curve, on the four particles of each curve by their
   weights; ghosts' shares return to their owners. One record per segment
   and disk (force on the other disk, at the force-weighted mean of the
   nodes' midpoints).
------------------------------------------------------------------------- */

void FixSPHGranContact::outline_forces(double &ncontacts, double &couple, double &deepest,
                                       tagint *deepest_pair)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) rim_force[i][0] = rim_force[i][1] = 0.0;
  contacts.clear();
  const int nsegments = (int) segment_first.size() - 1;
  const bool centred = model->centred_resultant;
  const std::vector<double> *centres = centred ? &disk_mass_centres() : nullptr;
  if (centred) resultants->clear();
  struct Node {
    CurveSample a;
    ChainPoint near;
  };
  for (int s = 0; s < nsegments; s++) {
    if (segment_first[s + 1] == segment_first[s]) continue;
    const int *parents = &segment_atoms[4 * s];
    const int a = parents[1];
    const auto &pa = pair->particle(a);
    const double d_a = pair->particle_spacing(pa.type);
    const double touching_kernel = kernel_of(pa.type, pa.type).value(d_a);
    Vec2 curve_a[4];
    for (int m = 0; m < 4; m++)
      curve_a[m] = {pair->particle(parents[m]).x, pair->particle(parents[m]).y};
    // built when a disk first passes the cheap estimate below (most segments
    // near another disk's rim do not)
    std::optional<OutlineSegment> built_a;
    // each chain: its length (4 to OUTLINE_MAX_CHAIN), then its particles
    for (int run = segment_first[s]; run < segment_first[s + 1];) {
      const int length = segment_j[run];
      const int *chain = &segment_j[run + 1];
      run += 1 + length;
      const tagint disk = pair->particle(chain[0]).molecule;
      const double touching = 0.5 * (d_a + pair->particle_spacing(pair->particle(chain[0]).type));
      // a cheap estimate first: the height of a and b over the tangent line
      // of their nearest chain particle (its normal of the last build); the
      // curve departs from that line by less than 0.1 d within half a spacing
      Vec2 chain_x[OUTLINE_MAX_CHAIN];
      for (int k = 0; k < length; k++)
        chain_x[k] = {pair->particle(chain[k]).x, pair->particle(chain[k]).y};
      int nearest[2];
      nearest_chain_particles<2>(curve_a + 1, chain_x, length, nearest);
      double height[2];
      for (int end = 0; end < 2; end++) {
        const Vec2 &p = curve_a[1 + end], &q = chain_x[nearest[end]];
        const double *normal = rim_normal[chain[nearest[end]]];
        height[end] = (p.x - q.x) * normal[1] + (p.y - q.y) * normal[2];
      }
      if (std::min(height[0], height[1]) > touching + (RIM_SKIP + 0.1) * d_a) continue;
      const OutlineChain outline_b(chain_x, length, model->smoothing_curve);
      if (!built_a) built_a.emplace(curve_a, model->smoothing_curve);
      const OutlineSegment &segment_a = *built_a;
      // the overlap of the point at t with the chain's curve, and the node's geometry
      int hint = -1;
      // (the particles' weights only where a node's force is applied)
      auto overlap_at = [&](double t, Node &node, double &slope, bool with_weights) {
        segment_a.evaluate(t, node.a.point, node.a.tangent);
        if (with_weights) segment_a.weights(t, node.a.point, node.a.beta);
        node.near.first = hint;    // the chain segment of the last point: a good guess
        if (!nearest_on_chain(node.a.point, outline_b, node.near, with_weights)) {
          slope = 0.0;
          return -std::numeric_limits<double>::max();
        }
        hint = node.near.first;
        slope = -dot(node.near.outward, node.a.tangent);    // the distance grows along outward
        const OutlineSegment &segment_b = outline_b.segment(node.near.first);
        if (model->smoothing_curve) {
          // the shrinks' change along t: A's directly, B's through the
          // parameter of the nearest point (fixed where it is B's particle)
          const double speed_b = dot(node.near.tangent, node.near.tangent);
          const double du_dt = node.near.u > 0.0 && node.near.u < 1.0 && speed_b > 0.0
              ? dot(node.a.tangent, node.near.tangent) / speed_b
              : 0.0;
          slope += segment_a.shrink_slope() + segment_b.shrink_slope() * du_dt;
        }
        return touching + segment_a.shrink(t) + segment_b.shrink(node.near.u) -
            node.near.signed_distance;
      };
      Node scratch;
      double t[OUTLINE_MAX_NODES], w[OUTLINE_MAX_NODES];
      const int nnodes = penetrating_nodes(
          [&](double tn, double &slope) {
            return overlap_at(tn, scratch, slope, false);
          },
          RIM_SKIP * d_a, t, w);
      double total_x = 0.0, total_y = 0.0, where_x = 0.0, where_y = 0.0, weight = 0.0;
      // resultant centres: this contact's two sides, and its loads per particle
      int on_a = -1, on_b = -1, chain_first = length, chain_last = -1;
      Vec2 away_from_b = {0.0, 0.0}, load_a[4] = {};
      Vec2 load_b[OUTLINE_MAX_CHAIN];
      for (int n = 0; n < nnodes; n++) {
        Node node;
        double slope;
        const double overlap = overlap_at(t[n], node, slope, true);
        if (overlap <= 0.0) continue;
        Vec2 v_p = {0.0, 0.0}, v_q = {0.0, 0.0};
        const int *other = chain + node.near.first;
        const Vec2 &outward = node.near.outward;
        for (int m = 0; m < 4; m++) {
          const auto &pm = pair->particle(parents[m]), &qm = pair->particle(other[m]);
          v_p.x += node.a.beta[m] * pm.vx;
          v_p.y += node.a.beta[m] * pm.vy;
          v_q.x += node.near.beta[m] * qm.vx;
          v_q.y += node.near.beta[m] * qm.vy;
        }
        const double rate = -((v_p.x - v_q.x) * outward.x + (v_p.y - v_q.y) * outward.y);
        const auto material = pair->surface_material(a, parents[2], t[n]);
        const double traction = ContactModel::traction(
            material, pair->surface_material(other[1], other[2], node.near.u), overlap, rate);
        if (overlap / d_a > deepest) {
          deepest = overlap / d_a;
          if (deepest_pair) {
            deepest_pair[0] = pa.molecule;
            deepest_pair[1] = disk;
          }
        }
        if (traction <= 0.0) continue;
        const double push = model->outline_node_push(
            traction, material, segment_a.line_weight(w[n], node.a.tangent), touching_kernel,
            model->both_sides ? 0.5 : 1.0);
        const double fx = push * outward.x, fy = push * outward.y;    // on x_t
        if (centred) {
          if (on_a < 0) {
            // each disk pushed away from the other along their line of centres
            double between[3] = {(*centres)[3 * pa.molecule] - (*centres)[3 * disk],
                                 (*centres)[3 * pa.molecule + 1] - (*centres)[3 * disk + 1], 0.0};
            domain->minimum_image(between);
            const double distance = std::sqrt(between[0] * between[0] + between[1] * between[1]);
            // (disks created on top of each other, warned about, have no line of
            // centres: their first node's line stands in for it)
            away_from_b = distance > 0.0 ? Vec2{between[0] / distance, between[1] / distance}
                                         : Vec2{outward.x, outward.y};
            on_a = resultants->begin(pa.molecule, disk, away_from_b);
            on_b = resultants->begin(disk, pa.molecule, {-away_from_b.x, -away_from_b.y});
            for (int k = 0; k < length; k++) load_b[k] = {0.0, 0.0};
          }
          // summed per particle over the nodes (the centred load is linear in them)
          for (int m = 0; m < 4; m++) {
            load_a[m].x += node.a.beta[m] * fx;
            load_a[m].y += node.a.beta[m] * fy;
            Vec2 &on_chain = load_b[node.near.first + m];
            on_chain.x -= node.near.beta[m] * fx;
            on_chain.y -= node.near.beta[m] * fy;
          }
          chain_first = std::min(chain_first, node.near.first);
          chain_last = std::max(chain_last, node.near.first + 3);
        } else {
          for (int m = 0; m < 4; m++) {
            rim_force[parents[m]][0] += node.a.beta[m] * fx;
            rim_force[parents[m]][1] += node.a.beta[m] * fy;
            rim_force[other[m]][0] -= node.near.beta[m] * fx;
            rim_force[other[m]][1] -= node.near.beta[m] * fy;
          }
        }
        const Vec2 &q = node.near.q;
        const double rx = node.a.point.x - q.x, ry = node.a.point.y - q.y;
        if (evflag && !centred) {
          double v[6] = {rx * fx, ry * fy, 0.0, rx * fy, 0.0, 0.0};
          int owner[1] = {a};
          v_tally(1, owner, 1.0, v);
        }
        if (!centred) couple += rx * fy - ry * fx;    // centred loads exert none
        total_x += fx;
        total_y += fy;
        where_x += push * 0.5 * (node.a.point.x + q.x);
        where_y += push * 0.5 * (node.a.point.y + q.y);
        weight += push;
      }
      if (on_a >= 0) {
        for (int m = 0; m < 4; m++)
          resultants->add(on_a, parents[m], offset_from_centre(parents[m], *centres), load_a[m]);
        for (int k = chain_first; k <= chain_last; k++)
          resultants->add(on_b, chain[k], offset_from_centre(chain[k], *centres), load_b[k]);
      }
      if (weight <= 0.0) continue;
      ncontacts += 1.0;
      if (centred) {    // the record's force as centred: along the line of centres
        const double along = total_x * away_from_b.x + total_y * away_from_b.y;
        total_x = along * away_from_b.x;
        total_y = along * away_from_b.y;
      }
      // force on the other disk from this segment's
      contacts.push_back(
          {pa.molecule, disk, -total_x, -total_y, where_x / weight, where_y / weight});
    }
  }
  if (centred)
    resultants->apply(world, [&](int i, double fx, double fy) {
      rim_force[i][0] += fx;
      rim_force[i][1] += fy;
      if (evflag) {    // the loads' virial, summed over both disks of each contact
        const double *xi = atom->x[i];
        double v[6] = {xi[0] * fx, xi[1] * fy, 0.0, xi[0] * fy, 0.0, 0.0};
        v_tally(1, &i, 1.0, v);
      }
    });
  comm->reverse_comm(this);
  double **f = atom->f;
  for (int i = 0; i < nlocal; i++) {
    f[i][0] += rim_force[i][0];
    f[i][1] += rim_force[i][1];
  }
}

/* ---------------------------------------------------------------------- */

const std::vector<double> &FixSPHGranContact::disk_mass_centres()
{
  // the contact and the walls ask in the same force evaluation
  if (gathered_mass_centres == evaluation) return mass_centres;
  gathered_mass_centres = evaluation;
  gather_disk_means(true, mass_centres);
  return mass_centres;
}

Vec2 FixSPHGranContact::offset_from_centre(int i, const std::vector<double> &centres) const
{
  const tagint disk = atom->molecule[i];
  double offset[3] = {atom->x[i][0] - centres[3 * disk], atom->x[i][1] - centres[3 * disk + 1],
                      0.0};
  domain->minimum_image(offset);
  return {offset[0], offset[1]};
}

/* ----------------------------------------------------------------------
   the colour contact law (sphgran_contact.h): pass 1 sums each candidate's
   colour from every foreign disk it meets and turns it into a force
   coefficient; the coefficients go to the ghosts; pass 2 applies the
   central pair forces to owned particles (each rank holds the full list of
   its owned particles, so a pair across ranks is evaluated on both with the
   same numbers: equal and opposite to the bit). The loops read the pair
   style's packed particle records (position, velocity estimate, volume,
   disk) of this step.
------------------------------------------------------------------------- */

void FixSPHGranContact::post_force_colour()
{
  // collective (it communicates): every rank builds at the same steps
  if (neighbor->ago == 0 || foreign_pairs_stale) {
    if (model->rim_points > 0) neighbor->build_one(list);
    build_foreign_pairs();
  }
  foreign_pairs_stale = 0;
  // disks created inside each other are worth a warning at their first run
  const bool first_run = update->setupflag && reference_colours();
  double deepest_start = 0.0;
  tagint deepest_pair[2] = {0, 0};

  double **f = atom->f;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int inum = list->inum;
  const int *ilist = list->ilist;

  double deepest = 0.0, nboundary = 0.0;
  for (int i = 0; i < nlocal; i++) nboundary += boundary[i][FLAG];

  // pass 1, candidates only: per foreign disk, colour, rate and the nearest
  // particle (whose material enters Eq. 36) become a force coefficient
  if (foreign_dw_over_r.size() < foreign_j.size()) foreign_dw_over_r.resize(foreign_j.size());
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    for (int k = 0; k < 2 * NSLOT; k++) slots[i][k] = 0.0;
    slots[i][DEEPEST] = -std::numeric_limits<double>::max();
    if (candidate[i] == 0.0) continue;
    const auto &pi = pair->particle(i);
    const double d_i = pair->particle_spacing(pi.type);
    const SurfaceMaterial material_i = pair->surface_material(i);
    const double share = energy_share_of(i);
    const Point point = {pi.x, pi.y, pi.vx, pi.vy};
    int nactive = 0;
    const int first = foreign_first[ii], count = foreign_first[ii + 1] - first;
    foreign_colours(
        point, &foreign_j[first], count,
        [&](tagint disk, double colour, double rate, int nearest, int, int) {
          const ColourReference ref = reference_of(disk);
          const double depth = colour_penetration(colour, ref, d_i);
          slots[i][DEEPEST] = std::max(slots[i][DEEPEST], depth / d_i);
          if (depth <= 0.0) return;
          const double traction = ContactModel::traction(
              material_i, pair->surface_material(nearest), depth, rate / ref.slope);
          deepest = std::max(deepest, depth / d_i);
          if (first_run && depth / d_i > deepest_start) {
            deepest_start = depth / d_i;
            deepest_pair[0] = pi.molecule;
            deepest_pair[1] = disk;
          }
          if (traction <= 0.0) return;
          if (nactive == NSLOT)
            error->one(FLERR,
                       "Fix sphgran/contact: atom {} penetrates more than {} other disks at once; "
                       "the disks overlap far beyond contact (check the packing and the time step)",
                       tag[i], NSLOT);
          slots[i][2 * nactive] = (double) disk;
          slots[i][2 * nactive++ + 1] = share *
              model->colour_coefficient(traction, material_i,
                                        kernel_of(pi.type, pi.type).value(d_i), 0.5, ref);
        });
    // pass 2 reads them back (the same numbers as evaluated there)
    std::copy(stage_dw_over_r.begin(), stage_dw_over_r.begin() + count,
              foreign_dw_over_r.begin() + first);
  }
  if (first_run) warn_overlapping_disks(deepest_start, deepest_pair);
  comm_mode = 1;
  comm->forward_comm(this, SLOT_COLUMNS);
  flag_inside_any();

  // pass 2: the central pair forces on owned particles
  double ncontacts = 0.0, couple = 0.0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int first = foreign_first[ii], end = foreign_first[ii + 1];
    const bool summed = candidate[i] != 0.0;    // pass 1 evaluated i's kernels
    const bool inside_i = inside_any[i];
    const tagint disk_i = pair->particle(i).molecule;
    tagint run_disk = -1;    // the pairs come sorted by j's disk: i's coefficient per run
    double c_i = 0.0;
    for (int p = first; p < end; p++) {
      const int j = foreign_j[p];
      if (!inside_i && !inside_any[j]) continue;    // most pairs: one byte each
      const tagint disk_j = pair->particle(j).molecule;
      if (disk_j != run_disk) {
        run_disk = disk_j;
        c_i = slot_coefficient(i, disk_j);
      }
      double fx, fy;
      if (!colour_pair_force(i, j, c_i, slot_coefficient(j, disk_i), fx, fy,
                             summed ? &foreign_dw_over_r[p] : nullptr))
        continue;
      const auto &pi = pair->particle(i), &pj = pair->particle(j);
      const double rx = pi.x - pj.x, ry = pi.y - pj.y;
      f[i][0] += fx;
      f[i][1] += fy;
      if (evflag) {
        // each pair is visited from both sides: half of x_i - x_j times the force on i
        double v[6] = {rx * fx, ry * fy, 0.0, rx * fy, 0.0, 0.0};
        int owned[1] = {i};
        v_tally(1, owned, 2.0, v);
      }
      if (tag[i] < tag[j]) {
        ncontacts += 1.0;
        couple += rx * fy - ry * fx;    // (x_i - x_j) x f_i
      }
    }
  }
  if (model->rim_points > 0) rim_point_forces(ncontacts, couple, deepest);
  contacts_step = -1;    // recorded on demand (particle_contacts)
  stats[0] = ncontacts;
  stats[1] = nboundary;
  stats[2] = deepest;
  stats[3] = couple;
}

void FixSPHGranContact::flag_inside_any()
{
  const int nall = atom->nlocal + atom->nghost;
  inside_any.resize(nall);
  for (int i = 0; i < nall; i++) inside_any[i] = slots[i][1] != 0.0;
}

/* ----------------------------------------------------------------------
   a WARNING, once, when the first run starts with a particle more than
   OVERLAP_WARNING d0 inside another disk (disks created on top of each
   other); collective
------------------------------------------------------------------------- */

void FixSPHGranContact::warn_overlapping_disks(double deepest_start, const tagint *disks)
{
  constexpr double OVERLAP_WARNING = 0.5;
  struct {
    double depth;
    int rank;
  } mine = {deepest_start, comm->me}, worst;
  MPI_Allreduce(&mine, &worst, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  if (worst.depth <= OVERLAP_WARNING) return;
  tagint pair_ids[2] = {disks[0], disks[1]};
  MPI_Bcast(pair_ids, 2, MPI_LMP_TAGINT, worst.rank, world);
  if (comm->me == 0)
    error->warning(FLERR,
                   "Fix sphgran/contact: disks {} and {} start {:.2f} d0 inside each other "
                   "(a particle of one is that deep in the other's outline); check the "
                   "create_atoms positions or the data file",
                   pair_ids[0], pair_ids[1], worst.depth);
}

/* ---------------------------------------------------------------------- */

const std::vector<FixSPHGranContact::ParticleContact> &FixSPHGranContact::particle_contacts()
{
  if (model->law == ContactModel::COLOUR && contacts_step != update->ntimestep) {
    record_colour_contacts();
    if (model->rim_points > 0) {
      double unused_count = 0.0, unused_couple = 0.0, unused_depth = 0.0;
      rim_point_pass<true>(unused_count, unused_couple, unused_depth);
    }
  }
  return contacts;
}

/* ----------------------------------------------------------------------
   the colour law's particle contacts of the last step, each pair once over
   all ranks (from the rank that owns the atom of the smaller ID)
------------------------------------------------------------------------- */

void FixSPHGranContact::record_colour_contacts()
{
  flag_inside_any();    // atoms may have come since the last step
  contacts.clear();
  const tagint *tag = atom->tag;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int p = foreign_first[ii]; p < foreign_first[ii + 1]; p++) {
      const int j = foreign_j[p];
      double fx, fy;
      const auto &pi = pair->particle(i), &pj = pair->particle(j);
      if (tag[i] > tag[j] ||
          !colour_pair_force(i, j, slot_coefficient(i, pj.molecule),
                             slot_coefficient(j, pi.molecule), fx, fy, nullptr))
        continue;
      // force on disk_j from disk_i, at the midpoint
      contacts.push_back(
          {pi.molecule, pj.molecule, -fx, -fy, 0.5 * (pi.x + pj.x), 0.5 * (pi.y + pj.y)});
    }
  }
  contacts_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   the disks' reference colours continue a run from a restart file
------------------------------------------------------------------------- */

void FixSPHGranContact::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const int n = (int) reference_colour.size();
  const int size = (1 + 3 * n) * (int) sizeof(double);
  fwrite(&size, sizeof(int), 1, fp);
  const double count = n;
  fwrite(&count, sizeof(double), 1, fp);
  fwrite(reference_colour.data(), sizeof(double), n, fp);
  fwrite(reference_slope.data(), sizeof(double), n, fp);
  fwrite(reference_diameter.data(), sizeof(double), n, fp);
}

void FixSPHGranContact::restart(char *buf)
{
  const auto *values = (const double *) buf;
  const int n = (int) values[0];
  reference_colour.assign(values + 1, values + 1 + n);
  reference_slope.assign(values + 1 + n, values + 1 + 2 * n);
  reference_diameter.assign(values + 1 + 2 * n, values + 1 + 3 * n);
}

/* ----------------------------------------------------------------------
   all particle contacts go to rank 0, which sums them per disk pair
------------------------------------------------------------------------- */

const std::vector<FixSPHGranContact::DiskContact> &FixSPHGranContact::disk_contacts()
{
  if (gathered_contacts == evaluation) return disk_contact_cache;
  gathered_contacts = evaluation;
  std::vector<DiskContact> &result = disk_contact_cache;
  result.clear();
  particle_contacts();
  constexpr int NRECORD = 6;
  std::vector<double> mine;
  mine.reserve(NRECORD * contacts.size());
  for (const auto &c : contacts) {
    const bool swap = c.disk_i > c.disk_j;
    mine.insert(mine.end(),
                {(double) (swap ? c.disk_j : c.disk_i), (double) (swap ? c.disk_i : c.disk_j),
                 swap ? -c.fx : c.fx, swap ? -c.fy : c.fy, c.x, c.y});
  }
  const auto all = SPHGRAN::gather_on_root(mine, MPI_DOUBLE, world);
  const int total = (int) all.size();

  if (comm->me != 0) return result;
  // force and force-weighted point sums per disk pair (output time only)
  std::map<std::pair<tagint, tagint>, std::vector<double>> pairs;
  for (int r = 0; r < total; r += NRECORD) {
    const double *rec = &all[r];
    auto &sum = pairs[{(tagint) rec[0], (tagint) rec[1]}];
    if (sum.empty()) sum.assign(5, 0.0);
    const double weight = std::sqrt(rec[2] * rec[2] + rec[3] * rec[3]);
    sum[0] += rec[2];
    sum[1] += rec[3];
    sum[2] += weight * rec[4];
    sum[3] += weight * rec[5];
    sum[4] += weight;
  }
  for (const auto &entry : pairs) {
    const auto &sum = entry.second;
    result.push_back(
        {entry.first.first, entry.first.second, sum[0], sum[1], sum[2] / sum[4], sum[3] / sum[4]});
  }
  return result;
}

/* ---------------------------------------------------------------------- */

const std::vector<double> &FixSPHGranContact::disk_centres()
{
  if (gathered_centres == evaluation) return disk_centre_cache;
  gathered_centres = evaluation;
  gather_disk_means(false, disk_centre_cache);
  return disk_centre_cache;
}

// per disk (index = molecule ID): the mean of its particles' unwrapped
// positions, weighted by their masses (by_mass) or not, and the weights' sum
void FixSPHGranContact::gather_disk_means(bool by_mass, std::vector<double> &means)
{
  const tagint ndisks = largest_disk_id();
  std::vector<double> local(3 * (ndisks + 1), 0.0);
  means.assign(3 * (ndisks + 1), 0.0);
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    double unwrapped[3];
    domain->unmap(x[i], atom->image[i], unwrapped);
    const double weight = !by_mass ? 1.0 : atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    double *disk = &local[3 * atom->molecule[i]];
    disk[0] += weight * unwrapped[0];
    disk[1] += weight * unwrapped[1];
    disk[2] += weight;
  }
  MPI_Allreduce(local.data(), means.data(), (int) local.size(), MPI_DOUBLE, MPI_SUM, world);
  for (tagint d = 0; d <= ndisks; d++)
    if (means[3 * d + 2] > 0.0) {
      means[3 * d] /= means[3 * d + 2];
      means[3 * d + 1] /= means[3 * d + 2];
    }
}

/* ----------------------------------------------------------------------
   1: touching particle pairs, 2: boundary particles, 3: largest
   penetration over d0, 4: couple of the pair forces (all of the last step)
------------------------------------------------------------------------- */

double FixSPHGranContact::compute_vector(int n)
{
  double value;
  MPI_Allreduce(&stats[n], &value, 1, MPI_DOUBLE, n == 2 ? MPI_MAX : MPI_SUM, world);
  return value;
}

/* ---------------------------------------------------------------------- */

int FixSPHGranContact::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/,
                                         int * /*pbc*/)
{
  int m = 0;
  if (comm_mode == 0) {
    for (int k = 0; k < n; k++)
      for (int c = 0; c < NBOUNDARY; c++) buf[m++] = boundary[list_[k]][c];
  } else if (comm_mode == 1) {
    for (int k = 0; k < n; k++)
      for (int c = 0; c < SLOT_COLUMNS; c++) buf[m++] = slots[list_[k]][c];
  } else if (comm_mode == 2) {
    for (int k = 0; k < n; k++) buf[m++] = candidate[list_[k]];
  } else {
    for (int k = 0; k < n; k++)
      for (int c = 0; c < 3; c++) buf[m++] = rim_normal[list_[k]][c];
  }
  return m;
}

void FixSPHGranContact::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_mode == 0) {
    for (int i = first; i < first + n; i++)
      for (int c = 0; c < NBOUNDARY; c++) boundary[i][c] = buf[m++];
  } else if (comm_mode == 1) {
    for (int i = first; i < first + n; i++)
      for (int c = 0; c < SLOT_COLUMNS; c++) slots[i][c] = buf[m++];
  } else if (comm_mode == 2) {
    for (int i = first; i < first + n; i++) candidate[i] = buf[m++];
  } else {
    for (int i = first; i < first + n; i++)
      for (int c = 0; c < 3; c++) rim_normal[i][c] = buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

int FixSPHGranContact::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    buf[m++] = rim_force[i][0];
    buf[m++] = rim_force[i][1];
  }
  return m;
}

void FixSPHGranContact::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    rim_force[list_[k]][0] += buf[m++];
    rim_force[list_[k]][1] += buf[m++];
  }
}

/* ----------------------------------------------------------------------
   the boundary flags persist between re-detections and follow their atoms
------------------------------------------------------------------------- */

void FixSPHGranContact::grow_arrays(int nmax)
{
  memory->grow(boundary, nmax, NBOUNDARY, "sphgran/contact:boundary");
  memory->grow(slots, nmax, SLOT_COLUMNS, "sphgran/contact:slots");
  memory->grow(candidate, nmax, "sphgran/contact:candidate");
  memory->grow(energy_share, nmax, "sphgran/contact:energy_share");
  memory->grow(rim_force, nmax, 2, "sphgran/contact:rim_force");
  memory->grow(rim_normal, nmax, 3, "sphgran/contact:rim_normal");
  array_atom = boundary;
}

void FixSPHGranContact::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int c = 0; c < NBOUNDARY; c++) boundary[j][c] = boundary[i][c];
}

int FixSPHGranContact::pack_exchange(int i, double *buf)
{
  for (int c = 0; c < NBOUNDARY; c++) buf[c] = boundary[i][c];
  return NBOUNDARY;
}

int FixSPHGranContact::unpack_exchange(int nlocal, double *buf)
{
  for (int c = 0; c < NBOUNDARY; c++) boundary[nlocal][c] = buf[c];
  return NBOUNDARY;
}

double FixSPHGranContact::memory_usage()
{
  return (double) atom->nmax * (NBOUNDARY + SLOT_COLUMNS + 7) * sizeof(double) +
      (double) (foreign_first.capacity() + foreign_j.capacity() + segment_atoms.capacity() +
                segment_first.capacity() + segment_j.capacity()) *
      sizeof(int) +
      (double) contacts.capacity() * sizeof(ParticleContact);
}
