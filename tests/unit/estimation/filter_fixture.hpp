// Shared helpers of the LR-INS tests, in three parts: filter_basics.hpp
// (aliases, rotations, options), filter_sim.hpp (truth, measurements, feeding,
// delay line, keyframe odometry), filter_snapshot.hpp (read-out, comparison).
#pragma once

#include "tests/unit/estimation/filter_basics.hpp"
#include "tests/unit/estimation/filter_sim.hpp"
#include "tests/unit/estimation/filter_snapshot.hpp"
