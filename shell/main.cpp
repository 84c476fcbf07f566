#include <unistd.h>

#include <iostream>

#include "shell/cli.h"

int main(int argc, char** argv) {
  const bool terminal = isatty(STDIN_FILENO) && isatty(STDOUT_FILENO);
  return ringtoss::shell::RunMain(argc, argv, terminal, std::cin, std::cout, std::cerr);
}
