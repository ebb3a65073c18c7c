// Writes a unit's modelDescription.xml from the variable table the unit's binary is built from
// (lib/src/rt/fmu_unit.cpp), so that the description and the binary cannot disagree.
// Usage: fmu-model-description 2|3 TOKEN MODEL_IDENTIFIER OUTPUT
#include <cstdio>
#include <fstream>
#include <string>

#include "dutycycle/rt/fmu_unit.hpp"

int main(int argc, char** argv) {
  if (argc != 5 || (std::string(argv[1]) != "2" && std::string(argv[1]) != "3")) {
    std::fprintf(stderr, "usage: fmu-model-description 2|3 TOKEN MODEL_IDENTIFIER OUTPUT\n");
    return 64;
  }
  std::ofstream out(argv[4], std::ios::binary);
  out << dutycycle::fmu::model_description(std::stoi(argv[1]), argv[2], argv[3]);
  out.close();
  if (!out) {
    std::fprintf(stderr, "fmu-model-description: %s: cannot write\n", argv[4]);
    return 73;
  }
  return 0;
}
