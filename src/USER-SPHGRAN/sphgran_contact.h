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
   The penalty contact law of Tayeb, Mao & Zhang, IMECE2016-67553, after
   Seo & Min (2006): detection (Eq. 40), average normal (Eq. 41),
   penetration and its rate (Eq. 42), penalty parameters (Eq. 36) and the
   contact traction (Eq. 43). One law for disk-disk and disk-wall contact.
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_CONTACT_H
#define LMP_SPHGRAN_CONTACT_H

#include "sphgran_material.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace SPHGRAN {

struct Vec2 {
  double x, y;
};

inline double dot(const Vec2 &a, const Vec2 &b)
{
  return a.x * b.x + a.y * b.y;
}

// Eq. 40: particles of diameters d_i, d_j are candidates for contact when
// their centres are closer than this.
inline double contact_distance(double d_i, double d_j)
{
  const double larger_radius = 0.5 * (d_i > d_j ? d_i : d_j);
  const double mean_diameter = 0.5 * (d_i + d_j);
  return std::sqrt(larger_radius * larger_radius + mean_diameter * mean_diameter);
}

// Eq. 36: lambda_1 (N s / m^3, on the penetration rate) is the series
// impedance of the two materials, lambda_2 (N / m^3, on the penetration) the
// series modulus over the particle diameter d0.
struct PenaltyParameters {
  double rate = 0.0, stiffness = 0.0;
};

inline PenaltyParameters penalty_parameters(double rho_i, double c_i, double E_i, double rho_j,
                                            double c_j, double E_j, double d0)
{
  const double impedance_i = rho_i * c_i, impedance_j = rho_j * c_j;
  PenaltyParameters p;
  p.rate = impedance_i * impedance_j / (impedance_i + impedance_j);
  p.stiffness = E_i * E_j / ((E_i + E_j) * d0);
  return p;
}

// The same against a rigid body (E_j, rho_j c_j -> infinity).
inline PenaltyParameters rigid_penalty_parameters(double rho_i, double c_i, double E_i, double d0)
{
  PenaltyParameters p;
  p.rate = rho_i * c_i;
  p.stiffness = E_i / d0;
  return p;
}

// Eq. 41, whose printed text is garbled. Reading: theta is the angle between
// -n_i and n_j (both outward unit normals). Below the critical angle the
// normal is whichever of n_i, -n_j and (n_i - n_j)/|n_i - n_j| gives the
// largest projection of r_ij = x_j - x_i (the least penetration); at or above
// it, the bisector (n_i - n_j)/|n_i - n_j|. All three point from i's side
// to j's side. Returns false when the surfaces face the same way (n_i = n_j):
// then they are not in contact.
inline bool average_normal(const Vec2 &n_i, const Vec2 &n_j, const Vec2 &r_ij, double cos_critical,
                           Vec2 &n_av)
{
  const Vec2 difference = {n_i.x - n_j.x, n_i.y - n_j.y};
  const double length = std::sqrt(dot(difference, difference));
  if (length < 1.0e-8) return false;
  const Vec2 bisector = {difference.x / length, difference.y / length};
  const double cos_theta = -dot(n_i, n_j);
  if (cos_theta <= cos_critical) {
    n_av = bisector;
    return true;
  }
  const Vec2 minus_n_j = {-n_j.x, -n_j.y};
  n_av = n_i;
  double best = dot(r_ij, n_i);
  if (dot(r_ij, minus_n_j) > best) {
    n_av = minus_n_j;
    best = dot(r_ij, minus_n_j);
  }
  if (dot(r_ij, bisector) > best) n_av = bisector;
  return true;
}

// The contact normal of a particle pair of two disks. Two boundary
// particles: Eq. 41 (average_normal). Reading, beyond the paper: a boundary
// particle that has slipped between the other disk's boundary particles
// meets its interior particles, which have no normal; the pair then pushes
// along the boundary particle's own normal (oriented from i's side to j's),
// so that no particle passes into a neighbour disk unopposed. Returns false
// when there is no contact normal (two interior particles, or Eq. 41 says
// no).
inline bool contact_normal(bool i_boundary, bool j_boundary, const Vec2 &n_i, const Vec2 &n_j,
                           const Vec2 &r_ij, double cos_critical, Vec2 &n_av)
{
  if (i_boundary && j_boundary) return average_normal(n_i, n_j, r_ij, cos_critical, n_av);
  if (i_boundary) {
    n_av = n_i;
    return true;
  }
  if (j_boundary) {
    n_av = {-n_j.x, -n_j.y};
    return true;
  }
  return false;
}

// Reading beyond the paper (fix sphgran/contact normal central): the pair
// pushes along the line of the particle centres. Each pair force is then
// central, so the contact conserves angular momentum exactly, and the
// penetration (d_i + d_j)/2 - |r_ij| and the weight W(|r_ij|) depend on the
// distance alone (at given particle volumes), so its elastic part derives
// from a potential: sliding rims cannot gain energy.
// The mirror image behind a planar wall is this case, whichever normal is
// chosen. Returns false for coincident particles.
inline bool central_normal(const Vec2 &r_ij, Vec2 &n_av)
{
  const double distance = std::sqrt(dot(r_ij, r_ij));
  if (distance <= 0.0) return false;
  n_av = {r_ij.x / distance, r_ij.y / distance};
  return true;
}

// Eq. 42: penetration (positive when the particles overlap along n_av) and
// its rate. Reading: the signed projection r_ij . n_av replaces |r_ij . n_av|,
// so that the penetration keeps growing if a particle passes the other's
// centre line instead of turning back.
inline double penetration(double d_i, double d_j, const Vec2 &r_ij, const Vec2 &n_av)
{
  return 0.5 * (d_i + d_j) - dot(r_ij, n_av);
}

inline double penetration_rate(const Vec2 &v_i, const Vec2 &v_j, const Vec2 &n_av)
{
  return (v_i.x - v_j.x) * n_av.x + (v_i.y - v_j.y) * n_av.y;
}

// Eq. 43's traction lambda_1 dp/dt + lambda_2 p, repulsive only (reading:
// the penalty does not pull separating surfaces together).
inline double contact_traction(double penetration_depth, double rate, const PenaltyParameters &p)
{
  if (penetration_depth <= 0.0) return 0.0;
  const double traction = p.rate * rate + p.stiffness * penetration_depth;
  return traction > 0.0 ? traction : 0.0;
}

// The colour contact law (fix sphgran/contact normal colour, the default;
// a reading beyond the paper that keeps Eq. 36's penalty and Eq. 42's rate
// but measures the penetration in the colour field of the other body instead
// of along a normal). Particle i of disk A sees the colour of disk B,
// psi_iB = sum over j in B of V_j W_B(x_i - x_j) (Eq. 37 restricted to B,
// with B's own kernel). psi_iB equals B's reference value psi0_B at
// R_B + d_B/2 from B's centre and grows inwards with slope s_B, so
// p_iB = (psi_iB - psi0_B) / s_B + (d_i - d_B)/2 is the penetration (i's
// surface touches B's outline at R_B + d_i/2) and
// dp_iB/dt = sum_j V_j grad_i W_ij . (v_i - v_j) / s_B its rate. Each
// (particle, body) pair stores the energy U_iB = (1/2) (1/2) k_i p_iB^2 with
// the Eq. 36 stiffness and k_i = A_i V_i W(d0) (the Eq. 43 weight of one
// particle pair at the touching distance); the rate enters through the
// traction t_iB = lambda_1 dp/dt + lambda_2 p (contact_traction). The pair
// force on i from j,
//   f_ij = -(c_iB V_j grad_i W_B + c_jA V_i grad_i W_A),  c_iB = (1/2) k_i t_iB / s_B,
// lies on the line of the particle centres (angular momentum exact), is
// equal and opposite on j (linear momentum exact), and its elastic part is
// the gradient of sum U (no energy gain). B's field is smooth along its
// outline, so a rim sliding over it meets no bumps of the particle spacing.
// The factor 1/2: both disks' particles store energy, so two flat faces
// carry the Eq. 36 traction once; a wall (a rigid flat body, whose colour is
// HalfPlaneColour2D) has no particles and carries it whole.
struct ColourReference {
  double colour = 0.0;      // psi0: the body's colour at d/2 outside its outline
  double slope = 0.0;       // s: -d psi / d n there, 1/length
  double diameter = 0.0;    // d: the particle diameter psi0 was taken for
};

// The penetration of a particle of diameter d_i: its surface touches the
// outline where its centre is d_i/2 outside it, (d_i - d)/2 beyond the
// reference point (to first order in the slope; disks of other sizes).
inline double colour_penetration(double colour, const ColourReference &ref, double d_i)
{
  return (colour - ref.colour) / ref.slope + 0.5 * (d_i - ref.diameter);
}

// c_iB (or, with share 1, the wall's) from the traction: the coefficient of
// V_j grad_i W_ij in the pair force, or of the slope ratio for a wall
inline double colour_force_coefficient(double traction, double contact_length, double volume,
                                       double touching_weight, double share,
                                       const ColourReference &ref)
{
  return share * contact_length * volume * touching_weight * traction / ref.slope;
}

// The outline law's push (N per unit thickness) at a node of weight
// node_weight (a fraction of the segment) on a segment that carries
// contact_length of outline: Eq. 43's traction x A_i x V_j W_ij with one
// partner at the touching distance (volume x touching_kernel, as the colour
// law weighs a particle), `share` of it (1/2 between two disks whose
// segments both carry it, sides both; 1 where one side does, sides one and
// against a wall, which has no outline)
inline double outline_push(double traction, double contact_length, double node_weight,
                           double volume, double touching_kernel, double share)
{
  return share * contact_length * node_weight * volume * touching_kernel * traction;
}

// The outline law puts a contact's load on a few rim particles of each
// disk, and where the discrete disk, squeezed, loads them unevenly the
// resultant misses the disk's centre: a registration torque that spins the
// disks of a packing, which round frictionless disks never feel. With
// resultant centres each contact's loads on one disk, forces f_k at
// offsets x_k - c from its centre of mass c, are replaced by loads along
// one direction e (for two disks the line of their centres, for a wall its
// normal): f'_k = (f_k . e) (1 - m (s_k - m) / var) e, with s_k = (x_k - c)
// . t across e and m, var the mean and variance of s_k weighted by the
// shares f_k . e. They sum to the old resultant's component along e, keep
// their proportions to first order in m (and each share's sign where
// |m (s_k - m)| < var, a patch that straddles the line through c, as every
// contact of round disks does), and their first moment across e is zero:
// the line of action passes through c. Two disks loaded so by +-R e along their line of centres
// exchange no couple and exert no torque on either; a disk's spin changes
// only by its own SPH forces (none, with an angular-momentum-exact form).

// the shares' sums over one contact's loads on one disk
struct PatchMoments {
  double along = 0.0;     // sum f . e
  double first = 0.0;     // sum (f . e) s
  double second = 0.0;    // sum (f . e) s^2

  void add(const Vec2 &force, const Vec2 &offset, const Vec2 &direction)
  {
    const double share = dot(force, direction);
    const double across = direction.x * offset.y - direction.y * offset.x;
    along += share;
    first += share * across;
    second += share * across * across;
  }
  // m / var of the shares' s (0 for a patch of one point, which keeps its load)
  double shift(double &mean) const
  {
    if (along == 0.0) return mean = 0.0;
    mean = first / along;
    const double spread = second / along;
    const double variance = spread - mean * mean;
    return variance > 1.0e-12 * spread ? mean / variance : 0.0;
  }
};

// the load that replaces `force` at `offset` from the disk's centre of mass
inline Vec2 centred_load(const Vec2 &force, const Vec2 &offset, const Vec2 &direction,
                         const PatchMoments &moments)
{
  double mean;
  const double shift = moments.shift(mean);
  const double across = direction.x * offset.y - direction.y * offset.x;
  const double load = dot(force, direction) * (1.0 - shift * (across - mean));
  return {load * direction.x, load * direction.y};
}

// The contact model that fix sphgran/contact and fix sphgran/wall share
// (as GRANULAR's GranularModel serves pair granular and fix wall/gran): the
// law, the colour law's rim points and Eq. 43's contact length per particle
// A_i = area_factor d_i. fix sphgran/contact configures it; a wall takes
// its model (a wall without that fix keeps the colour law with its own
// area). Every contact force of both fixes is the Eq. 36/43 traction
// (traction, rigid_traction) times one of the weights below.
struct ContactModel {
  enum Law { AVERAGE, CENTRAL, COLOUR, OUTLINE };
  Law law = COLOUR;
  int rim_points = 0;              // colour law: points between neighbouring rim particles
  bool smoothing_curve = false;    // outline law: the B-spline curve (curve bspline)
  // outline law: both disks' segments integrate the overlap, each with half
  // of the traction (sides both); else only those of the disk of the lower
  // ID, with all of it (sides one)
  bool both_sides = true;
  // outline law: each contact's loads on a disk along one line through its
  // centre of mass (resultant centres; sphgran_resultant.h)
  bool centred_resultant = false;
  double area_factor = 1.0;    // A_i / d_i

  // the rim segments carry the contact (rim points or the outline law)
  bool on_segments() const { return law == OUTLINE || (law == COLOUR && rim_points > 0); }

  // Eq. 36/43 between surface points of two disks (the series impedance and
  // modulus, over the mean particle spacing), and against a rigid body
  static double traction(const SurfaceMaterial &i, const SurfaceMaterial &j, double depth,
                         double rate)
  {
    return contact_traction(depth, rate,
                            penalty_parameters(i.density, i.sound_speed, i.modulus, j.density,
                                               j.sound_speed, j.modulus,
                                               0.5 * (i.spacing + j.spacing)));
  }
  static double rigid_traction(const SurfaceMaterial &i, double depth, double rate)
  {
    return contact_traction(
        depth, rate, rigid_penalty_parameters(i.density, i.sound_speed, i.modulus, i.spacing));
  }

  // Eq. 43's weight of one particle pair at the kernel value `kernel`
  // (normal average / central; a wall's mirror image): the mean of A_i V_j
  // W and A_j V_i W, so that one force acts on both
  double pair_weight(const SurfaceMaterial &i, const SurfaceMaterial &j, double kernel) const
  {
    return 0.5 * area_factor * (i.spacing * j.volume + j.spacing * i.volume) * kernel;
  }
  // the colour law's coefficient c_iB of a surface point of material i
  // (colour_force_coefficient)
  double colour_coefficient(double traction, const SurfaceMaterial &i, double touching_weight,
                            double share, const ColourReference &ref) const
  {
    return colour_force_coefficient(traction, area_factor * i.spacing, i.volume, touching_weight,
                                    share, ref);
  }
  // the outline law's push at a node (outline_push)
  double outline_node_push(double traction, const SurfaceMaterial &i, double node_weight,
                           double touching_kernel, double share) const
  {
    return outline_push(traction, area_factor * i.spacing, node_weight, i.volume, touching_kernel,
                        share);
  }
};

// Rim points (fix sphgran/contact rim_points N, a reading beyond the paper):
// the colour law's energy is sampled at the particles, so the load on a
// disk rim sits on the few particles inside the other disk's outline and
// its resultant misses the disk's centre by a fraction of the particle
// spacing (a torque of 0.03 F_n R at 61 particles). N points between each
// pair of neighbouring rim particles a, b sample it more finely: point k
// (t = k / (N + 1)) lies on the Catmull-Rom curve through the rim particles
// prev, a, b, next (a circle through equally spaced points to 1e-3 of the
// spacing), x_t = sum_m beta_m(t) x_m with sum_m beta_m = 1, and a force F
// on it acts as beta_m F on particle m: the total force and the moment
// about any point are those of F at x_t (momenta exact). The rim particles
// and the points each carry 1 / (N + 1) of a particle's energy.
inline void catmull_rom_weights(double t, double beta[4])
{
  const double t2 = t * t, t3 = t2 * t;
  beta[0] = 0.5 * (-t + 2.0 * t2 - t3);
  beta[1] = 0.5 * (2.0 - 5.0 * t2 + 3.0 * t3);
  beta[2] = 0.5 * (t + 4.0 * t2 - 3.0 * t3);
  beta[3] = 0.5 * (-t2 + t3);
}

// the uniform cubic B-spline's weights of c[0..3] at t between c[1] and c[2]:
// a curve that smooths the rim particles (it passes inside them) with
// weights that are never negative
inline void bspline_weights(double t, double beta[4])
{
  const double s = 1.0 - t, t2 = t * t;
  beta[0] = s * s * s / 6.0;
  beta[1] = (3.0 * t2 * t - 6.0 * t2 + 4.0) / 6.0;
  beta[2] = (-3.0 * t2 * t + 3.0 * t2 + 3.0 * t + 1.0) / 6.0;
  beta[3] = t2 * t / 6.0;
}

// the rim point at t between c[1] and c[2], with its weights
inline Vec2 catmull_rom_point(const Vec2 c[4], double t, double beta[4])
{
  catmull_rom_weights(t, beta);
  Vec2 point = {0.0, 0.0};
  for (int m = 0; m < 4; m++) {
    point.x += beta[m] * c[m].x;
    point.y += beta[m] * c[m].y;
  }
  return point;
}

// The outline law (fix sphgran/contact normal outline, a reading beyond the
// paper that keeps Eq. 36's penalty and Eq. 42-43's damping). A disk's
// outline is a curve through its rim particles (OutlineSegment, below)
// offset by d/2; two outlines overlap by (d_A + d_B)/2 - s, s the signed
// distance (negative inside) of a point of A's curve from B's curve. Each
// rim segment of A integrates the Eq. 36 traction of that overlap along
// itself over the parts where it overlaps (penetrating_nodes), with half of
// it, B's segments doing the same against A (or, with sides one, only the
// disk of the lower ID, with all of it, as a mortar method integrates the
// gap along one side); at each node the force acts on
// the line through the point and its nearest point of B's curve, spread by
// the curves' weights over the four particles of each (momenta exact; no
// couple about a disk's centre beyond its curve's departure from a circle,
// which is none for a round disk).
//
// The curve of the segment between rim particles c1 and c2 (neighbours c0,
// c3) blends two circular arcs over the chord c1 c2: the arc of the circle
// through c0, c1, c2 and that of the circle through c1, c2, c3, each a
// height over the chord, h(t) = kappa L^2 t (1 - t) / (sqrt(1 - kappa^2 x^2)
// + sqrt(1 - kappa^2 L^2 / 4)), x = L (t - 1/2) (no division by the radius:
// a straight rim is kappa = 0), blended as (1 - t) h_1 + t h_2. Rim particles
// on a circle give that circle exactly, whatever their spacing and the
// registration of two disks (a Catmull-Rom cubic's normal turns away from
// the radius by up to 1.3e-3 rad on a 24-particle rim, 3.0e-3 on an
// 18-particle one: torques of 7.5e-4 and 2.0e-3 F_n R between resting 61-
// and 37-particle disks, which spun a packing's disks); neighbouring segments
// share the tangent at their common particle (the tangent of the circle
// through it and its two neighbours). The curve is not linear in the
// particles, so a node's weights are the Catmull-Rom weights corrected by
// the least change that reproduces the curve's point (sum 1, first moment
// the point: the force and its moment are those of the force at the point).
class OutlineSegment {
 public:
  OutlineSegment() = default;
  // smoothing: the curve is the rim particles' cubic B-spline instead (curve
  // bspline), whose exact weights spread each point's load over three or
  // four particles; it passes inside the particles by shrink(t), which the
  // contact adds to the surface's offset
  explicit OutlineSegment(const Vec2 c[4], bool smoothing = false) :
      origin(c[1]), smoothing(smoothing), end_shrink{0.0, 0.0}, curve_length(-1.0)
  {
    chord = {c[2].x - c[1].x, c[2].y - c[1].y};
    length = std::sqrt(dot(chord, chord));
    // outward for a counter-clockwise outline: to the right of the chord
    normal = {chord.y / length, -chord.x / length};
    kappa[0] = menger_curvature(c[0], c[1], c[2]);
    kappa[1] = menger_curvature(c[1], c[2], c[3]);
    for (int arc = 0; arc < 2; arc++) {
      // at most a half circle over the chord (kappa L / 2 is the sine of
      // the angle at the third particle: a sane rim is far below 1)
      const double limit = (1.0 - 1.0e-9) * 2.0 / length;
      kappa[arc] = std::min(std::max(kappa[arc], -limit), limit);
      end_root[arc] = std::sqrt(1.0 - 0.25 * kappa[arc] * kappa[arc] * length * length);
    }
    for (int m = 0; m < 4; m++) relative[m] = {c[m].x - origin.x, c[m].y - origin.y};
    if (smoothing) {
      // at a particle the B-spline sits (2 c_m - c_m-1 - c_m+1) / 6 inside it
      // (r (1 - cos theta) / 3 on a circle): the shrink at the segment's ends,
      // linear between them, continuous from segment to segment
      for (int end = 0; end < 2; end++) {
        const Vec2 &before = relative[end], &at = relative[end + 1], &after = relative[end + 2];
        const Vec2 tangent = {after.x - before.x, after.y - before.y};
        const double tangent_length = std::sqrt(dot(tangent, tangent));
        const Vec2 inward = {(2.0 * at.x - before.x - after.x) / 6.0,
                             (2.0 * at.y - before.y - after.y) / 6.0};
        // outward is to the right of a counter-clockwise tangent
        end_shrink[end] = tangent_length > 0.0
            ? (inward.x * tangent.y - inward.y * tangent.x) / tangent_length
            : 0.0;
      }
      // the cubic in powers of t (bspline_weights' polynomials collected),
      // so that the nearest-point search evaluates it by Horner's rule
      const Vec2 &p0 = relative[0], &p2 = relative[2], &p3 = relative[3];    // relative[1] = 0
      power[0] = {(p0.x + p2.x) / 6.0, (p0.y + p2.y) / 6.0};
      power[1] = {0.5 * (p2.x - p0.x), 0.5 * (p2.y - p0.y)};
      power[2] = {0.5 * (p0.x + p2.x), 0.5 * (p0.y + p2.y)};
      power[3] = {(-p0.x - 3.0 * p2.x + p3.x) / 6.0, (-p0.y - 3.0 * p2.y + p3.y) / 6.0};
    }
  }

  // how far the curve at t passes inside the rim particles' own outline
  // (0 for the circles)
  double shrink(double t) const
  {
    return smoothing ? (1.0 - t) * end_shrink[0] + t * end_shrink[1] : 0.0;
  }
  // its derivative in t (an overlap's slope includes it: the ends of an
  // overlapping part are found by Newton's method on the overlap)
  double shrink_slope() const { return smoothing ? end_shrink[1] - end_shrink[0] : 0.0; }

  // the point at t (0 at c1, 1 at c2), its first and second derivatives in t
  void evaluate(double t, Vec2 &point, Vec2 &first, Vec2 &second) const
  {
    if (smoothing) {
      smooth_point(t, point, first, &second);
      return;
    }
    double h[2], dh[2], ddh[2];
    for (int arc = 0; arc < 2; arc++) arc_height<true>(arc, t, h[arc], dh[arc], ddh[arc]);
    const double bend = 2.0 * (dh[1] - dh[0]) + (1.0 - t) * ddh[0] + t * ddh[1];
    place(t, h, dh, point, first);
    second = {bend * normal.x, bend * normal.y};
  }

  // the point at t and its derivative in t
  void evaluate(double t, Vec2 &point, Vec2 &first) const
  {
    if (smoothing) {
      smooth_point(t, point, first, nullptr);
      return;
    }
    double h[2], dh[2], unused;
    for (int arc = 0; arc < 2; arc++) arc_height<false>(arc, t, h[arc], dh[arc], unused);
    place(t, h, dh, point, first);
  }

  // weights of the four particles that sum to 1 and place the point:
  // sum_m beta_m c_m = point (Catmull-Rom's, plus the least-squares change
  // delta beta_m = y_m . S^-1 d with y_m = c_m - mean, S = sum y_m y_m^T and
  // d the curve's departure from the cubic)
  void weights(double t, const Vec2 &point, double beta[4]) const
  {
    if (smoothing) {    // the B-spline is linear in the particles: its own weights
      bspline_weights(t, beta);
      return;
    }
    catmull_rom_weights(t, beta);
    Vec2 mean = {0.0, 0.0}, d = {point.x - origin.x, point.y - origin.y};
    for (int m = 0; m < 4; m++) {
      mean.x += 0.25 * relative[m].x;
      mean.y += 0.25 * relative[m].y;
      d.x -= beta[m] * relative[m].x;
      d.y -= beta[m] * relative[m].y;
    }
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    Vec2 y[4];
    for (int m = 0; m < 4; m++) {
      y[m] = {relative[m].x - mean.x, relative[m].y - mean.y};
      sxx += y[m].x * y[m].x;
      sxy += y[m].x * y[m].y;
      syy += y[m].y * y[m].y;
    }
    const double determinant = sxx * syy - sxy * sxy;
    if (determinant <= 1.0e-12 * (sxx + syy) * (sxx + syy))
      return;    // collinear: the cubic is the curve
    const Vec2 mu = {(syy * d.x - sxy * d.y) / determinant, (sxx * d.y - sxy * d.x) / determinant};
    for (int m = 0; m < 4; m++) beta[m] += dot(y[m], mu);
  }

  // the fraction of the segment's line at a node of weight `parameter_weight`
  // in t where the curve's tangent is `tangent`: the line density is
  // uniform along the curve, not in t (whose speed varies by 1.5% along a
  // segment of an 18-particle rim), so that the load of a round disk does
  // not depend on its registration. The segment's length is taken as the
  // mean of its two arcs' (exact on a circle).
  double line_weight(double parameter_weight, const Vec2 &tangent) const
  {
    if (smoothing) {
      // the segment's length along the curve (3-point Gauss-Legendre of
      // |x'|), computed at its first force node (most segments the
      // nearest-point search builds never carry one)
      if (curve_length < 0.0) {
        constexpr double node = 0.7745966692414834;
        const double nodes[3] = {0.5 * (1.0 - node), 0.5, 0.5 * (1.0 + node)};
        const double gauss[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
        curve_length = 0.0;
        for (int k = 0; k < 3; k++) {
          Vec2 point, first;
          evaluate(nodes[k], point, first);
          curve_length += gauss[k] * std::sqrt(dot(first, first));
        }
      }
      return parameter_weight * std::sqrt(dot(tangent, tangent)) / curve_length;
    }
    double arcs = 0.0;
    for (int arc = 0; arc < 2; arc++) {
      const double half_angle_sine = 0.5 * kappa[arc] * length;
      arcs += std::fabs(half_angle_sine) > 1.0e-8 ? std::asin(half_angle_sine) / half_angle_sine
                                                  : 1.0;
    }
    return parameter_weight * std::sqrt(dot(tangent, tangent)) / (0.5 * arcs * length);
  }

  // the parameter of the point nearest to p of the circle of the segment's
  // mean curvature through its ends (the curve itself where the rim is a
  // circle, since t is linear in the distance along the chord): a start for
  // the nearest-point search that is exact on a circle
  double circle_parameter(const Vec2 &p) const
  {
    const double k = 0.5 * (kappa[0] + kappa[1]);
    const Vec2 r = {p.x - origin.x - 0.5 * chord.x, p.y - origin.y - 0.5 * chord.y};
    const double along = (r.x * chord.x + r.y * chord.y) / length, across = dot(r, normal);
    const double centre_cosine = std::sqrt(std::max(1.0 - 0.25 * k * k * length * length, 0.0));
    const double radial = std::sqrt(k * k * along * along +
                                    (k * across + centre_cosine) * (k * across + centre_cosine));
    return radial > 0.0 ? 0.5 + along / (length * radial) : 0.5;
  }

  // signed curvature of the circle through a, b, c (positive when the path
  // turns left, as a counter-clockwise outline does)
  static double menger_curvature(const Vec2 &a, const Vec2 &b, const Vec2 &c)
  {
    const Vec2 ab = {b.x - a.x, b.y - a.y}, bc = {c.x - b.x, c.y - b.y},
               ac = {c.x - a.x, c.y - a.y};
    const double lengths = std::sqrt(dot(ab, ab) * dot(bc, bc) * dot(ac, ac));
    return lengths > 0.0 ? 2.0 * (ab.x * bc.y - ab.y * bc.x) / lengths : 0.0;
  }

 private:
  // height of arc `arc` over the chord at t, and its derivatives in t
  // (the second only when asked)
  template <bool SECOND>
  void arc_height(int arc, double t, double &h, double &dh, double &ddh) const
  {
    const double k = kappa[arc], x = length * (t - 0.5), l2 = length * length;
    const double root = std::sqrt(std::max(1.0 - k * k * x * x, 1.0e-12));
    const double inv_root = 1.0 / root, inv_d = 1.0 / (root + end_root[arc]);
    const double g = l2 * t * (1.0 - t), dg = l2 * (1.0 - 2.0 * t);
    const double dd = -k * k * length * x * inv_root;    // of the denominator
    h = k * g * inv_d;
    dh = k * (dg - g * dd * inv_d) * inv_d;
    if (SECOND) {
      const double ddd = -k * k * l2 * inv_root * inv_root * inv_root;
      ddh = k *
          (-2.0 * l2 - 2.0 * dg * dd * inv_d - g * ddd * inv_d +
           2.0 * g * dd * dd * inv_d * inv_d) *
          inv_d;
    }
  }

  void smooth_point(double t, Vec2 &point, Vec2 &first, Vec2 *second) const
  {
    const Vec2 &a0 = power[0], &a1 = power[1], &a2 = power[2], &a3 = power[3];
    point = {origin.x + a0.x + t * (a1.x + t * (a2.x + t * a3.x)),
             origin.y + a0.y + t * (a1.y + t * (a2.y + t * a3.y))};
    first = {a1.x + t * (2.0 * a2.x + 3.0 * t * a3.x), a1.y + t * (2.0 * a2.y + 3.0 * t * a3.y)};
    if (second) *second = {2.0 * a2.x + 6.0 * t * a3.x, 2.0 * a2.y + 6.0 * t * a3.y};
  }

  void place(double t, const double h[2], const double dh[2], Vec2 &point, Vec2 &first) const
  {
    const double height = (1.0 - t) * h[0] + t * h[1];
    const double slope = h[1] - h[0] + (1.0 - t) * dh[0] + t * dh[1];
    point = {origin.x + t * chord.x + height * normal.x,
             origin.y + t * chord.y + height * normal.y};
    first = {chord.x + slope * normal.x, chord.y + slope * normal.y};
  }

  // no initialisers: OutlineChain holds an array of segments that it builds
  // only when asked for, so that default construction costs nothing
  Vec2 origin, chord, normal, relative[4];
  double length, kappa[2], end_root[2];
  bool smoothing;
  double end_shrink[2];
  Vec2 power[4];                  // the B-spline in powers of t, relative to origin
  mutable double curve_length;    // its length, once a node asks (line_weight)
};

// the point of the outline through c[0..3] at t, its derivative in t and
// the weights of the four particles
struct CurveSample {
  Vec2 point, tangent;
  double beta[4];
};

inline CurveSample outline_sample(const OutlineSegment &segment, double t)
{
  CurveSample sample;
  segment.evaluate(t, sample.point, sample.tangent);
  segment.weights(t, sample.point, sample.beta);
  return sample;
}

// the parameter u of the point of the outline segment (between c[1] and
// c[2]) nearest to p: Newton on (q(u) - p) . q'(u) = 0 from the nearest
// point of the segment's circle (circle_parameter) until a step below 1e-7
// (a fixed number of iterations would make the result depend on where it
// started); may leave [0, 1] when the nearest point lies on a neighbouring
// segment
inline double nearest_curve_parameter(const Vec2 &p, const OutlineSegment &segment)
{
  double u = segment.circle_parameter(p);
  for (int iteration = 0; iteration < 8; iteration++) {
    Vec2 q, dq, ddq;
    segment.evaluate(u, q, dq, ddq);
    q = {q.x - p.x, q.y - p.y};
    const double curvature_term = dot(dq, dq) + dot(q, ddq);
    if (curvature_term <= 0.0) break;    // beyond the centre of curvature: keep the estimate
    const double step = dot(q, dq) / curvature_term;
    u -= step;
    // quadratic convergence: after a step below 1e-7 the error left is of
    // the order of its square, at round-off
    if (std::fabs(step) < 1.0e-7) break;
  }
  return u;
}

// A disk's rim particles in the order of its outline (counter-clockwise),
// with the outline segments between them built when first asked for (the
// nearest-point search asks for the same few many times per step); at
// most OUTLINE_MAX_CHAIN particles (fix sphgran/contact stops with an ERROR
// before it builds a longer chain)
constexpr int OUTLINE_MAX_CHAIN = 32;

class OutlineChain {
 public:
  OutlineChain(const Vec2 *points, int count, bool smoothing = false) :
      x(points), length(count), smoothing(smoothing)
  {
    for (int k = 0; k < count; k++) built[k] = false;
  }
  // the segment between particles first + 1 and first + 2
  const OutlineSegment &segment(int first) const
  {
    if (!built[first]) {
      segments[first] = OutlineSegment(x + first, smoothing);
      built[first] = true;
    }
    return segments[first];
  }
  const Vec2 *const x;
  const int length;
  const bool smoothing;

 private:
  mutable OutlineSegment segments[OUTLINE_MAX_CHAIN];
  mutable bool built[OUTLINE_MAX_CHAIN];
};

// the nearest chain particle of each of N points, in one pass over the chain
template <int N>
void nearest_chain_particles(const Vec2 *points, const Vec2 *chain, int length, int nearest[N])
{
  double nearest_sq[N];
  for (int n = 0; n < N; n++) {
    nearest[n] = 0;
    nearest_sq[n] = std::numeric_limits<double>::max();
  }
  for (int k = 0; k < length; k++)
    for (int n = 0; n < N; n++) {
      const double dx = chain[k].x - points[n].x, dy = chain[k].y - points[n].y;
      if (dx * dx + dy * dy < nearest_sq[n]) {
        nearest_sq[n] = dx * dx + dy * dy;
        nearest[n] = k;
      }
    }
}

// The point of a chain's curve nearest to p. The chain is a disk's rim
// particles in the order of its outline (counter-clockwise, length >= 4);
// its curve is the outline through them (OutlineSegment). first (in/out) picks the
// chain segment (first + 1, first + 2): on entry a guess (< 0: the side of
// the nearest chain particle on which p lies), on return the one used. q
// and its weights beta on chain[first..first + 3] (with_weights); outward the unit vector
// along the line from q to p that points out of the disk (the disk's
// outward normal at q where q is p's foot); signed_distance of p along it
// (negative inside). False where the nearest point lies beyond the chain.
struct ChainPoint {
  Vec2 q, outward, tangent;    // tangent: the curve's derivative in u at q
  double beta[4];
  double signed_distance = 0.0,
         u = -1.0;    // u: q's parameter on its segment (first + 1, first + 2)
  int first = -1;
};

inline bool nearest_on_chain(const Vec2 &p, const OutlineChain &outline, ChainPoint &out,
                             bool with_weights = true)
{
  const Vec2 *chain = outline.x;
  const int length = outline.length;
  int first = out.first;
  if (first < 0) {
    int nearest;
    nearest_chain_particles<1>(&p, chain, length, &nearest);
    const Vec2 &ahead = chain[std::min(nearest + 1, length - 1)],
               &behind = chain[std::max(nearest - 1, 0)];
    const double side = (p.x - chain[nearest].x) * (ahead.x - behind.x) +
        (p.y - chain[nearest].y) * (ahead.y - behind.y);
    first = side >= 0.0 ? nearest - 1 : nearest - 2;
  }
  if (first < 0 || first + 3 >= length) return false;
  // on to a neighbouring segment while the nearest point lies beyond this
  // one's ends, but not back to the one just left: there the nearest point
  // is the particle they share (u, clamped, always belongs to `first`)
  double u = nearest_curve_parameter(p, outline.segment(first));
  for (int shift = 0, previous = -1; shift < 2; shift++) {
    const int next = u < 0.0 && first > 0 ? first - 1
        : u > 1.0 && first + 4 < length   ? first + 1
                                          : first;
    if (next == first || next == previous) break;
    previous = first;
    first = next;
    u = nearest_curve_parameter(p, outline.segment(first));
  }
  const OutlineSegment &segment = outline.segment(first);
  out.u = std::min(std::max(u, 0.0), 1.0);
  Vec2 &tangent = out.tangent;
  segment.evaluate(out.u, out.q, tangent);
  if (with_weights) segment.weights(out.u, out.q, out.beta);
  out.first = first;
  // the line through q and p (a force along it exerts no couple); the
  // tangent only says which way is out (the curve runs counter-clockwise)
  const Vec2 r = {p.x - out.q.x, p.y - out.q.y};
  const double distance = std::sqrt(dot(r, r));
  const double tangent_length = std::sqrt(dot(tangent, tangent));
  out.signed_distance = r.x * tangent.y - r.y * tangent.x >= 0.0 ? distance : -distance;
  if (distance > 1.0e-12 * tangent_length)
    out.outward = {r.x / out.signed_distance, r.y / out.signed_distance};
  else
    out.outward = {tangent.y / tangent_length, -tangent.x / tangent_length};
  return true;
}

// Gauss-Legendre nodes t and weights w (summing to the length of the parts)
// on the parts of [0, 1] where overlap(t) > 0; overlap(t, slope) returns the
// overlap and sets its derivative in t. The overlap of one segment with a
// smooth outline is close to a parabola in t: it is sampled at t = 0, 1/2
// and 1, the parabola's roots in [0, 1] are refined by Newton's method on
// overlap itself, to convergence (so that the ends, and the forces, vary
// smoothly with the positions), and each part gets 3 nodes (exact for a
// traction polynomial of degree 5 in t). A part narrower than the parabola
// shows is not seen: in practice an overlap below 0.004 d (61-particle
// disks). Nothing where both ends lie farther out than `reject` (the
// caller's bound on how much the middle of a segment can overlap beyond its
// ends). Returns the number of nodes (at most OUTLINE_MAX_NODES).
constexpr int OUTLINE_MAX_NODES = 6;

template <class Overlap>
int penetrating_nodes(Overlap &&overlap, double reject, double t[], double w[])
{
  double slope;
  const double start = overlap(0.0, slope), finish = overlap(1.0, slope);
  if (std::max(start, finish) < -reject) return 0;
  const double middle = overlap(0.5, slope);
  // the parabola through the samples, q(t) = start + b t + c t^2
  const double c = 2.0 * (start + finish - 2.0 * middle), b = finish - start - c;
  if (std::max({start, middle, finish}) <= 0.0) {
    // its top may still rise above 0 between the samples
    if (c >= 0.0) return 0;
    const double top_t = -0.5 * b / c;
    if (top_t <= 0.0 || top_t >= 1.0 || start + b * top_t + c * top_t * top_t <= 0.0) return 0;
  }
  double roots[2];
  int nroots = 0;
  if (std::fabs(c) < 1.0e-12 * (std::fabs(b) + std::fabs(start) + 1e-300)) {
    if (b != 0.0) roots[nroots++] = -start / b;
  } else {
    const double discriminant = b * b - 4.0 * c * start;
    if (discriminant > 0.0) {
      const double root = std::sqrt(discriminant);
      roots[0] = std::min((-b - root) / (2.0 * c), (-b + root) / (2.0 * c));
      roots[1] = std::max((-b - root) / (2.0 * c), (-b + root) / (2.0 * c));
      nroots = 2;
    }
  }
  // the ends of the parts: 0, 1 and the refined roots in between
  double ends[4];
  int nends = 0;
  ends[nends++] = 0.0;
  for (int k = 0; k < nroots; k++) {
    if (roots[k] <= 0.0 || roots[k] >= 1.0) continue;
    double root = roots[k];
    for (int step = 0; step < 8; step++) {
      const double value = overlap(root, slope);
      if (slope == 0.0) break;
      const double next = std::min(std::max(root - value / slope, 0.0), 1.0);
      const double change = std::fabs(next - root);
      root = next;
      // quadratic convergence: after a change below 1e-6 the root is within
      // about 1e-12, and the integral's error is quadratic in it (the
      // overlap vanishes at the root)
      if (change < 1.0e-6) break;
    }
    ends[nends++] = root;
  }
  ends[nends++] = 1.0;
  constexpr double GAUSS_OFFSET = 0.3872983346207417;    // sqrt(3/5) / 2
  int count = 0;
  for (int k = 0; k + 1 < nends && count < OUTLINE_MAX_NODES; k++) {
    const double a = ends[k], z = ends[k + 1];
    if (z <= a) continue;
    const double centre = 0.5 * (a + z), length = z - a;
    // a part overlaps where the parabola is positive in it
    if (start + b * centre + c * centre * centre <= 0.0) continue;
    t[count] = centre - GAUSS_OFFSET * length;
    t[count + 1] = centre;
    t[count + 2] = centre + GAUSS_OFFSET * length;
    w[count] = w[count + 2] = length * (5.0 / 18.0);
    w[count + 1] = length * (8.0 / 18.0);
    count += 3;
  }
  return count;
}

}    // namespace SPHGRAN

#endif
