#include "thermalDEM/exchange/drag.hpp"

#include "thermalDEM/exchange/inputChecks.hpp"

#include <cmath>

namespace thermalDEM {
namespace exchange {

namespace {

constexpr double pi = 3.14159265358979323846;

void check(const char* where, const DragInput& in)
{
    requirePositive(where, "diameter", in.d);
    requireVoidFraction(where, in.eps);
    requireNonNegative(where, "slipVelocity", in.slip);
    requirePositive(where, "rhoFluid", in.rhoF);
    requirePositive(where, "nuFluid", in.nuF);
}

} // namespace

double particleReynolds(const DragInput& in)
{
    check("particleReynolds", in);
    return in.eps * in.d * in.slip / in.nuF;
}

double brownLawlerCD(double Re)
{
    requirePositive("brownLawlerCD", "Re", Re);
    return brownLawlerCDRe(Re) / Re;
}

double brownLawlerCDRe(double Re)
{
    requireNonNegative("brownLawlerCDRe", "Re", Re);
    return 24.0 * (1.0 + 0.150 * std::pow(Re, 0.681)) + 0.407 * Re * Re / (Re + 8710.0);
}

double dallavalleCD(double Re)
{
    requirePositive("dallavalleCD", "Re", Re);
    const double s = 0.63 + 4.8 / std::sqrt(Re);
    return s * s;
}

double schillerNaumannCD(double Re)
{
    requirePositive("schillerNaumannCD", "Re", Re);
    return Re < 1000.0 ? 24.0 / Re * (1.0 + 0.15 * std::pow(Re, 0.687)) : 0.44;
}

double diFeliceChi(double Re)
{
    requireNonNegative("diFeliceChi", "Re", Re);
    if (Re == 0.0) return 3.7;
    const double x = 1.5 - std::log10(Re);
    return 3.7 - 0.65 * std::exp(-0.5 * x * x);
}

const std::vector<CoefficientField<BrownLawlerCoeffs>>& BrownLawlerCoeffs::fields()
{
    static const std::vector<CoefficientField<BrownLawlerCoeffs>> f{
        {"chi", &BrownLawlerCoeffs::chi, "-"}};
    return f;
}

double BrownLawler(const DragInput& in, const BrownLawlerCoeffs& c)
{
    check("BrownLawler", in);
    requireNonNegative("BrownLawler", "chi", c.chi);
    const double Re = in.eps * in.d * in.slip / in.nuF;
    return pi / 8.0 * in.rhoF * in.d * in.nuF * std::pow(in.eps, 1.0 - c.chi)
         * brownLawlerCDRe(Re);
}

double DiFelice(const DragInput& in)
{
    check("DiFelice", in);
    const double Re = in.eps * in.d * in.slip / in.nuF;
    // C_D |u| Re-> 0: (0.63 sqrt(Re) + 4.8)^2 / Re * |u|, written with C_D Re to stay finite
    const double s = 0.63 * std::sqrt(Re) + 4.8;
    const double CDRe = s * s;
    return pi / 8.0 * in.rhoF * in.d * in.nuF * std::pow(in.eps, 1.0 - diFeliceChi(Re)) * CDRe;
}

double WenYu(const DragInput& in)
{
    check("WenYu", in);
    const double Re = in.eps * in.d * in.slip / in.nuF;
    const double CDRe = Re < 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(Re, 0.687)) : 0.44 * Re;
    return pi / 8.0 * in.rhoF * in.d * in.nuF * std::pow(in.eps, 1.0 - 3.65) * CDRe;
}

double Gidaspow(const DragInput& in)
{
    check("Gidaspow", in);
    if (in.eps >= 0.8)
    {
        return WenYu(in);
    }
    const double muF = in.rhoF * in.nuF;
    const double solid = 1.0 - in.eps;
    const double betaVolume = 150.0 * solid * solid * muF / (in.eps * in.d * in.d)
                            + 1.75 * solid * in.rhoF * in.slip / in.d;
    return betaVolume * (pi / 6.0 * in.d * in.d * in.d) / solid;
}

const Selector<DragFactory>& dragModels()
{
    using S = Selector<DragFactory>;
    static const S models = S::withCoefficients("dragModel", {
        {"BrownLawler", {[](const CoefficientValues& v) -> DragModel
            {
                const BrownLawlerCoeffs c = assign(BrownLawlerCoeffs::fields(), v);
                return [c](const DragInput& in) { return BrownLawler(in, c); };
            }, describe(BrownLawlerCoeffs::fields())}},
        {"DiFelice", {[](const CoefficientValues&) -> DragModel
            { return [](const DragInput& in) { return DiFelice(in); }; }, {}}},
        {"WenYu", {[](const CoefficientValues&) -> DragModel
            { return [](const DragInput& in) { return WenYu(in); }; }, {}}},
        {"Gidaspow", {[](const CoefficientValues&) -> DragModel
            { return [](const DragInput& in) { return Gidaspow(in); }; }, {}}}});
    return models;
}

} // namespace exchange
} // namespace thermalDEM
