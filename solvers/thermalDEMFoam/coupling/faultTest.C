#include "faultTest.H"

#include "UPstream.H"

#include "thermalDEM/common/error.hpp"

#include <cstdlib>
#include <string>

Foam::faultTest::faultTest()
{
    if (const char* s = std::getenv("THERMALDEM_FAULT_AT"))
    {
        at_ = std::atof(s);
    }
}


void Foam::faultTest::check(double time) const
{
    // on the last rank only: in parallel the others are then waiting in an exchange
    if (armed() && time > at_ && UPstream::myProcNo() == UPstream::nProcs() - 1)
    {
        throw thermalDEM::InputError
        (
            "fault test", "THERMALDEM_FAULT_AT", thermalDEM::str(at_),
            "unset outside the bad-input suite (a DEM error injected after that time)"
        );
    }
}
