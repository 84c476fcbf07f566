// golden_compare TOLERANCES EXPECTED ACTUAL: exit 0 when ACTUAL matches EXPECTED under the
// tolerance table (golden_compare.h), 1 with the first difference on stdout when it does not,
// 2 when a file cannot be read or the table is malformed.

#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "golden_compare.h"

namespace {

std::string ReadFile(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(std::string("cannot read ") + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: golden_compare TOLERANCES EXPECTED ACTUAL\n";
    return 2;
  }
  try {
    const auto tolerances = ringtoss::golden::ParseTolerances(ReadFile(argv[1]), argv[1]);
    const auto mismatch = ringtoss::golden::FirstMismatch(ReadFile(argv[2]), ReadFile(argv[3]), tolerances);
    if (mismatch) {
      std::cout << *mismatch << "\n";
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "golden_compare: " << e.what() << "\n";
    return 2;
  }
}
