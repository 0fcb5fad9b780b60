#include "thermalDEM/dem/inputValidation.hpp"

#include "thermalDEM/common/error.hpp"

#include <algorithm>
#include <cmath>

namespace thermalDEM {

namespace {
std::string particleName(const Particles& p, std::size_t i)
{
    return "particle " + str(p.gid[i]);
}
}

void validateParticles(const Particles& p, const std::vector<PlaneWall>& planes)
{
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const std::string w = particleName(p, i);
        if (!(std::isfinite(p.radius[i]) && p.radius[i] > 0))
            throw InputError(w, "radius", str(p.radius[i]), "a finite value > 0 [m]");
        auto vec = [&](const char* k, const Vec3& a)
        {
            if (!isFinite(a))
                throw InputError(w, k, str(a.x) + " " + str(a.y) + " " + str(a.z), "finite values");
        };
        vec("position", p.x[i]);
        vec("velocity", p.v[i]);
        vec("angular velocity", p.omega[i]);
        if (!(std::isfinite(p.T[i]) && p.T[i] > 0 && p.T[i] <= maxTemperature))
            throw InputError(w, "temperature", str(p.T[i]),
                             "a value in (0, " + str(maxTemperature) + "] K");
        for (const auto& pl : planes)
        {
            const double d = signedDistance(pl, p.x[i]);
            if (d < 0)
                throw InputError(w, "position (outside wall " + pl.name + ")",
                                 str(p.x[i].x) + " " + str(p.x[i].y) + " " + str(p.x[i].z),
                                 "a centre on the inner side of the wall (signed distance "
                                 + str(d) + " m)");
        }
    }
}

void validateParticleInit(const ParticleInit& q, double rho, double cp)
{
    const std::string w = "particle " + str(q.gid);
    if (!(std::isfinite(q.radius) && q.radius > 0))
        throw InputError(w, "radius", str(q.radius), "a finite value > 0 [m]");
    if (!(std::isfinite(rho) && rho > 0))
        throw InputError(w, "material density rho", str(rho), "a finite value > 0 [kg/m3]");
    if (!(std::isfinite(cp) && cp > 0))
        throw InputError(w, "material heat capacity cp", str(cp), "a finite value > 0 [J/(kg K)]");
}

void validateOverlaps(const Particles& p, const NeighbourList& nl,
                      const std::vector<PlaneWall>& planes,
                      const std::vector<TriangleWall>& meshes, const WallList& tri, double lim)
{
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        for (std::uint32_t e = nl.start[i]; e < nl.start[i + 1]; ++e)
        {
            const std::size_t k = nl.j[e];
            const double delta = p.radius[i] + p.radius[k] - norm(p.x[i] - p.x[k]);
            const double frac = delta / std::min(p.radius[i], p.radius[k]);
            if (frac > lim)
                throw InputError(particleName(p, i) + " and " + particleName(p, k),
                                 "initial overlap / smaller radius", str(frac),
                                 "<= maxInitialOverlap = " + str(lim));
        }
        for (const auto& pl : planes)
        {
            const double frac = (p.radius[i] - signedDistance(pl, p.x[i])) / p.radius[i];
            if (frac > lim)
                throw InputError(particleName(p, i) + " and wall " + pl.name,
                                 "initial overlap / radius", str(frac),
                                 "<= maxInitialOverlap = " + str(lim));
        }
        if (!tri.built(i)) continue;
        for (std::uint32_t e = tri.start[i]; e < tri.start[i + 1]; ++e)
        {
            const TriangleWall& W = meshes[tri.wall[e]];
            const auto& T = W.triangles[tri.tri[e]];
            const Vec3 cp = closestPointOnTriangle(p.x[i], W.vertices[T[0]], W.vertices[T[1]],
                                                   W.vertices[T[2]]);
            const double frac = (p.radius[i] - norm(p.x[i] - cp)) / p.radius[i];
            if (frac > lim)
                throw InputError(particleName(p, i) + " and wall " + W.name + " (triangle "
                                 + str(tri.tri[e]) + ")", "initial overlap / radius", str(frac),
                                 "<= maxInitialOverlap = " + str(lim));
        }
    }
}

PlaneWall validatedPlane(const PlaneWall& w)
{
    PlaneWall c = w;
    const double l = norm(c.normal);
    if (!(l > 0) || !isFinite(c.point) || !std::isfinite(l))
    {
        throw InputError("wall " + c.name, "normal", str(c.normal.x) + " " + str(c.normal.y) + " "
                         + str(c.normal.z), "a finite non-zero vector");
    }
    c.normal *= 1 / l;
    return c;
}

void validateMesh(const TriangleWall& w)
{
    for (const auto& t : w.triangles)
    {
        for (int k : t)
        {
            if (k < 0 || k >= int(w.vertices.size()))
            {
                throw InputError("wall " + w.name, "triangle vertex", str(k),
                                 "an index in [0, " + str(w.vertices.size()) + ")");
            }
        }
    }
}

} // namespace thermalDEM
