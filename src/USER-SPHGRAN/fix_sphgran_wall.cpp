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

#include "fix_sphgran_wall.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_sphgran_contact.h"
#include "force.h"
#include "input.h"
#include "modify.h"
#include "pair_sphgran_elastic.h"
#include "sphgran_contact.h"
#include "sphgran_gather.h"
#include "sphgran_kernel.h"
#include "sphgran_resultant.h"
#include "update.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SPHGRAN;

namespace {
const char *const face_names[] = {"xlo", "xhi", "ylo", "yhi"};
// unit normal pointing from each wall into the container
const Vec2 inward[] = {{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}};
// +1 for the lo walls, -1 for the hi walls: inward along their axis
double inward_sign(int face)
{
  return face % 2 == 0 ? 1.0 : -1.0;
}
}    // namespace

/* ----------------------------------------------------------------------
   fix ID group sphgran/wall face position [face position ...] [area A]
   face = xlo, xhi, ylo, yhi; position = number or v_name (equal-style)
------------------------------------------------------------------------- */

FixSPHGranWall::FixSPHGranWall(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), have_previous(0), model(new ContactModel), own_area(1.0),
    area_given(false), mirror(0), force_flag(0), pair(nullptr), contact(nullptr)
{
  comm_reverse = 2;
  resultants = new CentredResultants;
  vector_flag = 1;
  size_vector = 2 * NFACES;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
  for (int k = 0; k < NFACES; k++) {
    active[k] = 0;
    constant_position[k] = position[k] = previous[k] = speed[k] = 0.0;
    variable_index[k] = -1;
    wall_force[k] = wall_force_all[k] = wall_moment[k] = 0.0;
  }

  int iarg = 3, nwalls = 0;
  while (iarg < narg) {
    if (iarg + 1 >= narg)
      error->all(FLERR, "Fix sphgran/wall: {} needs a value (a position or v_name)", arg[iarg]);
    int face = -1;
    for (int k = 0; k < NFACES; k++)
      if (strcmp(arg[iarg], face_names[k]) == 0) face = k;
    if (face >= 0) {
      if (active[face]) error->all(FLERR, "Fix sphgran/wall: wall {} given twice", arg[iarg]);
      active[face] = 1;
      nwalls++;
      if (utils::strmatch(arg[iarg + 1], "^v_"))
        variable_name[face] = arg[iarg + 1] + 2;
      else
        constant_position[face] = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    } else if (strcmp(arg[iarg], "area") == 0) {
      own_area = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      area_given = true;
      if (own_area <= 0.0)
        error->all(FLERR,
                   "Fix sphgran/wall: area (contact length per particle, in d0) must be > 0");
    } else if (strcmp(arg[iarg], "law") == 0) {
      if (strcmp(arg[iarg + 1], "colour") && strcmp(arg[iarg + 1], "mirror"))
        error->all(FLERR,
                   "Fix sphgran/wall: law must be 'colour' (the wall as a rigid flat body, the "
                   "default) or 'mirror' (Eq. 42-43 against the mirror particle), not {}",
                   arg[iarg + 1]);
      mirror = strcmp(arg[iarg + 1], "mirror") == 0;
    } else {
      error->all(FLERR,
                 "Unknown fix sphgran/wall keyword: {} (expected xlo, xhi, ylo, yhi, area, law)",
                 arg[iarg]);
    }
    iarg += 2;
  }
  if (nwalls == 0) error->all(FLERR, "Fix sphgran/wall needs at least one of xlo, xhi, ylo, yhi");
  if (domain->dimension != 2)
    error->all(FLERR, "Fix sphgran/wall is two-dimensional: use 'dimension 2'");
  if ((active[0] || active[1]) && domain->xperiodic)
    error->all(FLERR, "Fix sphgran/wall: an x wall needs a non-periodic x boundary");
  if ((active[2] || active[3]) && domain->yperiodic)
    error->all(FLERR, "Fix sphgran/wall: a y wall needs a non-periodic y boundary");
}

/* ---------------------------------------------------------------------- */

FixSPHGranWall::~FixSPHGranWall()
{
  delete model;
  delete resultants;
}

/* ---------------------------------------------------------------------- */

int FixSPHGranWall::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixSPHGranWall::init()
{
  pair = dynamic_cast<PairSPHGranElastic *>(force->pair_match("^sphgran/elastic", 0));
  if (!pair)
    error->all(FLERR,
               "Fix sphgran/wall requires pair_style sphgran/elastic (its materials, "
               "kernels, densities and sound speeds)");
  for (int k = 0; k < NFACES; k++) {
    if (variable_name[k].empty()) continue;
    variable_index[k] = input->variable->find(variable_name[k].c_str());
    if (variable_index[k] < 0)
      error->all(FLERR, "Fix sphgran/wall: variable {} for wall {} does not exist",
                 variable_name[k], face_names[k]);
    if (!input->variable->equalstyle(variable_index[k]))
      error->all(FLERR, "Fix sphgran/wall: variable {} for wall {} must be equal-style",
                 variable_name[k], face_names[k]);
  }
  // the rim points of fix sphgran/contact act on the walls too; their
  // segments are built in that fix's post_force, which must come first
  contact = nullptr;
  int wall_index = -1, contact_index = -1;
  const auto &fixes = modify->get_fix_list();
  for (int n = 0; n < (int) fixes.size(); n++) {
    if (fixes[n] == this) wall_index = n;
    if (!contact && utils::strmatch(fixes[n]->style, "^sphgran/contact$")) {
      contact = dynamic_cast<FixSPHGranContact *>(fixes[n]);
      contact_index = n;
    }
  }
  // one contact model: fix sphgran/contact's, where there is one (at each
  // init: the contact fix may have come or gone since the last run)
  if (contact) {
    *model = contact->contact_model();
    if (area_given && own_area != model->area_factor)
      error->all(FLERR,
                 "Fix sphgran/wall {}: area {} differs from fix sphgran/contact {}'s {}; the "
                 "contact model is set once, on fix sphgran/contact: give area there only",
                 id, own_area, contact->id, model->area_factor);
  } else {
    *model = ContactModel();
    model->area_factor = own_area;
  }
  if (contact && model->on_segments() && !mirror && contact_index > wall_index)
    error->all(FLERR,
               "Fix sphgran/wall {} uses the rim segments of fix sphgran/contact {}: define "
               "the contact fix before the wall fix",
               id, contact->id);
}

/* ---------------------------------------------------------------------- */

void FixSPHGranWall::update_positions(bool first)
{
  modify->clearstep_compute();
  for (int k = 0; k < NFACES; k++) {
    if (!active[k]) continue;
    position[k] = variable_index[k] >= 0 ? input->variable->compute_equal(variable_index[k])
                                         : constant_position[k];
    // the wall speed for the penetration rate, by a backward difference; a
    // setup keeps the speed of the last step (or of the restart file)
    if (first) {
      if (!have_previous) speed[k] = 0.0;
    } else {
      speed[k] = (position[k] - previous[k]) / update->dt;
    }
    previous[k] = position[k];
  }
  modify->addstep_compute(update->ntimestep + 1);
  have_previous = 1;
}

/* ----------------------------------------------------------------------
   a wall outside the box, or one with particle centres behind it, is an error
------------------------------------------------------------------------- */

void FixSPHGranWall::check_placement()
{
  const double lo[2] = {domain->boxlo[0], domain->boxlo[1]};
  const double hi[2] = {domain->boxhi[0], domain->boxhi[1]};
  for (int k = 0; k < NFACES; k++) {
    if (!active[k]) continue;
    const int dim = k / 2;
    if (position[k] < lo[dim] || position[k] > hi[dim])
      error->all(FLERR,
                 "Fix sphgran/wall: wall {} at {} is outside the box ({} to {}); place it "
                 "inside",
                 face_names[k], position[k], lo[dim], hi[dim]);
  }
  double **x = atom->x;
  const int *mask = atom->mask;
  tagint behind[NFACES] = {0, 0, 0, 0}, all_behind[NFACES];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < NFACES; k++) {
      if (!active[k]) continue;
      const double s = (x[i][k / 2] - position[k]) * inward_sign(k);
      if (s < 0.0 && atom->tag[i] > behind[k]) behind[k] = atom->tag[i];
    }
  }
  MPI_Allreduce(behind, all_behind, NFACES, MPI_LMP_TAGINT, MPI_MAX, world);
  for (int k = 0; k < NFACES; k++)
    if (all_behind[k])
      error->all(FLERR,
                 "Fix sphgran/wall: wall {} at {} has particles behind it at step {} (atom {}); "
                 "place walls outside the disks, or move them slower",
                 face_names[k], position[k], update->ntimestep, all_behind[k]);
}

/* ---------------------------------------------------------------------- */

void FixSPHGranWall::setup(int vflag)
{
  update_positions(true);
  check_placement();
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixSPHGranWall::post_force(int /*vflag*/)
{
  if (update->setupflag == 0) {
    update_positions(false);
    check_placement();
  }
  double **x = atom->x, **f = atom->f, **vest = atom->vest;
  const int *mask = atom->mask;
  force_flag = 0;
  for (int k = 0; k < NFACES; k++) wall_force[k] = wall_moment[k] = 0.0;
  pushes.clear();
  const bool segments = !mirror && contact && model->on_segments();

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double share = segments ? contact->energy_share_of(i) : 1.0;
    if (share == 0.0) continue;
    for (int k = 0; k < NFACES; k++) {
      if (!active[k]) continue;
      const double distance = (x[i][k / 2] - position[k]) * inward_sign(k);    // inside
      const double push =
          share * wall_push(pair->surface_material(i), k, distance, {vest[i][0], vest[i][1]});
      if (push <= 0.0) continue;
      const Vec2 n_w = inward[k];
      f[i][0] += push * n_w.x;
      f[i][1] += push * n_w.y;
      wall_force[k] += push;
      wall_moment[k] += push * x[i][k < 2 ? 1 : 0];
      pushes.push_back({i, k, push * n_w.x, push * n_w.y});
    }
  }
  if (segments) segment_pushes();
}

/* ----------------------------------------------------------------------
   the push (N per unit thickness, along the wall's inward normal; 0 where
   none) of wall `face` on particle i, or on a point of i's rim segment,
   `distance` inside the wall and moving at `velocity`: the contact law of
   Eq. 36 and 42-43 against a rigid counterface (E, rho c -> infinity).
   Colour law: the wall is a flat rigid body whose colour at distance z is
   that of a half-plane (HalfPlaneColour2D); it has no particles of its
   own, so the particle carries the whole traction. Mirror law: between
   particle i and its mirror image behind the wall (distance 2z, velocity
   mirrored about the moving wall).
------------------------------------------------------------------------- */

double FixSPHGranWall::wall_push(const SurfaceMaterial &material, int face, double distance,
                                 const Vec2 &velocity) const
{
  const int itype = material.type;
  const double d0 = pair->particle_spacing(itype);
  // both laws: the outline reaches the wall at distance d0/2 (the colour
  // falls with distance, so no penetration beyond)
  if (distance >= 0.5 * d0) return 0.0;
  const CubicSpline2D &kernel = pair->kernel(itype, itype);
  const Vec2 n_w = inward[face];
  const double approach = speed[face] * inward_sign(face) - dot(velocity, n_w);
  if (mirror) {
    const Vec2 r_mirror = {-2.0 * distance * n_w.x, -2.0 * distance * n_w.y};
    const Vec2 n_av = {-n_w.x, -n_w.y};
    const Vec2 v_mirror = {velocity.x + 2.0 * approach * n_w.x,
                           velocity.y + 2.0 * approach * n_w.y};
    const double traction = ContactModel::rigid_traction(
        material, penetration(d0, d0, r_mirror, n_av), penetration_rate(velocity, v_mirror, n_av));
    return traction * model->pair_weight(material, material, kernel.value(2.0 * distance));
  }
  const HalfPlaneColour2D &half_plane = HalfPlaneColour2D::instance();
  const ColourReference ref = {half_plane.colour(0.5 * d0 * kernel.inv_h),
                               half_plane.line_density(0.5 * d0 * kernel.inv_h) * kernel.inv_h, d0};
  const double slope = half_plane.line_density(distance * kernel.inv_h) * kernel.inv_h;
  const double depth = colour_penetration(half_plane.colour(distance * kernel.inv_h), ref, d0);
  const double traction =
      ContactModel::rigid_traction(material, depth, approach * slope / ref.slope);
  return model->colour_coefficient(traction, material, kernel.value(d0), 1.0, ref) * slope;
}

/* ----------------------------------------------------------------------
   the rim segments of fix sphgran/contact against the walls, at points on
   each segment's Catmull-Rom curve (sphgran_contact.h) whose pushes act on
   the segment's four particles by the curve's weights (force and moment
   exact); ghosts' shares return to their owners.
   Rim points (rim_points N): N points, each with 1 / (N + 1) of a
   particle's push; a segment whose ends are both more than 0.6 d0 inside
   the container is skipped (its points lie within 0.04 d0, the chord's
   sagitta, of the arc between them, beyond the d0/2 of reach).
   Outline law (normal outline): the segment's outline (the curve offset by
   d0/2) overlaps the wall by d0/2 - z(t), z the curve's height over the
   wall; the Eq. 36/43 traction against a rigid counterface is integrated
   along the segment where it overlaps (penetrating_nodes), whole (the wall
   has no outline of its own), per unit length of area x d0, with Eq. 43's
   W V for one partner at the touching distance, as against another disk.
------------------------------------------------------------------------- */

void FixSPHGranWall::segment_pushes()
{
  double **x = atom->x, **vest = atom->vest;
  const int *mask = atom->mask, *type = atom->type;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const bool outline = model->law == ContactModel::OUTLINE;
  const int npoints = model->rim_points;
  const std::vector<int> &segments = contact->rim_segments();
  if ((int) rim_force.size() < 2 * nall) rim_force.resize(2 * nall);
  std::fill(rim_force.begin(), rim_force.begin() + 2 * nall, 0.0);

  // resultant centres: each disk's push from each wall through its centre of mass
  const bool centred = outline && model->centred_resultant;
  const std::vector<double> *centres = centred ? &contact->disk_mass_centres() : nullptr;
  if (centred) resultants->clear();
  for (size_t s = 0; s + 3 < segments.size(); s += 4) {
    const int *parents = &segments[s];
    const int a = parents[1], itype = type[a];
    if (!(mask[a] & groupbit)) continue;
    const double d0 = pair->particle_spacing(itype);
    Vec2 curve[4];
    for (int m = 0; m < 4; m++) curve[m] = {x[parents[m]][0], x[parents[m]][1]};
    // the outline law's curve (rim points sit on the Catmull-Rom cubic)
    const OutlineSegment segment = outline ? OutlineSegment(curve, model->smoothing_curve)
                                           : OutlineSegment();
    for (int k = 0; k < NFACES; k++) {
      if (!active[k]) continue;
      const int axis = k / 2;
      const double sign = inward_sign(k);
      auto height = [&](const Vec2 &p) {
        return ((axis == 0 ? p.x : p.y) - position[k]) * sign;
      };
      double t[OUTLINE_MAX_NODES], w[OUTLINE_MAX_NODES];
      int nnodes = 0;
      if (outline) {
        auto overlap_at = [&](double tn, double &slope) {
          CurveSample sample;
          segment.evaluate(tn, sample.point, sample.tangent);
          slope = -(axis == 0 ? sample.tangent.x : sample.tangent.y) * sign;
          if (model->smoothing_curve) slope += segment.shrink_slope();
          return 0.5 * d0 + segment.shrink(tn) - height(sample.point);
        };
        nnodes = penetrating_nodes(overlap_at, 0.15 * d0, t, w);
      } else if (std::min(height(curve[1]), height(curve[2])) < 0.6 * d0) {
        for (; nnodes < npoints; nnodes++) {
          t[nnodes] = (double) (nnodes + 1) / (npoints + 1);
          w[nnodes] = 1.0 / (npoints + 1);
        }
      }
      if (nnodes == 0) continue;
      const Vec2 n_w = inward[k];
      int on_disk = -1;    // resultant centres: this segment's loads from wall k
      Vec2 load[4] = {};
      const double touching_kernel = pair->kernel(itype, itype).value(d0);
      for (int n = 0; n < nnodes; n++) {
        const auto material = pair->surface_material(a, parents[2], t[n]);
        CurveSample sample;
        if (outline)
          sample = outline_sample(segment, t[n]);
        else
          sample.point = catmull_rom_point(curve, t[n], sample.beta);
        Vec2 velocity = {0.0, 0.0};
        for (int m = 0; m < 4; m++) {
          velocity.x += sample.beta[m] * vest[parents[m]][0];
          velocity.y += sample.beta[m] * vest[parents[m]][1];
        }
        double push;
        if (outline) {
          const double approach = speed[k] * sign - dot(velocity, n_w);
          const double traction = ContactModel::rigid_traction(
              material, 0.5 * d0 + segment.shrink(t[n]) - height(sample.point), approach);
          push = model->outline_node_push(
              traction, material, segment.line_weight(w[n], sample.tangent), touching_kernel, 1.0);
        } else {
          push = w[n] * wall_push(material, k, height(sample.point), velocity);
        }
        if (push <= 0.0) continue;
        if (centred) {    // summed per particle over the nodes (the centred load is linear)
          if (on_disk < 0) on_disk = resultants->begin(atom->molecule[a], -1 - k, n_w);
          for (int m = 0; m < 4; m++) {
            load[m].x += sample.beta[m] * push * n_w.x;
            load[m].y += sample.beta[m] * push * n_w.y;
          }
        } else {
          for (int m = 0; m < 4; m++) {
            rim_force[2 * parents[m]] += sample.beta[m] * push * n_w.x;
            rim_force[2 * parents[m] + 1] += sample.beta[m] * push * n_w.y;
          }
        }
        wall_force[k] += push;
        wall_moment[k] += push * (k < 2 ? sample.point.y : sample.point.x);
        pushes.push_back({a, k, push * n_w.x, push * n_w.y});
      }
      if (on_disk >= 0)
        for (int m = 0; m < 4; m++)
          resultants->add(on_disk, parents[m], contact->offset_from_centre(parents[m], *centres),
                          load[m]);
    }
  }
  if (centred)
    resultants->apply(world, [&](int i, double fx, double fy) {
      rim_force[2 * i] += fx;
      rim_force[2 * i + 1] += fy;
    });
  comm->reverse_comm(this);
  double **f = atom->f;
  for (int i = 0; i < nlocal; i++) {
    f[i][0] += rim_force[2 * i];
    f[i][1] += rim_force[2 * i + 1];
  }
}

int FixSPHGranWall::pack_reverse_comm(int n, int first, double *buf)
{
  for (int i = first, m = 0; i < first + n; i++) {
    buf[m++] = rim_force[2 * i];
    buf[m++] = rim_force[2 * i + 1];
  }
  return 2 * n;
}

void FixSPHGranWall::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int k = 0, m = 0; k < n; k++) {
    rim_force[2 * list[k]] += buf[m++];
    rim_force[2 * list[k] + 1] += buf[m++];
  }
}

/* ----------------------------------------------------------------------
   1-4: force on the xlo, xhi, ylo, yhi wall (N per unit thickness, > 0 when
   pushed outward); 5-8: their positions
------------------------------------------------------------------------- */

double FixSPHGranWall::compute_vector(int n)
{
  if (n >= NFACES) return position[n - NFACES];
  if (!force_flag) {
    MPI_Allreduce(wall_force, wall_force_all, NFACES, MPI_DOUBLE, MPI_SUM, world);
    force_flag = 1;
  }
  return wall_force_all[n];
}

/* ---------------------------------------------------------------------- */

double FixSPHGranWall::container_area() const
{
  // a missing wall is replaced by the box boundary
  double bound[NFACES];
  for (int k = 0; k < NFACES; k++)
    bound[k] = active[k] ? position[k] : (k % 2 ? domain->boxhi[k / 2] : domain->boxlo[k / 2]);
  return (bound[1] - bound[0]) * (bound[3] - bound[2]);
}

/* ----------------------------------------------------------------------
   Eq. 44, sigma_ab = (1/2A) sum (F_a x_b + F_b x_a), over the forces the
   walls apply at the points where the particles meet them: the wall
   coordinate across it, the particle's along it
------------------------------------------------------------------------- */

void FixSPHGranWall::boundary_stress(double *sigma, double &area)
{
  double local[2 * NFACES], all[2 * NFACES];
  for (int k = 0; k < NFACES; k++) {
    local[k] = wall_force[k];
    local[NFACES + k] = wall_moment[k];
  }
  MPI_Allreduce(local, all, 2 * NFACES, MPI_DOUBLE, MPI_SUM, world);
  const double *force = all, *moment = all + NFACES;
  area = container_area();
  // xlo and ylo push along +x, +y; xhi and yhi along -x, -y
  sigma[0] = (force[0] * position[0] - force[1] * position[1]) / area;
  sigma[1] = (force[2] * position[2] - force[3] * position[3]) / area;
  sigma[2] = 0.5 * (moment[0] - moment[1] + moment[2] - moment[3]) / area;
}

/* ---------------------------------------------------------------------- */

void FixSPHGranWall::disk_centre_moments(const std::vector<double> &centres, double *moment)
{
  double local[3] = {0.0, 0.0, 0.0};
  for (const auto &p : pushes) {
    const double *centre = &centres[3 * atom->molecule[p.atom]];
    local[0] += p.fx * centre[0];
    local[1] += p.fy * centre[1];
    local[2] += 0.5 * (p.fx * centre[1] + p.fy * centre[0]);
  }
  MPI_Allreduce(local, moment, 3, MPI_DOUBLE, MPI_SUM, world);
}

/* ---------------------------------------------------------------------- */

std::vector<std::pair<tagint, int>> FixSPHGranWall::touching_disks()
{
  std::vector<tagint> mine;
  mine.reserve(2 * pushes.size());
  for (const auto &p : pushes) {
    mine.push_back(atom->molecule[p.atom]);
    mine.push_back(p.face);
  }
  const auto all = SPHGRAN::gather_on_root(mine, MPI_LMP_TAGINT, world);
  std::vector<std::pair<tagint, int>> touching;
  if (comm->me != 0) return touching;
  for (size_t r = 0; r + 1 < all.size(); r += 2) touching.emplace_back(all[r], (int) all[r + 1]);
  std::sort(touching.begin(), touching.end());
  touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
  return touching;
}

/* ----------------------------------------------------------------------
   positions and speeds of the last step continue a run from a restart file
------------------------------------------------------------------------- */

void FixSPHGranWall::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const int size = 2 * NFACES * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(previous, sizeof(double), NFACES, fp);
    fwrite(speed, sizeof(double), NFACES, fp);
  }
}

void FixSPHGranWall::restart(char *buf)
{
  memcpy(previous, buf, NFACES * sizeof(double));
  memcpy(speed, buf + NFACES * sizeof(double), NFACES * sizeof(double));
  have_previous = 1;
}
