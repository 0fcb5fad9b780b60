/*---------------------------------------------------------------------------*\
Class
    Foam::stepChoice

Description
    The CFD step and the DEM step of a coupled run, and the limit that bound
    each. The DEM step is given one of three ways (thermalDEMProperties):

        demDeltaT <number>;   fixed; the CFD step must be a whole multiple
        demDeltaT auto;       the largest step the DEM stability advisor accepts
                              (its binding limit: contact, Rayleigh, thermal)
        demSubSteps N;        the CFD step / N, re-derived when it changes

    With adjustTimeStep no, the CFD step is controlDict's deltaT: a fixed DEM
    step must divide it (else the run stops), auto takes deltaT/n with the
    smallest n that keeps it within the limit. With adjustTimeStep yes, the
    CFD step is the smallest of the Courant step, maxDeltaT and the coupling
    limit; a fixed or auto DEM step rounds it down to n DEM steps (n >= 1), and
    N sub-steps cap it at N x the advisor's limit. Every change of the chosen
    steps or of their bounds is logged in one line.
\*---------------------------------------------------------------------------*/
#ifndef stepChoice_H
#define stepChoice_H

#include "scalar.H"
#include "label.H"
#include "word.H"

namespace Foam
{

class Ostream;

//- How the DEM step is given
struct demStepInput
{
    scalar demDeltaT = 0;       // fixed DEM step [s], 0 if auto or sub-steps
    bool automatic = false;     // demDeltaT auto
    label subSteps = 0;         // demSubSteps N, 0 if not given
};

//- A choice of steps and what bound each
struct chosenSteps
{
    scalar cfd = 0;             // CFD step [s]
    label n = 0;                // DEM steps per CFD step (0: deltaT not a whole multiple)
    scalar dem = 0;             // DEM step [s]
    word cfdBound;              // Courant | maxDeltaT | coupling | deltaT | contact | ...
    word demBound;              // demDeltaT | demSubSteps | contact | Rayleigh | thermal
};

class stepChoice
{
    demStepInput input_;
    scalar limit_ = 0;          // the advisor's largest accepted DEM step [s]
    word limitBound_;           // its binding limit's short name
    chosenSteps last_;          // the last choice logged

    //- The DEM step when it is fixed (a number, or auto: the limit)
    scalar fixedStep() const { return input_.automatic ? limit_ : input_.demDeltaT; }
    word fixedBound() const { return input_.automatic ? limitBound_ : word("demDeltaT"); }

public:

    explicit stepChoice(const demStepInput& input) : input_(input) {}

    const demStepInput& input() const { return input_; }

    //- The advisor's limit on the DEM step [s] and the name of the limit that binds it
    void setLimit(scalar limit, const word& bound);

    //- A fixed CFD step dt (adjustTimeStep no, or a step chosen by adjust())
    chosenSteps forDeltaT(scalar dt, const word& cfdBound = "deltaT") const;

    //- adjustTimeStep yes: the CFD step from its limits [s], a whole number of DEM steps
    chosenSteps adjust(scalar courant, scalar maxDeltaT, scalar coupling) const;

    //- Log c if it differs from the last choice logged
    void log(const chosenSteps& c, Ostream& os);
};

} // namespace Foam

#endif
