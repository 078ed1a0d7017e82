// A small bonded sample generator, quick and deterministic, with a known
// structure: the `particles` sites of a triangular lattice nearest its
// centre (a disk-shaped cut), every lattice neighbour bonded. Not the
// paper's sample: the scenes run on prepared samples
// (dem/sample_preparation.h). The lattice serves the tests (e.g. its
// closed-form moduli), the DEM benchmark and the stability study's
// time-step sweep.
//
// The lattice spacing is the mean diameter (D_min + D_max)/2 with
// D_max = diameter_ratio D_min. With diameter_ratio = 1 the disks touch;
// otherwise diameters are drawn uniformly in [D_min, D_max] (GSL mt19937,
// seeded by SampleParameters::seed) and neighbours overlap or leave a gap;
// the bonds store that reference, so every contact action starts at zero.
// Solid fraction pi/(2 sqrt 3) ~ 0.907 for the monodisperse lattice,
// coordination 6 inside. Uses particles, minimum_diameter, diameter_ratio,
// density and seed of SampleParameters.
#pragma once

#include "dem/parameters.h"
#include "dem/sample.h"

namespace swellcheck::dem
{
  Sample make_bonded_triangular_lattice(const SampleParameters &parameters);
} // namespace swellcheck::dem
