// Uses the installed headers (prefixed includes) and calls one law and one selector.
#include "thermalDEM/dem/hertz.hpp"
#include "thermalDEM/exchange/drag.hpp"

#include <cmath>
#include <cstdio>

int main()
{
    // Hertz: F = 4/3 E* sqrt(R*) delta^1.5 = 4/3 at E* = R* = delta = 1
    const double F = thermalDEM::hertzForce(1.0, 1.0, 1.0);
    const auto& models = thermalDEM::exchange::dragModels();
    const thermalDEM::exchange::DragModel law =
        models.select("BrownLawler")(models.read("BrownLawler", {}));
    std::printf("hertzForce %.15g, BrownLawler selected: %s\n", F, law ? "yes" : "no");
    return std::fabs(F - 4.0 / 3.0) < 1e-15 && law ? 0 : 1;
}
