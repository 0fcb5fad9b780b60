// The contact laws the DEM kernel runs, against published or analytic numbers (not against the
// same formula retyped): Chung & Ooi's (2011) benchmark impacts for Hertz force, stiffness and
// contact radius; Mindlin's (1949) tangential-to-normal stiffness ratio; the linear-oscillator
// restitution that Tsuji's damping ratio is defined by, and a Hertz impact integrated with the
// library's own force, stiffness and damping; Batchelor & O'Brien's (1977) conductance and the
// scaling laws behind the softened-modulus corrections; the Rayleigh wave speed behind the
// Rayleigh time step. Sources: docs/references.md.
#include "thermalDEM/dem/conduction.hpp"
#include "thermalDEM/dem/hertz.hpp"
#include "thermalDEM/dem/stability.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace thermalDEM;

namespace {

constexpr double pi = 3.14159265358979323846;

double sphereMass(double rho, double R)
{
    return rho * 4.0 / 3.0 * pi * R * R * R;
}

// One row of Chung & Ooi (2011) tests 1-3: material, set-up and the peak overlap, peak force
// and contact duration of the elastic impact (Hertz theory; the paper's curves agree with
// these to about 0.5 %), printed to 4-5 significant digits.
struct ImpactRow
{
    const char* name;
    double E, nu, rho, R, v;  // rigid wall when wall = true; otherwise two equal spheres
    bool wall;
    double deltaMax, forceMax, duration;  // [m], [N], [s]
};

const ImpactRow impacts[] = {
    {"test 1 glass", 4.8e10, 0.20, 2800, 0.010, 20.0, false, 274.11e-6, 10.697e3, 40.34e-6},
    {"test 1 limestone", 2.0e10, 0.25, 2500, 0.010, 20.0, false, 368.30e-6, 7.108e3, 54.20e-6},
    {"test 2 Al alloy", 7.0e10, 0.30, 2699, 0.10, 0.2, true, 49.72e-6, 11.370e3, 731.7e-6},
    {"test 2 Mg alloy", 4.0e10, 0.35, 1800, 0.10, 0.2, true, 52.12e-6, 7.233e3, 767.1e-6},
    {"test 3 Al oxide", 3.8e11, 0.23, 4000, 0.0025, 3.9, true, 8.089e-6, 615.4, 6.105e-6},
    {"test 3 cast iron", 1.0e11, 0.25, 7000, 0.0025, 3.9, true, 17.19e-6, 506.8, 12.97e-6},
};

struct Effective
{
    double E, R, m;
};

Effective effective(const ImpactRow& r)
{
    const double m = sphereMass(r.rho, r.R);
    if (r.wall)
    {
        return {effectiveModulus(r.E, r.nu, 0.0, 0.0), effectiveRadius(r.R, 0.0),
                effectiveMass(m, 0.0)};
    }
    return {effectiveModulus(r.E, r.nu, r.E, r.nu), effectiveRadius(r.R, r.R),
            effectiveMass(m, m)};
}

// Printed digits of the table: 4 significant digits give at most 1.3e-4 relative rounding.
constexpr double tableRounding = 2e-4;

} // namespace

TEST(PublishedHertz, chungOoiPeakOverlapForceAndDuration)
{
    for (const ImpactRow& r : impacts)
    {
        const Effective s = effective(r);
        EXPECT_NEAR(hertzMaxOverlap(s.m, s.E, s.R, r.v) / r.deltaMax, 1.0, tableRounding) << r.name;
        EXPECT_NEAR(hertzMaxForce(s.m, s.E, s.R, r.v) / r.forceMax, 1.0, tableRounding) << r.name;
        EXPECT_NEAR(hertzContactDuration(s.m, s.E, s.R, r.v) / r.duration, 1.0, tableRounding)
            << r.name;
    }
}

// The force law the kernel calls, at the published peak overlap, gives the published peak force.
TEST(PublishedHertz, forceAtPeakOverlapIsThePeakForce)
{
    for (const ImpactRow& r : impacts)
    {
        const Effective s = effective(r);
        // two table entries, each rounded: 2 x rounding, and delta enters as delta^1.5
        EXPECT_NEAR(hertzForce(s.E, s.R, r.deltaMax) / r.forceMax, 1.0, 2.5 * tableRounding)
            << r.name;
    }
}

// F ~ delta^(3/2) gives dF/d delta = 3 F / (2 delta); a = (3 F R* / (4 E*))^(1/3) (Hertz 1882).
TEST(PublishedHertz, stiffnessAndContactRadiusAtPeak)
{
    for (const ImpactRow& r : impacts)
    {
        const Effective s = effective(r);
        const double S = hertzStiffness(s.E, s.R, r.deltaMax);
        EXPECT_NEAR(S / (1.5 * r.forceMax / r.deltaMax), 1.0, 2.5 * tableRounding) << r.name;
        const double a = contactRadius(s.R, r.deltaMax);
        // a from the peak force: cube root, so a third of the force's rounding (plus delta's)
        EXPECT_NEAR(a / std::cbrt(3.0 * r.forceMax * s.R / (4.0 * s.E)), 1.0, tableRounding)
            << r.name;
    }
}

// Mindlin (1949): for equal materials the no-slip tangential stiffness is 2(1 - nu)/(2 - nu)
// times the normal one, at any overlap (Johnson 1985, Contact Mechanics, sec. 7.2).
TEST(PublishedHertz, mindlinToHertzStiffnessRatio)
{
    for (double nu : {0.2, 0.25, 0.3, 0.35})
    {
        const double E = 7e10, R = 0.75e-3, delta = 1e-7;
        const double Sn = hertzStiffness(effectiveModulus(E, nu, E, nu), effectiveRadius(R, R), delta);
        const double St = mindlinStiffness(effectiveShearModulus(E, nu, E, nu),
                                           effectiveRadius(R, R), delta);
        // exact algebra: rounding only
        EXPECT_NEAR(St / Sn, 2.0 * (1.0 - nu) / (2.0 - nu), 1e-13) << "nu " << nu;
        // against a rigid wall: 1/G* = 2(2 - nu)(1 + nu)/E and 1/E* = (1 - nu^2)/E, same ratio
        const double SnW = hertzStiffness(effectiveModulus(E, nu, 0, 0), R, delta);
        const double StW = mindlinStiffness(effectiveShearModulus(E, nu, 0, 0), R, delta);
        EXPECT_NEAR(StW / SnW, 2.0 * (1.0 - nu) / (2.0 - nu), 1e-13) << "nu " << nu;
    }
}

// Tsuji et al. (1992) define beta from the damped linear oscillator, whose restitution is
// e = exp(-pi zeta / sqrt(1 - zeta^2)) with damping ratio zeta = -beta (analytic).
TEST(PublishedDamping, tsujiBetaIsTheLinearOscillatorRatio)
{
    for (double e : {0.05, 0.2, 0.5, 0.8, 0.98, 1.0})
    {
        const double z = -tsujiBeta(e);
        EXPECT_NEAR(std::exp(-pi * z / std::sqrt(1.0 - z * z)), e, 1e-14) << "e " << e;
    }
}

// Hertz impact integrated here with the kernel's own laws: F = F_n(delta) + gamma(S_n(delta)) v,
// gamma = dampingCoefficient(|beta|, S_n, m*), the attractive part kept. The Tsuji form then
// returns the input restitution (reference data sec. 2; Antypov & Elliott 2011 show the
// unclipped Hertz-Tsuji contact has a speed-independent e). Tolerance 1e-3: the integration
// error with 4000 steps per contact is about 1e-5, the damping prefactor enters e to first order.
TEST(PublishedDamping, hertzImpactRealisesTheInputRestitution)
{
    const ImpactRow& r = impacts[4];  // alumina on a rigid wall, 3.9 m/s
    const Effective s = effective(r);
    for (double e : {0.3, 0.6, 0.9})
    {
        const double absBeta = -tsujiBeta(e);
        const double dt = hertzContactDuration(s.m, s.E, s.R, r.v) / 4000.0;
        double delta = 0.0, v = r.v;  // overlap and its rate (approach positive)
        int steps = 0;
        do
        {
            const double Sn = hertzStiffness(s.E, s.R, delta);
            const double F = hertzForce(s.E, s.R, delta) + dampingCoefficient(absBeta, Sn, s.m) * v;
            v -= F / s.m * dt;
            delta += v * dt;
        } while (delta > 0.0 && ++steps < 100000);
        EXPECT_NEAR(-v / r.v, e, 1e-3) << "e " << e;
    }
}

// Batchelor & O'Brien (1977): H = 2 lambda a for two bodies of conductivity lambda touching on a
// circle of radius a; unlike bodies combine as 2 lambda_i lambda_j/(lambda_i + lambda_j).
TEST(PublishedConduction, batchelorOBrienOfAPressedAluminiumPair)
{
    // two of the seed's aluminium spheres (d 1.5 mm, E 69 GPa, nu 0.35, lambda 237) pressed with
    // 1 N: a = (3 F R*/(4 E*))^(1/3) = (3 * 1 * 3.75e-4 / (4 * 3.9316e10))^(1/3) = 1.9268e-5 m,
    // H = 2 * 237 * a = 9.133e-3 W/K (by hand, 5 digits; tolerance 1e-4 for the rounding)
    const double Es = effectiveModulus(69e9, 0.35, 69e9, 0.35), Rs = effectiveRadius(0.75e-3, 0.75e-3);
    EXPECT_NEAR(Es / 3.9316e10, 1.0, 1e-4);
    double delta = std::cbrt(std::pow(3.0 * 1.0 / (4.0 * Es * std::sqrt(Rs)), 2.0));  // F = 1 N
    EXPECT_NEAR(hertzForce(Es, Rs, delta), 1.0, 1e-12);
    const double a = contactRadius(Rs, delta);
    EXPECT_NEAR(a / 1.9268e-5, 1.0, 1e-4);
    EXPECT_NEAR(contactConductance(harmonicConductivity(237, 237), a) / 9.133e-3, 1.0, 1e-4);
    // aluminium against steel (lambda 16): harmonic mean 29.976 W/(m K), by hand
    EXPECT_NEAR(harmonicConductivity(237, 16) / 29.976, 1.0, 1e-4);
}

// The corrections are scaling laws of Hertz's impact: a_max ~ E*^(-1/5) and t_c ~ E*^(-2/5) at
// fixed speed, so heat per impact ~ a t_c ~ E*^(-3/5). ZhouYuZulli must restore the real contact
// radius, Morris the real a t_c product (Zhou, Yu & Zulli 2010; Morris et al. 2016).
TEST(PublishedConduction, correctionsRestoreTheRealImpact)
{
    const double R = 0.75e-3, m = sphereMass(2700, R), v = 0.1;
    const double EReal = effectiveModulus(69e9, 0.35, 69e9, 0.35);
    const double ESim = effectiveModulus(69e6, 0.35, 69e6, 0.35);
    const double Rs = effectiveRadius(R, R), ms = effectiveMass(m, m);
    const double aReal = contactRadius(Rs, hertzMaxOverlap(ms, EReal, Rs, v));
    const double aSim = contactRadius(Rs, hertzMaxOverlap(ms, ESim, Rs, v));
    const double tReal = hertzContactDuration(ms, EReal, Rs, v);
    const double tSim = hertzContactDuration(ms, ESim, Rs, v);
    // exact power laws: rounding only
    EXPECT_NEAR(aSim * conductanceCorrection(ConductionCorrection::ZhouYuZulli, ESim, EReal) / aReal,
                1.0, 1e-12);
    EXPECT_NEAR(aSim * tSim * conductanceCorrection(ConductionCorrection::Morris, ESim, EReal)
                    / (aReal * tReal),
                1.0, 1e-12);
    EXPECT_EQ(conductanceCorrection(ConductionCorrection::none, ESim, EReal), 1.0);
}

// Rayleigh (1885): the surface wave speed is xi v_s, xi the root in (0, 1) of
// (2 - xi^2)^4 = 16 (1 - xi^2)(1 - xi^2 (1 - 2 nu)/(2 (1 - nu))); the time for it to cross a
// sphere's radius R half way round is t_R = pi R sqrt(rho/G) / xi. Li, Xu & Thornton's (2005)
// linear fit 0.1631 nu + 0.8766 of xi is within 0.23 % of the root for 0.1 <= nu <= 0.45
// (computed here by bisection); tolerance 0.3 %.
TEST(PublishedStability, rayleighTimeStepAgainstTheRayleighWaveRoot)
{
    for (double nu : {0.1, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45})
    {
        const double k2 = (1.0 - 2.0 * nu) / (2.0 * (1.0 - nu));  // (v_s / v_p)^2
        auto f = [&](double x)
        {
            const double a = 2.0 - x * x;
            return a * a * a * a - 16.0 * (1.0 - x * x) * (1.0 - x * x * k2);
        };
        double lo = 0.5, hi = 0.99;  // f changes sign once here for these nu
        for (int i = 0; i < 100; ++i)
        {
            const double mid = 0.5 * (lo + hi);
            (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
        }
        const double xi = 0.5 * (lo + hi);
        const double R = 0.75e-3, rho = 2700.0, E = 69e9, G = E / (2.0 * (1.0 + nu));
        const double exact = pi * R * std::sqrt(rho / G) / xi;
        EXPECT_NEAR(rayleighTimeStep(R, rho, E, nu) / exact, 1.0, 3e-3) << "nu " << nu;
    }
}
