/* -*- c++ -*- ----------------------------------------------------------
   USER-SPHGRAN: SPH disks for granular packings (2D).
   The penalty contact law of Tayeb, Mao & Zhang, IMECE2016-67553, after
   Seo & Min (2006): detection (Eq. 40), average normal (Eq. 41),
   penetration and its rate (Eq. 42), penalty parameters (Eq. 36) and the
   contact traction (Eq. 43). One law for disk-disk and disk-wall contact.
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_CONTACT_H
#define LMP_SPHGRAN_CONTACT_H

#include <cmath>

namespace SPHGRAN {

struct Vec2 {
  double x, y;
};

inline double dot(const Vec2 &a, const Vec2 &b) { return a.x * b.x + a.y * b.y; }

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

}    // namespace SPHGRAN

#endif
