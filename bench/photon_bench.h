// lightlab-bench's photon comparison (issue 27): the Cornell box with the glass sphere rendered
// by lightlab's photon mapping (final gathering and progressive) and by POV-Ray 3.7's radiosity +
// photons (codegen::povScene with PovOptions::photons), timed side by side, each picture's error
// against the path tracer's reference, all three tone-mapped alike (clamped, linear, 8-bit: as
// POV-Ray writes it with File_Gamma=1.0).
#pragma once

#include <string>

#include "report.h"

namespace lightlab::bench {

/// Measures and prints the rows at o.threads threads, o.rounds rounds (POV-Ray's rows only when
/// povVersion is not empty); writes the pictures to o.images when it is set.
void runPhotonPovComparison(const Options& o, const std::string& povVersion);

}  // namespace lightlab::bench
