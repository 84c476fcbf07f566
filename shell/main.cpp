#include <unistd.h>

#include <iostream>

#include "shell/cli.h"
#include "shell/stdout_buffer.h"

int main(int argc, char** argv) {
  const bool terminal = isatty(STDIN_FILENO) && isatty(STDOUT_FILENO);
  ringtoss::shell::StdoutBuffer stdout_buffer;
  std::ostream out(&stdout_buffer);
  return ringtoss::shell::RunMain(argc, argv, terminal, std::cin, out, std::cerr);
}
