#include "thermalDEM/dem/collectiveResponse.hpp"

#include "thermalDEM/common/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace thermalDEM {

double frozenResponseLimit(double tau, double alpha)
{
    const double e = 1 - 2 * alpha * alpha;
    if (!(e > 0)) return std::numeric_limits<double>::infinity();
    return -tau * std::log(e);
}


void CollectiveResponse::begin(const Particles& p, std::vector<long> group, std::vector<double> r)
{
    const std::size_t n = p.nOwned;
    if (group.size() != n || r.size() != n)
        throw InputError("CollectiveResponse::begin", "size", str(group.size()),
                         "one group and one r per owned particle (" + str(n) + ")");
    long nGroups = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!(r[i] >= 0 && std::isfinite(r[i])))
            throw InputError("CollectiveResponse::begin", "r", str(r[i]),
                             "(1 - alpha)/alpha, finite and >= 0");
        nGroups = std::max(nGroups, group[i] + 1);
    }
    // the cells holding particles, numbered 0..k-1: the per-step sums touch only those
    std::vector<long> compact(nGroups, -1);
    long k = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (group[i] < 0) continue;
        long& c = compact[group[i]];
        if (c < 0) c = k++;
        group[i] = c;
    }
    group_ = std::move(group);
    r_ = std::move(r);
    if (n == 0 || k == 0) { group_.clear(); return; }
    u0_.assign(p.uFluid.begin(), p.uFluid.begin() + n);
    momentum_.assign(k, Vec3{});
    // a cell's particle mass does not change within the coupling step: summed once
    std::vector<double> mass(k, 0.0);
    for (std::size_t i = 0; i < n; ++i)
        if (group_[i] >= 0) mass[group_[i]] += p.mass[i];
    invMass_.resize(k);
    for (long g = 0; g < k; ++g) invMass_[g] = mass[g] > 0 ? 1 / mass[g] : 0.0;
    means(p, mean0_);
}

void CollectiveResponse::means(const Particles& p, std::vector<Vec3>& mean)
{
    std::fill(momentum_.begin(), momentum_.end(), Vec3{});
    for (std::size_t i = 0; i < group_.size(); ++i)
    {
        const long g = group_[i];
        if (g < 0) continue;
        momentum_[g] += p.mass[i] * p.v[i];
    }
    mean.resize(momentum_.size());
    for (std::size_t g = 0; g < momentum_.size(); ++g)
        mean[g] = invMass_[g] > 0 ? invMass_[g] * momentum_[g] : Vec3{};
}

void CollectiveResponse::apply(Particles& p)
{
    if (!active()) return;
    if (p.nOwned != group_.size())
        throw InputError("CollectiveResponse::apply", "owned particles", str(p.nOwned),
                         "the " + str(group_.size()) + " of begin() (no transfer within a "
                         "coupling step)");
    means(p, mean_);
    for (std::size_t i = 0; i < group_.size(); ++i)
    {
        const long g = group_[i];
        if (g < 0) continue;
        const Vec3 dv = mean_[g] - mean0_[g];
        const double r = r_[i];
        p.uFluid[i] = u0_[i] - r * dv;
        p.f[i] += (-p.beta[i] * r * (1 + r)) * dv;
    }
}

double CollectiveResponse::stableStep(const Particles& p) const
{
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < group_.size(); ++i)
    {
        const double r = r_[i];
        if (group_[i] < 0 || r <= 0 || p.beta[i] <= 0) continue;
        dt = std::min(dt, frozenResponseLimit(p.mass[i] / p.beta[i], 1 / (1 + r)));
    }
    return dt;
}

} // namespace thermalDEM
