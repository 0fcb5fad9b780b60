#include "scene.hpp"

#include <iostream>

using namespace thermalDEM;

namespace settledBed {

Material material()
{
    Material m;
    m.name = "bed";
    m.E = 6.9e7;
    m.nu = 0.35;
    m.rho = 2700;
    m.e = 0.9;
    m.mu = 0.4;
    m.muRoll = 0;
    m.lambda = 237;
    m.cp = 900;
    return m;
}

DEMSettings settings(double dt)
{
    DEMSettings set;
    set.dt = dt;
    set.gravity = {0, 0, -9.81};
    set.skin = 0.3e-3;
    set.conduction = true;
    set.rollingFriction = false;
    // A settled bed: nothing arrives faster than ~0.1 m/s (the free-fall estimate over the bed
    // height, 1.3 m/s, would ask for dt < 3.4e-6 s by the t_c/20 rule).
    set.maxImpactSpeed = 0.1;
    set.log = [](const std::string& t) { std::cout << t; };
    return set;
}

std::unique_ptr<System> makeSystem(const Scene& s, const DEMSettings& set)
{
    MaterialTable mats;
    mats.add(material());
    auto sys = std::make_unique<System>(mats, set);
    for (const auto& p : s.spheres)
    {
        ParticleInit q;
        q.x = p.x;
        q.radius = p.r;
        q.T = p.x.x > 0.015 ? 400 : 300;
        sys->addParticle(q);
    }
    auto plane = [&](const char* name, Vec3 pt, Vec3 n)
    {
        PlaneWall w;
        w.name = name;
        w.point = pt;
        w.normal = n;
        sys->addWall(w);
    };
    plane("zmin", {0, 0, 0}, {0, 0, 1});
    plane("xmin", {0, 0, 0}, {1, 0, 0});
    plane("xmax", {s.Lx, 0, 0}, {-1, 0, 0});
    plane("ymin", {0, 0, 0}, {0, 1, 0});
    plane("ymax", {0, s.Ly, 0}, {0, -1, 0});
    return sys;
}

} // namespace settledBed
