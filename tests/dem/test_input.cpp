// Bad input: each a clear InputError naming the particle or material and the value.
#include "impact.hpp"

#include "thermalDEM/dem/inputValidation.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <limits>

using namespace thermalDEM;
using namespace thermalDEM::test;

namespace {

struct Case
{
    Material m = material("steel", 2e8, 0.3, 7800, 0.8, 0.3);
    ParticleInit a, b;
    bool wall = true;
    bool triangleWall = false;  // the floor as two triangles instead of a plane
    Case()
    {
        a.gid = 17;
        a.radius = b.radius = 1e-3;
        a.x = {0, 0, 2e-3};
        b.x = {0, 0, 5e-3};
        b.gid = 18;
    }
    void run() const
    {
        MaterialTable mats;
        mats.add(m);
        System sys(mats, quietSettings(1e-7));
        sys.addParticle(a);
        sys.addParticle(b);
        if (wall && triangleWall)
        {
            TriangleWall w;
            w.name = "floor";
            w.vertices = {{-1e-2, -1e-2, 0}, {1e-2, -1e-2, 0}, {1e-2, 1e-2, 0}, {-1e-2, 1e-2, 0}};
            w.triangles = {{0, 1, 2}, {0, 2, 3}};
            sys.addWall(w);
        }
        else if (wall)
        {
            PlaneWall w;
            w.name = "floor";
            sys.addWall(w);
        }
        sys.initialise();
    }
};

// Runs c, expects an InputError whose where() contains `who` and value() equals `value`.
void expectError(const Case& c, const std::string& who, const std::string& key,
                 const std::string& value)
{
    try
    {
        c.run();
        FAIL() << "accepted bad " << key;
    }
    catch (const InputError& e)
    {
        EXPECT_NE(e.where().find(who), std::string::npos) << e.what();
        EXPECT_NE(e.keyword().find(key), std::string::npos) << e.what();
        EXPECT_EQ(e.value().substr(0, value.size()), value) << e.what();
    }
}

} // namespace

TEST(BadInput, validCaseIsAccepted)
{
    EXPECT_NO_THROW(Case().run());
}

TEST(BadInput, radius)
{
    Case c;
    c.a.radius = 0;
    expectError(c, "particle 17", "radius", "0");
    c.a.radius = -1e-3;
    expectError(c, "particle 17", "radius", "-0.001");
}

TEST(BadInput, restitution)
{
    Case c;
    c.m.e = 0;
    expectError(c, "material steel", "e", "0");
    c.m.e = 1.2;
    expectError(c, "material steel", "e", "1.2");
}

TEST(BadInput, friction)
{
    Case c;
    c.m.mu = -0.1;
    expectError(c, "material steel", "mu", "-0.1");
}

TEST(BadInput, poissonRatio)
{
    Case c;
    c.m.nu = 0.5;
    expectError(c, "material steel", "nu", "0.5");
    c.m.nu = -1;
    expectError(c, "material steel", "nu", "-1");
}

TEST(BadInput, pairOverride)
{
    MaterialTable mats;
    mats.add(material("a", 2e8, 0.3, 7800));
    mats.add(material("b", 2e8, 0.3, 7800));
    mats.setPair(0, 1, 1.5, 0.3);
    try
    {
        mats.finalise();
        FAIL() << "pair e = 1.5 accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.where(), "material pair a-b");
        EXPECT_EQ(e.value(), "1.5");
    }
}

TEST(BadInput, largeInitialOverlap)
{
    Case c;
    c.b.x = {0, 0, 3.8e-3};     // overlap 0.2 mm = 20 % of the radius
    expectError(c, "particle 17 and particle 18", "overlap", "0.2");
}

TEST(BadInput, largeInitialOverlapWithATriangleWall)
{
    // 87 % of the radius inside the floor made of triangles (once accepted: the check
    // covered planes only, and the particle was shot off the wall)
    Case c;
    c.triangleWall = true;
    EXPECT_NO_THROW(c.run());
    c.a.x = {3e-3, 1e-3, 0.13e-3};
    expectError(c, "particle 17 and wall floor (triangle", "overlap", "0.87");
    c.a.x = {3e-3, 1e-3, 0.96e-3};     // 4 % inside, below the default 5 %
    EXPECT_NO_THROW(c.run());
}

TEST(BadInput, absurdTemperature)
{
    // 1e300 K once reached the fluid's linear solver as a floating-point exception
    Case c;
    c.a.T = 1e300;
    expectError(c, "particle 17", "temperature", "1e+300");
    c.a.T = maxTemperature;
    EXPECT_NO_THROW(c.run());
}

TEST(BadInput, outsideTheWalls)
{
    Case c;
    c.a.x = {0, 0, -5e-3};
    expectError(c, "particle 17", "outside wall floor", "0");
}

TEST(BadInput, nonFinite)
{
    Case c;
    c.a.v.y = std::numeric_limits<double>::quiet_NaN();
    expectError(c, "particle 17", "velocity", "0 nan");
    Case d;
    d.m.E = std::numeric_limits<double>::infinity();
    expectError(d, "material steel", "E", "inf");
}

TEST(BadInput, unknownModelNames)
{
    MaterialTable mats;
    mats.add(material("a", 2e8, 0.3, 7800));
    DEMSettings s = quietSettings(1e-7);
    s.conductionCorrection = "Zhou";
    try
    {
        System sys(mats, s);
        FAIL() << "unknown correction accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.valid(), "one of (Morris ZhouYuZulli none)");
    }
}

// With OpenFOAM's floating-point traps on (FOAM_SIGFPE), a division by a zero mass or heat
// capacity is a SIGFPE: the inputs are checked before Particles::add() divides by them.
namespace {
struct TrapDivision
{
    TrapDivision() { feenableexcept(FE_DIVBYZERO | FE_INVALID); }
    ~TrapDivision() { fedisableexcept(FE_DIVBYZERO | FE_INVALID); }
};
}

TEST(BadInput, zeroRadiusCheckedBeforeDividing)
{
    TrapDivision trap;
    Case c;
    c.a.radius = 0;
    expectError(c, "particle 17", "radius", "0");
}

TEST(BadInput, zeroDensityOrHeatCapacityCheckedBeforeDividing)
{
    TrapDivision trap;
    Case c;
    c.m.rho = 0;
    expectError(c, "material steel", "rho", "0");
    Case d;
    d.m.cp = 0;
    expectError(d, "material steel", "cp", "0");
    // a table filled without add()'s checks still stops at the particle, not at a division
    Particles p;
    ParticleInit q;
    q.radius = 1e-3;
    EXPECT_THROW(p.add(q, 0, 900), InputError);
    EXPECT_THROW(p.add(q, 2700, 0), InputError);
    EXPECT_EQ(p.size(), 0u);
}
