/*---------------------------------------------------------------------------*\
Class
    Foam::particleEscape

Description
    Open boundaries the particles may leave through (thermalDEMProperties
    `escapePatches (outlet);`). After the DEM sub-steps of a coupling step, an
    owned particle whose cell at the step's start has a face on one of these
    patches, and whose centre is now beyond that face's plane and in no cell of
    this rank, is removed. What it carries out (count, mass, heat m c T,
    momentum m v) is summed for bed.dat's balance and the log. A particle that
    leaves the mesh anywhere else still stops the run (runStop, locate()).
\*---------------------------------------------------------------------------*/
#ifndef particleEscape_H
#define particleEscape_H

#include "fvMesh.H"
#include "particleFlux.H"
#include "particleCouplingValues.H"
#include "particleLocator.H"

#include "thermalDEM/dem/system.hpp"

#include <unordered_map>
#include <vector>

namespace Foam
{

class particleEscape
{
public:

    //- What the particles that left carried out (as they left), summed over the ranks
    using carriedOut = particleFlux;

    //- The patches named by escapePatches in dict (thermalDEMProperties); a name that is no
    //  patch, or a patch that is also a DEM wall (walls {}), is a FatalIOError
    particleEscape(const fvMesh& mesh, const dictionary& dict, const particleLocator& locator);

    bool any() const { return !faces_.empty(); }

    //- Remove the owned particles that left through an escape patch this step (cell: the
    //  cells at the step's start); collective. Returns this step's, over all ranks.
    carriedOut run(thermalDEM::System& sys, particleCouplingValues& values);

    //- Since the start of the run, over all ranks
    const carriedOut& total() const { return total_; }

private:

    const fvMesh& mesh_;
    const particleLocator& locator_;
    //- The escape faces of each cell that has any (cell -> boundary face indices)
    std::unordered_map<label, std::vector<label>> faces_;
    carriedOut total_;
};

} // namespace Foam

#endif
