// The settledBed scene (bench/settledBed/data, README.md there): spheres in a box of five plane
// walls, one material, Hertz-Mindlin contacts with conduction, as a libthermalDEM System.
#pragma once

#include "thermalDEM/dem/system.hpp"

#include <memory>
#include <string>
#include <vector>

namespace settledBed {

struct Sphere { thermalDEM::Vec3 x; double r; };

struct Scene
{
    std::vector<Sphere> spheres;
    double Lx = 0.03, Ly = 0.03;    // walls at x = 0, Lx; y = 0, Ly; z = 0; the top open [m]
    double Lz = 0.2;                // box height the peers are given [m]
    double dt = 5e-6;               // DEM step [s]
};

// The scene's material: softened aluminium (E 6.9e7 Pa, nu 0.35, rho 2700, e 0.9, mu 0.4,
// lambda 237 W/(m K), cp 900 J/(kg K)).
thermalDEM::Material material();

// The scene's settings at step dt: gravity -9.81 z, skin 0.3 mm, conduction, no rolling
// friction, maxImpactSpeed 0.1 m/s (a settled bed; bench/README.md).
thermalDEM::DEMSettings settings(double dt);

// A System of the scene's spheres (T 400 K where x > 0.015 m, else 300 K) and walls, not yet
// initialised.
std::unique_ptr<thermalDEM::System> makeSystem(const Scene& s, const thermalDEM::DEMSettings& set);

} // namespace settledBed
