// occsim: the command-line front end. All logic lives in cli.cpp so that tests can run it; here
// are the process-wide settings and the last-resort handlers (app::run_program_main: no
// exception ever leaves main, and a failure to write standard output is an error too: occsim
// guide > /dev/full).
#include "app/cli.h"
#include "app/failure_report.h"
#include "app/interrupt.h"
#include "io/output_file.h"
#include "io/process_memory.h"

int main(int argc, char** argv) {
  occsim::io::keep_freed_memory_for_reuse();
  occsim::app::install_last_resort_handler();
  occsim::app::install_interrupt_handlers();
  occsim::io::fail_writes_past_file_size_limit();
  return occsim::app::run_program_main(argc, argv);
}
