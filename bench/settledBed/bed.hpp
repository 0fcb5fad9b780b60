// The beds of the settledBed benchmark: the scene's own file, the same packing resized, and
// polydisperse beds generated (seeded) and settled once with libthermalDEM, then cached.
#pragma once

#include "scene.hpp"

#include <string>
#include <vector>

namespace settledBed {

// `id x y z radius` lines (SI, '#' comments), the format of data/particles.txt.
std::vector<Sphere> load(const std::string& file);
void save(const std::string& file, const std::vector<Sphere>& s, const std::string& comment);

// Same packing at another size n (0: as given). Fewer: the lowest n spheres; more: the bed
// tiled along x, the box as many times as long, cut at x = L if n is not a multiple.
// Returns the box length along x.
double resize(std::vector<Sphere>& s, long n, double Lx);

// Diameter ratio d_max/d_min = b/a, from "A:B" (integers, 0 < A <= B).
struct SizeRatio
{
    int a = 1, b = 1;
    double k() const { return double(b) / a; }
    std::string text() const { return std::to_string(a) + ":" + std::to_string(b); }
};
SizeRatio parseSizes(const std::string& text);

// Smallest diameter [m] of a distribution uniform in number on [d, k d] whose mean sphere
// volume is that of a sphere of diameter d0: mean d^3 = d^3 (k^4 - 1) / (4 (k - 1)) = d0^3.
double smallestDiameter(double k, double d0);

// A bed of n spheres of diameters uniform in number on [d, k d] (smallestDiameter(k, 1.5 mm):
// the solid volume of n spheres of the scene), in the scene's box and material, settled under
// gravity, with the step scaled to the smallest sphere: dt = 5e-6 s d / 1.5 mm (contact and
// Rayleigh times grow with the radius, so the smallest pair keeps the scene's steps per
// contact). Read from cacheDir if settled before with the same options, else generated from a
// fixed seed, settled and written there. log: progress lines.
Scene polydisperse(SizeRatio r, long n, const std::string& cacheDir);

// Geometry of a bed: largest sphere-sphere overlap / smaller radius, largest wall overlap /
// radius, sphere-sphere contacts (distance < r_i + r_j) per sphere, top of the bed.
struct BedCheck
{
    double pairOverlap = 0, wallOverlap = 0, contactsPerSphere = 0, top = 0;
    double dMin = 0, dMax = 0, solidVolume = 0;
};
BedCheck check(const Scene& s);

} // namespace settledBed
