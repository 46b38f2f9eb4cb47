// The lane kernel for x86-64 (SSE2): the lanes every x86-64 CPU runs; the flags are set in engine/CMakeLists.txt.
#define DSSI_LANES_ENTRY block_forces_sse2
#define DSSI_LANES_WIDTH 2
#include "engine/pair_lanes_body.hpp"
