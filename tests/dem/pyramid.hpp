// Test helper: the glass pyramid of the migration and System API tests, three particles with
// two pair contacts and a floor, moving so that the tangential springs are loaded.
#pragma once

#include "impact.hpp"

#include <functional>

namespace thermalDEM::test {

// glass with rolling friction, gravity, no particles and no walls yet; afterDrift: the
// settings' hook (none by default)
inline System glassSystem(std::function<bool(bool)> afterDrift = {})
{
    MaterialTable mats;
    Material m = material("glass", 1e7, 0.3, 2500, 0.3, 0.5);
    m.muRoll = 0.05;
    mats.add(m);
    DEMSettings s = quietSettings(2e-6);
    s.gravity = {0, 0, -9.81};
    s.afterDrift = std::move(afterDrift);
    return System(mats, s);
}

inline void addFloor(System& sys)
{
    PlaneWall w;
    w.name = "floor";
    sys.addWall(w);
}

// b sits in the groove between a and c, which rest on the floor; the three start moving so
// that the tangential springs are loaded. Initialised.
inline System pyramid(std::function<bool(bool)> afterDrift = {})
{
    System sys = glassSystem(std::move(afterDrift));
    ParticleInit a, b, c;
    a.radius = b.radius = c.radius = 1e-3;
    a.x = {-1.0005e-3, 0, 0.9995e-3};
    c.x = {1.0005e-3, 0, 0.9995e-3};
    b.x = {0, 0, 0.9995e-3 + 1.7315e-3};
    a.v = {-0.01, 0.003, 0};
    b.v = {0.002, -0.004, -0.01};
    c.omega = {0, 5, 1};
    sys.addParticle(a);
    sys.addParticle(b);
    sys.addParticle(c);
    addFloor(sys);
    sys.initialise();
    return sys;
}

} // namespace thermalDEM::test
