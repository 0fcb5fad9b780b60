/*---------------------------------------------------------------------------*\
Struct
    Foam::particleCouplingValues

Description
    What the coupling keeps per owned particle beside the DEM's own arrays,
    indexed like them: its cell, void fraction, heat transfer coefficient,
    Reynolds number and exponential-integrator conductance. A migration
    reorders or extends them together with the DEM's arrays.
\*---------------------------------------------------------------------------*/
#ifndef particleCouplingValues_H
#define particleCouplingValues_H

#include <cstddef>
#include <type_traits>
#include <vector>

namespace Foam
{

struct particleCouplingValues
{
    std::vector<long> cell;         // cell holding the centre on this rank, -1: none
    std::vector<double> eps;        // the particle's void fraction [-]
    std::vector<double> h;          // heat transfer coefficient [W/(m2 K)]
    std::vector<double> Re;         // particle Reynolds number [-]
    std::vector<double> G;          // conductance over the CFD step [W/K]

    //- One particle's values (1, 0, 0, 0 where not computed yet)
    struct one { long cell = -1; double eps = 1, h = 0, Re = 0, G = 0; };

    one at(std::size_t i) const
    {
        one v;
        v.cell = i < cell.size() ? cell[i] : -1;
        v.eps = i < eps.size() ? eps[i] : 1;
        v.h = i < h.size() ? h[i] : 0;
        v.Re = i < Re.size() ? Re[i] : 0;
        v.G = i < G.size() ? G[i] : 0;
        return v;
    }

    //- After the DEM's arrays were permuted by order and cut to their first nStay: the same
    //  for these (arrays not of length n, not computed yet, are only cut)
    void keep(const std::vector<std::size_t>& order, std::size_t n, std::size_t nStay)
    {
        auto keepOne = [&](auto& a)
        {
            if (a.size() != n) { a.resize(nStay); return; }
            std::remove_reference_t<decltype(a)> b(nStay);
            for (std::size_t k = 0; k < nStay; ++k) b[k] = a[order[k]];
            a.swap(b);
        };
        keepOne(cell); keepOne(eps); keepOne(h); keepOne(Re); keepOne(G);
    }

    //- After the DEM took these owned particles out (System::removeOwned; n owned before):
    //  the same here, the others kept in their order
    void remove(const std::vector<std::size_t>& leaving, std::size_t n)
    {
        if (leaving.empty()) return;
        std::vector<char> isLeaving(n, 0);
        for (std::size_t i : leaving) isLeaving[i] = 1;
        std::vector<std::size_t> stay;
        for (std::size_t i = 0; i < n; ++i) if (!isLeaving[i]) stay.push_back(i);
        keep(stay, n, stay.size());
    }

    void append(const one& v)
    {
        cell.push_back(v.cell);
        eps.push_back(v.eps); h.push_back(v.h); Re.push_back(v.Re); G.push_back(v.G);
    }
};

} // namespace Foam

#endif
