#pragma once
// External forces and prescribed kinematics per particle group, as functions of time.
// Fixed boundary groups take neither (the runner refuses such scenes).
#include <cstdint>
#include <vector>

#include "engine/particles.hpp"
#include "engine/time_function.hpp"

namespace dssi {

struct GroupLoad {
  std::uint16_t group = 0;
  TimeFunction fx, fy, torque;
  // false: the functions give the group's total force, shared equally by its particles;
  // true: each particle receives the full value.
  bool per_particle = false;
};

enum class MotionKind : std::uint8_t { free, velocity, displacement };

// Prescribed motion of a group, per component (x, y, rotation). A velocity function gives the
// velocity itself; a displacement function gives the displacement from the reference position.
// Rotation supports velocity only.
struct GroupMotion {
  std::uint16_t group = 0;
  MotionKind x = MotionKind::free, y = MotionKind::free, rotation = MotionKind::free;
  TimeFunction fx, fy, frot;
};

// Per-group values for one step, looked up by the update pass.
struct StepLoads {
  std::vector<double> fx, fy, torque;  // force on each particle of the group
  // every group's three values are group 0's, bit for bit (no loads at all, or the same on
  // every group): the update then reads them once instead of per particle
  bool uniform = true;
};

struct StepMotion {
  // per group: bit 0/1/2 = x/y/rotation velocity given; bit 3/4 = x/y displacement given
  std::vector<std::uint8_t> mask;
  std::vector<double> vx, vy, omega;  // velocities at t_{n+1/2}
  std::vector<double> ux, uy;         // displacements from reference at t_{n+1}
};

inline constexpr std::uint8_t kMoveVx = 1, kMoveVy = 2, kMoveOmega = 4, kMoveUx = 8, kMoveUy = 16;

std::vector<std::uint32_t> group_sizes(const GroupIndex& groups);

// Loads at time t, for the step that starts at t.
void evaluate_loads(const std::vector<GroupLoad>& loads, const std::vector<std::uint32_t>& sizes,
                    double t, StepLoads& out);
// Velocities at t + dt/2 and displacements at t + dt, for the step that starts at t.
void evaluate_motion(const std::vector<GroupMotion>& motions, std::size_t n_groups, double t,
                     double dt, StepMotion& out);

}  // namespace dssi
