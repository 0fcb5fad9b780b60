// Walls: triangulated surfaces behave like the plane they describe; heating budget of impacts.
#include "impact.hpp"

#include <gtest/gtest.h>

using namespace thermalDEM;
using namespace thermalDEM::test;

namespace {

TriangleWall squareFloor(double L)
{
    TriangleWall t;
    t.name = "mesh";
    t.vertices = {{-L, -L, 0}, {L, -L, 0}, {L, L, 0}, {-L, L, 0}};
    t.triangles = {{0, 1, 2}, {0, 2, 3}};      // shared edge along the diagonal x = y
    t.rigid = true;
    return t;
}

ImpactResult hit(bool mesh, Vec3 x, Vec3 v, double e, double mu)
{
    MaterialTable mats;
    mats.add(material("Al2O3", 3.8e11, 0.23, 4000, e, mu));
    DEMSettings s = quietSettings(6.105e-6 / 1000);
    s.maxImpactSpeed = 4;
    System sys(mats, s);
    ParticleInit p;
    p.radius = 0.0025;
    p.x = x;
    p.v = v;
    sys.addParticle(p);
    if (mesh)
    {
        sys.addWall(squareFloor(0.05));
        // runImpact measures against plane 0; with a mesh, measure here
        sys.initialise();
        ImpactResult r;
        bool touched = false;
        const auto& P = sys.view();
        for (long k = 0; k < 1000000; ++k)
        {
            sys.step();
            const double d = P.radius[0] - P.x[0].z;
            if (d > 0)
            {
                touched = true;
                r.duration += s.dt;
                r.deltaMax = std::max(r.deltaMax, d);
                r.forceMax = std::max(r.forceMax, norm(P.f[0]));
            }
            else if (touched) break;
        }
        r.v1 = P.v[0];
        r.w1 = P.omega[0];
        return r;
    }
    PlaneWall w;
    w.name = "floor";
    w.rigid = true;
    sys.addWall(w);
    return runImpact(sys);
}

} // namespace

// An impact on the shared edge of two coplanar triangles is one contact, as on the plane.
TEST(Walls, triangleMeshEdgeImpactEqualsPlane)
{
    const Vec3 x{0.001, 0.001, 0.0025 * (1 + 1e-6)};     // centre above the diagonal edge
    const Vec3 v{0.5, 0.2, -3.9};
    const auto a = hit(false, x, v, 0.8, 0.3), b = hit(true, x, v, 0.8, 0.3);
    // same law, same geometry: identical to round-off (1e-9 relative)
    EXPECT_NEAR(b.forceMax / a.forceMax, 1, 1e-9);
    EXPECT_NEAR(b.deltaMax / a.deltaMax, 1, 1e-9);
    EXPECT_NEAR(norm(b.v1 - a.v1) / norm(a.v1), 0, 1e-9);
    EXPECT_NEAR(norm(b.w1 - a.w1), 0, 1e-6 * norm(a.w1));
}

// With impact and frictional heating on, the mechanical energy lost in an oblique, damped,
// sliding impact reappears as heat: half in the particle, half in the wall.
TEST(Walls, impactAndFrictionHeatingBudget)
{
    MaterialTable mats;
    Material m = material("Al2O3", 3.8e11, 0.23, 4000, 0.5, 0.2);
    m.cp = 800;
    mats.add(m);
    DEMSettings s = quietSettings(6.105e-6 / 2000);
    s.maxImpactSpeed = 4;
    s.impactHeating = true;
    s.frictionalHeating = true;
    s.conduction = false;
    System sys(mats, s);
    ParticleInit p;
    p.radius = 0.0025;
    p.x = {0, 0, 0.0025 * (1 + 1e-6)};
    p.v = {2.0, 0, -3.0};
    p.T = 300;
    sys.addParticle(p);
    PlaneWall w;
    w.name = "floor";
    w.rigid = true;
    sys.addWall(w);
    sys.initialise();
    const auto e0 = sys.energy();
    const double H0 = e0.heat;
    runImpact(sys);
    const auto e1 = sys.energy();
    const double lost = e0.mechanical() - e1.mechanical();
    const double heat = e1.impactHeat + e1.frictionHeat;
    EXPECT_GT(e1.frictionHeat, 0);      // it slid
    EXPECT_GT(e1.impactHeat, 0);        // and was damped
    // dissipated power is evaluated with half-step velocities, the work of a Verlet step is
    // not exactly F.v dt: measured 5e-4 at t_c/dt = 2000, bound 2e-3
    EXPECT_NEAR(heat / lost, 1, 2e-3);
    // the particle keeps half: round-off of adding ~2000 increments of 1e-6 K to T = 300 K
    // (about 3e-14 K each against a rise of 2.4e-3 K)
    EXPECT_NEAR((e1.heat - H0) / (0.5 * heat), 1, 1e-7);
}

// Heating is off by default: no temperature change in the same impact.
TEST(Walls, heatingOffByDefault)
{
    MaterialTable mats;
    mats.add(material("Al2O3", 3.8e11, 0.23, 4000, 0.5, 0.2));
    DEMSettings s = quietSettings(6.105e-6 / 200);
    s.maxImpactSpeed = 4;
    System sys(mats, s);
    ParticleInit p;
    p.radius = 0.0025;
    p.x = {0, 0, 0.0025 * (1 + 1e-6)};
    p.v = {2.0, 0, -3.0};
    p.T = 300;
    sys.addParticle(p);
    PlaneWall w;
    w.name = "floor";
    sys.addWall(w);
    runImpact(sys);
    EXPECT_EQ(sys.view().T[0], 300);          // exactly: no heat source at all
    EXPECT_GT(sys.energy().dissipated, 0);         // although work was dissipated
}
