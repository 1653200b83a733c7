// Chapter 3 checks of the verification catalogue. Placeholder until the analysis exists: an
// empty list (flexb verify then lists no check for this chapter; it never reports a pass).
#include "verification_catalogue/check.hpp"

namespace flexb::verify {

std::vector<Check> chapter3_checks() { return {}; }

}  // namespace flexb::verify
