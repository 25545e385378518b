#pragma once
// The Parallel DEVS kernel: include this for everything.
#include "scn/devs/coupled.hpp"
#include "scn/devs/error.hpp"
#include "scn/devs/model.hpp"
#include "scn/devs/port.hpp"
#include "scn/devs/simulator.hpp"
#include "scn/devs/time.hpp"
