#include "particleCellMap.H"
#include "vectorConversion.H"

#include "thermalDEM/exchange/revVoidFraction.hpp"

Foam::particleCellMap::particleCellMap
(
    const fvMesh& mesh,
    const particleLocator& locator,
    const halo& h,
    thermalDEM::exchange::CellMapping mapping,
    const particleVoidFractionModel& own
)
:
    mesh_(mesh),
    locator_(locator),
    halo_(h),
    mapping_(mapping),
    own_(own)
{}


Foam::particleCellMap::lowest Foam::particleCellMap::voidFraction
(
    const thermalDEM::Particles& P,
    const std::vector<long>& cell,
    scalar epsMin,
    volScalarField& alpha,
    std::vector<double>& eps
)
{
    using namespace thermalDEM::exchange;
    const std::size_t n = P.nOwned;
    const std::size_t nAll = P.size();          // the owned, then the ghosts

    std::vector<thermalDEM::Vec3> centres(nAll);
    for (std::size_t i = 0; i < nAll; ++i) centres[i] = P.x[i];
    const SphereSet spheres(centres.data(), P.radius.data(), nAll);

    // The mapping asks for each particle's centre first (then, for divided, its 28 other
    // points): answer owned centres from the walk just done, other points by walking from
    // there. A ghost's centre is in its owner's cells, not here: its points are searched in
    // the tree until one is found here, then walked from.
    std::size_t next = 0;
    label seed = -1;
    CellLocator locator = [&](const thermalDEM::Vec3& q) -> long
    {
        if (next < nAll && q == centres[next])
        {
            seed = next < n ? cell[next] : -1;
            ++next;
            if (seed >= 0) return seed;
        }
        const point x(q[0], q[1], q[2]);
        const label c = seed >= 0 ? locator_.walk(x, seed) : locator_.treeFindCell(x);
        if (seed < 0 && next > n) seed = c;
        return c;
    };
    map_ = mapping_(spheres, locator);

    // Across ranks, each particle's points are found by its owner and its ghosts' holders:
    // renormalise every rank's weights by the particle's count of inside points over all.
    if (!halo_.domains().empty())
    {
        std::vector<double> count(map_.inside.begin(), map_.inside.end());
        halo_.sumFromGhosts(count, 1);
        halo_.copyToGhosts(count, 1);
        for (std::size_t i = 0; i < nAll; ++i)
        {
            if (count[i] <= map_.inside[i]) continue;
            const double f = map_.inside[i]/count[i];
            for (std::size_t k = map_.offset[i]; k < map_.offset[i + 1]; ++k) map_.weight[k] *= f;
        }
    }

    const scalarField& V = mesh_.V();
    const std::vector<double> cellV(V.begin(), V.end());
    const std::vector<double> a = cellVoidFraction(map_, spheres, cellV);

    lowest low;
    forAll(alpha, c)
    {
        alpha[c] = a[c];
        if (a[c] < low.alpha) { low.alpha = a[c]; low.cell = c; }
    }
    alpha.correctBoundaryConditions();

    // Each particle's own void fraction: the seed's REV, or its cells' alpha
    eps.assign(n, 1);
    if (own_.REV)
    {
        // over the owned particles and the ghosts (within the REV of owned ones)
        eps = revVoidFraction(spheres, REVSettings{own_.radius});
        eps.resize(n);
    }
    else
    {
        eps = atParticles(alpha, n);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (noCell(i)) eps[i] = 1;     // no cell: outside
        }
    }
    for (double& e : eps) e = std::max(e, double(epsMin));
    return low;
}
