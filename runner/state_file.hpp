#pragma once
// State files: a settled packing saved at the end of one run and used as the start of others
// (`particles: - state: {file: ...}`), so that a set of load cases does not re-settle its soil.
// Plain text, numbers in their shortest exact form, so a state round-trips bit for bit:
//   # dssi state 2
//   # time <t> thickness <t>
//   # counts particles <n> contacts <n> bonds <n> walls <n> cell <axes>
//   # materials <name>,<name>,...               (the writing scene's)
//   particles
//   material,group,fixed,x,y,theta,vx,vy,omega,radius,mass,inertia
//   ...
//   contacts
//   i,j,tangential,rolling
//   ...
//   bonds
//   i,j,rest_gap,tangential,rolling
//   walls
//   wall,i,tangential,rolling
//   cell                                        (a periodic cell's axes, where it was left)
//   axis,centre,length,strain_rate,servo_response
//   end
// Materials and groups are stored by name; velocities are the leapfrog half-step values;
// positions in a periodic cell are inside it.
//
// A version 2 file proves it is whole: every section present, each with the rows its counts
// line states, and the closing `end`. A short file, a missing section, a non-finite number or an
// index out of range is an error naming the file and line. Version 1 files (no counts, no `end`,
// written before 2026-12-16) stay readable, with a warning that a cut would go unnoticed.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene.hpp"
#include "engine/world.hpp"

namespace dssi::runner {

void write_state(const std::filesystem::path& path, const World& w);

struct LoadedState {
  std::vector<ParticleSpec> particles;
  std::vector<std::string> materials, groups;  // names, per particle
  std::vector<SavedContact> contacts;           // indices relative to the state's first particle
  std::vector<SavedBond> bonds;
  std::vector<SavedWallContact> walls;          // flat walls' history, by wall name
  std::optional<CellState> cell;                 // a periodic cell's axes (no particle images)
  double thickness = 1;
  std::vector<std::string> warnings;            // for the scene's warnings (version 1 files)
};

// Reads a state file; throws std::runtime_error naming the file and line of a bad entry.
LoadedState read_state(const std::filesystem::path& path);

}  // namespace dssi::runner
