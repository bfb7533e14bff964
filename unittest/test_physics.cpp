// Unit tests of the pure physics pieces: kernel (Eq. 10), EOS (Eq. 27-32),
// Jaumann rate (Eq. 5-6), artificial viscosity (Eq. 12-13) and artificial
// stress (Eq. 18-25). No LAMMPS instance is involved.

#include "lead_material.h"
#include "sphgran_contact.h"
#include "sphgran_coordination.h"
#include "sphgran_elastic.h"
#include "sphgran_kernel.h"
#include "sphgran_material.h"
#include "sphgran_order.h"
#include "sphgran_protocol.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace SPHGRAN;

namespace {

Material lead()
{
    return lead_material();
}

// sums of a square lattice of spacing dp around the origin, for h = 1.5 dp
struct LatticeSums {
    double w  = 0.0;                        // sum V W
    double gx = 0.0, gy = 0.0;              // sum V grad W
    double bxx = 0.0, bxy = 0.0, byy = 0.0; // sum V (x_j - x_i) (x) grad_i W
};

LatticeSums lattice_sums(const CubicSpline2D &kernel, double dp)
{
    LatticeSums s;
    const double volume = dp * dp;
    for (int a = -8; a <= 8; a++)
        for (int b = -8; b <= 8; b++) {
            // x_i at the origin, x_j = (a, b) dp; dx = x_i - x_j
            const double dx = -a * dp, dy = -b * dp;
            const double r = std::sqrt(dx * dx + dy * dy);
            double w, dw_over_r;
            kernel.evaluate(r, w, dw_over_r);
            s.w += volume * w;
            if (r == 0.0) continue;
            s.gx += volume * dw_over_r * dx;
            s.gy += volume * dw_over_r * dy;
            s.bxx += volume * (-dx) * dw_over_r * dx;
            s.bxy += volume * (-dx) * dw_over_r * dy;
            s.byy += volume * (-dy) * dw_over_r * dy;
        }
    return s;
}

} // namespace

TEST(Kernel, IntegratesToOneOverThePlane)
{
    // integral of W over its support by polar quadrature
    const CubicSpline2D kernel(1.0e-3);
    const int n     = 20000;
    const double dr = kernel.support() / n;
    double integral = 0.0;
    for (int k = 0; k < n; k++) {
        const double r = (k + 0.5) * dr;
        integral += 2.0 * M_PI * r * kernel.value(r) * dr;
    }
    EXPECT_NEAR(integral, 1.0, 1e-6);
    EXPECT_EQ(kernel.value(kernel.support()), 0.0);
    EXPECT_EQ(kernel.derivative(2.5e-3), 0.0);
}

TEST(Kernel, LatticeNormalisationAndGradient)
{
    // On a square lattice the particle sums are quadratures of the kernel
    // integrals: partition of unity and the identity first moment hold to
    // better than 1% at the paper's h = 1.5 dp (0.34% and 0.67%), and to
    // 0.02% at h = 3 dp; the odd moments vanish by symmetry.
    const double dp = 1.0e-3;
    for (double ratio : {1.5, 3.0}) {
        const CubicSpline2D kernel(ratio * dp);
        const LatticeSums s    = lattice_sums(kernel, dp);
        const double tolerance = ratio == 1.5 ? 1e-2 : 2e-4;
        EXPECT_NEAR(s.w, 1.0, tolerance) << "h / dp = " << ratio;
        EXPECT_NEAR(s.bxx, 1.0, tolerance) << "h / dp = " << ratio;
        EXPECT_NEAR(s.byy, 1.0, tolerance) << "h / dp = " << ratio;
        EXPECT_NEAR(s.gx, 0.0, 1e-12);
        EXPECT_NEAR(s.gy, 0.0, 1e-12);
        EXPECT_NEAR(s.bxy, 0.0, 1e-12);
    }
}

TEST(Kernel, DerivativeMatchesFiniteDifference)
{
    const CubicSpline2D kernel(1.0);
    for (double r : {0.1, 0.5, 0.99, 1.01, 1.5, 1.9}) {
        const double eps = 1e-6;
        const double fd  = (kernel.value(r + eps) - kernel.value(r - eps)) / (2 * eps);
        EXPECT_NEAR(kernel.derivative(r), fd, 1e-7) << "r = " << r;
        double w, dw_over_r;
        kernel.evaluate(r, w, dw_over_r);
        EXPECT_DOUBLE_EQ(w, kernel.value(r));
        EXPECT_NEAR(dw_over_r * r, kernel.derivative(r), 1e-14);
    }
}

TEST(Kernel, PairLoopMatchesSingleEvaluation)
{
    // the vectorised loop with a different kernel per pair, over an odd count
    // (a vector remainder), against evaluate() and the support's edges
    const CubicSpline2D narrow(1.0), wide(1.5);
    const int n = 15;
    std::vector<double> r_squared(n), inv_h(n), alpha_d(n), w(n), dw_over_r(n);
    for (int p = 0; p < n; p++) {
        const CubicSpline2D &kernel = p % 2 ? wide : narrow;
        const double r = 0.05 + 0.2 * p; // 0.05 .. 2.85: inside and beyond both supports
        r_squared[p]   = r * r;
        inv_h[p]       = kernel.inv_h;
        alpha_d[p]     = kernel.alpha_d;
    }
    evaluate_pairs(n, r_squared.data(), inv_h.data(), alpha_d.data(), w.data(), dw_over_r.data());
    for (int p = 0; p < n; p++) {
        const CubicSpline2D &kernel = p % 2 ? wide : narrow;
        double w1, dw1;
        kernel.evaluate(std::sqrt(r_squared[p]), w1, dw1);
        EXPECT_EQ(w[p], w1) << "pair " << p;
        EXPECT_EQ(dw_over_r[p], dw1) << "pair " << p;
        if (std::sqrt(r_squared[p]) >= kernel.support()) {
            EXPECT_EQ(w[p], 0.0);
            EXPECT_EQ(dw_over_r[p], 0.0);
        }
    }
    EXPECT_EQ(positive_part(-2.5), 0.0);
    EXPECT_EQ(positive_part(2.5), 2.5);
}

TEST(EquationOfState, ReferenceStateAndCoefficients)
{
    const Material m = lead();
    const MieGrueneisen eos(m);
    EXPECT_DOUBLE_EQ(m.a0(), 11340.0 * 1190.0 * 1190.0); // 16.06 GPa
    EXPECT_DOUBLE_EQ(m.b0(), m.a0() * 2.6);
    EXPECT_DOUBLE_EQ(m.c0_coeff(), m.a0() * (1.6 + 3 * 0.64));
    // zero to the rounding of eta = rho (1 / rho0) - 1, a unit in the last
    // place of 1 at most (g++ 12 gives 0, clang++ 14 a0 x 6.7e-17)
    EXPECT_NEAR(eos.pressure(m.rho0, 0.0), 0.0, m.a0() * std::numeric_limits<double>::epsilon());
    EXPECT_NEAR(std::sqrt(eos.sound_speed_squared(m.rho0, 0.0)), 1190.0, 1e-9);
}

TEST(EquationOfState, HandComputedCompressionAndTension)
{
    const Material m = lead();
    const MieGrueneisen eos(m);
    const double a0 = 11340.0 * 1190.0 * 1190.0;
    // compression: eta = 0.01, e = 100 J/kg
    {
        const double eta = 0.01, rho = 11340.0 * 1.01, e = 100.0;
        const double ph       = a0 * eta + 2.6 * a0 * eta * eta + 3.52 * a0 * eta * eta * eta;
        const double expected = (1.0 - 0.5 * 2.0 * eta) * ph + 2.0 * rho * e;
        EXPECT_NEAR(eos.pressure(rho, e), expected, 1e-6 * std::fabs(expected));
        EXPECT_NEAR(eos.pressure(rho, e), 1.65460e8, 1e4); // 0.165 GPa
    }
    // tension: eta = -0.01, the Hugoniot is linear (Eq. 29)
    {
        const double eta = -0.01, rho = 11340.0 * 0.99;
        const double expected = (1.0 + 0.5 * 2.0 * 0.01) * a0 * eta;
        EXPECT_NEAR(eos.pressure(rho, 0.0), expected, 1e-6 * std::fabs(expected));
        EXPECT_LT(eos.pressure(rho, 0.0), 0.0);
    }
    // sound speed by finite difference of p(rho) along an isentrope de = p / rho^2 drho
    {
        const double rho = 11340.0 * 1.02, e = 50.0, d = 1e-3;
        const double p  = eos.pressure(rho, e);
        const double fd = (eos.pressure(rho + d, e + p / (rho * rho) * d) -
                           eos.pressure(rho - d, e - p / (rho * rho) * d)) /
                          (2 * d);
        EXPECT_NEAR(eos.sound_speed_squared(rho, e), fd, 1e-6 * fd);
        // the pair style's call gives both at once: its pressure is pressure()'s,
        // its sound speed the isentrope's
        double p_state, c2_state;
        eos.state(rho, e, p_state, c2_state);
        EXPECT_EQ(p_state, p);
        EXPECT_NEAR(c2_state, fd, 1e-6 * fd);
    }
}

TEST(Jaumann, PureShearAndVolumetricStrainRate)
{
    const double G = 5.6e9;
    Tensor2 L;
    L << 0.0, 1.0, 1.0, 0.0; // pure shear, no spin
    Tensor2 rate = jaumann_stress_rate(Tensor2::Zero(), L, G);
    EXPECT_DOUBLE_EQ(rate(0, 1), 2.0 * G);
    EXPECT_DOUBLE_EQ(rate(0, 0), 0.0);
    L << 1.0, 0.0, 0.0, 1.0; // areal expansion: deviatoric part of plane strain
    rate = jaumann_stress_rate(Tensor2::Zero(), L, G);
    EXPECT_NEAR(rate(0, 0), 2.0 * G * (1.0 - 2.0 / 3.0), 1e-3);
    EXPECT_NEAR(rate(1, 1), 2.0 * G / 3.0, 1e-3);
}

TEST(Jaumann, RigidSpinRotatesAStressedState)
{
    // with L = W (rigid spin omega), s evolves as the rotated tensor R s R^T
    const double omega = 3.0;
    Tensor2 W;
    W << 0.0, -omega, omega, 0.0;
    Tensor2 s;
    s << 2.0, 0.5, 0.5, -1.0;
    const Tensor2 rate     = jaumann_stress_rate(s, W, 5.6e9);
    const Tensor2 expected = W * s - s * W; // d/dt (R s R^T) at t = 0
    EXPECT_NEAR((rate - expected).norm(), 0.0, 1e-12);
    EXPECT_NEAR(rate.trace(), 0.0, 1e-12);
    EXPECT_NEAR(rate(0, 1), rate(1, 0), 1e-12);
}

TEST(ArtificialViscosity, OnlyOnApproach)
{
    EXPECT_EQ(artificial_viscosity(1.0, 1.0, 1.0, 1000.0, 1000.0, 1.0, 1.0), 0.0);
    const double h = 1e-3, r2 = 1e-6, vx = -1e-3; // approaching at 1 m/s over 1 mm
    const double mu       = h * vx / (r2 + 0.01 * h * h);
    const double expected = (-1.0 * 1190.0 * mu + 1.0 * mu * mu) / 11340.0;
    EXPECT_NEAR(artificial_viscosity(vx, r2, h, 1190.0, 11340.0, 1.0, 1.0), expected,
                1e-14 * expected);

    // the loop over staged pairs gives the same, receding pairs included
    const std::vector<double> v_dot_x = {vx, -vx, 0.0, 2 * vx, 0.5 * vx};
    const int n                       = (int)v_dot_x.size();
    const std::vector<double> rsq(n, r2), hs(n, h), sound(n, 1190.0), density(n, 11340.0);
    std::vector<double> viscosity(n);
    artificial_viscosity_pairs(n, v_dot_x.data(), rsq.data(), hs.data(), sound.data(),
                               density.data(), 1.0, 1.0, viscosity.data());
    // approaching pairs by Eq. 12-13 written out, receding and still ones 0
    for (int p : {0, 3, 4}) {
        const double mu_p = h * v_dot_x[p] / (r2 + 0.01 * h * h);
        const double pi_p = (-1190.0 * mu_p + mu_p * mu_p) / 11340.0;
        EXPECT_NEAR(viscosity[p], pi_p, 1e-14 * pi_p) << p;
        EXPECT_GT(viscosity[p], 0.0) << p;
    }
    EXPECT_EQ(viscosity[1], 0.0);
    EXPECT_EQ(viscosity[2], 0.0);
}

TEST(ArtificialStress, TensionOnlyInThePrincipalFrame)
{
    const double rho = 1000.0, eps = 0.3;
    Tensor2 sigma;
    sigma << -1e6, 0.0, 0.0, -2e6; // compression: no artificial stress
    EXPECT_EQ(artificial_stress(sigma, rho, eps).norm(), 0.0);

    sigma << 1e6, 0.0, 0.0, -2e6; // tension along x only
    Tensor2 r = artificial_stress(sigma, rho, eps);
    EXPECT_NEAR(r(0, 0), -eps * 1e6 / (rho * rho), 1e-12);
    EXPECT_NEAR(r(1, 1), 0.0, 1e-12);
    EXPECT_NEAR(r(0, 1), 0.0, 1e-12);

    // the same state rotated by 30 degrees gives the rotated R
    const double a = M_PI / 6.0;
    Eigen::Matrix2d rot;
    rot << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    const Tensor2 rotated = artificial_stress(rot * sigma * rot.transpose(), rho, eps);
    EXPECT_NEAR((rotated - rot * r * rot.transpose()).norm(), 0.0, 1e-12);

    // pure shear: one principal tension, one compression
    sigma << 0.0, 1e6, 1e6, 0.0;
    r = artificial_stress(sigma, rho, eps);
    EXPECT_NEAR(r(0, 0), -0.5 * eps * 1e6 / (rho * rho), 1e-12);
    EXPECT_NEAR(r(1, 1), -0.5 * eps * 1e6 / (rho * rho), 1e-12);
    EXPECT_NEAR(r(0, 1), -0.5 * eps * 1e6 / (rho * rho), 1e-12);
}

// sigma : L of sigma = s - p I: a rotation (antisymmetric L) does no work on a
// symmetric stress, a compression at rate eps does 2 p eps (plane strain,
// per unit volume), and the deviatoric stress works on the symmetric part
TEST(StressPower, RotationDoesNoWork)
{
    Tensor2 s, rotation, compression, shear;
    s << 3.0e6, 1.0e6, 1.0e6, -2.0e6;
    rotation << 0.0, -5.0, 5.0, 0.0;
    compression << -2.0, 0.0, 0.0, -2.0;
    shear << 0.0, 4.0, 0.0, 0.0; // simple shear: strain rate 2 off the diagonal
    EXPECT_NEAR(stress_power(7.0e6, s, rotation), 0.0, 1e-6);
    EXPECT_NEAR(stress_power(7.0e6, Tensor2::Zero(), compression), 2.0 * 7.0e6 * 2.0, 1e-6);
    EXPECT_NEAR(stress_power(0.0, s, shear), 1.0e6 * 4.0, 1e-6);
}

TEST(SignalSpeed, PlaneStrainPWave)
{
    // lead: c^2 + 4 G / (3 rho) -> 1440 m/s
    const double c = signal_speed(1190.0 * 1190.0, 5.6e9, 11340.0);
    EXPECT_NEAR(c, std::sqrt(1190.0 * 1190.0 + 4.0 * 5.6e9 / (3.0 * 11340.0)), 1e-9);
    EXPECT_NEAR(c, 1440.6, 0.5);
}

// total Lagrangian pieces: F - dt/2 Fdot is F at the step's middle when
// the positions move linearly over the step, so L F_mid = Fdot; a rigid
// rotation's L is then skew to second order in the step
TEST(TotalLagrangian, MidstepVelocityGradient)
{
    Tensor2 start, rate;
    start << 1.01, 0.02, -0.03, 0.98;
    rate << 0.5, -3.0, 2.0, -0.4;
    const double dt   = 1e-3;
    const Tensor2 end = start + dt * rate;
    const Tensor2 l   = midstep_velocity_gradient(end, rate, dt);
    EXPECT_LT((l * (start + 0.5 * dt * rate) - rate).norm(), 1e-12);
    // a rotation at omega = 2 over one step: symmetric part O(omega^3 dt^2)
    const double omega = 2.0, a0 = 0.3, a1 = a0 + omega * dt;
    Tensor2 r0, r1;
    r0 << std::cos(a0), -std::sin(a0), std::sin(a0), std::cos(a0);
    r1 << std::cos(a1), -std::sin(a1), std::sin(a1), std::cos(a1);
    const Tensor2 spin = midstep_velocity_gradient(r1, (r1 - r0) / dt, dt);
    EXPECT_LT((spin + spin.transpose()).norm(), 1e-6);
    EXPECT_NEAR(spin(1, 0), omega, 1e-6);
}

// P B0^-1 with P = J sigma F^-T: P F^T = J sigma, symmetric (no couple),
// and sigma itself for F = I
TEST(TotalLagrangian, FirstPiolaTermIsCoupleFree)
{
    Tensor2 sigma, f, b0;
    sigma << 3.0e6, 1.0e6, 1.0e6, -2.0e6;
    f << 1.02, 0.3, -0.1, 0.97;
    b0 << 1.1, 0.05, 0.05, 0.9;
    const Tensor2 term = first_piola_term(sigma, f, b0.inverse());
    const Tensor2 p    = term * b0;
    const Tensor2 pft  = p * f.transpose();
    EXPECT_LT((pft - pft.transpose()).norm(), 1e-9 * sigma.norm());
    EXPECT_LT((pft - f.determinant() * sigma).norm(), 1e-9 * sigma.norm());
    EXPECT_LT((first_piola_term(sigma, Tensor2::Identity(), Tensor2::Identity()) - sigma).norm(),
              1e-9 * sigma.norm());
}

// the quadratic fit: over an irregular one-sided neighbourhood (a particle
// on a free face) the weights give the exact gradient of a quadratic field;
// neighbours on one line fall back to the linear fit (exact along the line)
TEST(TotalLagrangian, QuadraticFitIsExactForQuadraticFields)
{
    const double h = 1.0;
    const CubicSpline2D kernel(h);
    std::vector<std::pair<double, double>> neighbours;
    for (int a = -2; a <= 2; a++)
        for (int b = -2; b <= 0; b++)
            if ((a || b) && a * a + b * b < 6)
                neighbours.push_back({0.7 * a + 0.05 * b * b, 0.7 * b + 0.03 * a});
    auto gradient_of = [&](auto field, const double *rows) {
        double gx = 0.0, gy = 0.0;
        for (auto [dx, dy] : neighbours) {
            double cx, cy;
            quadratic_gradient_weight(rows, dx / h, dy / h, kernel.value(std::hypot(dx, dy)) / h,
                                      cx, cy);
            const double df = field(dx, dy) - field(0.0, 0.0);
            gx += df * cx; // unit volumes
            gy += df * cy;
        }
        return std::make_pair(gx, gy);
    };
    double moments[QUADRATIC_MOMENTS] = {0.0}, rows[QUADRATIC_FIT];
    for (auto [dx, dy] : neighbours)
        add_quadratic_moments(moments, quadratic_basis(dx / h, dy / h),
                              kernel.value(std::hypot(dx, dy)));
    quadratic_fit_rows(moments, rows);
    // f = 1 + 2x - 3y + 0.5 x^2 - 1.5 x y + 2 y^2: grad at the origin (2, -3)
    auto quadratic = [](double x, double y) {
        return 1.0 + 2.0 * x - 3.0 * y + 0.5 * x * x - 1.5 * x * y + 2.0 * y * y;
    };
    const auto [gx, gy] = gradient_of(quadratic, rows);
    EXPECT_NEAR(gx, 2.0, 1e-12);
    EXPECT_NEAR(gy, -3.0, 1e-12);

    // collinear neighbours: M is singular, the linear fit along x remains
    neighbours                     = {{-1.0, 0.0}, {-0.5, 0.0}, {0.6, 0.0}, {1.2, 0.0}};
    double line[QUADRATIC_MOMENTS] = {0.0};
    for (auto [dx, dy] : neighbours)
        add_quadratic_moments(line, quadratic_basis(dx / h, dy / h),
                              kernel.value(std::hypot(dx, dy)));
    quadratic_fit_rows(line, rows);
    for (int c = 2; c < QUADRATIC_BASIS; c++)
        EXPECT_EQ(rows[c], 0.0);
    const auto [lx, ly] = gradient_of(
        [](double x, double) {
            return 4.0 * x;
        },
        rows);
    EXPECT_NEAR(lx, 4.0, 1e-12);
    EXPECT_EQ(ly, 0.0);
}

// ---- contact law (Eq. 36, 40-43) and the cyclic protocol ----

TEST(ContactLaw, DetectionDistanceAndPenaltyParameters)
{
    EXPECT_NEAR(contact_distance(1.0, 1.0), std::sqrt(0.25 + 1.0), 1e-15); // Eq. 40
    const PenaltyParameters p = penalty_parameters(11340, 1190, 16e9, 11340, 1190, 16e9, 6.7e-4);
    EXPECT_NEAR(p.rate, 0.5 * 11340 * 1190, 1e-6); // Eq. 36, equal impedances
    EXPECT_NEAR(p.stiffness, 8e9 / 6.7e-4, 1e-3 * 8e9 / 6.7e-4);
    const PenaltyParameters rigid = rigid_penalty_parameters(11340, 1190, 16e9, 6.7e-4);
    EXPECT_DOUBLE_EQ(rigid.rate, 11340.0 * 1190.0);
    EXPECT_DOUBLE_EQ(rigid.stiffness, 16e9 / 6.7e-4);
}

// The contact model both contact fixes share, against hand-computed values:
// lead on lead (rho 11340, c 1190, E 16 GPa, d 1 mm), and lead on a steel-like
// surface point (rho 7850, c 4500, E 200 GPa, d 2 mm)
TEST(ContactLaw, ContactModelWeighsTheTraction)
{
    const SurfaceMaterial lead  = {11340.0, 1190.0, 1e-6, 16e9, 1e-3, 1};
    const SurfaceMaterial steel = {7850.0, 4500.0, 4e-6, 200e9, 2e-3, 2};
    // lambda_1 = 11340 * 1190 / 2 = 6,747,300 N s/m^3, lambda_2 = 8e9 / 1e-3
    EXPECT_NEAR(ContactModel::traction(lead, lead, 1e-5, 0.1), 674730.0 + 8e7, 1e-6);
    // lambda_1 = 13,494,600 * 35,325,000 / 48,819,600; lambda_2 = (16e9 * 200e9 / 216e9) / 1.5e-3
    EXPECT_NEAR(ContactModel::traction(lead, steel, 1e-5, 0.1),
                0.1 * 13494600.0 * 35325000.0 / 48819600.0 + 1e-5 * 16e9 * 200e9 / 216e9 / 1.5e-3,
                1e-6);
    EXPECT_NEAR(ContactModel::rigid_traction(lead, 1e-5, 0.1), 1349460.0 + 1.6e8, 1e-6);
    // repulsive only, and nothing without penetration
    EXPECT_EQ(ContactModel::traction(lead, lead, 1e-5, -1e3), 0.0);
    EXPECT_EQ(ContactModel::rigid_traction(lead, -1e-5, 1.0), 0.0);

    ContactModel model;
    model.area_factor = 0.5;
    // (A_i V_j + A_j V_i) / 2 W = 0.5 (0.5e-3 * 4e-6 + 1e-3 * 1e-6) * 1000
    EXPECT_NEAR(model.pair_weight(lead, steel, 1000.0), 1.5e-6, 1e-20);
    // the outline law: share * A_i * node weight * V_i * W(d) * traction
    EXPECT_NEAR(model.outline_node_push(2e8, lead, 0.25, 1000.0, 0.5),
                0.5 * 0.5e-3 * 0.25 * 1e-6 * 1000.0 * 2e8, 1e-15);
    // the colour law: share * A_i * V_i * W(d) * traction / slope
    const ColourReference ref = {0.24, 2000.0, 1e-3};
    EXPECT_NEAR(model.colour_coefficient(2e8, lead, 1000.0, 0.5, ref),
                0.5 * 0.5e-3 * 1e-6 * 1000.0 * 2e8 / 2000.0, 1e-18);
    EXPECT_FALSE(model.on_segments());
    model.rim_points = 2;
    EXPECT_TRUE(model.on_segments());
    model.law = ContactModel::CENTRAL;
    EXPECT_FALSE(model.on_segments());
    model.law = ContactModel::OUTLINE;
    EXPECT_TRUE(model.on_segments());
}

TEST(ContactLaw, AverageNormalOnFlatCurvedAndCornerContacts)
{
    const double cos_c = std::cos(70.0 * M_PI / 180.0);
    Vec2 n;
    // flat: opposite normals, j straight ahead: n_av = n_i
    ASSERT_TRUE(average_normal({1, 0}, {-1, 0}, {0.9, 0.0}, cos_c, n));
    EXPECT_NEAR(n.x, 1.0, 1e-15);
    EXPECT_NEAR(n.y, 0.0, 1e-15);
    // curved: normals 20 degrees apart, below the critical angle: the candidate
    // with the largest projection of r_ij (least penetration)
    const double a = 20.0 * M_PI / 180.0;
    const Vec2 ni = {1, 0}, nj = {-std::cos(a), -std::sin(a)};
    const Vec2 r = {0.9, 0.2};
    ASSERT_TRUE(average_normal(ni, nj, r, cos_c, n));
    const double best =
        std::max({dot(r, ni), dot(r, {-nj.x, -nj.y}), dot(r, {std::cos(a / 2), std::sin(a / 2)})});
    EXPECT_NEAR(dot(r, n), best, 1e-12);
    // corner: normals 90 degrees apart, above the critical angle: the bisector
    ASSERT_TRUE(average_normal({1, 0}, {0, -1}, {0.5, 0.5}, cos_c, n));
    EXPECT_NEAR(n.x, std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(n.y, std::sqrt(0.5), 1e-15);
    // surfaces facing the same way are not in contact
    EXPECT_FALSE(average_normal({1, 0}, {1, 0}, {0.5, 0.0}, cos_c, n));
}

// normal central: along the line of the centres, so the penetration is
// (d_i + d_j)/2 - |r_ij| whatever the particles' boundary normals
TEST(ContactLaw, CentralNormalFollowsTheLineOfCentres)
{
    Vec2 n;
    ASSERT_TRUE(central_normal({0.3, -0.4}, n));
    EXPECT_DOUBLE_EQ(n.x, 0.6);
    EXPECT_DOUBLE_EQ(n.y, -0.8);
    EXPECT_DOUBLE_EQ(penetration(1.0, 1.0, {0.3, -0.4}, n), 0.5);
    EXPECT_FALSE(central_normal({0.0, 0.0}, n)); // coincident: no direction
}

// The half-plane colour of a flat rigid body (the wall of the colour law):
// half the kernel's unit integral at its edge, nothing beyond the support,
// W integrated across the line through the centre is 15 / (7 pi) (by hand:
// 2 (15 / 7 pi) (11/24 + 1/24)), and colour falls at the rate line_density.
TEST(ContactLaw, HalfPlaneColourOfAFlatBody)
{
    const auto &half_plane = SPHGRAN::HalfPlaneColour2D::instance();
    EXPECT_NEAR(half_plane.colour(0.0), 0.5, 1e-9);
    EXPECT_EQ(half_plane.colour(2.0), 0.0);
    EXPECT_EQ(half_plane.line_density(2.5), 0.0);
    EXPECT_NEAR(half_plane.line_density(0.0), 15.0 / (7.0 * M_PI), 1e-9);
    for (double q : {0.1, 1.0 / 3.0, 0.7, 1.2, 1.8}) {
        const double step = 1e-4;
        const double slope =
            (half_plane.colour(q - step) - half_plane.colour(q + step)) / (2 * step);
        EXPECT_NEAR(slope, half_plane.line_density(q), 1e-6) << q;
    }
}

// The colour law's penetration and force coefficient (sphgran_contact.h):
// zero at the reference colour, the field's excess over its slope inside,
// shifted by half the difference of the particle diameters;
// c = share A V W(d0) t / s.
TEST(ContactLaw, ColourPenetrationAndCoefficient)
{
    const SPHGRAN::ColourReference ref = {0.24, 400.0, 6e-4};
    EXPECT_EQ(SPHGRAN::colour_penetration(0.24, ref, 6e-4), 0.0);
    EXPECT_NEAR(SPHGRAN::colour_penetration(0.28, ref, 6e-4), 1e-4, 1e-16);
    EXPECT_LT(SPHGRAN::colour_penetration(0.2, ref, 6e-4), 0.0);
    // a particle 1.4 times larger touches 0.2 x 6e-4 m earlier
    EXPECT_NEAR(SPHGRAN::colour_penetration(0.24, ref, 8.4e-4), 1.2e-4, 1e-16);
    // traction 2e8 Pa, A = 6e-4 m, V = 4e-7 m^2, W(d0) = 2.5e5 1/m^2, half of it
    EXPECT_NEAR(SPHGRAN::colour_force_coefficient(2e8, 6e-4, 4e-7, 2.5e5, 0.5, ref),
                0.5 * 2e8 * 6e-4 * 4e-7 * 2.5e5 / 400.0, 1e-9);
}

TEST(ContactLaw, CatmullRomRimPointsLieOnTheCircleOfTheRim)
{
    // the weights interpolate (t = 0, 1 give a, b) and sum to 1 (a translation
    // moves the point with the particles: linear momentum exact)
    double beta[4];
    SPHGRAN::catmull_rom_weights(0.0, beta);
    EXPECT_DOUBLE_EQ(beta[1], 1.0);
    EXPECT_DOUBLE_EQ(beta[0] + beta[2] + beta[3], 0.0);
    SPHGRAN::catmull_rom_weights(1.0, beta);
    EXPECT_DOUBLE_EQ(beta[2], 1.0);
    for (double t : {0.25, 0.5, 0.75}) {
        SPHGRAN::catmull_rom_weights(t, beta);
        EXPECT_NEAR(beta[0] + beta[1] + beta[2] + beta[3], 1.0, 1e-15);
    }
    // the rim of a 61-particle disk: 24 particles on a circle of radius 4 dp.
    // a chord's midpoint falls 0.034 dp inside the circle, the curve's within
    // 1e-3 dp of it (the cubic's error, 4.4e-4 dp by hand)
    const double radius = 4.0, step = 2.0 * M_PI / 24.0;
    SPHGRAN::catmull_rom_weights(0.5, beta);
    double x = 0.0, y = 0.0;
    for (int m = 0; m < 4; m++) {
        x += beta[m] * radius * std::cos((m - 1) * step);
        y += beta[m] * radius * std::sin((m - 1) * step);
    }
    const double chord_gap = radius - radius * std::cos(0.5 * step);
    EXPECT_NEAR(chord_gap, 0.034, 0.001);
    EXPECT_LT(std::fabs(std::sqrt(x * x + y * y) - radius), 1.0e-3);
    EXPECT_NEAR(std::atan2(y, x), 0.5 * step, 1e-12); // halfway along the arc, by symmetry
}

namespace {
// an outline segment's first and second derivatives in t against finite
// differences of its points, on an irregular, convex quadruple
void expect_derivatives_of_an_irregular_segment(bool smoothing)
{
    const Vec2 irregular[4] = {{0.0, -1.0}, {1.0, -0.2}, {1.3, 0.8}, {0.9, 1.9}};
    const SPHGRAN::OutlineSegment segment(irregular, smoothing);
    for (double t : {0.0, 0.3, 0.7, 1.0}) {
        const double h = 1e-6;
        Vec2 p, d1, d2, up, up1, down, down1, unused;
        segment.evaluate(t, p, d1, d2);
        segment.evaluate(t + h, up, up1, unused);
        segment.evaluate(t - h, down, down1, unused);
        EXPECT_NEAR(d1.x, (up.x - down.x) / (2 * h), 1e-8) << t << " " << smoothing;
        EXPECT_NEAR(d1.y, (up.y - down.y) / (2 * h), 1e-8) << t << " " << smoothing;
        EXPECT_NEAR(d2.x, (up1.x - down1.x) / (2 * h), 1e-7) << t << " " << smoothing;
        EXPECT_NEAR(d2.y, (up1.y - down1.y) / (2 * h), 1e-7) << t << " " << smoothing;
    }
}

// a sample's weights sum to 1 and place its point
void expect_weights_place_the_point(const SPHGRAN::CurveSample &sample, const Vec2 *c, double scale)
{
    double sum  = 0.0;
    Vec2 placed = {0.0, 0.0};
    for (int m = 0; m < 4; m++) {
        sum += sample.beta[m];
        placed.x += sample.beta[m] * c[m].x;
        placed.y += sample.beta[m] * c[m].y;
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
    EXPECT_NEAR(placed.x, sample.point.x, 1e-14 * scale);
    EXPECT_NEAR(placed.y, sample.point.y, 1e-14 * scale);
}
} // namespace

// The outline law's curve (OutlineSegment): through rim particles on a
// circle it is that circle, at any spacing and any turn of the particles
// (point on the circle, tangent along it, to round-off); its derivatives
// agree with finite differences of its points; its weights sum to 1 and
// place the point; its line weights are uniform along a circle; collinear particles give their
// line; on an ellipse the segments meet with one tangent direction at a shared particle.
TEST(ContactLaw, OutlineCurveThroughRimParticles)
{
    auto on_circle = [](double radius, double angle) {
        return Vec2{1.5 + radius * std::cos(angle), -0.7 + radius * std::sin(angle)};
    };
    for (int rim : {12, 18, 24, 36})
        for (double turn : {0.0, 0.37, 2.1}) {
            const double step = 2.0 * M_PI / rim, radius = 3.0;
            Vec2 c[4];
            for (int m = 0; m < 4; m++)
                c[m] = on_circle(radius, turn + (m - 1) * step);
            const SPHGRAN::OutlineSegment segment(c);
            for (double t : {0.0, 0.1, 0.5, 0.77, 1.0}) {
                const SPHGRAN::CurveSample sample = SPHGRAN::outline_sample(segment, t);
                const Vec2 r                      = {sample.point.x - 1.5, sample.point.y + 0.7};
                EXPECT_NEAR(std::sqrt(dot(r, r)), radius, 1e-14 * radius) << rim << " " << t;
                EXPECT_NEAR(dot(r, sample.tangent), 0.0,
                            1e-13 * radius * std::sqrt(dot(sample.tangent, sample.tangent)));
                // uniform line density on a circle: a node's weight per unit t is
                // its speed over the arc's length
                const double speed = std::sqrt(dot(sample.tangent, sample.tangent));
                EXPECT_NEAR(segment.line_weight(1.0, sample.tangent), speed / (radius * step),
                            1e-13)
                    << rim << " " << t;
                expect_weights_place_the_point(sample, c, radius);
            }
        }
    // derivatives against finite differences on an irregular, convex quadruple
    expect_derivatives_of_an_irregular_segment(false);
    // collinear particles: the line between them
    const Vec2 line[4]              = {{-1.0, 2.0}, {0.0, 2.0}, {1.0, 2.0}, {2.0, 2.0}};
    const SPHGRAN::CurveSample flat = SPHGRAN::outline_sample(SPHGRAN::OutlineSegment(line), 0.4);
    EXPECT_NEAR(flat.point.x, 0.4, 1e-15);
    EXPECT_NEAR(flat.point.y, 2.0, 1e-15);
    // an ellipse: one tangent direction where two segments meet
    std::vector<Vec2> ellipse;
    for (int k = 0; k < 5; k++)
        ellipse.push_back({2.0 * std::cos(0.4 * k), std::sin(0.4 * k)});
    Vec2 unused, end_tangent, start_tangent;
    SPHGRAN::OutlineSegment(ellipse.data()).evaluate(1.0, unused, end_tangent, unused);
    SPHGRAN::OutlineSegment(ellipse.data() + 1).evaluate(0.0, unused, start_tangent, unused);
    EXPECT_NEAR(end_tangent.x * start_tangent.y - end_tangent.y * start_tangent.x, 0.0,
                1e-14 * dot(end_tangent, start_tangent));
    EXPECT_GT(dot(end_tangent, start_tangent), 0.0);
}

// The B-spline curve (curve bspline): on rim particles of a circle its
// points plus their shrink lie on the circle to the curve's ripple (below
// 1e-4 of the radius from 18 rim particles on), the shrink at a particle is
// r (1 - cos theta) / 3 and continuous from segment to segment; its weights
// are the B-spline's (non-negative, sum 1, placing the point), its
// derivatives agree with finite differences, its line weight integrates to 1
// over the segment; collinear particles have no shrink.
TEST(ContactLaw, OutlineBSplineCurve)
{
    for (int rim : {12, 18, 24, 36}) {
        const double step = 2.0 * M_PI / rim, radius = 3.0;
        std::vector<Vec2> c;
        for (int m = 0; m < 5; m++)
            c.push_back(
                {radius * std::cos(0.3 + (m - 1) * step), radius * std::sin(0.3 + (m - 1) * step)});
        const SPHGRAN::OutlineSegment segment(c.data(), true), next(c.data() + 1, true);
        const double shrink = radius * (1.0 - std::cos(step)) / 3.0;
        EXPECT_NEAR(segment.shrink(0.0), shrink, 1e-14 * radius) << rim;
        EXPECT_NEAR(segment.shrink(1.0), next.shrink(0.0), 1e-14 * radius) << rim;
        double line = 0.0;
        for (int k = 0; k <= 100; k++) {
            const double t                    = k / 100.0;
            const SPHGRAN::CurveSample sample = SPHGRAN::outline_sample(segment, t);
            const double r = std::sqrt(dot(sample.point, sample.point)) + segment.shrink(t);
            EXPECT_NEAR(r, radius, (rim >= 18 ? 1e-4 : 5e-4) * radius) << rim << " " << t;
            expect_weights_place_the_point(sample, c.data(), radius);
            for (int m = 0; m < 4; m++)
                EXPECT_GE(sample.beta[m], 0.0);
            // the trapezoidal sum of the line weight over t
            line +=
                (k == 0 || k == 100 ? 0.5 : 1.0) * 0.01 * segment.line_weight(1.0, sample.tangent);
        }
        EXPECT_NEAR(line, 1.0, 1e-5) << rim;
    }
    expect_derivatives_of_an_irregular_segment(true);
    const Vec2 line[4] = {{-1.0, 2.0}, {0.0, 2.0}, {1.0, 2.0}, {2.0, 2.0}};
    const SPHGRAN::OutlineSegment flat(line, true);
    EXPECT_EQ(flat.shrink(0.5), 0.0);
    const SPHGRAN::CurveSample on_line = SPHGRAN::outline_sample(flat, 0.4);
    EXPECT_NEAR(on_line.point.x, 0.4, 1e-15);
    EXPECT_NEAR(on_line.point.y, 2.0, 1e-15);
}

// resultant centres: a contact's loads on a disk, redistributed along e,
// keep their resultant's component along e, pass through the centre (no
// torque about it), keep a patch symmetric about e as it was, and leave a
// patch of one point on the line through the centre as it was.
TEST(ContactLaw, CentredLoadsPassThroughTheCentre)
{
    const Vec2 e = {std::cos(0.4), std::sin(0.4)};
    // an uneven patch: loads pushing mostly along e, a little across it,
    // on points beside the line through the centre (offsets of a rim at 3)
    std::vector<Vec2> offsets, forces;
    for (int k = 0; k < 5; k++) {
        const double angle = 0.4 + M_PI + (k - 1.7) * 0.25;
        offsets.push_back({3.0 * std::cos(angle), 3.0 * std::sin(angle)});
        const double push = 1.0 + 0.3 * k - 0.1 * k * k;
        forces.push_back({push * e.x - 0.05 * k * e.y, push * e.y + 0.05 * k * e.x});
    }
    PatchMoments moments;
    double along = 0.0, torque_before = 0.0;
    for (size_t k = 0; k < offsets.size(); k++) {
        moments.add(forces[k], offsets[k], e);
        along += dot(forces[k], e);
        torque_before += offsets[k].x * forces[k].y - offsets[k].y * forces[k].x;
    }
    Vec2 sum      = {0.0, 0.0};
    double torque = 0.0;
    for (size_t k = 0; k < offsets.size(); k++) {
        const Vec2 load = centred_load(forces[k], offsets[k], e, moments);
        EXPECT_NEAR(load.x * e.y - load.y * e.x, 0.0, 1e-15); // along e
        EXPECT_GT(dot(load, e), 0.0);                         // each share keeps its sign
        sum.x += load.x;
        sum.y += load.y;
        torque += offsets[k].x * load.y - offsets[k].y * load.x;
    }
    EXPECT_GT(std::fabs(torque_before), 0.1 * along); // the patch did miss the centre
    EXPECT_NEAR(sum.x, along * e.x, 1e-14 * along);
    EXPECT_NEAR(sum.y, along * e.y, 1e-14 * along);
    EXPECT_NEAR(torque, 0.0, 1e-14 * along * 3.0);

    // symmetric about e: the loads along e as they were
    PatchMoments symmetric;
    const Vec2 t     = {-e.y, e.x};
    const Vec2 left  = {-3.0 * e.x + 0.5 * t.x, -3.0 * e.y + 0.5 * t.y},
               right = {-3.0 * e.x - 0.5 * t.x, -3.0 * e.y - 0.5 * t.y};
    const Vec2 push  = {2.0 * e.x, 2.0 * e.y};
    symmetric.add(push, left, e);
    symmetric.add(push, right, e);
    const Vec2 kept = centred_load(push, left, e, symmetric);
    EXPECT_NEAR(kept.x, push.x, 1e-15);
    EXPECT_NEAR(kept.y, push.y, 1e-15);

    // one point (no spread to move): its load along e, as it was
    PatchMoments single;
    single.add(push, left, e);
    const Vec2 alone = centred_load(push, left, e, single);
    EXPECT_NEAR(alone.x, push.x, 1e-15);
    EXPECT_NEAR(alone.y, push.y, 1e-15);
}

// The nearest point of a chain on a circle (a 24-particle rim of radius 4):
// at the circle's distance and along the radius to round-off (the curve is
// the circle), on the line through p along `outward` (the force exerts no
// couple), outside and inside; the same point from a guess one segment off.
TEST(ContactLaw, OutlineNearestPointOfAChainOnACircle)
{
    const double radius = 4.0, step = 2.0 * M_PI / 24.0;
    std::vector<Vec2> chain;
    for (int k = -3; k <= 3; k++)
        chain.push_back({radius * std::cos(k * step), radius * std::sin(k * step)});
    for (double gap : {0.5, 0.05, -0.2})
        for (double angle : {0.0, 0.3 * step, -0.8 * step, 1.4 * step}) {
            const Vec2 p = {(radius + gap) * std::cos(angle), (radius + gap) * std::sin(angle)};
            SPHGRAN::ChainPoint near;
            near.first = -1;
            ASSERT_TRUE(SPHGRAN::nearest_on_chain(
                p, SPHGRAN::OutlineChain(chain.data(), (int)chain.size()), near))
                << gap << " " << angle;
            EXPECT_NEAR(near.signed_distance, gap, 1e-13 * radius) << gap << " " << angle;
            const double radial = std::atan2(near.outward.y, near.outward.x);
            EXPECT_NEAR(std::remainder(radial - angle, 2 * M_PI), 0.0, 1e-13)
                << gap << " " << angle;
            const Vec2 r = {p.x - near.q.x, p.y - near.q.y};
            EXPECT_NEAR(r.x * near.outward.y - r.y * near.outward.x, 0.0, 1e-14)
                << gap << " " << angle;
            EXPECT_NEAR(dot(r, near.outward), near.signed_distance, 1e-14);
            double sum = 0.0;
            for (double b : near.beta)
                sum += b;
            EXPECT_NEAR(sum, 1.0, 1e-14);
            for (int guess : {near.first - 1, near.first + 1}) {
                if (guess < 0 || guess + 3 >= (int)chain.size()) continue;
                SPHGRAN::ChainPoint again;
                again.first = guess;
                ASSERT_TRUE(SPHGRAN::nearest_on_chain(
                    p, SPHGRAN::OutlineChain(chain.data(), (int)chain.size()), again));
                EXPECT_NEAR(again.q.x, near.q.x, 1e-14);
                EXPECT_NEAR(again.q.y, near.q.y, 1e-14);
            }
        }
    // where the nearest point is a chain particle (the end of two segments),
    // the search may find it just beyond either segment's end and must still
    // end on that particle
    for (double nudge : {-1e-13, 0.0, 1e-13})
        for (double gap : {0.3, -0.1}) {
            const Vec2 p = {(radius + gap) * std::cos(step + nudge),
                            (radius + gap) * std::sin(step + nudge)};
            SPHGRAN::ChainPoint near;
            ASSERT_TRUE(SPHGRAN::nearest_on_chain(
                p, SPHGRAN::OutlineChain(chain.data(), (int)chain.size()), near));
            EXPECT_NEAR(near.q.x, chain[4].x, 1e-12) << nudge << " " << gap;
            EXPECT_NEAR(near.q.y, chain[4].y, 1e-12) << nudge << " " << gap;
        }
    // beyond the chain's end: no point
    const Vec2 beyond = {radius * std::cos(5 * step), radius * std::sin(5 * step)};
    SPHGRAN::ChainPoint none;
    none.first = -1;
    EXPECT_FALSE(SPHGRAN::nearest_on_chain(
        beyond, SPHGRAN::OutlineChain(chain.data(), (int)chain.size()), none));
}

// The outline law's quadrature: for an overlap that is a parabola in t
// (what a segment meets against a smooth outline), delta - k (t - t0)^2, the
// nodes cover exactly the part where it is positive, so that they integrate
// the elastic traction (proportional to the overlap) and its square to
// round-off: (4/3) delta w and (16/15) delta^2 w with w the half width
// sqrt(delta / k); a part reaching an end of the segment, two parts
// (overlap positive at both ends), a top between samples that are all
// negative, and nothing where both ends are farther out than `reject`.
TEST(ContactLaw, OutlineQuadratureOfTheOverlappingPart)
{
    auto integrate = [](double delta, double k, double t0, double power, double reject = 10.0) {
        auto overlap = [=](double t, double &slope) {
            slope = -2.0 * k * (t - t0);
            return delta - k * (t - t0) * (t - t0);
        };
        double t[SPHGRAN::OUTLINE_MAX_NODES], w[SPHGRAN::OUTLINE_MAX_NODES], unused;
        const int n = SPHGRAN::penetrating_nodes(overlap, reject, t, w);
        double sum  = 0.0;
        for (int i = 0; i < n; i++)
            sum += w[i] * std::pow(std::max(overlap(t[i], unused), 0.0), power);
        return sum;
    };
    // inside the segment: half width 0.2 (centred) and 0.05 (between the samples at 0.5 and 1)
    for (double t0 : {0.5, 0.8}) {
        const double k = 25.0, delta = t0 == 0.5 ? 1.0 : 0.0625, half = std::sqrt(delta / k);
        EXPECT_NEAR(integrate(delta, k, t0, 1.0), 4.0 / 3.0 * delta * half, 1e-14) << t0;
        EXPECT_NEAR(integrate(delta, k, t0, 2.0), 16.0 / 15.0 * delta * delta * half, 1e-14) << t0;
    }
    // reaching past t = 1: the part from 0.9 to 1, the integral of delta - k (t - t0)^2 there
    {
        const double k = 4.0, t0 = 1.2, delta = k * 0.3 * 0.3;
        const double exact = delta * 0.1 - k * (std::pow(-0.2, 3) - std::pow(-0.3, 3)) / 3.0;
        EXPECT_NEAR(integrate(delta, k, t0, 1.0), exact, 1e-14);
    }
    // a dip: overlapping near both ends (k < 0), parts [0, 0.3] and [0.7, 1]
    {
        const double k = -1.0, t0 = 0.5, delta = -0.04;
        const double part = delta * 0.3 - k * (std::pow(-0.2, 3) - std::pow(-0.5, 3)) / 3.0;
        EXPECT_NEAR(integrate(delta, k, t0, 1.0), 2.0 * part, 1e-14);
    }
    // a top between samples that are all below zero: 0.25 wide around t = 0.25
    EXPECT_NEAR(integrate(0.01, 0.64, 0.25, 1.0), 4.0 / 3.0 * 0.01 * 0.125, 1e-14);
    // farther out than reject at both ends (a top inside that the caller's
    // bound says cannot happen is not looked for)
    EXPECT_EQ(integrate(0.01, 1.0, 0.5, 1.0, 0.15), 0.0);
    EXPECT_GT(integrate(0.01, 1.0, 0.5, 1.0, 0.3), 0.0);
}

TEST(ContactLaw, PenetrationAndRepulsiveTraction)
{
    const Vec2 n = {1, 0};
    EXPECT_DOUBLE_EQ(penetration(1.0, 1.0, {0.9, 0.3}, n), 0.1); // Eq. 42
    EXPECT_DOUBLE_EQ(penetration_rate({1, 0}, {-1, 0}, n), 2.0); // approaching
    PenaltyParameters p;
    p.rate      = 2.0;
    p.stiffness = 10.0;
    EXPECT_DOUBLE_EQ(contact_traction(0.1, 2.0, p), 2.0 * 2.0 + 10.0 * 0.1);
    EXPECT_EQ(contact_traction(-0.1, 2.0, p), 0.0);  // apart
    EXPECT_EQ(contact_traction(0.1, -10.0, p), 0.0); // no pull while separating
}

TEST(CyclicProtocol, CompressHoldExpandHold)
{
    CyclicProtocol c;
    c.amplitude = 0.02;
    c.speed     = 0.1;
    c.hold      = 0.05;
    c.cycles    = 2;
    EXPECT_DOUBLE_EQ(c.travel_time(), 0.2);
    EXPECT_DOUBLE_EQ(c.period(), 0.5);
    auto s = c.at(0.1);
    EXPECT_EQ(s.stage, CyclicProtocol::COMPRESS);
    EXPECT_NEAR(s.displacement, 0.01, 1e-15);
    EXPECT_DOUBLE_EQ(s.velocity, 0.1);
    s = c.at(0.22);
    EXPECT_EQ(s.stage, CyclicProtocol::HOLD_COMPRESSED);
    EXPECT_DOUBLE_EQ(s.displacement, 0.02);
    s = c.at(0.35);
    EXPECT_EQ(s.stage, CyclicProtocol::EXPAND);
    EXPECT_NEAR(s.displacement, 0.01, 1e-12);
    EXPECT_DOUBLE_EQ(s.velocity, -0.1);
    s = c.at(0.48);
    EXPECT_EQ(s.stage, CyclicProtocol::HOLD_EXPANDED);
    EXPECT_EQ(s.cycle, 1);
    s = c.at(0.6);
    EXPECT_EQ(s.cycle, 2);
    EXPECT_NEAR(s.displacement, 0.01, 1e-12);
    s = c.at(1.0);
    EXPECT_EQ(s.stage, CyclicProtocol::DONE);
    EXPECT_EQ(s.displacement, 0.0);
    EXPECT_EQ(c.at(-1.0).stage, CyclicProtocol::BEFORE);
}

TEST(Coordination, RattlersRemovedIteratively)
{
    // a ring of four disks: everyone has 2 < 3 contacts, all rattlers
    auto z = coordination(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}, {}, 3);
    EXPECT_DOUBLE_EQ(z.mean, 2.0);
    EXPECT_DOUBLE_EQ(z.rattler_fraction, 1.0);
    EXPECT_DOUBLE_EQ(z.mean_without_rattlers, 0.0);
    // a hexagonal cluster of 7 (the centre touches 6, each outer disk 3) plus
    // one disk hanging on an outer one: only that disk is a rattler
    std::vector<std::pair<int, int>> c;
    for (int k = 1; k <= 6; k++) {
        c.emplace_back(0, k);
        c.emplace_back(k, k % 6 + 1);
    }
    c.emplace_back(1, 7);
    z = coordination(8, c, {}, 3);
    EXPECT_DOUBLE_EQ(z.contacts, 13.0);
    EXPECT_DOUBLE_EQ(z.mean, 26.0 / 8.0);
    EXPECT_DOUBLE_EQ(z.rattler_fraction, 1.0 / 8.0);
    EXPECT_DOUBLE_EQ(z.mean_without_rattlers, 24.0 / 7.0);
    // a chain hanging on the cluster is peeled off disk by disk
    c.emplace_back(7, 8);
    z = coordination(9, c, {}, 3);
    EXPECT_DOUBLE_EQ(z.rattler_fraction, 2.0 / 9.0);
    EXPECT_DOUBLE_EQ(z.mean_without_rattlers, 24.0 / 7.0);
}

TEST(Coordination, WallsHoldDisksAndCountAsContacts)
{
    // a row of three disks between two walls: 0 and 2 touch a wall and their
    // neighbour; without the walls all three are rattlers
    const std::vector<std::pair<int, int>> row = {{0, 1}, {1, 2}};
    auto z                                     = coordination(3, row, {}, 2);
    EXPECT_DOUBLE_EQ(z.rattler_fraction, 1.0);
    z = coordination(3, row, {1, 0, 1}, 2);
    EXPECT_DOUBLE_EQ(z.rattler_fraction, 0.0);
    EXPECT_DOUBLE_EQ(z.wall_contacts, 2.0);
    EXPECT_DOUBLE_EQ(z.mean, 2.0 * 4.0 / 3.0); // four constraints on three disks
    EXPECT_DOUBLE_EQ(z.mean_without_rattlers, 2.0 * 4.0 / 3.0);
    // a fourth disk touching only a wall is still a rattler, and its wall
    // contact leaves with it
    z = coordination(4, row, {1, 0, 1, 1}, 2);
    EXPECT_DOUBLE_EQ(z.rattler_fraction, 0.25);
    EXPECT_DOUBLE_EQ(z.mean, 2.0 * 5.0 / 4.0);
    EXPECT_DOUBLE_EQ(z.mean_without_rattlers, 2.0 * 4.0 / 3.0);
}

TEST(BondOrder, HexagonalCrystalIsOneAndRandomCentresAreNot)
{
    // a rotated hexagonal patch: every interior disk has six neighbours at 60
    // degrees, so |psi_6| = 1 there and the phases agree across the patch
    std::vector<double> x, y, r;
    const double a = 2.1, turn = 0.3;
    for (int i = -6; i <= 6; i++)
        for (int j = -6; j <= 6; j++) {
            const double px = a * (i + 0.5 * j), py = a * (0.5 * std::sqrt(3.0) * j);
            x.push_back(std::cos(turn) * px - std::sin(turn) * py);
            y.push_back(std::sin(turn) * px + std::cos(turn) * py);
            r.push_back(1.0);
        }
    auto order = bond_order_psi6(x, y, r, 1.4);
    EXPECT_EQ(order.counted, (int)x.size());
    EXPECT_NEAR(order.global, 1.0, 1e-12); // edge disks too: their bonds are lattice bonds
    EXPECT_NEAR(order.local_mean, 1.0, 1e-12);

    // a square lattice: four bonds at 90 degrees cancel inside; the 24 edge
    // disks keep three bonds (|psi_6| = 1/3), the 4 corners two (0)
    x.clear();
    y.clear();
    r.clear();
    for (int i = 0; i < 8; i++)
        for (int j = 0; j < 8; j++) {
            x.push_back(2.1 * i);
            y.push_back(2.1 * j);
            r.push_back(1.0);
        }
    order = bond_order_psi6(x, y, r, 1.2);
    EXPECT_NEAR(order.local_mean, 24.0 / 3.0 / 64.0, 1e-12);

    // uniformly random centres (a gas): local order well below a crystal's and
    // the global phase averages out
    x.clear();
    y.clear();
    r.clear();
    unsigned state = 12345u;
    auto uniform   = [&state]() {
        state = state * 1664525u + 1013904223u;
        return (state >> 8) / double(1u << 24);
    };
    for (int k = 0; k < 2000; k++) {
        x.push_back(100.0 * uniform());
        y.push_back(100.0 * uniform());
        r.push_back(1.0);
    }
    order = bond_order_psi6(x, y, r, 1.4);
    EXPECT_LT(order.local_mean, 0.6);
    EXPECT_LT(order.global, 0.05);
}

TEST(Contact, InteriorParticlesMeetABoundaryParticleAlongItsNormal)
{
    const Vec2 n_i = {1.0, 0.0}, n_j = {-0.6, -0.8}, r_ij = {0.5, 0.1};
    const double cos_critical = std::cos(70.0 * M_PI / 180.0);
    Vec2 n_av, expected;
    ASSERT_TRUE(contact_normal(true, true, n_i, n_j, r_ij, cos_critical, n_av));
    ASSERT_TRUE(average_normal(n_i, n_j, r_ij, cos_critical, expected));
    EXPECT_EQ(n_av.x, expected.x);
    EXPECT_EQ(n_av.y, expected.y);
    // an intruding boundary particle i and an interior particle j: i's normal
    ASSERT_TRUE(contact_normal(true, false, n_i, {0.0, 0.0}, r_ij, cos_critical, n_av));
    EXPECT_EQ(n_av.x, 1.0);
    EXPECT_EQ(n_av.y, 0.0);
    // the other way round: minus j's normal, still from i's side to j's
    ASSERT_TRUE(contact_normal(false, true, {0.0, 0.0}, n_j, r_ij, cos_critical, n_av));
    EXPECT_DOUBLE_EQ(n_av.x, 0.6);
    EXPECT_DOUBLE_EQ(n_av.y, 0.8);
    // two interior particles never touch
    EXPECT_FALSE(contact_normal(false, false, n_i, n_j, r_ij, cos_critical, n_av));
}
