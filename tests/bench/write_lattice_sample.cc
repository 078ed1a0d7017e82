// Writes a bonded triangular lattice of N disks as a sample directory,
// OUT/lattice-N/sample/, for memory and speed measurements of whole runs
// on samples larger than the preparation makes quickly:
//   build/tests/bench/swellcheck-lattice-sample 100000 /tmp/lattice
// then a scene with `set directory = /tmp/lattice/lattice-100000/sample`
// in its Sample section (README, "Speed").
#include "dem/lattice_sample.h"
#include "rundir/run_directory.h"
#include "rundir/sample_files.h"

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

int main(int argc, char **argv)
{
  if (argc != 3)
    {
      std::cerr << "usage: swellcheck-lattice-sample N OUT\n";
      return 2;
    }
  try
    {
      swellcheck::dem::SampleParameters parameters;
      parameters.particles = static_cast<unsigned>(std::stoul(argv[1]));
      const swellcheck::dem::Sample sample = swellcheck::dem::make_bonded_triangular_lattice(parameters);
      const swellcheck::rundir::RunDirectory directory(argv[2], "lattice-" + std::string(argv[1]));
      swellcheck::rundir::write_sample_directory(directory, sample, parameters, {{"procedure", "triangular lattice"}});
      std::cout << directory.path("sample").string() << "\n";
    }
  catch (const std::exception &error)
    {
      std::cerr << "swellcheck-lattice-sample: " << error.what() << "\n";
      return 2;
    }
  return 0;
}
