// Size distributions against their analytic moments.
//
// The sampler is an inverse cumulative distribution; the reference values are the closed-form
// moments of the truncated laws (Johnson, Kotz & Balakrishnan 1994, Continuous Univariate
// Distributions vol. 1, ch. 13-14), a different route to the same number. Samples are taken at
// stratified u = (k + 1/2)/N, so the sample mean is a midpoint-rule integral of d(u) over
// [0, 1): its error is O(1/N^2) for a smooth d(u), about 1e-9 relative at N = 1e5 here. The
// bound 1e-6 leaves room for that and the steep ends of the log-normal.
#include "thermalDEM/dem/sizeDistribution.hpp"
#include "thermalDEM/common/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace thermalDEM;

namespace {

constexpr double pi = 3.14159265358979323846;
double phi(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * pi); }

struct Moments { double mean, var; };

Moments sampled(const SizeDistribution& s, int n = 100000)
{
    double m = 0, m2 = 0;
    for (int k = 0; k < n; ++k)
    {
        const double d = s((k + 0.5) / n);
        m += d;
        m2 += d * d;
    }
    m /= n;
    return {m, m2 / n - m * m};
}

SizeDistribution make(const std::string& name, const CoefficientValues& v)
{
    const auto& laws = sizeDistributions();
    return laws.select(name)(laws.read(name, v));
}

} // namespace

TEST(SizeDistribution, InverseNormalMatchesTabulatedQuantiles)
{
    // standard normal quantiles (Abramowitz & Stegun 1964, table 26.5), to 1e-12
    EXPECT_NEAR(inverseNormalCDF(0.975), 1.959963984540054, 1e-12);
    EXPECT_NEAR(inverseNormalCDF(0.5), 0.0, 1e-14);
    EXPECT_NEAR(inverseNormalCDF(0.001), -3.090232306167814, 1e-12);
}

TEST(SizeDistribution, UniformMeanAndVariance)
{
    const auto s = make("uniform", {{"min", 1e-3}, {"max", 3e-3}});
    const Moments m = sampled(s);
    EXPECT_NEAR(m.mean / 2e-3 - 1, 0, 1e-9);
    EXPECT_NEAR(m.var / (4e-6 / 12) - 1, 0, 1e-6);
    EXPECT_DOUBLE_EQ(s.smallest(), 1e-3);
    EXPECT_DOUBLE_EQ(s.largest(), 3e-3);
}

TEST(SizeDistribution, TruncatedNormalMeanAndVariance)
{
    // asymmetric truncation, so the mean moves off mu: alpha = -1, beta = 2
    const double mu = 2e-3, sd = 2e-4, lo = mu - sd, hi = mu + 2 * sd;
    const auto s = make("normal", {{"mean", mu}, {"sd", sd}, {"min", lo}, {"max", hi}});
    const double a = -1, b = 2, Z = 0.5 * (std::erfc(-b / std::sqrt(2.0)) - std::erfc(-a / std::sqrt(2.0)));
    const double mean = mu + sd * (phi(a) - phi(b)) / Z;
    const double var = sd * sd * (1 + (a * phi(a) - b * phi(b)) / Z - std::pow((phi(a) - phi(b)) / Z, 2));
    const Moments m = sampled(s);
    EXPECT_NEAR(m.mean / mean - 1, 0, 1e-6);
    EXPECT_NEAR(m.var / var - 1, 0, 1e-5);
    // a range far in the upper tail (5 to 6 sd) is still sampled inside it
    const auto t = make("normal", {{"mean", mu}, {"sd", sd}, {"min", mu + 5 * sd}, {"max", mu + 6 * sd}});
    for (double u : {0.0, 0.3, 0.999999}) EXPECT_TRUE(t(u) >= mu + 5 * sd && t(u) <= mu + 6 * sd);
    EXPECT_LT(t(0.5), mu + 5.2 * sd);   // most of a tail's mass is near its start
}

TEST(SizeDistribution, TruncatedLogNormalMean)
{
    const double med = 1e-3, sg = 0.3, lo = 0.6e-3, hi = 2e-3;
    const auto s = make("logNormal", {{"median", med}, {"sigma", sg}, {"min", lo}, {"max", hi}});
    const double mu = std::log(med), a = (std::log(lo) - mu) / sg, b = (std::log(hi) - mu) / sg;
    auto Phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
    const double mean = std::exp(mu + 0.5 * sg * sg) * (Phi(b - sg) - Phi(a - sg)) / (Phi(b) - Phi(a));
    EXPECT_NEAR(sampled(s).mean / mean - 1, 0, 1e-6);
}

TEST(SizeDistribution, TableIsPiecewiseLinearInNumber)
{
    // 30 % between 1 and 2 mm, 70 % between 2 and 4 mm: mean 0.3*1.5 + 0.7*3 = 2.55 mm,
    // median on the second segment at 2 + (0.5 - 0.3)/0.7 * 2 mm
    const auto s = SizeDistribution::table({{1e-3, 0}, {2e-3, 0.3}, {4e-3, 1}});
    EXPECT_NEAR(sampled(s).mean / 2.55e-3 - 1, 0, 1e-9);
    EXPECT_NEAR(s(0.5), 2e-3 + 0.2 / 0.7 * 2e-3, 1e-15);
    EXPECT_DOUBLE_EQ(s.largest(), 4e-3);
}

TEST(SizeDistribution, BadCoefficientsAreRefused)
{
    EXPECT_THROW(make("uniform", {{"min", 2e-3}, {"max", 1e-3}}), InputError);
    EXPECT_THROW(make("normal", {{"mean", 1e-3}, {"sd", 0.0}, {"min", 1e-4}, {"max", 2e-3}}), InputError);
    EXPECT_THROW(make("normal", {{"mean", 1e-3}, {"sd", 1e-5}, {"min", 5e-3}, {"max", 6e-3}}), InputError);
    EXPECT_THROW(make("logNormal", {{"median", -1.0}, {"sigma", 0.3}, {"min", 1e-4}, {"max", 2e-3}}), InputError);
    EXPECT_THROW(make("uniform", {{"min", 1e-3}}), InputError);     // max missing
    EXPECT_THROW(SizeDistribution::table({{1e-3, 0}, {2e-3, 0.5}}), InputError);   // F ends below 1
    EXPECT_THROW(SizeDistribution::table({{2e-3, 0}, {1e-3, 1}}), InputError);     // d decreasing
    EXPECT_THROW(SizeDistribution::fixed(0), InputError);
}
