// occsim: the command-line front end. All logic lives in cli.cpp so that tests can run it.
#include <iostream>

#include "app/cli.h"

int main(int argc, char** argv) { return occsim::app::run(argc, argv, std::cout, std::cerr); }
