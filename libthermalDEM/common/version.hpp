#pragma once

namespace thermalDEM {

const char* version();

} // namespace thermalDEM
