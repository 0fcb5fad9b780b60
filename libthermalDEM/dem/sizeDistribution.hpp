// Particle size distributions: the diameter of one particle from one uniform random number.
//
// Each distribution is by number (the fraction of particles below a diameter, not of mass),
// sampled by its inverse cumulative distribution, d = F^-1(u) with u uniform in [0, 1), so
// that one random number gives one diameter whatever the law: the same seed gives the same
// sizes on any number of ranks and in any draw order. The unbounded laws (normal, log-normal)
// are truncated to [min, max] and renormalised, since a diameter must be > 0 and a bed needs a
// largest one (the neighbour grid, the halo and the step limits are sized by it).
//
// Selected by name as every model of the library (common/selector.hpp), keyword
// "sizeDistribution", coefficients in "<name>Coeffs":
//   uniform    min, max [m]
//   normal     mean, sd, min, max [m]           truncated normal
//   logNormal  median [m], sigma [-], min, max  ln d normal with mean ln(median), sd sigma
//   table      points ((d F) ...)               piecewise-linear cumulative number fraction,
//                                               F from 0 to 1, d and F increasing (read by the
//                                               caller: a list, not scalar coefficients)
#pragma once

#include "thermalDEM/common/coefficients.hpp"
#include "thermalDEM/common/selector.hpp"

#include <functional>
#include <utility>
#include <vector>

namespace thermalDEM {

struct UniformSizeCoeffs
{
    double min = requiredCoefficient;   // [m]
    double max = requiredCoefficient;   // [m]
    static const std::vector<CoefficientField<UniformSizeCoeffs>>& fields();
};

struct NormalSizeCoeffs
{
    double mean = requiredCoefficient;  // [m], of the untruncated normal
    double sd = requiredCoefficient;    // [m], > 0
    double min = requiredCoefficient;   // [m], > 0
    double max = requiredCoefficient;   // [m], > min
    static const std::vector<CoefficientField<NormalSizeCoeffs>>& fields();
};

struct LogNormalSizeCoeffs
{
    double median = requiredCoefficient;    // [m], exp of the mean of ln d
    double sigma = requiredCoefficient;     // [-], sd of ln d, > 0
    double min = requiredCoefficient;       // [m], > 0
    double max = requiredCoefficient;       // [m], > min
    static const std::vector<CoefficientField<LogNormalSizeCoeffs>>& fields();
};

// Standard normal cumulative distribution Phi(x) = erfc(-x/sqrt 2)/2 and its inverse
// (bisection on Phi to the last bit; Phi^-1(0) = -inf, Phi^-1(1) = inf).
double normalCDF(double x);
double inverseNormalCDF(double p);

// The laws, u in [0, 1) -> d [m]. Each checks its coefficients (InputError naming
// "<name>Coeffs" and the keyword) when built by SizeDistribution below, not per call.
double uniformSize(const UniformSizeCoeffs& c, double u);
double normalSize(const NormalSizeCoeffs& c, double u);
double logNormalSize(const LogNormalSizeCoeffs& c, double u);
double tableSize(const std::vector<std::pair<double, double>>& points, double u);

// One distribution, its law bound: d(u), and the range [smallest, largest] of its diameters.
class SizeDistribution
{
public:
    // every particle of diameter d (> 0)
    static SizeDistribution fixed(double d);
    // a table of (d, F) points: throws InputError("tableCoeffs", "points", ...) unless d > 0
    // increasing, F non-decreasing from 0 to 1, at least two points
    static SizeDistribution table(std::vector<std::pair<double, double>> points);

    double operator()(double u) const { return law_(u); }
    double smallest() const { return lo_; }
    double largest() const { return hi_; }
    bool isFixed() const { return lo_ == hi_; }

private:
    friend const Selector<SizeDistribution (*)(const CoefficientValues&)>& sizeDistributions();
    SizeDistribution(std::function<double(double)> law, double lo, double hi)
    : law_(std::move(law)), lo_(lo), hi_(hi) {}

    std::function<double(double)> law_;
    double lo_ = 0, hi_ = 0;
};

using SizeDistributionFactory = SizeDistribution (*)(const CoefficientValues&);

// uniform, normal, logNormal (with coefficients) and table (none here: SizeDistribution::table).
// The factories check the coefficients and throw InputError naming "<name>Coeffs".
const Selector<SizeDistributionFactory>& sizeDistributions();

} // namespace thermalDEM
