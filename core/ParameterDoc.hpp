// The parameter reference, generated from what the components declare: `shrike --parameters`
// prints it and the build writes it to docs/parameters.md.
#pragma once

#include <string>

namespace shrike {
std::string parameterReference(bool markdown);
}
