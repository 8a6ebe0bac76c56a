// navbox-rt's process: reads and checks the board, opens the devices of its
// hardware (RtHardware: the Linux ports of a real board, or the simulated
// hardware of pc-sim in navbox-rt-sim), starts the drivers, the LR-INS and
// the DDS link, runs the threads of DESIGN.md with the board's priorities and
// CPUs, prints a health line each second, and stops them cleanly on
// SIGINT/SIGTERM, at the end of --duration or when the hardware says the run
// is over. Every device and driver is checked before the first RT thread
// starts: a missing or wrong device stops the process with a message, no
// thread started.
#pragma once

#include "rt_core/app/rt_hardware.hpp"
#include "rt_core/app/rt_options.hpp"

namespace navbox::app {

/// The whole of navbox-rt after the command line; returns the exit status.
int run_rt_process(const RtOptions& options, RtHardware& hardware);

/// The description at the top of navbox-rt's --help.
extern const char* const kRtDescription;

}  // namespace navbox::app
