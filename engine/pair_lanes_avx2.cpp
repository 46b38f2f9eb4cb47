// The lane kernel for x86-64-v3 (AVX2); the flags are set in engine/CMakeLists.txt.
#define DSSI_LANES_ENTRY block_forces_avx2
#define DSSI_LANES_WIDTH 4
#include "engine/pair_lanes_body.hpp"
