// The lane kernel for x86-64-v4 (AVX-512); the flags are set in engine/CMakeLists.txt.
#define DSSI_LANES_ENTRY block_forces_avx512
#define DSSI_LANES_WIDTH 8
#include "engine/pair_lanes_body.hpp"
