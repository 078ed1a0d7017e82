#include "reports/command_line.h"

#include <iostream>

int main(int argc, char **argv)
{
  return swellcheck::reports::run_command_line(argc, argv, std::cout, std::cerr);
}
