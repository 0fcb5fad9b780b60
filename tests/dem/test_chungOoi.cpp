// Chung & Ooi (2011) benchmark impacts, tests 1, 2, 3, 4 and 7, against the numbers in
// shared/reference/verification-data.md section 1 (computed from the Hertz formulas).
#include "impact.hpp"

#include <gtest/gtest.h>

using namespace thermalDEM;
using namespace thermalDEM::test;

namespace {

const double pi = 3.14159265358979323846;

// Two equal spheres of radius R approaching head-on at +-v along x.
ImpactResult headOn(const Material& m, double R, double v, double dt, Vec3 w1 = {}, Vec3 w2 = {})
{
    MaterialTable mats;
    mats.add(m);
    System sys(mats, quietSettings(dt));
    ParticleInit a, b;
    a.radius = b.radius = R;
    a.x = {-R - 1e-6 * R, 0, 0};
    b.x = {R + 1e-6 * R, 0, 0};
    a.v = {v, 0, 0};
    b.v = {-v, 0, 0};
    a.omega = w1;
    b.omega = w2;
    sys.addParticle(a);
    sys.addParticle(b);
    return runImpact(sys);
}

// One sphere hitting the rigid plane z = 0 with velocity vel.
ImpactResult onPlane(const Material& m, double R, Vec3 vel, double dt)
{
    MaterialTable mats;
    mats.add(m);
    System sys(mats, quietSettings(dt));
    ParticleInit a;
    a.radius = R;
    a.x = {0, 0, R * (1 + 1e-6)};
    a.v = vel;
    sys.addParticle(a);
    PlaneWall w;
    w.name = "floor";
    w.rigid = true;
    sys.addWall(w);
    return runImpact(sys);
}

struct Expected { double deltaMax, forceMax, duration; };

void expectHertz(const ImpactResult& r, const Expected& x)
{
    // 1 %: the tolerance; the step (t_c/2000) makes the discretisation error ~1e-3.
    EXPECT_NEAR(r.deltaMax / x.deltaMax, 1, 0.01);
    EXPECT_NEAR(r.forceMax / x.forceMax, 1, 0.01);
    EXPECT_NEAR(r.duration / x.duration, 1, 0.01);
}

} // namespace

TEST(ChungOoi, test1GlassSpheresHeadOn)
{
    const auto r = headOn(material("glass", 4.8e10, 0.2, 2800), 0.01, 10, 40.34e-6 / 2000);
    expectHertz(r, {274.11e-6, 10.697e3, 40.34e-6});
    EXPECT_NEAR(r.v1.x, -10, 1e-3 * 10);   // elastic: speeds reversed (e = 1 to 1e-3)
}

TEST(ChungOoi, test1LimestoneSpheresHeadOn)
{
    const auto r = headOn(material("limestone", 2.0e10, 0.25, 2500), 0.01, 10, 54.20e-6 / 2000);
    expectHertz(r, {368.30e-6, 7.108e3, 54.20e-6});
}

TEST(ChungOoi, test2AluminiumOnRigidPlane)
{
    const auto r = onPlane(material("Al", 7.0e10, 0.3, 2699), 0.1, {0, 0, -0.2}, 731.7e-6 / 2000);
    expectHertz(r, {49.72e-6, 11.370e3, 731.7e-6});
}

TEST(ChungOoi, test2MagnesiumOnRigidPlane)
{
    const auto r = onPlane(material("Mg", 4.0e10, 0.35, 1800), 0.1, {0, 0, -0.2}, 767.1e-6 / 2000);
    expectHertz(r, {52.12e-6, 7.233e3, 767.1e-6});
}

TEST(ChungOoi, test3ElasticAluminaAndCastIron)
{
    const auto a = onPlane(material("Al2O3", 3.8e11, 0.23, 4000), 0.0025, {0, 0, -3.9}, 6.105e-6 / 2000);
    expectHertz(a, {8.089e-6, 0.6154e3, 6.105e-6});
    const auto c = onPlane(material("castIron", 1.0e11, 0.25, 7000), 0.0025, {0, 0, -3.9}, 12.97e-6 / 2000);
    expectHertz(c, {17.19e-6, 0.5068e3, 12.97e-6});
}

// Realised restitution equals the input for e = 0.1 ... 1 although the normal force is clipped
// at zero: the damping is calibrated for the clipped contact.
TEST(ChungOoi, test3RealisedRestitution)
{
    for (double e : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0})
    {
        for (const Material& m : {material("Al2O3", 3.8e11, 0.23, 4000, e),
                                  material("castIron", 1.0e11, 0.25, 7000, e)})
        {
            const auto r = onPlane(m, 0.0025, {0, 0, -3.9}, 6.105e-6 / 2000);
            // 1e-3: the tolerance on |e_out - e_in|
            EXPECT_NEAR(r.v1.z / 3.9, e, 1e-3) << m.name << " e = " << e;
        }
    }
}

// Oblique impact in gross sliding: rigid-body impulse theory (reference table).
TEST(ChungOoi, test4ObliqueGrossSliding)
{
    const double e = 0.98, mu = 0.092, R = 0.0025, V = 3.9;
    const struct { double theta, vtRatio, omega, rebound; } table[] = {
        {40, 0.7829, -544.2, 11.62}, {60, 0.8948, -355.2, 48.16}, {80, 0.9679, -123.4, 78.98}};
    for (const auto& row : table)
    {
        const double th = row.theta * pi / 180;
        const double vt = V * std::sin(th), vn = V * std::cos(th);
        const auto r = onPlane(material("Al2O3", 3.8e11, 0.23, 4000, e, mu), R, {vt, 0, -vn},
                               6.105e-6 / 2000);
        // 2 %: the tolerance for test 4 (other codes hold 1.6-2.5 %)
        EXPECT_NEAR(r.v1.x / vt / row.vtRatio, 1, 0.02) << "theta " << row.theta;
        // omega about y: sliding in +x on a floor below spins the sphere with omega_y > 0 in
        // our right-handed frame; the table's sign convention is clockwise-negative.
        EXPECT_NEAR(r.w1.y / -row.omega, 1, 0.02) << "theta " << row.theta;
        const double rebound = std::atan((r.v1.x - r.w1.y * R) / r.v1.z) * 180 / pi;
        EXPECT_NEAR(rebound / row.rebound, 1, 0.02) << "theta " << row.theta;
    }
}

// Head-on impact with opposite spins: the contact point does not slip, so spins and
// tangential speeds come out unchanged.
TEST(ChungOoi, test7OppositeSpins)
{
    Material m = material("Al", 7.0e10, 0.33, 2700, 0.5, 0.4);
    const double R = 0.1;
    const Vec3 w{0, 0, 1.0};
    const double vtc = 0.2 / 0.1 * 0;  // no tangential translation in this set-up
    const auto r = headOn(m, R, 0.2, 1e-6, w, -1.0 * w);
    EXPECT_NEAR(r.w1.z, 1.0, 1e-6);    // the tolerance: exact to 1e-6
    EXPECT_NEAR(r.w2.z, -1.0, 1e-6);
    EXPECT_NEAR(r.v1.y, vtc, 1e-6);
    EXPECT_NEAR(r.v1.x / -0.2, 0.5, 1e-3);     // restitution 0.5 realised (calibrated damping)
}

// The same calibration holds for a particle pair (m* = m/2, R* = R/2): realised e = input.
TEST(ChungOoi, realisedRestitutionOfAPair)
{
    for (double e : {0.1, 0.3, 0.5, 0.7, 0.9})
    {
        const auto r = headOn(material("glass", 4.8e10, 0.2, 2800, e), 0.01, 1.0, 40.34e-6 / 1000);
        // 1e-3: the tolerance on |e_out - e_in|
        EXPECT_NEAR(r.v2.x / 1.0, e, 1e-3) << "e = " << e;
        EXPECT_NEAR(r.v1.x / -1.0, e, 1e-3) << "e = " << e;
    }
}

// Two materials: glass on limestone head-on (E* and m* from both), and a pair restitution
// set for the mixed pair only.
TEST(ChungOoi, mixedMaterialPair)
{
    MaterialTable mats;
    const int g = mats.add(material("glass", 4.8e10, 0.2, 2800, 0.9));
    const int l = mats.add(material("limestone", 2.0e10, 0.25, 2500, 0.9));
    mats.setPair(g, l, 0.5, 0.0);
    const double R = 0.01, v = 1.0;
    const double mg = 2800 * 4.0 / 3.0 * M_PI * R * R * R, ml = 2500 * 4.0 / 3.0 * M_PI * R * R * R;
    const double Es = effectiveModulus(4.8e10, 0.2, 2.0e10, 0.25), ms = effectiveMass(mg, ml);
    const double tc = hertzContactDuration(ms, Es, 0.5 * R, 2 * v);
    DEMSettings s = quietSettings(tc / 2000);
    s.maxImpactSpeed = 2 * v;
    System sys(mats, s);
    ParticleInit a, b;
    a.radius = b.radius = R;
    a.x = {-R * (1 + 1e-6), 0, 0};
    b.x = {R * (1 + 1e-6), 0, 0};
    a.v = {v, 0, 0};
    b.v = {-v, 0, 0};
    a.material = g;
    b.material = l;
    sys.addParticle(a);
    sys.addParticle(b);
    const auto r = runImpact(sys);
    // realised e of the mixed pair = its own setting 0.5, not the materials' 0.9 (1e-3 as above)
    const double e = (r.v2.x - r.v1.x) / (2 * v);
    EXPECT_NEAR(e, 0.5, 1e-3);
    // total momentum: exchanged equally (round-off)
    EXPECT_NEAR(mg * r.v1.x + ml * r.v2.x, mg * v - ml * v, 1e-12);
}
