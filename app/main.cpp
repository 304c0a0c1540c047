// occsim: the command-line front end. All logic lives in cli.cpp so that tests can run it.
#include <iostream>

#include "app/cli.h"
#include "app/interrupt.h"

int main(int argc, char** argv) {
  occsim::app::install_interrupt_handlers();
  return occsim::app::run(argc, argv, std::cout, std::cerr);
}
