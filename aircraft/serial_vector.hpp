// Compiled vector kernels for SUNDIALS' serial N_Vector.
//
// CVODE and KINSOL do all their arithmetic on the state through the vector's table of
// operations: a BDF step calls a linear sum some 10 to 20 times, a weighted norm a few
// times, and the predictor and the corrector their linear combinations. The serial
// vector's own kernels, as Debian 12 ships them (libsundials 6.4.1), take about 380
// instructions for a linear sum of 18 values: unoptimised code, every loop variable
// kept in memory. With the kernels below, the frames of the rough-runway take-off
// (vibrations.yaml, 40 Hz) take 22 % fewer instructions (callgrind: 626 M -> 486 M over
// three runs of its 1800 frames).
//
// use_compiled_kernels() points a serial vector's operations at plain loops over its
// contiguous array, compiled with the project: the same content, the same results up to
// rounding, and the same aliasing rules (the output may be any of the inputs). Some sums
// are grouped differently from SUNDIALS' special cases (a x + b y where it computes
// c (x - y)), so an integration's path can move by its rounding. Clones
// copy the table, so the vectors CVODE and KINSOL make from it use the kernels too. The
// rarely used operations (masks, constraint tests, quotients) keep SUNDIALS' own.
#pragma once

#include <nvector/nvector_serial.h>

namespace aw::aircraft {

// Replaces the arithmetic of `v`, a serial vector, with compiled loops; returns v.
N_Vector use_compiled_kernels(N_Vector v);

}  // namespace aw::aircraft
