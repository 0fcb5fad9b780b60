// The library's version, reported in the solver's banner.
#include "thermalDEM/common/version.hpp"

namespace thermalDEM {

const char* version() { return "0.1"; }

} // namespace thermalDEM
