#include "thermalDEM/exchange/revVoidFraction.hpp"

#include "thermalDEM/common/error.hpp"
#include "thermalDEM/exchange/inputChecks.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace thermalDEM {
namespace exchange {

namespace {

// Uniform cell list over the particle centres (counting sort): the particles of cell c are
// order[start[c] .. start[c+1]).
class CellList
{
public:
    CellList(const SphereSet& p, double cellSize)
    {
        for (int k = 0; k < 3; ++k)
        {
            lo_[k] = hi_[k] = p.n ? p.centre[0][k] : 0.0;
        }
        for (std::size_t i = 0; i < p.n; ++i)
        {
            for (int k = 0; k < 3; ++k)
            {
                lo_[k] = std::min(lo_[k], p.centre[i][k]);
                hi_[k] = std::max(hi_[k], p.centre[i][k]);
            }
        }
        // keep the number of cells O(N) even for a sparse, spread-out set
        h_ = cellSize;
        const double maxCells = 8.0 * static_cast<double>(p.n) + 27.0;
        for (;;)
        {
            double total = 1.0;
            for (int k = 0; k < 3; ++k)
            {
                // capped before the cast so that a far-away particle cannot overflow it
                dim_[k] = static_cast<long>(std::min(std::floor((hi_[k] - lo_[k]) / h_), 1e9)) + 1;
                total *= static_cast<double>(dim_[k]);
            }
            if (total <= maxCells) break;
            h_ *= std::cbrt(total / maxCells) * 1.01;
        }
        start_.assign(static_cast<std::size_t>(dim_[0] * dim_[1] * dim_[2]) + 1, 0);
        cellOf_.resize(p.n);
        for (std::size_t i = 0; i < p.n; ++i)
        {
            cellOf_[i] = index(coord(p.centre[i]));
            ++start_[cellOf_[i] + 1];
        }
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        order_.resize(p.n);
        std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
        for (std::size_t i = 0; i < p.n; ++i) order_[fill[cellOf_[i]]++] = i;
    }

    // Call f(j) for every particle j in the 27 cells around point x.
    template<class F>
    void forNeighbours(const Vec3& x, F&& f) const
    {
        const std::array<long, 3> c = coord(x);
        for (long i = std::max(c[0] - 1, 0L); i <= std::min(c[0] + 1, dim_[0] - 1); ++i)
        for (long j = std::max(c[1] - 1, 0L); j <= std::min(c[1] + 1, dim_[1] - 1); ++j)
        for (long k = std::max(c[2] - 1, 0L); k <= std::min(c[2] + 1, dim_[2] - 1); ++k)
        {
            const std::size_t cell = index({i, j, k});
            for (std::size_t m = start_[cell]; m < start_[cell + 1]; ++m) f(order_[m]);
        }
    }

private:
    std::array<long, 3> coord(const Vec3& x) const
    {
        std::array<long, 3> c;
        for (int k = 0; k < 3; ++k)
        {
            c[k] = std::min(std::max(static_cast<long>(std::floor((x[k] - lo_[k]) / h_)), 0L),
                            dim_[k] - 1);
        }
        return c;
    }
    std::size_t index(const std::array<long, 3>& c) const
    {
        return static_cast<std::size_t>((c[2] * dim_[1] + c[1]) * dim_[0] + c[0]);
    }

    Vec3 lo_, hi_;
    std::array<long, 3> dim_;
    double h_;
    std::vector<std::size_t> start_, order_, cellOf_;
};

double distance(const Vec3& a, const Vec3& b)
{
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

} // namespace

std::vector<double> revVoidFraction(const SphereSet& p, const REVSettings& rev,
                                    const std::vector<HalfSpace>& walls)
{
    const char* where = "revVoidFraction";
    requirePositive(where, "REVradius", rev.radius);
    double rMax = 0.0;
    for (std::size_t i = 0; i < p.n; ++i)
    {
        requirePositive(where, "radius of particle", i, p.radius[i]);
        for (int k = 0; k < 3; ++k)
        {
            if (!std::isfinite(p.centre[i][k]))
            {
                throw InputError(where, "position of particle " + str(i),
                                 str(p.centre[i][k]), "finite coordinates");
            }
        }
        rMax = std::max(rMax, p.radius[i]);
    }
    if (p.n && !(rev.radius > rMax))
    {
        throw InputError(where, "REVradius", str(rev.radius),
                         "> the largest particle radius " + str(rMax)
                         + " (a few particle diameters)");
    }

    // Fluid-side fraction of each particle (1 unless it overlaps a wall)
    std::vector<double> inFluid(p.n, 1.0);
    if (!walls.empty())
    {
        for (std::size_t j = 0; j < p.n; ++j)
        {
            inFluid[j] = clippedSphereVolume(p.centre[j], p.radius[j], walls)
                       / ballVolume(p.radius[j]);
        }
    }

    const double R = rev.radius;
    const CellList cells(p, R + rMax);
    std::vector<double> eps(p.n);
    for (std::size_t i = 0; i < p.n; ++i)
    {
        const Vec3& xi = p.centre[i];
        double Vs = 0.0;
        cells.forNeighbours(xi, [&](std::size_t j) {
            const double rj = p.radius[j];
            const double c = distance(xi, p.centre[j]);
            if (c >= R + rj) return;
            Vs += (c + rj <= R ? ballVolume(rj) : sphereSphereIntersectionVolume(R, rj, c))
                * inFluid[j];
        });
        const double Vrev = walls.empty() ? ballVolume(R) : clippedSphereVolume(xi, R, walls);
        eps[i] = Vrev > 0.0 ? std::min(std::max(1.0 - Vs / Vrev, 0.0), 1.0) : 1.0;
    }
    return eps;
}

} // namespace exchange
} // namespace thermalDEM
