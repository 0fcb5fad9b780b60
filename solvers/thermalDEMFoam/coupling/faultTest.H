/*---------------------------------------------------------------------------*\
Class
    Foam::faultTest

Description
    A library error in the time loop, on demand, for the bad-input suite only:
    with the environment variable THERMALDEM_FAULT_AT=<t> set, the first DEM
    sub-step of the CFD step that ends after t throws a thermalDEM::InputError
    from inside the library's run, as a law refusing its input would, on the
    last rank only (in parallel the others wait in the ghost exchange). The
    suite watches the run stop with the error's message and its state written
    (thermalDEMCloud::guarded). Unset, check() costs one comparison.
\*---------------------------------------------------------------------------*/
#ifndef faultTest_H
#define faultTest_H

namespace Foam
{

class faultTest
{
    double at_ = -1;        // the time after which the DEM fails; < 0: never

public:

    //- Read THERMALDEM_FAULT_AT, if set
    faultTest();

    bool armed() const { return at_ >= 0; }

    //- In a DEM sub-step of the CFD step ending at time: throw once time > at
    void check(double time) const;
};

} // namespace Foam

#endif
