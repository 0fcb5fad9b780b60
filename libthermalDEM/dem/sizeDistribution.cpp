#include "thermalDEM/dem/sizeDistribution.hpp"
#include "thermalDEM/common/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace thermalDEM {

namespace {

bool finitePositive(double v) { return std::isfinite(v) && v > 0; }

void requirePositive(const char* coeffs, const char* key, double v, const char* unit)
{
    if (!finitePositive(v))
        throw InputError(coeffs, key, str(v), std::string("a finite value > 0 ") + unit);
}

void requireRange(const char* coeffs, double lo, double hi)
{
    requirePositive(coeffs, "min", lo, "[m]");
    if (!(std::isfinite(hi) && hi > lo))
        throw InputError(coeffs, "max", str(hi), "a finite value > min = " + str(lo) + " [m]");
}

// x in [a, b] where the standard normal truncated to [a, b] has cumulative fraction u.
// Sampled on the side of the mean where the interval lies, so that Phi is taken where it is
// small and exact (erfc), never as 1 - (a number close to 1).
double truncatedStandardNormal(double a, double b, double u)
{
    if (a > 0) return -truncatedStandardNormal(-b, -a, 1 - u);
    const double pa = normalCDF(a), target = pa + u * (normalCDF(b) - pa);
    double lo = a, hi = b;
    for (int k = 0; k < 200 && lo < hi; ++k)
    {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (normalCDF(mid) < target ? lo : hi) = mid;
    }
    return std::min(b, std::max(a, 0.5 * (lo + hi)));
}

// The truncated interval must hold some probability in double precision.
void requireMass(const char* coeffs, double a, double b)
{
    const double mass = a > 0 ? normalCDF(-a) - normalCDF(-b) : normalCDF(b) - normalCDF(a);
    if (!(mass > 0))
        throw InputError(coeffs, "min, max", str(a) + ", " + str(b) + " standard deviations",
                         "a range [min, max] that holds part of the distribution");
}

} // namespace


const std::vector<CoefficientField<UniformSizeCoeffs>>& UniformSizeCoeffs::fields()
{
    static const std::vector<CoefficientField<UniformSizeCoeffs>> f{
        {"min", &UniformSizeCoeffs::min, "m"}, {"max", &UniformSizeCoeffs::max, "m"}};
    return f;
}

const std::vector<CoefficientField<NormalSizeCoeffs>>& NormalSizeCoeffs::fields()
{
    static const std::vector<CoefficientField<NormalSizeCoeffs>> f{
        {"mean", &NormalSizeCoeffs::mean, "m"}, {"sd", &NormalSizeCoeffs::sd, "m"},
        {"min", &NormalSizeCoeffs::min, "m"}, {"max", &NormalSizeCoeffs::max, "m"}};
    return f;
}

const std::vector<CoefficientField<LogNormalSizeCoeffs>>& LogNormalSizeCoeffs::fields()
{
    static const std::vector<CoefficientField<LogNormalSizeCoeffs>> f{
        {"median", &LogNormalSizeCoeffs::median, "m"}, {"sigma", &LogNormalSizeCoeffs::sigma, "-"},
        {"min", &LogNormalSizeCoeffs::min, "m"}, {"max", &LogNormalSizeCoeffs::max, "m"}};
    return f;
}


double normalCDF(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double inverseNormalCDF(double p)
{
    if (!(p > 0)) return -std::numeric_limits<double>::infinity();
    if (!(p < 1)) return std::numeric_limits<double>::infinity();
    return truncatedStandardNormal(-40, 40, (p - normalCDF(-40)) / (normalCDF(40) - normalCDF(-40)));
}

double uniformSize(const UniformSizeCoeffs& c, double u) { return c.min + u * (c.max - c.min); }

double normalSize(const NormalSizeCoeffs& c, double u)
{
    const double a = (c.min - c.mean) / c.sd, b = (c.max - c.mean) / c.sd;
    return std::min(c.max, std::max(c.min, c.mean + c.sd * truncatedStandardNormal(a, b, u)));
}

double logNormalSize(const LogNormalSizeCoeffs& c, double u)
{
    const double mu = std::log(c.median);
    const double a = (std::log(c.min) - mu) / c.sigma, b = (std::log(c.max) - mu) / c.sigma;
    return std::min(c.max, std::max(c.min, std::exp(mu + c.sigma * truncatedStandardNormal(a, b, u))));
}

double tableSize(const std::vector<std::pair<double, double>>& points, double u)
{
    // the first segment whose upper fraction is above u (flat segments hold no particle)
    auto it = std::upper_bound(points.begin(), points.end(), u,
                               [](double v, const std::pair<double, double>& p) { return v < p.second; });
    if (it == points.begin()) return points.front().first;
    if (it == points.end()) return points.back().first;
    const auto& lo = *(it - 1);
    const auto& hi = *it;
    return lo.first + (u - lo.second) / (hi.second - lo.second) * (hi.first - lo.first);
}


SizeDistribution SizeDistribution::fixed(double d)
{
    requirePositive("particles", "d", d, "[m]");
    return SizeDistribution([d](double) { return d; }, d, d);
}

SizeDistribution SizeDistribution::table(std::vector<std::pair<double, double>> points)
{
    if (points.size() < 2)
        throw InputError("tableCoeffs", "points", str(points.size()) + " points",
                         "at least two (d F) points, F from 0 to 1");
    for (std::size_t k = 0; k < points.size(); ++k)
    {
        const double d = points[k].first, F = points[k].second;
        requirePositive("tableCoeffs", "points d", d, "[m]");
        if (k && !(d > points[k - 1].first))
            throw InputError("tableCoeffs", "points d", str(d),
                             "diameters increasing, > " + str(points[k - 1].first) + " [m]");
        if (!(F >= (k ? points[k - 1].second : 0.0) && F <= 1))
            throw InputError("tableCoeffs", "points F", str(F),
                             "cumulative number fractions non-decreasing in [0, 1]");
    }
    if (points.front().second != 0 || points.back().second != 1)
        throw InputError("tableCoeffs", "points F",
                         str(points.front().second) + " ... " + str(points.back().second),
                         "a first fraction of 0 and a last of 1");
    const double lo = points.front().first, hi = points.back().first;
    return SizeDistribution([p = std::move(points)](double u) { return tableSize(p, u); }, lo, hi);
}


const Selector<SizeDistributionFactory>& sizeDistributions()
{
    using S = Selector<SizeDistributionFactory>;
    static const S laws = S::withCoefficients("sizeDistribution", {
        {"uniform", {[](const CoefficientValues& v)
            {
                const UniformSizeCoeffs c = assign(UniformSizeCoeffs::fields(), v);
                requireRange("uniformCoeffs", c.min, c.max);
                return SizeDistribution([c](double u) { return uniformSize(c, u); }, c.min, c.max);
            }, describe(UniformSizeCoeffs::fields())}},
        {"normal", {[](const CoefficientValues& v)
            {
                const NormalSizeCoeffs c = assign(NormalSizeCoeffs::fields(), v);
                requireRange("normalCoeffs", c.min, c.max);
                requirePositive("normalCoeffs", "sd", c.sd, "[m]");
                if (!std::isfinite(c.mean))
                    throw InputError("normalCoeffs", "mean", str(c.mean), "a finite value [m]");
                requireMass("normalCoeffs", (c.min - c.mean) / c.sd, (c.max - c.mean) / c.sd);
                return SizeDistribution([c](double u) { return normalSize(c, u); }, c.min, c.max);
            }, describe(NormalSizeCoeffs::fields())}},
        {"logNormal", {[](const CoefficientValues& v)
            {
                const LogNormalSizeCoeffs c = assign(LogNormalSizeCoeffs::fields(), v);
                requireRange("logNormalCoeffs", c.min, c.max);
                requirePositive("logNormalCoeffs", "median", c.median, "[m]");
                requirePositive("logNormalCoeffs", "sigma", c.sigma, "[-]");
                const double mu = std::log(c.median);
                requireMass("logNormalCoeffs", (std::log(c.min) - mu) / c.sigma,
                            (std::log(c.max) - mu) / c.sigma);
                return SizeDistribution([c](double u) { return logNormalSize(c, u); }, c.min, c.max);
            }, describe(LogNormalSizeCoeffs::fields())}},
        {"table", {[](const CoefficientValues&) -> SizeDistribution
            {
                throw InputError("sizeDistribution", "table", "without points",
                                 "tableCoeffs { points ((d F) ...); } read by the caller");
            }, {}}}});
    return laws;
}

} // namespace thermalDEM
