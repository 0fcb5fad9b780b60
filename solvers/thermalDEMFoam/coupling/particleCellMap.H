/*---------------------------------------------------------------------------*\
Class
    Foam::particleCellMap

Description
    The map between particles and the cells their volume lies in (weights of
    the centre or divided mapping), over the owned particles and the ghosts,
    and the three things done with it:

      voidFraction  the cells' fluid fraction alpha, and each particle's own
                    void fraction (its cells' alpha, or the seed's REV)
      atParticles   a cell field at each owned particle (weighted sum)
      deposit       per-particle values spread over their cells

    A particle sees the cell values it deposits into. In a decomposed run a
    particle's cells may be on several ranks: weights are renormalised with
    the particle's count of inside points over its owner and ghosts, values
    at a particle are summed from its ghosts, and what is deposited is copied
    from the owner to its ghosts (the halo), so that the sums are the serial
    ones to round-off.
\*---------------------------------------------------------------------------*/
#ifndef particleCellMap_H
#define particleCellMap_H

#include "volFields.H"

#include "cloudSettings.H"
#include "particleLocator.H"
#include "parallel/halo.H"

#include <vector>

namespace Foam
{

class particleCellMap
{
    const fvMesh& mesh_;
    const particleLocator& locator_;
    const halo& halo_;
    const thermalDEM::exchange::CellMapping mapping_;
    const particleVoidFractionModel own_;
    thermalDEM::exchange::ParticleCellMap map_;

public:

    particleCellMap
    (
        const fvMesh& mesh,
        const particleLocator& locator,
        const halo& h,
        thermalDEM::exchange::CellMapping mapping,
        const particleVoidFractionModel& own
    );

    //- Lowest fluid fraction of this rank's cells and its cell (-1: none)
    struct lowest { scalar alpha = 1; label cell = -1; };

    //- Build the map from the particles (owned cells from locate: cell) and fill alpha and
    //  each owned particle's void fraction eps (at least epsMin)
    lowest voidFraction
    (
        const thermalDEM::Particles& P,
        const std::vector<long>& cell,
        scalar epsMin,
        volScalarField& alpha,
        std::vector<double>& eps
    );

    //- Particles in the map: the owned, then the ghosts
    std::size_t size() const { return map_.offset.size() - 1; }

    //- Has particle i no cell on any rank (outside the mesh)?
    bool noCell(std::size_t i) const { return map_.offset[i + 1] == map_.offset[i]; }

    //- A cell field at each of the nOwned owned particles
    template<class Type>
    std::vector<Type> atParticles
    (
        const GeometricField<Type, fvPatchField, volMesh>& f,
        std::size_t nOwned
    ) const;

    //- Spread per-particle values (width doubles each, the owned filled in, sized
    //  width*size()) over the cells: add(cell, weight, values of the particle) for every
    //  share of every particle, the ghosts with their owners' values
    template<class Add>
    void deposit(std::vector<double>& values, int width, const Add& add) const;
};

} // namespace Foam

#include "particleCellMapTemplates.H"

#endif
