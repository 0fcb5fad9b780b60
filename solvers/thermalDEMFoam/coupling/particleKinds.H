/*---------------------------------------------------------------------------*\
Struct
    Foam::particleKind

Description
    The kinds of particle a bed holds, read from particles {} of
    constant/thermalDEMProperties in one of two forms:

      one kind:   particles { material glass; d 2e-3; T 300; fill { ... } }
      several:    particles
                  {
                      small { material glass; d 1e-3; T 300; fill { ... } }
                      large { material steel; sizeDistribution normal;
                              normalCoeffs { mean 3e-3; sd 2e-4; min 2.5e-3;
                              max 3.5e-3; } T 300; positionsFile large; }
                      frozen no;      // of all kinds
                  }

    Each kind has a material, a diameter (d) or a size distribution
    (sizeDistribution <law>; <law>Coeffs { ... }, by number; thermalDEM's
    dem/sizeDistribution.hpp), an initial temperature and its positions (a
    fill or a positions file). The kinds are numbered in the order given;
    the number is the particle's "kind" field in the written cloud, and the
    names are kept with the cloud so that a restart with other kinds is
    refused.
\*---------------------------------------------------------------------------*/
#ifndef particleKinds_H
#define particleKinds_H

#include "dictionary.H"
#include "thermalDEM/dem/sizeDistribution.hpp"
#include "thermalDEM/dem/system.hpp"

#include <cstdint>

namespace Foam
{

struct particleKind
{
    word name;                          // "particles" in the one-kind form
    const dictionary* dict = nullptr;   // its dictionary (fill, positionsFile)
    int material = -1;
    word materialName;
    thermalDEM::SizeDistribution size = thermalDEM::SizeDistribution::fixed(1);
    label seed = 1;                     // of the sizes (a fill has its own for the positions)
    scalar T = 0;                       // initial temperature [K]
    std::string log;                    // "key value" of what was read, defaults marked

    //- The diameter of the kind's particle number i (0, 1, ... in the kind's own order):
    //  a counter-based draw, so the same on any number of ranks and in any order
    scalar diameter(label i) const;
};

//- The i-th uniform number in [0, 1) of a seed's sequence, without drawing the ones before
//  it (the same on any number of ranks and in any order of draws)
double counterUniform(std::uint64_t seed, std::uint64_t i);

//- The kinds of particles {} (FatalIOError on a bad entry); sys gives the materials
List<particleKind> readParticleKinds(const dictionary& propertiesDict, const thermalDEM::System& sys);

//- The kinds' names, in order
wordList kindNames(const List<particleKind>& kinds);

//- The largest diameter of all kinds [m]
scalar largestDiameter(const List<particleKind>& kinds);

} // namespace Foam

#endif
