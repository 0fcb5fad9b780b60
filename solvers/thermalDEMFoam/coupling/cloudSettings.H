/*---------------------------------------------------------------------------*\
Struct
    Foam::cloudSettings

Description
    constant/thermalDEMProperties read into plain values: the models selected
    by name, the coupling constants, the materials and the DEM settings.
    Every value used is logged; a value not given in the file is logged with
    "(default)". Walls and particles read their own sub-dictionaries
    (demWalls, particleSources).
\*---------------------------------------------------------------------------*/
#ifndef cloudSettings_H
#define cloudSettings_H

#include "dictionary.H"
#include "vector.H"

#include "thermalDEM/dem/system.hpp"
#include "thermalDEM/exchange/cellVoidFraction.hpp"
#include "thermalDEM/exchange/convection.hpp"
#include "thermalDEM/exchange/drag.hpp"

namespace Foam
{

//- The fluid-particle exchange laws and their coefficients
struct exchangeModels
{
    thermalDEM::exchange::DragLaw drag = nullptr;
    thermalDEM::exchange::DragCoeffs dragCoeffs;
    thermalDEM::exchange::NusseltLaw nusselt = nullptr;
};

//- How each particle's own void fraction is found
struct particleVoidFractionModel
{
    bool REV = false;           // the seed's representative volume (else the cells' alpha)
    scalar radius = 0;          // REV sphere radius [m]
};

struct cloudSettings
{
    word cloudName;
    scalar demDeltaT = 0;       // [s]
    scalar alphaMin = 0;        // the run stops below this fluid fraction
    bool frozen = false;        // particles held in place (a fixed porous bed)
    exchangeModels exchange;
    thermalDEM::exchange::CellMapping mapping = nullptr;
    particleVoidFractionModel particleVoidFraction;
    thermalDEM::MaterialTable materials;
    thermalDEM::DEMSettings dem;   // without its log and afterDrift hooks (the cloud's)
};

//- Read the settings; g is the gravity the DEM applies [m/s2]
cloudSettings readCloudSettings(const dictionary& dict, const vector& g);

//- A word keyword whose value must be one of a library Selector's names; an unknown one
//  stops with the list of valid names
template<class Value>
Value selectFrom
(
    const dictionary& dict,
    const word& key,
    const thermalDEM::Selector<Value>& models,
    const word& deflt = word::null
);

} // namespace Foam

#include "cloudSettingsTemplates.H"

#endif
