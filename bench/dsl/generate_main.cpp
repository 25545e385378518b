// dsl_bench_gen N FILE: writes the generated scenario, for timing `scn lint FILE`.
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "generate.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: dsl_bench_gen N FILE\n";
    return 2;
  }
  std::ofstream out(argv[2]);
  out << scn::bench::generate_scenario(std::atoi(argv[1]));
  return out ? 0 : 1;
}
