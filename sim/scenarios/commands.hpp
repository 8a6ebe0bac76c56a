// The navbox-sim commands; each returns the process exit status.
#pragma once

namespace navbox::sim {

int command_flight(int argc, char** argv);
int command_montecarlo(int argc, char** argv);
int command_lr24h(int argc, char** argv);
int command_precision(int argc, char** argv);
int command_fly(int argc, char** argv);

}  // namespace navbox::sim
