#include "thermalDEM/dem/material.hpp"

#include "thermalDEM/dem/conduction.hpp"
#include "thermalDEM/dem/hertz.hpp"

#include "thermalDEM/common/error.hpp"

#include <cmath>

namespace thermalDEM {

void validateMaterial(const Material& m)
{
    const std::string where = "material " + m.name;
    auto check = [&](const char* key, double v, bool ok, const char* valid)
    {
        if (!std::isfinite(v) || !ok) throw InputError(where, key, str(v), valid);
    };
    check("E", m.E, m.E > 0, "a finite value > 0 [Pa]");
    check("nu", m.nu, m.nu > -1 && m.nu < 0.5, "-1 < nu < 0.5");
    check("rho", m.rho, m.rho > 0, "a finite value > 0 [kg/m3]");
    check("e", m.e, m.e > 0 && m.e <= 1, "0 < e <= 1");
    check("mu", m.mu, m.mu >= 0, "mu >= 0");
    check("muRoll", m.muRoll, m.muRoll >= 0, "muRoll >= 0");
    check("lambda", m.lambda, m.lambda >= 0, "lambda >= 0 [W/(m K)]");
    check("cp", m.cp, m.cp > 0, "cp > 0 [J/(kg K)]");
    check("Ereal", m.Ereal, m.Ereal >= 0, "Ereal >= 0 [Pa] (0: same as E)");
    check("rollDamping", m.rollDamping, m.rollDamping >= 0, "rollDamping >= 0");
}

int MaterialTable::add(const Material& m)
{
    validateMaterial(m);    // before any particle divides by its rho or cp
    materials_.push_back(m);
    return int(materials_.size()) - 1;
}

void MaterialTable::setPair(int a, int b, double e, double mu, double muRoll)
{
    overrides_.push_back({a, b, e, mu, muRoll});
}

int MaterialTable::index(const std::string& name) const
{
    for (int i = 0; i < size(); ++i)
    {
        if (materials_[i].name == name) return i;
    }
    std::string names;
    for (const auto& m : materials_) names += (names.empty() ? "" : " ") + m.name;
    throw InputError("materials", "material", name, "one of (" + names + ")");
}

PairCoefficients MaterialTable::combine(int a, int b, bool rigidB) const
{
    const Material& A = materials_.at(a);
    const Material& B = materials_.at(b);
    PairCoefficients c;
    c.e = 0.5 * (A.e + B.e);
    c.mu = 0.5 * (A.mu + B.mu);
    c.muRoll = 0.5 * (A.muRoll + B.muRoll);
    for (const auto& o : overrides_)
    {
        if ((o.a == a && o.b == b) || (o.a == b && o.b == a))
        {
            c.e = o.e;
            c.mu = o.mu;
            c.muRoll = o.muRoll;
        }
    }
    const std::string where = "material pair " + A.name + "-" + B.name;
    if (!(c.e > 0 && c.e <= 1)) throw InputError(where, "e", str(c.e), "0 < e <= 1");
    if (!(c.mu >= 0)) throw InputError(where, "mu", str(c.mu), "mu >= 0");
    if (!(c.muRoll >= 0)) throw InputError(where, "muRoll", str(c.muRoll), "muRoll >= 0");
    c.rollDamping = 0.5 * (A.rollDamping + B.rollDamping);
    const double EB = rigidB ? 0 : B.E;
    c.Estar = effectiveModulus(A.E, A.nu, EB, B.nu);
    c.Gstar = effectiveShearModulus(A.E, A.nu, EB, B.nu);
    const double ErA = A.Ereal > 0 ? A.Ereal : A.E;
    const double ErB = rigidB ? 0 : (B.Ereal > 0 ? B.Ereal : B.E);
    c.EstarReal = effectiveModulus(ErA, A.nu, ErB, B.nu);
    c.dampRatio = calibratedDampingRatio(c.e, true);
    c.lambdaH = harmonicConductivity(A.lambda, B.lambda);
    return c;
}

void MaterialTable::finalise()
{
    for (const auto& m : materials_) validateMaterial(m);
    for (const auto& o : overrides_)
    {
        if (o.a < 0 || o.a >= size() || o.b < 0 || o.b >= size())
        {
            throw InputError("material pair", "index", str(o.a) + " " + str(o.b),
                             "indices in [0, " + str(size()) + ")");
        }
    }
    const int n = size();
    pairs_.assign(n * n, PairCoefficients());
    for (int a = 0; a < n; ++a)
    {
        for (int b = a; b < n; ++b)
        {
            pairs_[a * n + b] = pairs_[b * n + a] = combine(a, b, false);
        }
    }
}

PairCoefficients MaterialTable::wallPair(int a, int w, bool rigid) const
{
    return combine(a, w, rigid);
}

} // namespace thermalDEM
