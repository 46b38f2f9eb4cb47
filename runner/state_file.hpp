#pragma once
// State files: a settled packing saved at the end of one run and used as the start of others
// (`particles: - state: {file: ...}`), so that a set of load cases does not re-settle its soil.
// Plain text, numbers in their shortest exact form, so a state round-trips bit for bit:
//   # dssi state 1
//   # time <t> thickness <t>
//   particles
//   material,group,fixed,x,y,theta,vx,vy,omega,radius,mass,inertia
//   ...
//   contacts
//   i,j,tangential,rolling
//   ...
//   bonds
//   i,j,rest_gap,tangential,rolling
//   walls                                  (only where the scene has flat walls)
//   wall,i,tangential,rolling
//   cell                                   (only in a periodic cell: where it was left)
//   axis,centre,length,strain_rate,servo_response
// Materials and groups are stored by name; velocities are the leapfrog half-step values;
// positions in a periodic cell are inside it.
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
};

// Reads a state file; throws std::runtime_error naming the file and line of a bad entry.
LoadedState read_state(const std::filesystem::path& path);

}  // namespace dssi::runner
