/*---------------------------------------------------------------------------*\
Namespace
    Foam::ranks

Description
    Small collectives of a decomposed run that leave the serial values as
    they are, so that the code calling them has no parallel branch.
\*---------------------------------------------------------------------------*/
#ifndef ranks_H
#define ranks_H

#include "Pstream.H"
#include "boolList.H"
#include "labelList.H"
#include "ops.H"

namespace Foam
{
namespace ranks
{

//- Each flag or-ed over the ranks (the gather and scatter do nothing on one rank)
inline void orOverRanks(boolList& flags)
{
    Pstream::listCombineGather(flags, orEqOp<bool>());
    Pstream::listCombineScatter(flags);
}

//- Each value the smallest over the ranks (nothing to do on one rank)
inline void minOverRanks(labelList& values)
{
    Pstream::listCombineGather(values, minEqOp<label>());
    Pstream::listCombineScatter(values);
}

//- " on this rank" in a decomposed run, nothing on one rank: for messages about the
//  particles one rank holds
inline const char* onThisRank()
{
    return Pstream::parRun() ? " on this rank" : "";
}

} // namespace ranks
} // namespace Foam

#endif
