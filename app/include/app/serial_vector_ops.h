// Compiled element loops for SUNDIALS' serial N_Vector. Debian 12's libsundials-cvode6 (6.4.1)
// is built without optimisation: its vector operations spill every variable to the stack and
// take about 20 instructions per element, more than half of what CVODE costs per step on the
// plant's 43 states (docs/closed-loop.md, "Performance"). These loops compute the same IEEE
// operations in the same order, with the same special cases, so the results are bit for bit the
// library's (tests/app/serial_vector_ops_test.cpp); only the weighted RMS norm is our own, with
// four partial sums.
#pragma once

#include <sundials/sundials_nvector.h>

namespace b747::app {

// Replaces the operations of a serial vector (N_VNew_Serial). CVODE clones every vector it needs
// from the one it is given, operations table included.
void install_compiled_vector_ops(N_Vector v);

}  // namespace b747::app
