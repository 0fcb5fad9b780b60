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

#include "stepChoice.H"

#include "thermalDEM/dem/system.hpp"
#include "thermalDEM/exchange/cellVoidFraction.hpp"
#include "thermalDEM/exchange/convection.hpp"
#include "thermalDEM/exchange/drag.hpp"
#include "thermalDEM/exchange/particleVoidFraction.hpp"

#include <string>
#include <vector>

namespace Foam
{

//- The fluid-particle exchange laws and their coefficients
struct exchangeModels
{
    thermalDEM::exchange::DragModel drag;      // with its coefficients bound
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
    demStepInput demStep;       // demDeltaT <number> | auto, or demSubSteps N
    scalar alphaMin = 0;        // the run stops below this fluid fraction
    bool frozen = false;        // particles held in place (a fixed porous bed)
    bool collectiveResponse = true; // the fluid's response to a cell's collective motion
                                    // at every DEM step (dem/collectiveResponse.hpp)
    bool allowUnstableCoupling = false; // run on above the coupling limit (couplingLimit.H)
    exchangeModels exchange;
    thermalDEM::exchange::CellMapping mapping = nullptr;
    word mappingName;                   // its cellVoidFraction name
    particleVoidFractionModel particleVoidFraction;
    thermalDEM::MaterialTable materials;
    thermalDEM::DEMSettings dem;   // without its log and afterDrift hooks (the cloud's)
};

//- Read the settings; g is the gravity the DEM applies [m/s2]
cloudSettings readCloudSettings(const dictionary& dict, const vector& g);

//- Stop (FatalIOError) when dict holds <other>Coeffs for a model other than the chosen one
//  among models (keyword key): they would be ignored
void refuseOtherCoeffs
(
    const dictionary& dict,
    const word& key,
    const word& chosen,
    const std::vector<std::string>& models
);

//- A model chosen by name from a library Selector, with its coefficients
template<class Value>
struct selectedModel
{
    word name;
    Value value{};
    thermalDEM::CoefficientValues coeffs;   // complete: given ones and defaults
};

//- The one way a model is chosen: keyword key names a model of the Selector (deflt when
//  not given; required when deflt is empty). An unknown name stops with the valid names;
//  the model's <name>Coeffs sub-dictionary is read by its coefficient description (an
//  unknown coefficient or a missing required one stops, naming the valid ones), and a
//  <other>Coeffs of a model not selected stops too (it would be ignored). Logs the choice
//  and the coefficients, values not given marked "(default)" (as logKey if given).
template<class Value>
selectedModel<Value> selectModel
(
    const dictionary& dict,
    const word& key,
    const thermalDEM::Selector<Value>& models,
    const word& deflt = word::null,
    const word& logKey = word::null
);

} // namespace Foam

#include "cloudSettingsTemplates.H"

#endif
